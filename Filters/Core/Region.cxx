#include "Region.h"

#include <algorithm>
#include <cmath>

namespace tfd
{

bool InsidePolygon(const std::vector<std::array<double, 2>>& polygon, double x, double y)
{
  const std::size_t n = polygon.size();
  if (n < 3)
  {
    return false;
  }
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++)
  {
    const auto& a = polygon[i];
    const auto& b = polygon[j];
    // On the edge (a, b): inside.
    const double cross = (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]);
    if (cross == 0.0 && std::min(a[0], b[0]) <= x && x <= std::max(a[0], b[0]) &&
      std::min(a[1], b[1]) <= y && y <= std::max(a[1], b[1]))
    {
      return true;
    }
    if ((a[1] > y) != (b[1] > y) && x < (b[0] - a[0]) * (y - a[1]) / (b[1] - a[1]) + a[0])
    {
      inside = !inside;
    }
  }
  return inside;
}

std::vector<TriangleMesh::Id> PointsInPolygon(
  const TriangleMesh& mesh, const std::vector<std::array<double, 2>>& polygon)
{
  std::vector<TriangleMesh::Id> ids;
  for (TriangleMesh::Id p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const auto q = mesh.Point(p);
    if (InsidePolygon(polygon, q[0], q[1]))
    {
      ids.push_back(p);
    }
  }
  return ids;
}

} // namespace tfd
