// BoundarySplines: region boundaries as cubic line-singularity splines (paper 2, sections IV-A
// and IV-C).
//
// A region's boundary is traced along the cracks between its pixels and the others, region on
// the right as the image is shown (clockwise on screen), starting at the top edge of its first
// pixel in row order; its points are the crack midpoints, so two regions that touch share the
// very same points. Sharpness s_i = cos of the angle between p_{i-10} - p_i and p_{i+10} - p_i
// (-1 on a straight run, 0 at a right angle); key points are the local maxima of s at least
// SharpnessThreshold, plus evenly spaced ones wherever key points are more than 30 points
// apart. Between adjacent key points a cubic f(t) = a0 + a1 t + a2 t^2 + a3 t^3 is fitted by
// least squares to the points at t = j / l, constrained to pass through both key points, so the
// pieces join.
//
// Where two regions share a boundary, the ends of the shared stretch become key points of both,
// sharp key points of either are inserted into the other (insert), key points closer than
// MergeDistance points are merged into the sharper one (pull), key points of the same boundary
// closer than that to a shared key point are removed (delete), and the neighbour's pieces on the
// stretch are the same curves reversed: no gap. The outward side of a shared piece takes the
// neighbour's inward continuity.
#ifndef tfd_BoundarySplines_h
#define tfd_BoundarySplines_h

#include "LineSingularity.h"

#include <vector>

namespace tfd
{

struct BoundarySplineOptions
{
  int sharpnessOffset = 10; ///< s_i compares p_i with the points this far before and after
  int keyPointSpacing = 30; ///< at most this many points between adjacent key points
  double sharpnessThreshold =
    -0.75;                ///< a sharpness maximum below this is not a key point (~139 deg)
  int maximumWindow = 10; ///< a key point is the sharpest within this many points
  int mergeDistance = 5;  ///< pull and delete distance, in boundary points
};

/// The boundary of region `label` (crack midpoints, region on the right on screen) and, per
/// point, the label outside it. Empty when the label is absent.
RegionBoundary TraceBoundary(const Raster<int>& regions, int label);

/// s_i for every point of a closed sequence.
std::vector<double> Sharpness(const std::vector<PixelPoint>& points, int offset);

/// The key points of a closed sequence, ascending: sharpness maxima, then the spacing fill.
/// sharp (if given) says which came from sharpness.
std::vector<int> FindKeyPoints(const std::vector<PixelPoint>& points,
  const BoundarySplineOptions& options, std::vector<bool>* sharp = nullptr);

/// The cubic through points[from] and points[to] (indices of the closed sequence; to may be
/// below from, wrapping round) fitted to the points between by least squares.
LineSingularitySpline FitSpline(const std::vector<PixelPoint>& points, int from, int to);

/// The same curve traversed the other way: g(t) = f(1 - t).
LineSingularitySpline ReversedSpline(const LineSingularitySpline& spline);

/// Largest distance from points[from..to] to the spline at t = j / l.
double FitError(
  const std::vector<PixelPoint>& points, int from, int to, const LineSingularitySpline& spline);

/// Boundaries, key points and splines of every region of an index image (labels 1..K), with
/// shared boundaries unified. Default continuity: inward continuous, outward discontinuous,
/// except on shared stretches where outward is the neighbour's inward. Labels <= 0 are outside
/// every region; a label above the number of pixels is an error (tfd::Error).
std::vector<RegionBoundary> ExtractLineSingularities(
  const Raster<int>& regions, const BoundarySplineOptions& options = {});

/// Makes the outward side of every shared piece equal its neighbour's inward side.
void UnifyContinuity(std::vector<RegionBoundary>& boundaries);

} // namespace tfd

#endif
