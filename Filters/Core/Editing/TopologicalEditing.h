// TopologicalEditing: pair cancellation and movement of degenerate points (paper 1, VI-B3).
//
// Both work on the vector field alpha(T) = w, the deviator, in a region of triangles around the
// points (a capsule around the segment between them, widened step by step within a bound):
//
// - Cancellation: the pair's indices sum to zero, so w winds zero times along the region's
//   boundary and has a continuous angle there. The inside is refilled as
//   w = exp(harmonic fill of log|w|) * exp(i harmonic fill of arg w): a field that matches the
//   boundary, is smooth, and has no zero inside.
// - Movement: with h(z) = (z - q)^n (or its conjugate for a negative index; n = |vector index|)
//   the field g = w / h has winding zero along the boundary; it is refilled as above and the
//   inside becomes g h, with exactly one zero, at the target q, of the same index. A wedge stays
//   a wedge and a trisector a trisector; for index +1 the boundary decides whether it arrives as
//   a node, a center or a focus.
//
// The fill alone would meet the untouched field with a jump in its derivative: the region's edge
// would show as a kink in every hyperstreamline crossing it. So the fill is the field only in the
// capsule's core (radius r, at least half the pair's distance); across a band out to R (about
// 2 r) it fades into the old field as w_old (w_fill / w_old)^s, s falling smoothly from 1 to 0
// with every derivative 0 at both ends. Where the old field has no zero neither has the blend,
// and at R it meets the old field without a kink. R is picked among a few nearby radii where the
// field itself varies evenly, and the result's roughness says how the edge came out.
//
// Other degenerate points: the region first keeps clear of them, so that they and the field
// around them stay as they were. Where that leaves no region that meets the field smoothly, it
// grows past them instead: h gets a zero like each of theirs, in place, so the fill has them
// too, and s falls to 0 towards each (smoothly, and above 0 everywhere but at the zero), so the
// field there is nearly the old one and the region has no edge near them.
//
// The result is checked on the piecewise-linear model (no zero left inside but the kept ones, or
// exactly the one at the target); if the check fails the region is widened and the edit tried
// again. An edit that cannot be done leaves the field untouched and says why.
#ifndef tfd_TopologicalEditing_h
#define tfd_TopologicalEditing_h

#include "DegeneratePoints.h"
#include "RegionSmoothing.h"

#include <string>
#include <vector>

namespace tfd
{

struct TopologicalEditOptions
{
  double initialRadius = 2.0; ///< capsule radius to start with, in typical edge lengths
  double maximumRadius = 40.0; ///< widest capsule core tried, in typical edge lengths
  /// The least outer radius of the region (core and blending band), in the field's units.
  double minimumRadius = 0.0;
  LaplacianWeights weights = LaplacianWeights::Cotangent;
};

struct TopologicalEditResult
{
  std::string why; ///< empty on success
  std::size_t regionTriangles = 0; ///< the region used
  std::size_t regionPoints = 0; ///< the field's points the edit changed
  double radius = 0.0; ///< the radius of its core, where the field is the fill, in the field's units
  double outerRadius = 0.0; ///< where the fill has faded into the old field
  /// How much faster the field turns across the region's edge than beside it (the largest ratio
  /// over the edges that cross, to the median variation of the untouched field next to them).
  /// At most 1.8 unless no region tried was smoother; then the smoothest is used.
  double roughness = 0.0;
  /// The first-order zeros of other degenerate points inside the region: 0 when it kept clear of
  /// them (they and the field around them are as they were); otherwise the fill kept each, and
  /// the field fades back to the old one towards it, which moves it by a small part of its cell.
  std::size_t keptInside = 0;
};

/// "" for a usable minimum radius (finite, 0 or more), else why not.
std::string CheckMinimumRadius(double radius);

/// Cancels the degenerate points `a` and `b` (indices summing to zero) of the field (u, v),
/// given all of its degenerate points (a and b among them).
TopologicalEditResult CancelPair(const TriangleMesh& mesh, double* u, double* v,
  const DegeneratePoint& a, const DegeneratePoint& b, const std::vector<DegeneratePoint>& all,
  const TopologicalEditOptions& options = {});

/// Moves the degenerate point `p` to (x, y).
TopologicalEditResult MovePoint(const TriangleMesh& mesh, double* u, double* v,
  const DegeneratePoint& p, double x, double y, const std::vector<DegeneratePoint>& all,
  const TopologicalEditOptions& options = {});

} // namespace tfd

#endif
