#include "SurfaceShapes.h"

#include "Error.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <utility>

namespace tfd
{

TriangleSoup Icosphere(int levels, double radius)
{
  if (levels < 0 || levels > 10)
  {
    throw Error("an icosphere has 0 to 10 levels of subdivision; got " + std::to_string(levels));
  }
  const double g = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleSoup soup;
  soup.xyz = { -1, g, 0, 1, g, 0, -1, -g, 0, 1, -g, 0, 0, -1, g, 0, 1, g, 0, -1, -g, 0, 1, -g,
    g, 0, -1, g, 0, 1, -g, 0, -1, -g, 0, 1 };
  soup.triangles = { 0, 11, 5, 0, 5, 1, 0, 1, 7, 0, 7, 10, 0, 10, 11, 1, 5, 9, 5, 11, 4, 11, 10,
    2, 10, 7, 6, 7, 1, 8, 3, 9, 4, 3, 4, 2, 3, 2, 6, 3, 6, 8, 3, 8, 9, 4, 9, 5, 2, 4, 11, 6, 2, 10,
    8, 6, 7, 9, 8, 1 };
  std::vector<double>& xyz = soup.xyz;
  for (int level = 0; level < levels; ++level)
  {
    std::map<std::pair<std::int64_t, std::int64_t>, std::int64_t> middle;
    const auto mid = [&](std::int64_t a, std::int64_t b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end())
      {
        return it->second;
      }
      const std::int64_t id = static_cast<std::int64_t>(xyz.size() / 3);
      for (int c = 0; c < 3; ++c)
      {
        xyz.push_back(0.5 * (xyz[3 * a + c] + xyz[3 * b + c]));
      }
      middle.emplace(key, id);
      return id;
    };
    std::vector<std::int64_t> finer;
    finer.reserve(4 * soup.triangles.size());
    for (std::size_t i = 0; i < soup.triangles.size(); i += 3)
    {
      const std::int64_t a = soup.triangles[i], b = soup.triangles[i + 1], c = soup.triangles[i + 2];
      const std::int64_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
      finer.insert(finer.end(), { a, ab, ca, b, bc, ab, c, ca, bc, ab, bc, ca });
    }
    soup.triangles = std::move(finer);
  }
  for (std::size_t i = 0; i < xyz.size(); i += 3)
  {
    const double r = std::sqrt(xyz[i] * xyz[i] + xyz[i + 1] * xyz[i + 1] + xyz[i + 2] * xyz[i + 2]);
    for (int c = 0; c < 3; ++c)
    {
      xyz[i + c] *= radius / r;
    }
  }
  return soup;
}

} // namespace tfd
