/**
 * tfdTensorArrays: moving tensor fields in and out of VTK arrays, per the data contract in
 * docs/arrays.md.
 *
 * Tensors travel as VTK's 9-component row-major 3x3 layout with the z row and column zero, the
 * layout vtkTensorGlyph and ParaView show as is. Readers also take the 6-component symmetric
 * order XX, YY, ZZ, XY, YZ, XZ. Only the in-plane part (xx, xy, yy) is used; the off-diagonal
 * pair is averaged.
 */
#ifndef tfdTensorArrays_h
#define tfdTensorArrays_h

#include "tfdFiltersCommonModule.h" // for export macro

#include "SymmetricTensor.h" // for tfd::SymmetricTensor
#include "vtkType.h"          // for vtkIdType

#include <string> // for std::string
#include <vector> // for std::vector

#include "vtkSmartPointer.h" // for vtkSmartPointer

class vtkDataArray;
class vtkDoubleArray;
class vtkPointData;

namespace tfd
{
/// Fixed array names (docs/arrays.md).
namespace arrays
{
constexpr const char* Tensors = "Tensors";
constexpr const char* MajorEigenvector = "MajorEigenvector";
constexpr const char* MinorEigenvector = "MinorEigenvector";
constexpr const char* Anisotropy = "Anisotropy";
/// Point data of surface fields: the unit vertex normals the tangent tensors are normal to.
constexpr const char* Normals = "Normals";
/// Field data of a designed field: every design element's centre (x, y, 0) and tensor index.
constexpr const char* ElementCenter = "ElementCenter";
constexpr const char* ElementIndex = "ElementIndex";
/// Point data of degenerate points: the element whose centre the point is, -1 if induced.
constexpr const char* ElementId = "ElementId";
}

/**
 * Reads a 9- or 6-component tensor array into planar symmetric tensors. Returns false and says
 * why for another number of components or a NaN or infinite value (naming the tuple).
 */
TFDFILTERSCOMMON_EXPORT bool ReadPlanarTensors(
  vtkDataArray* array, std::vector<SymmetricTensor>& tensors, std::string& why);

/**
 * Reads the deviator w = (Txx - Tyy) / 2 + i Txy of a 9- or 6-component tensor array: the vector
 * field alpha(T) of paper 1, VI-B3, that the topology algorithms work on. Same checks and
 * messages as ReadPlanarTensors.
 */
TFDFILTERSCOMMON_EXPORT bool ReadDeviators(
  vtkDataArray* array, std::vector<double>& u, std::vector<double>& v, std::string& why);

/**
 * The array in slot if nothing but slot holds it any more (no earlier output still shows it),
 * else a new one put in slot: lets filters reuse their output memory between executions.
 */
template <typename ArrayType>
ArrayType* RecycledArray(vtkSmartPointer<ArrayType>& slot)
{
  if (!slot || slot->GetReferenceCount() > 1)
  {
    slot = vtkSmartPointer<ArrayType>::New();
  }
  return slot;
}

/**
 * The contract arrays of one tensor field. A filter that keeps the set between executions lets
 * AddTensorFieldArrays reuse arrays nobody else holds any more, which saves allocating and
 * page-faulting fresh memory on every update of an interactive pipeline.
 */
struct TFDFILTERSCOMMON_EXPORT TensorFieldArrays
{
  vtkSmartPointer<vtkDoubleArray> tensors, major, minor, anisotropy;
};

/**
 * Adds the contract arrays for n points to pd: Tensors (active tensors, 9 components),
 * MajorEigenvector (active vectors) and MinorEigenvector (unit, (0, 0, 0) at degenerate
 * points), Anisotropy (major minus minor eigenvalue). The tensor at point k is base[k] (or zero
 * when base is null) plus the traceless tensor with deviator u[k] + i v[k]. Runs in parallel.
 * Returns false if any resulting value is not finite (the arrays are then not added). With
 * recycle, arrays in it that only it still references are reused, and the new ones are kept.
 */
TFDFILTERSCOMMON_EXPORT bool AddTensorFieldArrays(vtkPointData* pd, vtkIdType n, const double* u,
  const double* v, const SymmetricTensor* base, TensorFieldArrays* recycle = nullptr);

/**
 * Replaces the derived contract arrays of pd held in double (MajorEigenvector, MinorEigenvector,
 * Anisotropy) by single-precision copies under the same names; the active vectors stay active.
 * Tensors and every other array are left as they are. Runs in parallel. For files: the derived
 * arrays follow from the tensors, and single precision is more than a picture needs.
 */
TFDFILTERSCOMMON_EXPORT void UseSinglePrecisionDerivedArrays(vtkPointData* pd);
}

#endif
