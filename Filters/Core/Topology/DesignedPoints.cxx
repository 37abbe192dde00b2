#include "DesignedPoints.h"

#include <cmath>
#include <limits>
#include <unordered_map>

namespace tfd
{

std::vector<int> DesignedElements(const std::vector<DegeneratePoint>& points,
  const std::vector<DesignedCentre>& centres, double radius)
{
  std::vector<int> element(points.size(), -1);
  if (points.empty() || centres.empty() || !(radius > 0.0) || !std::isfinite(radius))
  {
    return element;
  }
  // Points by grid cell of side `radius`: a centre's candidates lie in its cell's 3 x 3 block.
  auto cell = [radius](double x, double y) {
    const auto cx = static_cast<long long>(std::floor(x / radius));
    const auto cy = static_cast<long long>(std::floor(y / radius));
    return std::make_pair(cx, cy);
  };
  auto key = [](long long cx, long long cy) {
    return static_cast<unsigned long long>(cx) * 0x9E3779B97F4A7C15ull ^
      static_cast<unsigned long long>(cy);
  };
  std::unordered_multimap<unsigned long long, std::size_t> buckets;
  buckets.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    const auto c = cell(points[k].x, points[k].y);
    buckets.emplace(key(c.first, c.second), k);
  }
  std::vector<double> claimedAt(points.size(), std::numeric_limits<double>::infinity());
  for (const DesignedCentre& centre : centres)
  {
    if (!std::isfinite(centre.x) || !std::isfinite(centre.y))
    {
      continue;
    }
    const auto c = cell(centre.x, centre.y);
    std::size_t best = points.size();
    double bestDistance = radius;
    for (long long dy = -1; dy <= 1; ++dy)
    {
      for (long long dx = -1; dx <= 1; ++dx)
      {
        const auto range = buckets.equal_range(key(c.first + dx, c.second + dy));
        for (auto it = range.first; it != range.second; ++it)
        {
          const DegeneratePoint& p = points[it->second];
          const double d = std::hypot(p.x - centre.x, p.y - centre.y);
          if (p.index == centre.index && d <= bestDistance &&
            (best == points.size() || d < bestDistance || it->second < best))
          {
            best = it->second;
            bestDistance = d;
          }
        }
      }
    }
    if (best < points.size() && bestDistance < claimedAt[best])
    {
      element[best] = centre.element;
      claimedAt[best] = bestDistance;
    }
  }
  return element;
}

} // namespace tfd
