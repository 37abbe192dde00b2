// TriangleMesh: the piecewise-linear domain every topology algorithm works on (paper 1,
// section VI-A: tensors sampled at vertices, linear inside triangles).
//
// A grid becomes triangles by splitting every cell (i, j) along the same diagonal, from its
// lower-left corner (i, j) to its upper-right corner (i + 1, j + 1):
//   triangle 2c:     (i, j), (i + 1, j), (i + 1, j + 1)
//   triangle 2c + 1: (i, j), (i + 1, j + 1), (i, j + 1)      with c = j (nx - 1) + i
// so every filter agrees on where the degenerate points are. Triangles are counterclockwise.
// A grid's triangles, points and neighbours are computed on the fly, not stored.
#ifndef tfd_TriangleMesh_h
#define tfd_TriangleMesh_h

#include "Grid.h"

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace tfd
{

class TriangleMesh
{
public:
  using Id = std::int64_t;

  /// The triangulated grid described above.
  static TriangleMesh FromGrid(const Grid& grid);

  /// A planar mesh from points (x, y interleaved) and triangles (three point ids each).
  /// Throws tfd::Error for ids out of range. Triangles are reoriented counterclockwise.
  /// Neighbours and the point-location buckets are built on first use (thread-safe), so work
  /// that only visits triangles (finding first-order zeros) does not pay for them.
  /// `counterclockwise` promises that every triangle already is, which skips that pass.
  static TriangleMesh FromTriangles(
    std::vector<double> xy, std::vector<Id> triangles, bool counterclockwise = false);

  /// A mesh over arrays it does not own (for example VTK's own point and connectivity arrays):
  /// point p at coordinates[stride p], [stride p + 1]; triangle t's ids at triangles[3 t ..].
  /// The caller keeps the arrays alive as long as the mesh and promises ids in range and
  /// counterclockwise triangles.
  static TriangleMesh View(const double* coordinates, int stride, Id numberOfPoints,
    const Id* triangles, Id numberOfTriangles);

  TriangleMesh() = default;
  TriangleMesh(TriangleMesh&&) = default;
  TriangleMesh& operator=(TriangleMesh&&) = default;
  TriangleMesh(const TriangleMesh& other);
  TriangleMesh& operator=(const TriangleMesh& other);

  Id NumberOfPoints() const
  {
    return this->IsGrid() ? static_cast<Id>(this->Grid_.size[0]) * this->Grid_.size[1]
                          : this->PointCount;
  }
  Id NumberOfTriangles() const
  {
    return this->IsGrid() ? 2 * static_cast<Id>(this->Grid_.size[0] - 1) * (this->Grid_.size[1] - 1)
                          : this->TriangleCount;
  }
  std::array<double, 2> Point(Id p) const
  {
    if (this->IsGrid())
    {
      const Id nx = this->Grid_.size[0];
      return { this->Grid_.origin[0] + static_cast<double>(p % nx) * this->Grid_.spacing[0],
        this->Grid_.origin[1] + static_cast<double>(p / nx) * this->Grid_.spacing[1] };
    }
    const double* c = this->Coordinates + this->Stride * p;
    return { c[0], c[1] };
  }
  std::array<Id, 3> Triangle(Id t) const
  {
    if (this->IsGrid())
    {
      const Id nx = this->Grid_.size[0], c = t / 2;
      const Id a = (c / (nx - 1)) * nx + c % (nx - 1);
      return (t & 1) ? std::array<Id, 3>{ a, a + nx + 1, a + nx }
                     : std::array<Id, 3>{ a, a + 1, a + nx + 1 };
    }
    const Id* v = this->Triangles + 3 * t;
    return { v[0], v[1], v[2] };
  }

  /// The triangle across edge k of triangle t (edge k joins corners k and k + 1), or -1 on the
  /// boundary.
  Id Neighbor(Id t, int k) const
  {
    return this->IsGrid() ? this->GridNeighbor(t, k) : this->MeshNeighbors()[3 * t + k];
  }

  /// True for a mesh made by FromGrid.
  bool IsGrid() const { return this->Grid_.size[0] > 1; }

  /// Barycentric coordinates of (x, y) in triangle t.
  std::array<double, 3> Barycentric(Id t, double x, double y) const;

  /// The triangle containing (x, y), walking from `hint` (any triangle, or -1); -1 if the point
  /// is outside the mesh.
  Id Locate(double x, double y, Id hint = -1) const;

  /// The grid this mesh came from, if any (size[0] == 0 otherwise).
  const Grid& SourceGrid() const { return this->Grid_; }

  /// xmin, xmax, ymin, ymax of the points.
  std::array<double, 4> Bounds() const;

  /// Median edge length: the scale for radii given "in cells".
  double TypicalEdgeLength() const { return this->EdgeLength; }

private:
  Id GridNeighbor(Id t, int k) const;
  const std::vector<Id>& MeshNeighbors() const;
  Id LocateInBuckets(double x, double y) const;

  // A mesh's storage: its own (OwnedXY, OwnedTriangles) or someone else's; always read through
  // the pointers.
  std::vector<double> OwnedXY;
  std::vector<Id> OwnedTriangles;
  const double* Coordinates = nullptr;
  int Stride = 2;
  Id PointCount = 0;
  const Id* Triangles = nullptr;
  Id TriangleCount = 0;
  void PointAtOwned();
  void MeasureEdges();
  Grid Grid_;
  double EdgeLength = 1.0;

  // Built on first use: neighbours across each edge, and uniform buckets of triangles by
  // bounding box to start point-location walks.
  struct Lazy
  {
    std::once_flag neighborsBuilt, bucketsBuilt;
    std::vector<Id> neighbors;
    double bucketOrigin[2] = { 0.0, 0.0 };
    double bucketSize = 1.0;
    int bucketCount[2] = { 0, 0 };
    std::vector<Id> bucketStart, bucketTriangles;
  };
  std::shared_ptr<Lazy> Cache = std::make_shared<Lazy>();
  void BuildNeighbors(Lazy& lazy) const;
  void BuildBuckets(Lazy& lazy) const;
};

} // namespace tfd

#endif
