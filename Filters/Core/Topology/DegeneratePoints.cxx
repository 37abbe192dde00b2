#include "DegeneratePoints.h"

#include "TriangleRings.h"
#include "detail/SpatialHash.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tfd
{

namespace
{
using Id = TriangleMesh::Id;
constexpr double Pi = 3.14159265358979323846;

// s + e = a + b exactly (Knuth's two-sum).
inline void TwoSum(double a, double b, double& s, double& e)
{
  s = a + b;
  const double bb = s - a;
  e = (a - (s - bb)) + (b - bb);
}

// The exact sign of a0 b1 - a1 b0. Rounded arithmetic gets the sign of a nearly vanishing cross
// product wrong at random (a regular element's values are all parallel, for one), and wrong
// signs would make spurious zeros; exact signs make every decision consistent.
int CrossSign(const double* a, const double* b)
{
  const double p = a[0] * b[1];
  const double q = a[1] * b[0];
  const double d = p - q;
  // Error of the rounded products and difference is below 3 eps (|p| + |q|).
  if (std::abs(d) > 4.0 * 2.220446049250313e-16 * (std::abs(p) + std::abs(q)))
  {
    return d > 0.0 ? 1 : -1;
  }
  // Exact: p + ep - q - eq with ep, eq the products' rounding errors (fma is exact), summed as a
  // nonoverlapping expansion; its sign is the sign of its largest nonzero component.
  const double ep = std::fma(a[0], b[1], -p);
  const double eq = std::fma(a[1], b[0], -q);
  const double terms[4] = { ep, -eq, p, -q };
  double h[4];
  int n = 0;
  for (double t : terms)
  {
    // Grow the expansion h[0..n) by t (Shewchuk's GROW-EXPANSION, zeros dropped).
    double q0 = t;
    int m = 0;
    for (int k = 0; k < n; ++k)
    {
      double sum, err;
      TwoSum(q0, h[k], sum, err);
      q0 = sum;
      if (err != 0.0)
      {
        h[m++] = err;
      }
    }
    if (q0 != 0.0)
    {
      h[m++] = q0;
    }
    n = m;
  }
  return n == 0 ? 0 : (h[n - 1] > 0.0 ? 1 : -1);
}

// Which side of the directed w-space segment a -> b the perturbed origin (eps, eps^2) lies on:
// the sign of cross(a - o, b - o) = cross(a, b) + eps (a_y - b_y) + eps^2 (b_x - a_x). Swapping
// a and b negates every term exactly, so the two triangles of an edge always agree.
int Side(const double* a, const double* b)
{
  const int c = CrossSign(a, b);
  if (c != 0)
  {
    return c;
  }
  const double d = a[1] - b[1];
  if (d != 0.0)
  {
    return d > 0.0 ? 1 : -1;
  }
  const double e = b[0] - a[0];
  return e > 0.0 ? 1 : (e < 0.0 ? -1 : 0);
}

double Wrap(double a)
{
  return a - 2.0 * Pi * std::round(a / (2.0 * Pi));
}

// Union-find over cluster items.
struct DisjointSets
{
  std::vector<std::size_t> parent;
  explicit DisjointSets(std::size_t n)
    : parent(n)
  {
    std::iota(parent.begin(), parent.end(), 0);
  }
  std::size_t Find(std::size_t i)
  {
    while (parent[i] != i)
    {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  }
  void Join(std::size_t a, std::size_t b) { parent[this->Find(a)] = this->Find(b); }
};

struct Item
{
  double x, y;
  Id triangle;
  int sign; // 0 for a zero triangle
};

// Mean of cos 2(major angle - radial angle) over the boundary vertices of `region`: +1 when the
// major eigenvector is radial (node), -1 when tangential (center).
double RadialAlignment(const TriangleMesh& mesh, const double* u, const double* v,
  const std::vector<Id>& region, double cx, double cy)
{
  double sum = 0.0;
  int count = 0;
  for (Id t : region)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Id n = mesh.Neighbor(t, k);
      if (n >= 0 && std::binary_search(region.begin(), region.end(), n))
      {
        continue;
      }
      const Id p = mesh.Triangle(t)[k];
      if (u[p] == 0.0 && v[p] == 0.0)
      {
        continue;
      }
      const auto q = mesh.Point(p);
      const double major = 0.5 * std::atan2(v[p], u[p]);
      const double radial = std::atan2(q[1] - cy, q[0] - cx);
      sum += std::cos(2.0 * (major - radial));
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

DegeneratePoint Single(const Item& item)
{
  DegeneratePoint p;
  p.x = item.x;
  p.y = item.y;
  p.triangle = item.triangle;
  p.index = 0.5 * item.sign;
  p.type = item.sign > 0 ? DegenerateType::Wedge : DegenerateType::Trisector;
  return p;
}
} // namespace

const char* DegenerateTypeName(DegenerateType type)
{
  switch (type)
  {
    case DegenerateType::Wedge:
      return "wedge";
    case DegenerateType::Trisector:
      return "trisector";
    case DegenerateType::Node:
      return "node";
    case DegenerateType::Center:
      return "center";
    case DegenerateType::Focus:
      return "focus";
    case DegenerateType::Saddle:
      return "saddle";
    case DegenerateType::HigherPositive:
      return "higher-positive";
    case DegenerateType::HigherNegative:
      return "higher-negative";
    case DegenerateType::Region:
      return "region";
  }
  return "unknown";
}

void LinearZero(const double w[3][2], double barycentric[3])
{
  // Solve l1 (w1 - w0) + l2 (w2 - w0) = -w0.
  const double ax = w[1][0] - w[0][0], ay = w[1][1] - w[0][1];
  const double bx = w[2][0] - w[0][0], by = w[2][1] - w[0][1];
  const double det = ax * by - ay * bx;
  double l1 = 1.0 / 3.0, l2 = 1.0 / 3.0;
  if (det != 0.0)
  {
    l1 = (-w[0][0] * by + w[0][1] * bx) / det;
    l2 = (-ax * w[0][1] + ay * w[0][0]) / det;
  }
  double l[3] = { 1.0 - l1 - l2, l1, l2 };
  double total = 0.0;
  for (double& c : l)
  {
    c = std::clamp(c, 0.0, 1.0);
    total += c;
  }
  for (int k = 0; k < 3; ++k)
  {
    barycentric[k] = total > 0.0 ? l[k] / total : 1.0 / 3.0;
  }
}

int TriangleZero(const double w[3][2], double barycentric[3])
{
  const int s0 = Side(w[0], w[1]);
  const int s1 = Side(w[1], w[2]);
  const int s2 = Side(w[2], w[0]);
  if (s0 == 0 || s0 != s1 || s1 != s2)
  {
    return 0;
  }
  LinearZero(w, barycentric);
  return s0;
}

namespace
{
// The work for one triangle with corners a, b, c.
inline void TestTriangle(const TriangleMesh& mesh, const double* u, const double* v, Id t, Id a,
  Id b, Id c, std::vector<FirstOrderZero>& zeros, std::vector<Id>& zeroTriangles)
{
  // Quick rejection, exact under the perturbation: if all three u (or v) are strictly positive,
  // or all strictly negative, the perturbed origin (eps, eps^2) is outside. Most triangles stop
  // here.
  const double ua = u[a], ub = u[b], uc = u[c], va = v[a], vb = v[b], vc = v[c];
  if ((ua > 0.0 && ub > 0.0 && uc > 0.0) || (ua < 0.0 && ub < 0.0 && uc < 0.0) ||
    (va > 0.0 && vb > 0.0 && vc > 0.0) || (va < 0.0 && vb < 0.0 && vc < 0.0))
  {
    return;
  }
  const double w[3][2] = { { ua, va }, { ub, vb }, { uc, vc } };
  int zeroCorners = 0;
  for (int k = 0; k < 3; ++k)
  {
    zeroCorners += w[k][0] == 0.0 && w[k][1] == 0.0;
  }
  if (zeroCorners >= 2)
  {
    zeroTriangles.push_back(t);
    return;
  }
  double l[3];
  const int sign = TriangleZero(w, l);
  if (sign != 0)
  {
    FirstOrderZero z;
    z.triangle = t;
    z.sign = sign;
    const Id corner[3] = { a, b, c };
    for (int k = 0; k < 3; ++k)
    {
      const auto p = mesh.Point(corner[k]);
      z.x += l[k] * p[0];
      z.y += l[k] * p[1];
    }
    zeros.push_back(z);
  }
}
} // namespace

void FindFirstOrderZeros(const TriangleMesh& mesh, const double* u, const double* v, Id begin,
  Id end, std::vector<FirstOrderZero>& zeros, std::vector<Id>& zeroTriangles)
{
  if (mesh.IsGrid())
  {
    // Walk cells in storage order: corners a = (i, j), b = a + 1, d = a + nx, e = d + 1.
    const Id nx = mesh.SourceGrid().size[0], cx = nx - 1;
    for (Id t = begin; t < end;)
    {
      const Id c = t / 2;
      const Id a = (c / cx) * nx + c % cx;
      if ((t & 1) == 0)
      {
        TestTriangle(mesh, u, v, t, a, a + 1, a + nx + 1, zeros, zeroTriangles);
        ++t;
      }
      if (t < end)
      {
        TestTriangle(mesh, u, v, t, a, a + nx + 1, a + nx, zeros, zeroTriangles);
        ++t;
      }
    }
    return;
  }
  for (Id t = begin; t < end; ++t)
  {
    const auto p = mesh.Triangle(t);
    TestTriangle(mesh, u, v, t, p[0], p[1], p[2], zeros, zeroTriangles);
  }
}

double BoundaryWinding(
  const TriangleMesh& mesh, const double* u, const double* v, const std::vector<Id>& triangles)
{
  double total = 0.0;
  for (Id t : triangles)
  {
    const auto p = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      const Id n = mesh.Neighbor(t, k);
      if (n >= 0 && std::binary_search(triangles.begin(), triangles.end(), n))
      {
        continue;
      }
      const Id a = p[k], b = p[(k + 1) % 3];
      total += Wrap(std::atan2(v[b], u[b]) - std::atan2(v[a], u[a]));
    }
  }
  return total / (2.0 * Pi);
}

int NearestDegeneratePoint(const std::vector<DegeneratePoint>& points, double x, double y)
{
  // A distance beyond the doubles (a point or (x, y) near the ends of the range) is infinite, a
  // NaN one counts as infinite: any point is still nearer than none, so a caller that found
  // points always gets one of them to index with.
  int best = points.empty() ? -1 : 0;
  double distance = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    const double d = std::hypot(points[k].x - x, points[k].y - y);
    if (d < distance)
    {
      distance = d;
      best = static_cast<int>(k);
    }
  }
  return best;
}

double DomainBoundaryWinding(const TriangleMesh& mesh, const double* u, const double* v)
{
  double total = 0.0;
  for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const auto p = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      if (mesh.Neighbor(t, k) < 0)
      {
        const Id a = p[k], b = p[(k + 1) % 3];
        total += Wrap(std::atan2(v[b], u[b]) - std::atan2(v[a], u[a]));
      }
    }
  }
  return total / (2.0 * Pi);
}

namespace
{
// CloseClusters in D dimensions: cells of side radius / 1.5 (D = 2) or radius / 1.8 (D = 3), so
// that two points of one cell are less than the radius apart (side sqrt(D) < radius) and points
// closer than the radius are at most two cells apart along each axis.
template <std::size_t D>
std::vector<std::size_t> ClustersOf(const std::vector<std::array<double, D>>& points, double radius)
{
  static_assert(D == 2 || D == 3, "cells are sized for 2 and 3 dimensions");
  const std::size_t n = points.size();
  DisjointSets sets(n);
  const double side = radius / (D == 2 ? 1.5 : 1.8);
  constexpr long long limit = 4503599627370496LL; // detail::CellOf's clamp
  struct Entry
  {
    std::array<long long, D> cell; // compared from the last axis to the first
    std::size_t point;
  };
  std::vector<Entry> entries;
  entries.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    // A point with a coordinate that is not finite is closer than the radius to no point.
    bool finite = radius > 0.0;
    Entry e{ {}, i };
    for (std::size_t a = 0; a < D; ++a)
    {
      finite = finite && std::isfinite(points[i][a]);
      e.cell[a] = detail::CellOf(points[i][a], side);
    }
    if (finite)
    {
      entries.push_back(e);
    }
  }
  auto cellBefore = [](const std::array<long long, D>& a, const std::array<long long, D>& b) {
    for (std::size_t k = D; k-- > 0;)
    {
      if (a[k] != b[k])
      {
        return a[k] < b[k];
      }
    }
    return false;
  };
  auto before = [&](const Entry& a, const Entry& b) {
    return a.cell != b.cell ? cellBefore(a.cell, b.cell) : a.point < b.point;
  };
  std::sort(entries.begin(), entries.end(), before);
  // The cells: [start[c], start[c + 1]) of entries.
  std::vector<std::size_t> start;
  for (std::size_t e = 0; e < entries.size(); ++e)
  {
    if (e == 0 || entries[e].cell != entries[e - 1].cell)
    {
      start.push_back(e);
    }
  }
  start.push_back(entries.size());
  // The neighbouring cells after a cell in the sort order (offsets in [-2, 2]^D whose last
  // nonzero axis is positive), so that each pair of cells is visited once.
  std::vector<std::array<long long, D>> offsets;
  std::array<long long, D> offset{};
  constexpr long long codes = D == 2 ? 25 : 125; // 5^D
  for (long long code = 0; code < codes; ++code)
  {
    long long rest = code;
    for (std::size_t a = 0; a < D; ++a, rest /= 5)
    {
      offset[a] = rest % 5 - 2;
    }
    if (cellBefore(std::array<long long, D>{}, offset))
    {
      offsets.push_back(offset);
    }
  }
  const double r2 = radius * radius;
  auto close = [&](std::size_t i, std::size_t j) {
    double d2 = 0.0;
    for (std::size_t a = 0; a < D; ++a)
    {
      d2 += (points[j][a] - points[i][a]) * (points[j][a] - points[i][a]);
    }
    return d2 < r2;
  };
  // A clamped cell (coordinates beyond 2^52 cells) gathers far points: its points are tested
  // pair by pair like those of two cells.
  auto clamped = [&](const Entry& e) {
    return std::any_of(e.cell.begin(), e.cell.end(),
      [&](long long c) { return c <= -limit || c >= limit; });
  };
  for (std::size_t c = 0; c + 1 < start.size(); ++c)
  {
    const std::size_t b0 = start[c], b1 = start[c + 1];
    const bool exact = !clamped(entries[b0]);
    for (std::size_t e = b0 + 1; e < b1; ++e)
    {
      if (exact)
      {
        sets.Join(entries[b0].point, entries[e].point);
        continue;
      }
      for (std::size_t f = b0; f < e; ++f)
      {
        if (close(entries[f].point, entries[e].point))
        {
          sets.Join(entries[f].point, entries[e].point);
        }
      }
    }
    // Two exact cells need one close pair to become one cluster; pairs are tested until then.
    for (const auto& d : offsets)
    {
      Entry key{ entries[b0].cell, 0 };
      for (std::size_t a = 0; a < D; ++a)
      {
        key.cell[a] += d[a];
      }
      const auto it = std::lower_bound(entries.begin() + b1, entries.end(), key, before);
      if (it == entries.end() || it->cell != key.cell)
      {
        continue;
      }
      const std::size_t n0 = static_cast<std::size_t>(it - entries.begin());
      const std::size_t n1 = *std::upper_bound(start.begin(), start.end(), n0);
      const bool bothExact = exact && !clamped(*it);
      if (bothExact && sets.Find(entries[b0].point) == sets.Find(entries[n0].point))
      {
        continue;
      }
      bool joined = false;
      for (std::size_t e = b0; e < b1 && !joined; ++e)
      {
        for (std::size_t f = n0; f < n1; ++f)
        {
          if (close(entries[e].point, entries[f].point))
          {
            sets.Join(entries[e].point, entries[f].point);
            if (bothExact)
            {
              joined = true;
              break;
            }
          }
        }
      }
    }
  }
  // Each point's cluster as its smallest member.
  std::vector<std::size_t> smallest(n, n), label(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    std::size_t& m = smallest[sets.Find(i)];
    m = std::min(m, i);
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    label[i] = smallest[sets.Find(i)];
  }
  return label;
}
} // namespace

std::vector<std::size_t> CloseClusters(const std::vector<std::array<double, 2>>& xy, double radius)
{
  return ClustersOf<2>(xy, radius);
}

std::vector<std::size_t> CloseClusters(const std::vector<std::array<double, 3>>& xyz, double radius)
{
  return ClustersOf<3>(xyz, radius);
}

ClusterLists GroupClusters(const std::vector<std::size_t>& label)
{
  // The clusters in the order of their smallest members (a label is its cluster's first point).
  const std::size_t n = label.size();
  std::vector<std::size_t> slot(n), count;
  for (std::size_t i = 0; i < n; ++i)
  {
    if (label[i] == i)
    {
      slot[i] = count.size();
      count.push_back(0);
    }
    ++count[slot[label[i]]];
  }
  ClusterLists lists;
  lists.begin.assign(count.size() + 1, 0);
  for (std::size_t k = 0; k < count.size(); ++k)
  {
    lists.begin[k + 1] = lists.begin[k] + count[k];
  }
  lists.members.resize(n);
  std::vector<std::size_t> fill(lists.begin.begin(), lists.begin.end() - 1);
  for (std::size_t i = 0; i < n; ++i)
  {
    lists.members[fill[slot[label[i]]]++] = i;
  }
  return lists;
}

DegenerateType WindingType(int winding, double radialAlignment)
{
  switch (winding)
  {
    case 1:
      return DegenerateType::Wedge;
    case -1:
      return DegenerateType::Trisector;
    case 2:
      return radialAlignment > 0.7
        ? DegenerateType::Node
        : (radialAlignment < -0.7 ? DegenerateType::Center : DegenerateType::Focus);
    case -2:
      return DegenerateType::Saddle;
    default:
      return winding > 0 ? DegenerateType::HigherPositive : DegenerateType::HigherNegative;
  }
}

std::vector<DegeneratePoint> ClassifyDegeneratePoints(const TriangleMesh& mesh, const double* u,
  const double* v, const std::vector<FirstOrderZero>& zeros,
  const std::vector<Id>& zeroTriangles, const DegeneratePointOptions& options)
{
  std::vector<Item> items;
  items.reserve(zeros.size() + zeroTriangles.size());
  for (const FirstOrderZero& z : zeros)
  {
    items.push_back({ z.x, z.y, z.triangle, z.sign });
  }
  for (Id t : zeroTriangles)
  {
    const auto p = mesh.Triangle(t);
    double x = 0.0, y = 0.0;
    for (int k = 0; k < 3; ++k)
    {
      x += mesh.Point(p[k])[0] / 3.0;
      y += mesh.Point(p[k])[1] / 3.0;
    }
    items.push_back({ x, y, t, 0 });
  }
  const double h = mesh.TypicalEdgeLength();
  const double radius = std::max(options.mergeRadius, 2.5) * h;
  // Zero triangles always join each other (one point per region); first-order zeros join when
  // merging is on.
  std::vector<std::size_t> label(items.size());
  std::iota(label.begin(), label.end(), 0);
  {
    const std::size_t first = options.merge ? 0 : zeros.size();
    std::vector<std::array<double, 2>> xy;
    for (std::size_t i = first; i < items.size(); ++i)
    {
      xy.push_back({ items[i].x, items[i].y });
    }
    const std::vector<std::size_t> joined = CloseClusters(xy, options.merge ? radius : 2.0 * h);
    for (std::size_t i = first; i < items.size(); ++i)
    {
      label[i] = first + joined[i - first];
    }
  }
  const ClusterLists clusters = GroupClusters(label);
  std::vector<DegeneratePoint> points;
  for (std::size_t k = 0; k < clusters.Count(); ++k)
  {
    const std::vector<std::size_t> members(clusters.members.begin() + clusters.begin[k],
      clusters.members.begin() + clusters.begin[k + 1]);
    if (members.size() == 1 && items[members[0]].sign != 0)
    {
      points.push_back(Single(items[members[0]]));
      continue;
    }
    bool region = false;
    std::vector<Id> seeds;
    double cx = 0.0, cy = 0.0;
    for (std::size_t m : members)
    {
      region = region || items[m].sign == 0;
      seeds.push_back(items[m].triangle);
      cx += items[m].x / members.size();
      cy += items[m].y / members.size();
    }
    const std::vector<Id> area = GrowTriangles(mesh, seeds, 2);
    const double winding = std::round(BoundaryWinding(mesh, u, v, area));
    if (!region && winding == 0.0)
    {
      for (std::size_t m : members)
      {
        points.push_back(Single(items[m]));
      }
      continue;
    }
    DegeneratePoint p;
    p.x = cx;
    p.y = cy;
    p.index = 0.5 * winding;
    p.members = static_cast<int>(members.size());
    p.triangle = mesh.Locate(cx, cy, items[members[0]].triangle);
    if (p.triangle < 0)
    {
      p.triangle = items[members[0]].triangle;
    }
    const int turns = static_cast<int>(winding);
    const double alignment = turns == 2 ? RadialAlignment(mesh, u, v, area, cx, cy) : 0.0;
    p.type = region ? DegenerateType::Region : WindingType(turns, alignment);
    points.push_back(p);
  }
  return points;
}

std::vector<DegeneratePoint> FindDegeneratePoints(
  const TriangleMesh& mesh, const double* u, const double* v, const DegeneratePointOptions& options)
{
  std::vector<FirstOrderZero> zeros;
  std::vector<Id> zeroTriangles;
  FindFirstOrderZeros(mesh, u, v, 0, mesh.NumberOfTriangles(), zeros, zeroTriangles);
  return ClassifyDegeneratePoints(mesh, u, v, zeros, zeroTriangles, options);
}

} // namespace tfd
