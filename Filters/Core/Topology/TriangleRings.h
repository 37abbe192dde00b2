// TriangleRings: a set of triangles grown by rings of edge neighbours, on any mesh with
// Neighbor(t, k) (the planar TriangleMesh and the SurfaceMesh in 3D). Merged degenerate points
// take their index and type from the rings around their cluster.
#ifndef tfd_TriangleRings_h
#define tfd_TriangleRings_h

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <vector>

namespace tfd
{

/// The seed triangles (any order, repeats allowed) and every triangle up to `rings` edge
/// neighbours away, sorted and unique.
template <typename Mesh>
std::vector<std::int64_t> GrowTriangles(
  const Mesh& mesh, std::vector<std::int64_t> seeds, int rings)
{
  std::sort(seeds.begin(), seeds.end());
  seeds.erase(std::unique(seeds.begin(), seeds.end()), seeds.end());
  std::vector<std::int64_t> all = seeds, front = seeds;
  for (int r = 0; r < rings; ++r)
  {
    std::vector<std::int64_t> next;
    for (std::int64_t t : front)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::int64_t n = mesh.Neighbor(t, k);
        if (n >= 0 && !std::binary_search(all.begin(), all.end(), n))
        {
          next.push_back(n);
        }
      }
    }
    std::sort(next.begin(), next.end());
    next.erase(std::unique(next.begin(), next.end()), next.end());
    std::vector<std::int64_t> merged;
    merged.reserve(all.size() + next.size());
    std::merge(all.begin(), all.end(), next.begin(), next.end(), std::back_inserter(merged));
    all.swap(merged);
    front.swap(next);
  }
  return all;
}

} // namespace tfd

#endif
