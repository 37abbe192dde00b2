// SurfaceDegeneratePoints: the degenerate points of a tangent tensor field on a SurfaceMesh,
// with index, position and type (paper 1, sections VI-A and VI-C: the planar topology on the
// triangles of a surface, without a parameterization).
//
// A triangle holds a zero of w when its index (SurfaceTransport::TriangleIndex) is nonzero: the
// sum of its edges' Deltas and twice its curvature, exact, so the tensor indices of a closed mesh
// sum to its Euler characteristic. The zero's position is where the triangle's linear field (its
// corners' values carried into corner 0's frame) vanishes: tfd::TriangleZero, or the nearest
// point of the triangle where the curvature makes the carried values disagree with the index.
// An edge whose two vertices have w = 0 exactly makes its triangles a degenerate region, reported
// once per connected region.
//
// Merging and types follow the planar code (DegeneratePoints.h): points closer than the merge
// radius (in 3D, in typical edge lengths) are one cluster, whose index is the sum of its
// triangles' (so merging keeps the sum); a cluster of index 0 is a close pair reported unmerged;
// an index +1 point is a node, center or focus by how the major eigenvector turns against the
// direction away from it at the vertices around the cluster.
#ifndef tfd_SurfaceDegeneratePoints_h
#define tfd_SurfaceDegeneratePoints_h

#include "DegeneratePoints.h"
#include "SurfaceField.h"
#include "SurfaceTransport.h"

#include <array>
#include <vector>

namespace tfd
{

/// A triangle with a nonzero index.
struct SurfaceZero
{
  double x = 0.0, y = 0.0, z = 0.0;
  std::array<double, 3> barycentric = { 0.0, 0.0, 0.0 };
  SurfaceMesh::Id triangle = -1;
  int sign = 0; ///< the triangle's vector index: +1 (wedge), -1 (trisector), rarely +-2
};

struct SurfaceDegeneratePoint
{
  double x = 0.0, y = 0.0, z = 0.0;
  std::array<double, 3> barycentric = { 0.0, 0.0, 0.0 }; ///< in `triangle`, corner by corner
  double index = 0.0; ///< tensor index: +-1/2, +-1, ..., N/2
  DegenerateType type = DegenerateType::Wedge;
  SurfaceMesh::Id triangle = -1;
  int members = 1; ///< triangles merged into it
};

/// Each vertex's octant code of w (the detector decides most triangles from them).
std::vector<unsigned char> OctantCodes(const SurfaceField& field);

/// Phase 1 over triangles [begin, end) (independent per triangle; callers may split the range
/// across threads): the triangles with a nonzero index (the same as
/// SurfaceTransport::TriangleIndex), and the triangles with an all-zero edge. `octants` is
/// OctantCodes(field).
void FindSurfaceZeros(const SurfaceTransport& transport, const SurfaceField& field,
  const std::vector<unsigned char>& octants, SurfaceMesh::Id begin, SurfaceMesh::Id end,
  std::vector<SurfaceZero>& zeros, std::vector<SurfaceMesh::Id>& zeroTriangles);

/// Phase 2: clusters, indices and types (options as in the plane: merge, and the merge radius
/// in typical edge lengths, at least 2.5).
std::vector<SurfaceDegeneratePoint> ClassifySurfaceDegeneratePoints(
  const SurfaceTransport& transport, const SurfaceField& field,
  const std::vector<SurfaceZero>& zeros, const std::vector<SurfaceMesh::Id>& zeroTriangles,
  const DegeneratePointOptions& options = {});

/// Both phases, phase 1 split across tfd::ParallelFor (the result does not depend on the split).
std::vector<SurfaceDegeneratePoint> FindSurfaceDegeneratePoints(const SurfaceTransport& transport,
  const SurfaceField& field, const DegeneratePointOptions& options = {});

} // namespace tfd

#endif
