/**
 * @class   tfdFieldEdit
 * @brief   base of the filters that edit a tensor field inside a region
 *
 * Reads the input's tensors (the active point tensors by default; 9 or 6 components) on a 2D
 * vtkImageData or planar triangle vtkPolyData, lets the subclass change them at the points inside
 * the region polygon (or everywhere, for the edits that allow it, when no polygon is given), and
 * writes the input's structure with the edited tensor field contract (docs/arrays.md). The region
 * is the points inside the polygon, together with any points and cells named by id (a cell adds
 * all its points). Every value outside the region is copied unchanged.
 *
 * A surface field (a triangle vtkPolyData not in one plane z = constant, docs/surfaces.md) is
 * edited on the surface: its region is the patch inside a closed polyline on it
 * (AddRegionSurfacePoint), with or instead of points and cells by id, and the output has the
 * surface field arrays (Tensors, Normals, MajorEigenvector, ...). Bad input and edits that cannot be done are errors with
 * an empty output.
 */
#ifndef tfdFieldEdit_h
#define tfdFieldEdit_h

#include "tfdFiltersEditingModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"

#include <array>   // for std::array
#include <cstdint> // for std::int64_t
#include <string>  // for std::string
#include <vector>  // for std::vector

namespace tfd
{
class PolarMapper;
class SurfaceTransport;
class TriangleMesh;
struct SurfaceField;
}

class TFDFILTERSEDITING_EXPORT tfdFieldEdit : public vtkDataSetAlgorithm
{
public:
  vtkTypeMacro(tfdFieldEdit, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The region: a polygon in the plane, vertex by vertex (closed implicitly). Default: none.
   */
  void AddRegionPoint(double x, double y);
  void RemoveAllRegionPoints();
  int GetNumberOfRegionPoints() const { return static_cast<int>(this->Region.size()); }
  ///@}

  ///@{
  /**
   * The region as ids: points of the input, and cells of the input (each adds all its points),
   * with or instead of the polygon. Default: none. An id out of range is an error.
   */
  void AddRegionPointId(vtkIdType id);
  void AddRegionCellId(vtkIdType id);
  void RemoveAllRegionIds();
  int GetNumberOfRegionPointIds() const { return static_cast<int>(this->RegionPointIds.size()); }
  int GetNumberOfRegionCellIds() const { return static_cast<int>(this->RegionCellIds.size()); }
  ///@}

  ///@{
  /**
   * On a surface: the region as a closed polyline on it, point by point (closed implicitly; each
   * point is snapped to its nearest vertex and the points joined by shortest edge paths; the
   * region is the smaller patch the loop cuts off, docs/editing.md). Default: none.
   */
  void AddRegionSurfacePoint(double x, double y, double z);
  void RemoveAllRegionSurfacePoints();
  int GetNumberOfRegionSurfacePoints() const { return static_cast<int>(this->SurfaceRegion.size()); }
  ///@}

protected:
  tfdFieldEdit();
  ~tfdFieldEdit() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /**
   * The edit: change the isotropic part mu and the deviator (u, v) at the points in `region`
   * (sorted ids; all points when `whole` is true). Return "" or why the edit cannot be done.
   */
  virtual std::string Edit(const tfd::TriangleMesh& mesh, const std::vector<std::int64_t>& region,
    bool whole, std::vector<double>& mu, std::vector<double>& u, std::vector<double>& v) = 0;

  /**
   * The edit on a surface field (values in the vertices' frames, SurfaceField.h), with the same
   * meaning of `region` and `whole`. Return "" or why not.
   */
  virtual std::string EditSurface(const tfd::SurfaceTransport& transport,
    const tfd::PolarMapper& mapper, const std::vector<std::int64_t>& region, bool whole,
    tfd::SurfaceField& field) = 0;

  /** Whether the edit may apply to the whole field when no region is given. */
  virtual bool AllowsWholeField() const { return true; }

  std::vector<std::array<double, 2>> Region;
  std::vector<vtkIdType> RegionPointIds;
  std::vector<vtkIdType> RegionCellIds;
  std::vector<std::array<double, 3>> SurfaceRegion;

private:
  int RequestSurface(vtkDataSet* input, vtkDataArray* tensors, vtkDataSet* output);

  tfdFieldEdit(const tfdFieldEdit&) = delete;
  void operator=(const tfdFieldEdit&) = delete;
};

#endif
