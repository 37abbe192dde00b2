// LineSingularity: the data that flows between the stages of stroke-driven design (paper 2).
//
// Paper 2, section III: a line singularity is a connected path on a region boundary where the
// tensor field is zero. The boundary is cut into short cubic pieces (section IV-A), and each
// piece says, for each side, whether the field there is continuous with the piece's tangent:
//   dual line singularity    discontinuous on both sides
//   single line singularity  discontinuous on one side
//   separatrix               continuous on both sides
//
// Everything here is in pixel coordinates as an image editor shows them: x to the right, y down,
// pixel (x, y) has its centre at the integer point (x, y), (0, 0) is the top-left pixel. The VTK
// filters convert to and from vtkImageData's y-up frame (row order flipped, tensor xy negated).
#ifndef tfd_LineSingularity_h
#define tfd_LineSingularity_h

#include "Raster.h"

#include <array>
#include <cstddef>
#include <vector>

namespace tfd
{

using PixelPoint = std::array<double, 2>;

/// A user stroke: a polyline in pixel coordinates, in drawing order.
struct Stroke
{
  std::vector<PixelPoint> points;
};

/// The three kinds of boundary piece (paper 2, section III).
enum class LineSingularityType
{
  Dual = 0,      ///< discontinuous on both sides
  Single = 1,    ///< discontinuous on exactly one side
  Separatrix = 2 ///< continuous on both sides
};

/// One cubic piece of a region boundary between two adjacent key points:
/// f(t) = a0 + a1 t + a2 t^2 + a3 t^3 for t in [0, 1], f(0) and f(1) the key points.
struct LineSingularitySpline
{
  std::array<PixelPoint, 4> coefficients{}; ///< a0..a3
  int region = 0;                 ///< label of the region whose boundary this piece is on (>= 1)
  bool inwardContinuous = true;   ///< the field inside the region follows the tangent (default)
  bool outwardContinuous = false; ///< the field outside follows the tangent (default: no)
  /// On a boundary shared with another region: that region's label and the index of the same
  /// piece (traversed the other way) in its boundary; 0 and -1 elsewhere. The outward side of a
  /// shared piece is the neighbour's inward side (paper 2, section IV-C).
  int neighbourRegion = 0;
  int neighbourSpline = -1;

  PixelPoint Evaluate(double t) const
  {
    PixelPoint p{};
    for (int d = 0; d < 2; ++d)
    {
      p[d] = coefficients[0][d] +
        t * (coefficients[1][d] + t * (coefficients[2][d] + t * coefficients[3][d]));
    }
    return p;
  }
  PixelPoint Tangent(double t) const
  {
    PixelPoint v{};
    for (int d = 0; d < 2; ++d)
    {
      v[d] = coefficients[1][d] + t * (2.0 * coefficients[2][d] + 3.0 * t * coefficients[3][d]);
    }
    return v;
  }
  LineSingularityType Type() const
  {
    if (inwardContinuous && outwardContinuous)
    {
      return LineSingularityType::Separatrix;
    }
    if (!inwardContinuous && !outwardContinuous)
    {
      return LineSingularityType::Dual;
    }
    return LineSingularityType::Single;
  }
};

/// The boundary of one region: a closed sequence of boundary pixels, the indices of its key
/// points in that sequence (ascending), and one spline from each key point to the next (the last
/// one closing the loop).
struct RegionBoundary
{
  int region = 0;
  std::vector<PixelPoint> points;
  /// Per point: the label of the pixel just outside it (0 outside every region).
  std::vector<int> outsideRegions;
  std::vector<int> keyPoints;
  std::vector<LineSingularitySpline> splines;
};

/// The result of segmenting an image from strokes (paper 2, section IV-A): an index image of
/// regions (0 outside every region, k inside region k) and the boundaries of the regions.
struct Segmentation
{
  Raster<int> regions;
  std::vector<RegionBoundary> boundaries;
  std::vector<int> strokeRegions; ///< the region label each stroke ended up in (>= 1)
};

} // namespace tfd

#endif
