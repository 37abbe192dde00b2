// TriangleMesh: the piecewise-linear domain every topology algorithm works on (paper 1,
// section VI-A: tensors sampled at vertices, linear inside triangles).
//
// A grid becomes triangles by splitting every cell (i, j) along the same diagonal, from its
// lower-left corner (i, j) to its upper-right corner (i + 1, j + 1):
//   triangle 2c:     (i, j), (i + 1, j), (i + 1, j + 1)
//   triangle 2c + 1: (i, j), (i + 1, j + 1), (i, j + 1)      with c = j (nx - 1) + i
// so every filter agrees on where the degenerate points are. Triangles are counterclockwise.
#ifndef tfd_TriangleMesh_h
#define tfd_TriangleMesh_h

#include "BasisField.h" // for tfd::Grid

#include <array>
#include <cstdint>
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
  static TriangleMesh FromTriangles(std::vector<double> xy, std::vector<Id> triangles);

  Id NumberOfPoints() const { return static_cast<Id>(this->XY.size() / 2); }
  Id NumberOfTriangles() const { return static_cast<Id>(this->Triangles.size() / 3); }
  const double* Point(Id p) const { return &this->XY[2 * p]; }
  const Id* Triangle(Id t) const { return &this->Triangles[3 * t]; }

  /// The triangle across edge k of triangle t (edge k joins corners k and k + 1), or -1 on the
  /// boundary.
  Id Neighbor(Id t, int k) const { return this->Neighbors[3 * t + k]; }

  /// Barycentric coordinates of (x, y) in triangle t.
  std::array<double, 3> Barycentric(Id t, double x, double y) const;

  /// The triangle containing (x, y), walking from `hint` (any triangle, or -1); -1 if the point
  /// is outside the mesh.
  Id Locate(double x, double y, Id hint = -1) const;

  /// The grid this mesh came from, if any (size[0] == 0 otherwise).
  const Grid& SourceGrid() const { return this->Grid_; }

  /// Median edge length: the scale for radii given "in cells".
  double TypicalEdgeLength() const { return this->EdgeLength; }

private:
  void BuildNeighbors();
  void BuildBuckets();
  Id LocateInBuckets(double x, double y) const;

  std::vector<double> XY;
  std::vector<Id> Triangles;
  std::vector<Id> Neighbors;
  Grid Grid_;
  double EdgeLength = 1.0;
  // Uniform buckets of triangles by bounding box, to start walks on general meshes.
  double BucketOrigin[2] = { 0.0, 0.0 };
  double BucketSize = 1.0;
  int BucketCount[2] = { 0, 0 };
  std::vector<Id> BucketStart, BucketTriangles;
};

} // namespace tfd

#endif
