// tfdTensorFieldInput: what every topology filter reads from its input: the triangle mesh and
// the deviator w = (Txx - Tyy) / 2 + i Txy at each point (alpha(T) of paper 1, VI-B3). The
// rendering modules read their input the same way.
#ifndef tfdTensorFieldInput_h
#define tfdTensorFieldInput_h

#include "tfdFiltersCommonModule.h" // for export macro
#include "tfdPlanarDomain.h"

#include "TriangleMesh.h"

#include <string>
#include <vector>

class vtkDataArray;
class vtkDataSet;
class vtkInformation;

namespace tfd
{
struct TensorFieldInput
{
  PlanarDomain domain;
  TriangleMesh mesh;
  std::vector<double> u, v;
};

/// The input ports every topology filter has: port 0 the tensor field (vtkImageData or
/// vtkPolyData), port 1 (if any) an optional data set of the given type (points or seeds).
TFDFILTERSCOMMON_EXPORT void FillTopologyInputPort(
  int port, vtkInformation* info, const char* optionalType);

/// Fills field from input and its tensor array (null: the input has none). Returns "" or why
/// the input cannot be used.
TFDFILTERSCOMMON_EXPORT std::string ReadTensorFieldInput(
  vtkDataSet* input, vtkDataArray* tensors, TensorFieldInput& field);
}

#endif
