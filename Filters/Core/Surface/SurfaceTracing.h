// SurfaceTracing: hyperstreamlines and separatrices on a SurfaceMesh, traced across triangles
// without a parameterization (paper 1, section VI-C: "consistently trace hyperstreamlines based
// on a surface tensor field without the need for a surface parameterization").
//
// Each triangle is unfolded into its own plane: x along its edge from corner 0 to corner 1, y =
// normal x x. Its field is the linear one of its corners' values carried into corner 0's frame
// (SurfaceTransport::CornerValues), turned into the triangle's plane by the polar angle of that
// edge at corner 0. A line follows the major or minor eigenvector of that field (a midpoint step,
// the direction signed like the line's), ends each step where it leaves the triangle, and goes on
// in the neighbour with its direction carried through the shared edge (the angle to the edge is
// kept, as if the two triangles were unfolded flat).
#ifndef tfd_SurfaceTracing_h
#define tfd_SurfaceTracing_h

#include "Hyperstreamlines.h"
#include "SurfaceDegeneratePoints.h"

#include <array>
#include <functional>
#include <vector>

namespace tfd
{

/// A place on the surface: a triangle and a point of it in the triangle's own plane.
struct SurfaceLocation
{
  SurfaceMesh::Id triangle = -1;
  double x = 0.0, y = 0.0;
};

/// The eigenvector fields of a surface tensor field, triangle by triangle.
class SurfaceEigenvectors
{
public:
  /// The transport, mesh and field must outlive this object. The field's corner values are
  /// carried into each triangle's plane here, once: a field changed later is not seen.
  SurfaceEigenvectors(const SurfaceTransport& transport, const SurfaceField& field);

  const SurfaceMesh& Mesh() const { return this->Transport.Mesh(); }
  const SurfaceTransport& Transports() const { return this->Transport; }

  /// The deviator at a location, in its triangle's plane.
  std::complex<double> Deviator(const SurfaceLocation& at) const;
  /// The unit eigenvector of `family` at a location (in its triangle's plane), signed to make a
  /// non-negative dot product with reference; false where the field vanishes.
  bool Direction(const SurfaceLocation& at, EigenFamily family, const double reference[2],
    double direction[2]) const;

  /// The triangle's plane in 3D: its corner 0 and unit axes.
  void Frame(SurfaceMesh::Id t, SurfaceMesh::Vector& origin, SurfaceMesh::Vector& x,
    SurfaceMesh::Vector& y) const;
  SurfaceMesh::Vector Point(const SurfaceLocation& at) const;
  /// The location of a point of triangle t given by its barycentric coordinates.
  SurfaceLocation At(SurfaceMesh::Id t, const std::array<double, 3>& barycentric) const;
  /// A direction of triangle t's plane as a 3D vector, and a 3D vector's part in the plane.
  SurfaceMesh::Vector ToWorld(SurfaceMesh::Id t, const double direction[2]) const;
  void FromWorld(SurfaceMesh::Id t, const SurfaceMesh::Vector& v, double direction[2]) const;

  /// Goes straight from `at` along `direction` (unit, in at's triangle) for up to `length`,
  /// crossing at most one edge: stops on the edge where it leaves the triangle and moves to
  /// the neighbour there, carrying the direction. Returns the length gone; `at` and
  /// `direction` are updated; `boundary` says the edge had no neighbour (then `at` stays in its
  /// triangle, on the edge).
  double Walk(SurfaceLocation& at, double direction[2], double length, bool& boundary) const;

  /// Walks `length` in all, across as many triangles as it takes; false if the boundary stops it.
  bool WalkFar(SurfaceLocation& at, double direction[2], double length) const;

private:
  const SurfaceTransport& Transport;
  const SurfaceField& Field;
  std::vector<double> Corners; ///< per triangle: corners 1 and 2 in its plane (x1, x2, y2)
  std::vector<double> Turn;    ///< per triangle: the polar angle of its edge 01 at corner 0
  std::vector<double> Axes;    ///< per triangle: corner 0 and its plane's unit x and y in 3D
  /// Per triangle: its corners' deviators carried into its plane, so a trace step reads three
  /// numbers instead of transporting them again.
  std::vector<std::complex<double>> Values;
};

struct SurfaceTrace
{
  std::vector<double> xyz;                 ///< points, x, y, z interleaved
  std::vector<SurfaceMesh::Id> triangles;  ///< the triangle of each point
  Termination end = Termination::MaximumLength;
  double length = 0.0;
};

/// Degenerate points (and their triangles) that end traces, hashed in 3D cells of the stop radius.
class SurfaceStops
{
public:
  static constexpr std::size_t None = StopPoints::None;
  SurfaceStops() = default;
  SurfaceStops(std::vector<SurfaceMesh::Vector> points, std::vector<SurfaceMesh::Id> triangles,
    double cell);
  const std::vector<SurfaceMesh::Vector>& Points() const { return this->Points_; }
  const std::vector<SurfaceMesh::Id>& Triangles() const { return this->Triangles_; }
  /// The lowest index other than `skip` whose point is closer than `radius` (<= the cell) to q.
  std::size_t FirstNear(const SurfaceMesh::Vector& q, double radius, std::size_t skip) const;

private:
  std::vector<SurfaceMesh::Vector> Points_;
  std::vector<SurfaceMesh::Id> Triangles_;
  std::vector<std::pair<unsigned long long, std::size_t>> Cells; ///< sorted (cell key, point)
  /// One bit per hashed cell key that has points: most cells a trace asks about have none, and
  /// a bit says so without a search.
  std::vector<unsigned long long> Occupied;
  double Cell = 1.0;
};

/// Traces from `start` in the eigenvector direction closest to `initial` (in start's triangle)
/// until a termination, as the planar TraceHyperstreamline (same options, in typical edge
/// lengths of the surface; closed when back within half a step of the start). `stops` end the
/// trace within the stop radius; `seedStop` only counts once the trace has gone twice that.
/// tooClose (optional) ends it without the new point (TooClose).
SurfaceTrace TraceSurfaceHyperstreamline(const SurfaceEigenvectors& field, SurfaceLocation start,
  const double initial[2], const TraceOptions& options, const SurfaceStops& stops = {},
  std::size_t seedStop = SurfaceStops::None,
  const std::function<bool(const SurfaceMesh::Vector&)>& tooClose = nullptr);

struct SurfaceSeparatrix
{
  SurfaceTrace trace;
  std::size_t seed = 0; ///< index of the degenerate point it leaves
  EigenFamily family = EigenFamily::Major;
};

/// The separatrices of every point that HasSeparatrices, both families as asked, stopping at the
/// other points. As in the plane: a wedge's or trisector's rays from SeparatrixAngles of its
/// triangle's linear field, starting 0.05 edge lengths out; a merged point's where the
/// eigenvector is radial on a circle of RadialSeparatrixRadius edge lengths (walked straight
/// out from the point in every direction of its triangle's plane), starting on it.
std::vector<SurfaceSeparatrix> TraceSurfaceSeparatrices(const SurfaceEigenvectors& field,
  const std::vector<SurfaceDegeneratePoint>& points, bool major, bool minor,
  const TraceOptions& options);

/// Evenly spaced hyperstreamlines of one family (after Jobard and Lefer, on the surface): lines
/// about `separation` apart (3D distance), seeded at the triangles' centroids in order and then
/// `separation` away on either side of accepted lines; a line stops where it comes closer than
/// `test` to another one, and lines shorter than the separation are dropped. 0 < test <=
/// separation. Accepted lines are tested through samples at most test / 4 apart along them, so a
/// line may come up to 0.8% closer than `test` to another between two samples. The cost is
/// linear in the points traced (a hash of cells twice the test distance; docs/internals).

std::vector<SurfaceTrace> EvenlySpacedSurfaceHyperstreamlines(const SurfaceEigenvectors& field,
  double separation, double test, const TraceOptions& options, const SurfaceStops& stops = {});

} // namespace tfd

#endif
