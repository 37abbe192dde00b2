#include "DesignedPoints.h"

#include <cmath>
#include <limits>
#include <unordered_map>

namespace tfd
{

std::vector<int> DesignedElements(const std::vector<DegeneratePoint>& points,
  const std::vector<DesignedCentre>& centres, double radius)
{
  std::vector<std::array<double, 4>> located(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    located[k] = { points[k].x, points[k].y, 0.0, points[k].index };
  }
  return DesignedElements(located, centres, radius);
}

std::vector<int> DesignedElements(const std::vector<std::array<double, 4>>& points,
  const std::vector<DesignedCentre>& centres, double radius)
{
  std::vector<int> element(points.size(), -1);
  if (points.empty() || centres.empty() || !(radius > 0.0) || !std::isfinite(radius))
  {
    return element;
  }
  // Points by grid cell of side `radius`: a centre's candidates lie in its cell's 3 x 3 x 3
  // block.
  auto cell = [radius](double x, double y, double z) {
    return std::array<long long, 3>{ static_cast<long long>(std::floor(x / radius)),
      static_cast<long long>(std::floor(y / radius)), static_cast<long long>(std::floor(z / radius)) };
  };
  auto key = [](long long cx, long long cy, long long cz) {
    return (static_cast<unsigned long long>(cx) * 0x9E3779B97F4A7C15ull ^
             static_cast<unsigned long long>(cy)) * 0xC2B2AE3D27D4EB4Full ^
      static_cast<unsigned long long>(cz);
  };
  std::unordered_multimap<unsigned long long, std::size_t> buckets;
  buckets.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    const auto c = cell(points[k][0], points[k][1], points[k][2]);
    buckets.emplace(key(c[0], c[1], c[2]), k);
  }
  std::vector<double> claimedAt(points.size(), std::numeric_limits<double>::infinity());
  for (const DesignedCentre& centre : centres)
  {
    if (!std::isfinite(centre.x) || !std::isfinite(centre.y) || !std::isfinite(centre.z))
    {
      continue;
    }
    const auto c = cell(centre.x, centre.y, centre.z);
    std::size_t best = points.size();
    double bestDistance = radius;
    for (long long dz = -1; dz <= 1; ++dz)
    {
      for (long long dy = -1; dy <= 1; ++dy)
      {
        for (long long dx = -1; dx <= 1; ++dx)
        {
          const auto range = buckets.equal_range(key(c[0] + dx, c[1] + dy, c[2] + dz));
          for (auto it = range.first; it != range.second; ++it)
          {
            const auto& p = points[it->second];
            const double d =
              std::sqrt((p[0] - centre.x) * (p[0] - centre.x) + (p[1] - centre.y) * (p[1] - centre.y) +
                (p[2] - centre.z) * (p[2] - centre.z));
            if (p[3] == centre.index && d <= bestDistance &&
              (best == points.size() || d < bestDistance || it->second < best))
            {
              best = it->second;
              bestDistance = d;
            }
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
