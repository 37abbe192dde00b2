// DegeneratePoints: where the piecewise-linear tensor field's deviator vanishes, with index and
// type (paper 1, sections II and VI-A, after Delmarcelle-Hesselink and Tricoche).
//
// Through the map alpha(T) = (Re w, Im w) of section VI-B3, a degenerate point of T is a zero of
// the vector field w, and its tensor index is half the zero's vector index. Inside a triangle w
// is linear, so a triangle holds at most one isolated zero, found by testing whether the origin
// lies in the triangle spanned by the three vertex values in w-space.
//
// Points on edges and vertices: the test point is the origin perturbed symbolically to
// (eps, eps^2) in w-space (simulation of simplicity). Each edge's side test then depends only on
// its two end values, computed the same way (up to sign) from both triangles that share it, so a
// zero exactly on an edge or vertex is reported by exactly one triangle. An edge whose two
// vertices both have w = 0 exactly (and so any all-zero triangle) is part of a degenerate region
// instead, reported once per connected region.
//
// Clustering: the piecewise-linear image of a node, center, saddle or order-N zero is a small
// cloud of wedges and trisectors. Points closer than the merge radius are merged (transitively);
// the merged point's index is the winding of w around the cluster (the boundary of the cluster's
// triangles grown by two rings, all of them closer to a member than the merge radius), and its
// type comes from that index and, for index +1, from how the major eigenvector turns relative to
// the radial direction around it (node: radial, center: tangential, focus: in between). A cluster
// whose winding is 0 is a close pair that cancels; its members are reported unmerged.
#ifndef tfd_DegeneratePoints_h
#define tfd_DegeneratePoints_h

#include "TriangleMesh.h"

#include <array>
#include <cstddef>
#include <vector>

namespace tfd
{

enum class DegenerateType
{
  Wedge = 0,
  Trisector = 1,
  Node = 2,
  Center = 3,
  Focus = 4,
  Saddle = 5,
  HigherPositive = 6,
  HigherNegative = 7,
  Region = 8
};

/// "wedge", "trisector", "node", "center", "focus", "saddle", "higher-positive",
/// "higher-negative", "region".
const char* DegenerateTypeName(DegenerateType type);

/// One first-order zero of the piecewise-linear deviator.
struct FirstOrderZero
{
  double x = 0.0, y = 0.0;
  TriangleMesh::Id triangle = -1;
  int sign = 0; ///< vector index of alpha(T): +1 (wedge, tensor index +1/2) or -1 (trisector)
};

struct DegeneratePoint
{
  double x = 0.0, y = 0.0;
  double index = 0.0; ///< tensor index: +-1/2, +-1, ..., N/2
  DegenerateType type = DegenerateType::Wedge;
  TriangleMesh::Id triangle = -1; ///< the triangle it lies in
  int members = 1; ///< first-order zeros (and zero triangles) merged into it
};

struct DegeneratePointOptions
{
  bool merge = true; ///< merge clusters of first-order points (default true)
  double mergeRadius = 3.0; ///< in typical edge lengths of the mesh (default 3, at least 2.5)
};

/// The zero of w in one triangle given its vertex values w[k] = (u, v): returns the zero's
/// vector index (+1 or -1) and its barycentric coordinates, or 0 if the triangle holds none
/// under the symbolic perturbation above.
int TriangleZero(const double w[3][2], double barycentric[3]);

/// Phase 1, independent per triangle (callers may split [begin, end) across threads): the
/// first-order zeros, and the triangles with an all-zero edge (degenerate regions).
void FindFirstOrderZeros(const TriangleMesh& mesh, const double* u, const double* v,
  TriangleMesh::Id begin, TriangleMesh::Id end, std::vector<FirstOrderZero>& zeros,
  std::vector<TriangleMesh::Id>& zeroTriangles);

/// Single-linkage clusters: points closer than `radius` belong to one cluster, transitively
/// (points with a coordinate that is not finite are alone). Returns each point's cluster as the
/// index of its first point. O(n log n) on meshes of bounded density: the points are sorted into
/// square cells of side radius / 1.5, the points of a cell join without a test, and two cells up
/// to two apart are compared pair by pair only until one pair is close or all pairs are not.
std::vector<std::size_t> CloseClusters(const std::vector<std::array<double, 2>>& xy, double radius);

/// CloseClusters for points in 3D (x, y, z), with cubic cells of side radius / 1.8.
std::vector<std::size_t> CloseClusters(
  const std::vector<std::array<double, 3>>& xyz, double radius);

/// CloseClusters' labels as lists: cluster k, in the order of the clusters' first points, has
/// the points members[begin[k]] .. members[begin[k + 1] - 1], in increasing order.
struct ClusterLists
{
  std::vector<std::size_t> begin, members;
  std::size_t Count() const { return this->begin.empty() ? 0 : this->begin.size() - 1; }
};
ClusterLists GroupClusters(const std::vector<std::size_t>& label);

/// The type of a merged point of the given vector winding (twice its tensor index). For winding
/// 2, `radialAlignment` (the mean of cos 2(major angle - radial angle) around it) tells a node
/// (above 0.7), a center (below -0.7) and a focus apart; it is not read for other windings.
DegenerateType WindingType(int winding, double radialAlignment);

/// Barycentric coordinates of the zero of the linear field with corner values w[k] = (u, v),
/// clamped into the triangle (the centroid where the values are collinear).
void LinearZero(const double w[3][2], double barycentric[3]);

/// Phase 2: clusters (CloseClusters at the merge radius), indices and types.
std::vector<DegeneratePoint> ClassifyDegeneratePoints(const TriangleMesh& mesh, const double* u,
  const double* v, const std::vector<FirstOrderZero>& zeros,
  const std::vector<TriangleMesh::Id>& zeroTriangles, const DegeneratePointOptions& options);

/// Both phases on one thread.
std::vector<DegeneratePoint> FindDegeneratePoints(const TriangleMesh& mesh, const double* u,
  const double* v, const DegeneratePointOptions& options = {});

/// The index of the point of `points` nearest (x, y) (the first where all distances overflow);
/// -1 only if `points` is empty.
int NearestDegeneratePoint(const std::vector<DegeneratePoint>& points, double x, double y);

/// Winding number (in turns) of w along the boundary of a set of triangles, counterclockwise:
/// the sum of the vector indices of the zeros inside. `triangles` must be sorted.
double BoundaryWinding(const TriangleMesh& mesh, const double* u, const double* v,
  const std::vector<TriangleMesh::Id>& triangles);

/// Winding number (in turns) of w along the mesh's whole boundary (Poincare-Hopf: the sum of all
/// vector indices inside).
double DomainBoundaryWinding(const TriangleMesh& mesh, const double* u, const double* v);

} // namespace tfd

#endif
