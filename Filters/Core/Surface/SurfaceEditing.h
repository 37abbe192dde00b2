// SurfaceEditing: paper 1's edits (section VI-B) on the surfaces of section VII: matrix actions,
// pair cancellation and movement of degenerate points (smoothing: SurfaceSmoothing.h).
//
// Rotation by theta multiplies w by e^{2 i theta} in every vertex's frame: turning the tangent
// plane about the normal is the same in every frame, so it needs nothing more than in the plane.
// Reflection does: the paper's F_theta (MatrixAction.h: w -> e^{2 i theta} conj(w)) mirrors the
// eigenvectors in the line at angle theta / 2 from the plane's x axis, and a surface has no x
// axis. Here the axis is a tangent direction given at one point (by default the vertex of the
// region nearest its centre, with the design elements' default reference direction,
// SurfaceDesign.h) and carried to every vertex of the region by parallel transport along the
// geodesic from that point (its geodesic polar map, PolarMap.h): with phi_q the polar angle of
// the carried axis in q's frame, w_q -> e^{2 i (theta + 2 phi_q)} conj(w_q), the mirror line at
// theta / 2 from the carried axis. On a flat sheet that is the planar reflection. A region that holds no geodesic
// disc's cut locus gets a continuous axis; over a whole closed surface of nonzero Euler
// characteristic no continuous line field exists, so the carried axis (and the reflected field)
// jumps where the geodesics from the point meet again (on a sphere, at the antipode).
//
// Cancellation and movement run the planar algorithm (TopologicalEditing.h) on a chart: the
// geodesic polar map around the edited points (from the surface point nearest their midpoint)
// lays the triangles within a reach flat at (r cos theta, r sin theta), and each vertex's value
// is read in the carried reference frame, w e^{-2 i phi}. On the chart the frames are one, so the
// planar fill, fade and checks apply as they are; the values the edit changed are turned back
// into their vertices' frames, and nothing else is written, so the field outside the edited
// region keeps its bits. The chart is grown (its reach doubled) when the edit reaches its edge,
// and stops short of any triangle the polar map folds over. The result is then checked on the
// surface's own piecewise-linear model (SurfaceDegeneratePoints.h): a cancellation must leave every
// other degenerate point with its index within an edge length of where it was and nothing else;
// a movement the moved point within a few edge lengths of the target. Otherwise the field is left
// as it was and the edit says why.
#ifndef tfd_SurfaceEditing_h
#define tfd_SurfaceEditing_h

#include "Design.h"
#include "MatrixAction.h"
#include "PolarMap.h"
#include "SurfaceDegeneratePoints.h"
#include "SurfaceField.h"
#include "TopologicalEditing.h"

#include <optional>
#include <string>
#include <vector>

namespace tfd
{

/// Where a reflection's axis is given: a point near the surface and a direction there (projected
/// onto the tangent plane). Unset: the region's vertex nearest the mean of its vertices, and
/// DefaultReferenceAxis of its normal.
struct SurfaceReflectionAxis
{
  std::optional<SurfaceMesh::Vector> point;
  std::optional<SurfaceMesh::Vector> direction;
};

/// Rotates or reflects (by or at theta, radians) the deviators of the region's vertices (sorted,
/// unique; empty: every vertex). Returns "" or why not: a field on another mesh, a vertex not on
/// the mesh, an axis point off the surface or a direction along its normal, region vertices the
/// axis cannot be carried to (on another part of the surface). The field is unchanged on failure.
std::string ApplySurfaceMatrixAction(const PolarMapper& mapper, MatrixActionKind kind,
  double theta, const std::vector<SurfaceMesh::Id>& region, SurfaceField& field,
  const SurfaceReflectionAxis& axis = {});

struct SurfaceEditResult
{
  std::string why; ///< empty on success
  std::size_t regionPoints = 0; ///< the vertices the edit changed
  double radius = 0.0; ///< the planar edit's core radius and outer radius, on the chart
  double outerRadius = 0.0;
  double roughness = 0.0; ///< as TopologicalEditResult's, on the chart
  std::size_t keptInside = 0;
  double chartReach = 0.0; ///< the geodesic radius of the chart used
};

/// Cancels the degenerate points a and b (indices summing to zero) of the field, given all its
/// degenerate points (FindSurfaceDegeneratePoints; a and b among them). `mapper` is on
/// transport's mesh.
SurfaceEditResult CancelSurfacePair(const SurfaceTransport& transport, const PolarMapper& mapper,
  SurfaceField& field, const SurfaceDegeneratePoint& a, const SurfaceDegeneratePoint& b,
  const std::vector<SurfaceDegeneratePoint>& all, const TopologicalEditOptions& options = {});

/// Moves the degenerate point p to the surface point nearest `target` (within 5% of the bounding
/// box diagonal of the surface).
SurfaceEditResult MoveSurfacePoint(const SurfaceTransport& transport, const PolarMapper& mapper,
  SurfaceField& field, const SurfaceDegeneratePoint& p, const SurfaceMesh::Vector& target,
  const std::vector<SurfaceDegeneratePoint>& all, const TopologicalEditOptions& options = {});

/// The index of the point of `points` nearest `position` (3D), -1 if there is none.
int NearestSurfaceDegeneratePoint(
  const std::vector<SurfaceDegeneratePoint>& points, const SurfaceMesh::Vector& position);

/// Replays a surface design's edits (FieldEdit's surface members: regions as closed polylines,
/// points in 3D) on the field, in order. Returns "" or the first failure as "edits[k]: why"; the
/// field is then as the edits before k left it.
std::string ApplySurfaceEdits(const std::vector<FieldEdit>& edits,
  const SurfaceTransport& transport, const PolarMapper& mapper, SurfaceField& field);

} // namespace tfd

#endif
