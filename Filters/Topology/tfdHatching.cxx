#include "tfdHatching.h"

#include "tfdPolylineOutput.h"
#include "tfdSurfaceFieldIO.h"

#include "CurvatureTensor.h"
#include "Error.h"
#include "Hatching.h"

#include "vtkDataSetAttributes.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(tfdHatching);

tfdHatching::tfdHatching()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

int tfdHatching::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  return 1;
}

int tfdHatching::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  tfd::SurfaceMesh mesh;
  std::string why = tfd::ReadSurfaceMesh(input, mesh);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  tfd::SurfaceField field;
  if (this->UseCurvature)
  {
    field = tfd::CurvatureTensor(mesh).tensor;
  }
  else if (!(why = tfd::ReadSurfaceField(
               this->GetInputArrayToProcess(0, inputVector), mesh, field)).empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  this->UpdateProgress(0.2);
  tfd::HatchingOptions options;
  options.spacing = this->Spacing * mesh.BoundingDiagonal();
  options.testRatio = this->TestRatio;
  options.stepSize = this->StepSize;
  options.stopAtDegeneratePoints = this->StopAtDegeneratePoints;
  tfd::HatchingLines lines;
  try
  {
    const tfd::SurfaceTransport transport(mesh);
    lines = tfd::TraceHatching(transport, field, options);
  }
  catch (const tfd::Error& e)
  {
    vtkErrorMacro(<< e.what() << " (Spacing " << this->Spacing << " of the diagonal)");
    return 0;
  }
  this->UpdateProgress(0.9);
  std::vector<tfd::PolylineRecord> records;
  vtkNew<vtkIdTypeArray> cells;
  cells->SetName("CellId");
  for (const auto* family : { &lines.major, &lines.minor })
  {
    for (const tfd::SurfaceTrace& t : *family)
    {
      if (t.triangles.size() < 2)
      {
        continue; // as WritePolylines drops it
      }
      records.push_back({ &t.xyz, -1,
        family == &lines.major ? tfd::EigenFamily::Major : tfd::EigenFamily::Minor, t.end, t.end,
        3 });
      for (tfd::SurfaceMesh::Id c : t.triangles)
      {
        cells->InsertNextValue(c);
      }
    }
  }
  tfd::WritePolylines(records, true, output);
  output->GetPointData()->AddArray(cells);
  this->UpdateProgress(1.0);
  return 1;
}

void tfdHatching::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "UseCurvature: " << this->UseCurvature << "\n";
  os << indent << "Spacing: " << this->Spacing << "\n";
  os << indent << "TestRatio: " << this->TestRatio << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "StopAtDegeneratePoints: " << this->StopAtDegeneratePoints << "\n";
}
