// DesignedPoints: which degenerate points a design placed, and which the combination of its
// elements induced.
#ifndef tfd_DesignedPoints_h
#define tfd_DesignedPoints_h

#include "DegeneratePoints.h"

#include <array>
#include <vector>

namespace tfd
{

/// The centre of one singular design element and the tensor index it asks for there.
struct DesignedCentre
{
  double x = 0.0, y = 0.0;
  double index = 0.0;
  int element = -1; ///< its place in the design's list of elements
  double z = 0.0;   ///< on a surface
};

/// For every point, the element whose centre it is, or -1 for a point the design induced: each
/// centre claims the nearest point within `radius` whose index is the centre's (a point that two
/// centres could claim goes to the nearer). Points are bucketed on a grid of `radius` cells, so
/// this takes O(points + centres) time for centres that are at least `radius` apart.
std::vector<int> DesignedElements(
  const std::vector<DegeneratePoint>& points, const std::vector<DesignedCentre>& centres,
  double radius);

/// The same for points anywhere in 3D (on a surface): each point's x, y, z and tensor index.
std::vector<int> DesignedElements(const std::vector<std::array<double, 4>>& points,
  const std::vector<DesignedCentre>& centres, double radius);

} // namespace tfd

#endif
