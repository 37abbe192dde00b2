/**
 * tfdPlanarDomain: the geometry of a tensor field's support, read once from a VTK data set for
 * every filter: a 2D vtkImageData (one z slice) or a planar vtkPolyData of triangles. All the
 * checks of bad input live here, so every filter rejects the same things with the same words.
 */
#ifndef tfdPlanarDomain_h
#define tfdPlanarDomain_h

#include "tfdFiltersCommonModule.h" // for export macro

#include "Grid.h"         // for tfd::Grid
#include "TriangleMesh.h" // for tfd::TriangleMesh
#include "vtkType.h"      // for vtkIdType

#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataSet;

namespace tfd
{

struct TFDFILTERSCOMMON_EXPORT PlanarDomain
{
  /// An axis-aligned image: its points are this grid (x fastest).
  bool isGrid = false;
  Grid grid;
  /// Otherwise (a mesh, or an image with a rotated direction matrix): point k at
  /// coordinates[stride k], [stride k + 1], and triangle t's counterclockwise point ids at
  /// triangleIds[3 t ..]. They point into the input's own arrays where those can be used as they
  /// are (double points, 64-bit connectivity, counterclockwise triangles), into xy and triangles
  /// below otherwise; either way the input and this domain must outlive their use.
  const double* coordinates = nullptr;
  int stride = 2;
  const TriangleMesh::Id* triangleIds = nullptr;
  vtkIdType numberOfTriangles = 0;
  std::vector<double> xy;
  std::vector<TriangleMesh::Id> triangles;
  vtkIdType numberOfPoints = 0;
  /// True for images: a triangle t lies in image cell t / 2.
  bool fromImage = false;
};

/**
 * Reads input's geometry into domain. Returns "" on success, otherwise what is wrong: an empty
 * data set, a 3D image, cells that are not triangles, a mesh that is not planar, zero-area
 * triangles, non-finite coordinates, or an unsupported data set type.
 */
TFDFILTERSCOMMON_EXPORT std::string ReadPlanarDomain(vtkDataSet* input, PlanarDomain& domain);

/// The triangle mesh topology algorithms work on (see TriangleMesh.h for the split of cells):
/// a view of the domain's arrays, valid while the domain and its input are.
TFDFILTERSCOMMON_EXPORT TriangleMesh MakeTriangleMesh(const PlanarDomain& domain);

/// The VTK cell id of triangle t of MakeTriangleMesh(domain).
inline vtkIdType CellOfTriangle(const PlanarDomain& domain, TriangleMesh::Id t)
{
  return domain.fromImage ? t / 2 : t;
}

}

#endif
