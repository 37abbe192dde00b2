#include "SurfaceRegion.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <set>
#include <sstream>
#include <utility>

namespace tfd
{

namespace
{
using Id = SurfaceMesh::Id;

double Distance(const SurfaceMesh::Vector& a, const SurfaceMesh::Vector& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
    (a[2] - b[2]) * (a[2] - b[2]));
}

std::string Finish(std::vector<Id>& region)
{
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  return region.empty() ? "the region is empty" : std::string();
}

// Each vertex's neighbours along mesh edges (compressed rows).
struct Adjacency
{
  std::vector<Id> start, next;

  explicit Adjacency(const SurfaceMesh& mesh)
  {
    const Id n = mesh.NumberOfPoints();
    std::vector<std::vector<Id>> rows(static_cast<std::size_t>(n));
    for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      const auto v = mesh.Triangle(t);
      for (int k = 0; k < 3; ++k)
      {
        rows[v[k]].push_back(v[(k + 1) % 3]);
        rows[v[(k + 1) % 3]].push_back(v[k]);
      }
    }
    start.push_back(0);
    for (auto& row : rows)
    {
      std::sort(row.begin(), row.end());
      row.erase(std::unique(row.begin(), row.end()), row.end());
      next.insert(next.end(), row.begin(), row.end());
      start.push_back(static_cast<Id>(next.size()));
    }
  }
};

// The shortest edge path from a to b (both ends included), or empty if b is not reached.
std::vector<Id> EdgePath(const SurfaceMesh& mesh, const Adjacency& adjacency, Id a, Id b)
{
  const double infinity = std::numeric_limits<double>::infinity();
  std::vector<double> distance(static_cast<std::size_t>(mesh.NumberOfPoints()), infinity);
  std::vector<Id> from(distance.size(), -1);
  using Entry = std::pair<double, Id>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> queue;
  distance[a] = 0.0;
  queue.push({ 0.0, a });
  while (!queue.empty())
  {
    const auto [d, p] = queue.top();
    queue.pop();
    if (d > distance[p])
    {
      continue;
    }
    if (p == b)
    {
      break;
    }
    for (Id k = adjacency.start[p]; k < adjacency.start[p + 1]; ++k)
    {
      const Id q = adjacency.next[k];
      const double e = d + Distance(mesh.Point(p), mesh.Point(q));
      if (e < distance[q])
      {
        distance[q] = e;
        from[q] = p;
        queue.push({ e, q });
      }
    }
  }
  std::vector<Id> path;
  if (distance[b] == infinity)
  {
    return path;
  }
  for (Id p = b; p != -1; p = from[p])
  {
    path.push_back(p);
  }
  std::reverse(path.begin(), path.end());
  return path;
}
} // namespace

std::string SurfaceRegionOfVertices(
  const SurfaceMesh& mesh, std::vector<Id> vertices, std::vector<Id>& region)
{
  for (Id p : vertices)
  {
    if (p < 0 || p >= mesh.NumberOfPoints())
    {
      return "region vertex " + std::to_string(p) + " is not on the mesh (it has " +
        std::to_string(mesh.NumberOfPoints()) + " vertices)";
    }
  }
  region = std::move(vertices);
  return Finish(region);
}

std::string SurfaceRegionOfTriangles(
  const SurfaceMesh& mesh, const std::vector<Id>& triangles, std::vector<Id>& region)
{
  region.clear();
  for (Id t : triangles)
  {
    if (t < 0 || t >= mesh.NumberOfTriangles())
    {
      return "region triangle " + std::to_string(t) + " is not on the mesh (it has " +
        std::to_string(mesh.NumberOfTriangles()) + " triangles)";
    }
    const auto v = mesh.Triangle(t);
    region.insert(region.end(), v.begin(), v.end());
  }
  return Finish(region);
}

std::string SurfaceRegionInsidePolygon(const SurfaceMesh& mesh,
  const std::vector<std::array<double, 3>>& polygon, std::vector<Id>& region)
{
  region.clear();
  if (polygon.size() < 3)
  {
    return "the polygon needs at least 3 points (it has " + std::to_string(polygon.size()) + ")";
  }
  // 1. Snap each point to its nearest vertex.
  std::vector<Id> corners;
  const double far = 0.05 * mesh.BoundingDiagonal();
  for (std::size_t k = 0; k < polygon.size(); ++k)
  {
    const SurfaceMesh::Vector p = { polygon[k][0], polygon[k][1], polygon[k][2] };
    const Id q = mesh.NearestVertex(p);
    const double d = Distance(p, mesh.Point(q));
    if (!(d <= far))
    {
      std::ostringstream s;
      s << "polygon point " << k << " (" << p[0] << ", " << p[1] << ", " << p[2]
        << ") is not on the surface: it is " << d
        << " from the nearest vertex, more than 5% of the bounding-box diagonal (" << far << ")";
      return s.str();
    }
    if (corners.empty() || corners.back() != q)
    {
      corners.push_back(q);
    }
  }
  while (corners.size() > 1 && corners.back() == corners.front())
  {
    corners.pop_back();
  }
  // 2. The loop of edges through them.
  const Adjacency adjacency(mesh);
  std::set<std::pair<Id, Id>> loop;
  for (std::size_t k = 0; k < corners.size(); ++k)
  {
    const Id a = corners[k], b = corners[(k + 1) % corners.size()];
    const std::vector<Id> path = EdgePath(mesh, adjacency, a, b);
    if (path.empty())
    {
      return "the polygon's points " + std::to_string(k) + " and " +
        std::to_string((k + 1) % corners.size()) + " lie on different parts of the surface";
    }
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
    {
      loop.insert({ std::min(path[i], path[i + 1]), std::max(path[i], path[i + 1]) });
    }
  }
  const auto onLoop = [&](Id a, Id b) { return loop.count({ std::min(a, b), std::max(a, b) }) > 0; };
  // 3. The pieces the loop cuts the triangles into; the smallest one it touches.
  const Id nt = mesh.NumberOfTriangles();
  std::vector<Id> piece(static_cast<std::size_t>(nt), -1);
  std::vector<double> area;
  std::vector<char> touches;
  for (Id seed = 0; seed < nt; ++seed)
  {
    if (piece[seed] >= 0)
    {
      continue;
    }
    const Id label = static_cast<Id>(area.size());
    area.push_back(0.0);
    touches.push_back(0);
    std::vector<Id> stack = { seed };
    piece[seed] = label;
    while (!stack.empty())
    {
      const Id t = stack.back();
      stack.pop_back();
      area[label] += mesh.TriangleArea(t);
      const auto v = mesh.Triangle(t);
      for (int k = 0; k < 3; ++k)
      {
        if (onLoop(v[k], v[(k + 1) % 3]))
        {
          touches[label] = 1;
          continue;
        }
        const Id n = mesh.Neighbor(t, k);
        if (n >= 0 && piece[n] < 0)
        {
          piece[n] = label;
          stack.push_back(n);
        }
      }
    }
  }
  // A piece the loop touches on one side only bounds it; one it touches on both sides (the loop
  // runs through it without cutting it off) encloses nothing.
  std::vector<char> bothSides(area.size(), 0);
  for (Id t = 0; t < nt; ++t)
  {
    const auto v = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      const Id n = mesh.Neighbor(t, k);
      if (n >= 0 && onLoop(v[k], v[(k + 1) % 3]) && piece[n] == piece[t])
      {
        bothSides[piece[t]] = 1;
      }
    }
  }
  Id best = -1;
  for (Id label = 0; label < static_cast<Id>(area.size()); ++label)
  {
    if (touches[label] && !bothSides[label] && (best < 0 || area[label] < area[best]))
    {
      best = label;
    }
  }
  if (best < 0)
  {
    return "the polygon encloses no patch of the surface (its loop of edges cuts nothing off)";
  }
  for (Id t = 0; t < nt; ++t)
  {
    if (piece[t] == best)
    {
      const auto v = mesh.Triangle(t);
      region.insert(region.end(), v.begin(), v.end());
    }
  }
  return Finish(region);
}

} // namespace tfd
