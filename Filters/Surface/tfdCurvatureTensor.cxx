#include "tfdCurvatureTensor.h"

#include "tfdSurfaceFieldIO.h"

#include "CurvatureTensor.h"

#include "vtkDoubleArray.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(tfdCurvatureTensor);

int tfdCurvatureTensor::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  tfd::SurfaceMesh mesh;
  const std::string why = tfd::ReadSurfaceMesh(input, mesh);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  this->UpdateProgress(0.2);
  const tfd::CurvatureTensorField curvature = tfd::CurvatureTensor(mesh);
  this->UpdateProgress(0.8);
  output->ShallowCopy(input);
  if (!tfd::AddSurfaceFieldArrays(output, mesh, curvature.tensor))
  {
    output->Initialize();
    vtkErrorMacro(<< "the curvature is not finite (a degenerate or self-intersecting region?)");
    return 0;
  }
  vtkNew<vtkDoubleArray> principal;
  principal->SetName("PrincipalCurvatures");
  principal->SetNumberOfComponents(2);
  principal->SetNumberOfTuples(mesh.NumberOfPoints());
  for (vtkIdType p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    principal->SetTypedComponent(p, 0, curvature.k1[p]);
    principal->SetTypedComponent(p, 1, curvature.k2[p]);
  }
  output->GetPointData()->AddArray(principal);
  this->UpdateProgress(1.0);
  return 1;
}

void tfdCurvatureTensor::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
}
