#include "tfdTensorFieldInput.h"

#include "tfdTensorArrays.h"

#include "Error.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"

namespace tfd
{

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
