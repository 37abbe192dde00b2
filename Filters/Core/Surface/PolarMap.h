// PolarMap: geodesic polar maps, the discrete exponential map that carries a planar design
// element to a surface (paper 1, section VII-C, after Zhang et al.'s vector field design on
// surfaces).
//
// From a source point on the surface and a reference tangent direction there, every vertex q
// within a reach gets its geodesic distance r, the polar angle theta at the source (from the
// reference direction, counterclockwise) of the geodesic that reaches q, and the frame angle
// phi: the polar angle in q's own frame (SurfaceMesh.h) of the reference direction carried to q
// by parallel transport along that geodesic. A planar pattern is then read at
// (r cos theta, r sin theta), and a deviator w in the source's frame is e^{2 i phi} w in q's.
//
// How: Dijkstra-ordered propagation over the triangles (a fast-marching scheme with a point
// source, as Novotni and Klein's "Computing geodesic distances on triangular meshes", 2002).
// When a vertex of triangle (a, b, c) is settled with a and b both reached, the triangle is
// unfolded into the plane and the virtual source S is placed at distance r_a from a and r_b
// from b, on the far side of ab; if the segment S c crosses ab, c is a candidate at |S c|, its
// polar angle that of S c turned by the angle that maps the unfolded plane to the source's
// (interpolated between a's and b's along ab), and its frame that of the direction back to S
// turned by pi. Otherwise c is reached through a vertex: r_a + |a c|, the polar angle of the
// exponential map's step (Schmidt, Grimm and Wyvill 2006: U_c = U_a + (c - a) in a's carried
// frame), the frame carried along the edge (the mesh's connection). The smallest candidate
// wins. A vertex settled too early (a neighbour across an obtuse or a near-source triangle is
// settled after it) is settled again when a candidate improves it, so the map is exact on flat
// meshes and the error on curved ones is that of unfolding, about one edge length's curvature.
#ifndef tfd_PolarMap_h
#define tfd_PolarMap_h

#include "SurfaceMesh.h"

#include <array>
#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

namespace tfd
{

/// A point of the surface: a triangle and the barycentric weights of its corners (each >= 0,
/// summing to 1).
struct SurfacePoint
{
  SurfaceMesh::Id triangle = 0;
  std::array<double, 3> barycentric = { 1.0, 0.0, 0.0 };
};

/// The surface point at vertex p (a corner of its first triangle).
SurfacePoint VertexPoint(const SurfaceMesh& mesh, SurfaceMesh::Id p);

/// The vertex a surface point sits on (a weight within 1e-12 of 1), or -1 inside a triangle or
/// an edge.
SurfaceMesh::Id PointVertex(const SurfaceMesh& mesh, const SurfacePoint& point);

/// The point in 3D.
SurfaceMesh::Vector PointPosition(const SurfaceMesh& mesh, const SurfacePoint& point);

/// The normal of the tangent plane at a surface point: its vertex's normal at a vertex, else
/// its triangle's.
SurfaceMesh::Vector PointNormal(const SurfaceMesh& mesh, const SurfacePoint& point);

/// Finds closest surface points: keeps each triangle's bounding sphere, so that a search tests
/// only the triangles that could beat the nearest vertex (one pass over the spheres).
class SurfaceLocator
{
public:
  explicit SurfaceLocator(const SurfaceMesh& mesh);

  /// The surface point closest to `position` (finite) and, in `distance`, how far it is.
  SurfacePoint Closest(const SurfaceMesh::Vector& position, double* distance = nullptr) const;

private:
  const SurfaceMesh* Surface;
  std::vector<double> Spheres; ///< per triangle: centre x, y, z and radius
};

/// SurfaceLocator(mesh).Closest(position, distance), for a single search.
SurfacePoint ClosestSurfacePoint(const SurfaceMesh& mesh, const SurfaceMesh::Vector& position,
  double* distance = nullptr);

/// A geodesic polar map: per reached vertex (in the order they were first reached) its
/// distance, polar angle and frame angle (radians), as described above.
struct PolarMap
{
  std::vector<SurfaceMesh::Id> vertices;
  std::vector<double> distance, angle, frame;
};

/// Computes polar maps on one mesh; holds its vertex-to-corner table, so that many maps (one
/// per design element) share it. Map is const: maps may be computed in parallel.
class PolarMapper
{
public:
  explicit PolarMapper(const SurfaceMesh& mesh);

  const SurfaceMesh& Mesh() const { return *this->Surface; }

  /// The polar map of every vertex within geodesic distance `reach` (infinite: the source's
  /// whole component) of `source`, with polar angle 0 along `reference` (a 3D direction,
  /// projected onto the tangent plane at the source; it must not be along the normal).
  /// Throws tfd::Error for a source outside the mesh or a reference with no tangent part.
  PolarMap Map(const SurfacePoint& source, const SurfaceMesh::Vector& reference,
    double reach = std::numeric_limits<double>::infinity()) const;

private:
  using Index = std::int32_t; ///< a vertex or a spoke, numbered as below

  /// A corner of a triangle as seen from its vertex q, with what propagation reads from it.
  /// Vertices are renumbered in breadth-first order and their spokes stored in that order, so
  /// settling q reads nearby memory: the next and previous corners (renumbered) and their
  /// spokes, the edge to the next (length, connection rho, polar angle gamma at q), the
  /// corner's true angle and polar angle over true angle (scale), and the previous corner
  /// unfolded with q at the origin and the next on the positive x axis (px, py > 0). The next
  /// corner unfolded from the previous (its x axis towards q) follows from these and is worked
  /// out where it is needed: 80 bytes a spoke, which the table's build writes out of order.
  /// No default member values: the table is filled whole, not zeroed first.
  struct Spoke
  {
    Index next, previous, nextSpoke, previousSpoke;
    double length, rho, gamma, angle, scale;
    double px, py, previousLength;
  };

  /// Fills the spokes of triangle t's corners (spokeOf: each corner's spoke).
  void FillSpokes(SurfaceMesh::Id t, const std::vector<Index>& spokeOf);

  const SurfaceMesh* Surface;
  std::vector<SurfaceMesh::Id> Order; ///< mesh vertex of each renumbered vertex
  std::vector<Index> Rank; ///< renumbered vertex of each mesh vertex
  std::vector<Index> SpokeStart; ///< per renumbered vertex, where its spokes start
  std::unique_ptr<Spoke[]> Spokes; ///< per corner: 3 * triangles
  /// Per spoke: 1 where the edge to its previous corner is on the boundary (bytes, so that the
  /// table may be filled in parallel).
  std::vector<unsigned char> BoundarySpokes;
};

} // namespace tfd

#endif
