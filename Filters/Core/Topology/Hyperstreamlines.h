// Hyperstreamlines: curves tangent to the major or minor eigenvector field everywhere along their
// trace (paper 1, section II, after Delmarcelle and Hesselink), traced with fourth-order
// Runge-Kutta through the piecewise-linear field. The eigenvector field has no sign, so every
// evaluation takes the sign closest to the direction the curve is already going.
#ifndef tfd_Hyperstreamlines_h
#define tfd_Hyperstreamlines_h

#include "TriangleMesh.h"

#include <array>
#include <cstddef>
#include <functional>
#include <initializer_list>
#include <limits>
#include <vector>

namespace tfd
{

enum class EigenFamily
{
  Major = 0,
  Minor = 1
};

/// Why a trace ended.
enum class Termination
{
  Boundary = 0,        ///< left the domain (the last point is on the boundary)
  DegeneratePoint = 1, ///< reached another degenerate point (the last point is that point)
  MaximumLength = 2,
  Closed = 3,          ///< came back to where it started (the last point is the first)
  Cycle = 4,           ///< ran into a part of itself traced before
  VanishingField = 5,  ///< the field vanishes (a degenerate region)
  MaximumSteps = 6,
  TooClose = 7         ///< came closer than the separation to another line (evenly spaced)
};

/// "boundary", "degenerate-point", "maximum-length", "closed", "cycle", "vanishing-field",
/// "maximum-steps", "too-close".
const char* TerminationName(Termination end);

struct TraceOptions
{
  EigenFamily family = EigenFamily::Major;
  double stepSize = 0.25;     ///< RK4 step, in typical edge lengths (default 0.25)
  double maximumLength = 0.0; ///< in the field's units; 0 means 4 x the domain's diagonal
  double stopRadius = 1.0;    ///< a degenerate point this close (in edge lengths) ends a trace
  int maximumSteps = 200000;
};

/// The unit eigenvector field of one family over a triangle mesh, with w = (Txx - Tyy)/2 + i Txy
/// given at its points.
class EigenvectorField
{
public:
  EigenvectorField(const TriangleMesh& mesh, const double* u, const double* v, EigenFamily family);

  /// The unit eigenvector at (x, y), signed to make a non-negative dot product with reference.
  /// Returns false outside the mesh or where the field vanishes. hint speeds up the point search
  /// and is updated.
  bool Direction(double x, double y, const double reference[2], TriangleMesh::Id& hint,
    double direction[2]) const;

  /// As Direction, telling why not: 0 sampled, 1 outside the mesh, 2 the field vanishes.
  int Sample(double x, double y, const double reference[2], TriangleMesh::Id& hint,
    double direction[2]) const;

  const TriangleMesh& Mesh() const { return this->Mesh_; }
  EigenFamily Family() const { return this->Family_; }
  /// The linearly interpolated deviator at (x, y) in triangle t.
  void Deviator(TriangleMesh::Id t, double x, double y, double& u, double& v) const;
  /// The diagonal of the mesh's bounding box.
  double Diagonal() const { return this->Diagonal_; }

  /// For a grid mesh: is (x, y) inside (the same test Sample makes)?
  bool InsideGrid(double x, double y) const
  {
    return x >= this->GridBox[0] && x <= this->GridBox[1] && y >= this->GridBox[2] &&
      y <= this->GridBox[3];
  }

private:
  const TriangleMesh& Mesh_;
  const double* U;
  const double* V;
  EigenFamily Family_;
  double Diagonal_ = 1.0;
  double InverseSpacing[2] = { 1.0, 1.0 }; ///< of a grid mesh
  double GridBox[4] = { 0.0, 0.0, 0.0, 0.0 };
};

/// Degenerate points that end traces, sorted into square cells so that the test each step makes
/// (is a stop within the stop radius of the step?) looks at the stops near the step only, not at
/// all of them. A vector or a braced list of points converts to it; callers that trace many lines
/// build it once.
class StopPoints
{
public:
  static constexpr std::size_t None = std::numeric_limits<std::size_t>::max();

  StopPoints() = default;
  StopPoints(std::vector<std::array<double, 2>> points);
  StopPoints(std::initializer_list<std::array<double, 2>> points);

  const std::vector<std::array<double, 2>>& Points() const { return this->Points_; }

  /// The lowest index k other than `skip` whose point is closer than `radius` to the segment
  /// from a to b, or None.
  std::size_t FirstNear(const double a[2], const double b[2], double radius, std::size_t skip) const;

private:
  struct Entry
  {
    long long cx, cy;
    std::size_t point;
  };
  std::vector<std::array<double, 2>> Points_;
  std::vector<Entry> Cells; ///< sorted by cell, then point; empty: every query scans all points
  double Cell = 1.0;
};

struct Trace
{
  std::vector<double> xy; ///< points, x and y interleaved
  Termination end = Termination::MaximumLength;
  double length = 0.0;
};

/// Traces from (x, y) in the direction closest to `initial` until one of the terminations.
/// `stops` are degenerate points that end the trace when it comes within the stop radius; the
/// one with index `seedStop` (if any) is the trace's own start and only counts after the trace
/// has gone twice the stop radius. If tooClose is given and says true for a new point, the trace
/// ends there (TooClose) without it.
Trace TraceHyperstreamline(const EigenvectorField& field, double x, double y,
  const double initial[2], const TraceOptions& options,
  const StopPoints& stops = {},
  std::size_t seedStop = std::numeric_limits<std::size_t>::max(),
  const std::function<bool(double, double)>& tooClose = nullptr);

/// A full hyperstreamline through (x, y): both halves joined, the backward one reversed.
/// end[0] is the backward half's termination, end[1] the forward one's.
Trace TraceBothWays(const EigenvectorField& field, double x, double y, const TraceOptions& options,
  const StopPoints& stops, Termination end[2],
  const std::function<bool(double, double)>& tooClose = nullptr);

/// TraceBothWays for many seeds: traces[k] and ends[k] (backward, forward) for seeds[k]. Seeds
/// are traced two at a time in lockstep, which is faster than one by one.
void TraceSeedsBothWays(const EigenvectorField& field, const std::array<double, 2>* seeds,
  std::size_t count, const TraceOptions& options,
  const StopPoints& stops, Trace* traces,
  std::array<Termination, 2>* ends);

/// Evenly spaced hyperstreamlines (after Jobard and Lefer): lines about `separation` apart
/// (in the field's units) covering the domain, seeded from (x, y) and then from points
/// `separation` away on either side of accepted lines; a line stops when it comes closer than
/// half the separation to another one. Lines shorter than the separation are dropped.
std::vector<Trace> EvenlySpacedHyperstreamlines(const EigenvectorField& field, double separation,
  double x, double y, const TraceOptions& options,
  const StopPoints& stops = {});

} // namespace tfd

#endif
