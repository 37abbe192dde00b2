#include "tfdTensorFieldInput.h"

#include "tfdTensorArrays.h"

#include "Error.h"

#include "vtkAlgorithm.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkInformation.h"

namespace tfd
{

void FillTopologyInputPort(int port, vtkInformation* info, const char* optionalType)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  if (port == 0)
  {
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
    info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    return;
  }
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), optionalType);
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
}

std::string ReadTensorFieldInput(vtkDataSet* input, vtkDataArray* tensors, TensorFieldInput& field)
{
  if (!input)
  {
    return "no input";
  }
  if (!tensors)
  {
    return "the input has no point tensors (set the active tensors or name the array with "
           "SetInputArrayToProcess)";
  }
  std::string why = ReadPlanarDomain(input, field.domain);
  if (!why.empty())
  {
    return why;
  }
  if (tensors->GetNumberOfTuples() != field.domain.numberOfPoints)
  {
    return "the tensor array has " + std::to_string(tensors->GetNumberOfTuples()) +
      " tuples for " + std::to_string(field.domain.numberOfPoints) + " points";
  }
  if (!ReadDeviators(tensors, field.u, field.v, why))
  {
    return why;
  }
  try
  {
    field.mesh = MakeTriangleMesh(field.domain);
  }
  catch (const Error& e)
  {
    return e.what();
  }
  if (field.mesh.NumberOfTriangles() == 0)
  {
    return "the input has no triangles (an image needs at least 2 x 2 points)";
  }
  return {};
}

} // namespace tfd
