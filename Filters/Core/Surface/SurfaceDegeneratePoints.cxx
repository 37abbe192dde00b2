#include "SurfaceDegeneratePoints.h"

#include "Parallel.h"
#include "TriangleRings.h"
#include "detail/TriangleIndex.h"
#include "detail/Vector3.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tfd
{

namespace
{
using Id = SurfaceMesh::Id;
using Vector = SurfaceMesh::Vector;
using detail::Dot;


// Where the linear field of triangle t vanishes, and its barycentric coordinates.
void PlaceZero(const SurfaceTransport& transport, const SurfaceField& field, Id t, int sign,
  SurfaceZero& zero)
{
  std::complex<double> carried[3];
  transport.CornerValues(field.u.data(), field.v.data(), t, carried);
  const double w[3][2] = { { carried[0].real(), carried[0].imag() },
    { carried[1].real(), carried[1].imag() }, { carried[2].real(), carried[2].imag() } };
  double l[3];
  if (TriangleZero(w, l) != sign)
  {
    LinearZero(w, l); // the carried values disagree with the index: the nearest point
  }
  const auto p = transport.Mesh().Triangle(t);
  zero.triangle = t;
  zero.sign = sign;
  for (int k = 0; k < 3; ++k)
  {
    zero.barycentric[k] = l[k];
    const Vector q = transport.Mesh().Point(p[k]);
    zero.x += l[k] * q[0];
    zero.y += l[k] * q[1];
    zero.z += l[k] * q[2];
  }
}

// The point of triangle t nearest q's projection on its plane, clamped into the triangle, as
// barycentric coordinates; returns the squared distance from q.
double Project(const SurfaceMesh& mesh, Id t, const Vector& q, std::array<double, 3>& l)
{
  const auto p = mesh.Triangle(t);
  const Vector a = mesh.Point(p[0]), b = mesh.Point(p[1]), c = mesh.Point(p[2]);
  const Vector e1 = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
  const Vector e2 = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
  const Vector d = { q[0] - a[0], q[1] - a[1], q[2] - a[2] };
  const double g11 = Dot(e1, e1), g12 = Dot(e1, e2), g22 = Dot(e2, e2);
  const double r1 = Dot(d, e1), r2 = Dot(d, e2), det = g11 * g22 - g12 * g12;
  double s = (g22 * r1 - g12 * r2) / det, r = (g11 * r2 - g12 * r1) / det;
  l = { 1.0 - s - r, s, r };
  if (l[0] < 0.0 || l[1] < 0.0 || l[2] < 0.0)
  {
    double total = 0.0;
    for (double& x : l)
    {
      x = std::max(x, 0.0);
      total += x;
    }
    for (double& x : l)
    {
      x /= total;
    }
  }
  double d2 = 0.0;
  for (int c3 = 0; c3 < 3; ++c3)
  {
    const double x = l[0] * a[c3] + l[1] * b[c3] + l[2] * c[c3] - q[c3];
    d2 += x * x;
  }
  return d2;
}

// Mean of cos 2(major angle - radial angle) at the vertices on the boundary of `region` (sorted
// triangles), each in its own frame: +1 where the major eigenvector points away from `centre`
// (a node), -1 where it goes around it (a center).
double RadialAlignment(const SurfaceMesh& mesh, const SurfaceField& field,
  const std::vector<Id>& region, const Vector& centre)
{
  double sum = 0.0;
  int count = 0;
  for (Id t : region)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Id across = mesh.Neighbor(t, k);
      const Id p = mesh.Triangle(t)[k];
      const double u = field.u[p], v = field.v[p];
      if ((across >= 0 && std::binary_search(region.begin(), region.end(), across)) ||
        (u == 0.0 && v == 0.0))
      {
        continue;
      }
      const Vector q = mesh.Point(p);
      const double radial =
        mesh.PolarAngle(p, { q[0] - centre[0], q[1] - centre[1], q[2] - centre[2] });
      sum += std::cos(std::atan2(v, u) - 2.0 * radial);
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

struct Item
{
  Vector at;
  std::array<double, 3> barycentric;
  Id triangle;
  int sign;    // the triangle's vector index
  bool region; // a triangle with an all-zero edge
};
} // namespace

std::vector<unsigned char> OctantCodes(const SurfaceField& field)
{
  std::vector<unsigned char> codes(field.u.size());
  ParallelFor(0, static_cast<Id>(codes.size()), [&](std::int64_t first, std::int64_t last) {
    for (std::int64_t p = first; p < last; ++p)
    {
      codes[p] = detail::OctantCode(field.u[p], field.v[p]);
    }
  }, 65536);
  return codes;
}

void FindSurfaceZeros(const SurfaceTransport& transport, const SurfaceField& field,
  const std::vector<unsigned char>& octants, Id begin, Id end, std::vector<SurfaceZero>& zeros,
  std::vector<Id>& zeroTriangles)
{
  const Id* corners = transport.Mesh().Connectivity().data();
  const float* r = transport.OctantConnections();
  const unsigned char* codes = octants.data();
  // Blocks: gather each triangle's octant differences (the memory-bound part), then decide the
  // whole block at once (vectorized), then look at the few triangles that need more.
  constexpr int B = 256;
  float x[3][B];
  const float* const rows[3] = { x[0], x[1], x[2] };
  int index[B];
  unsigned char decided[B], zeroCorners[B];
  for (Id t0 = begin; t0 < end; t0 += B)
  {
    const int n = static_cast<int>(std::min<Id>(B, end - t0));
    for (int i = 0; i < n; ++i)
    {
      const Id* p = corners + 3 * (t0 + i);
      const int c0 = codes[p[0]], c1 = codes[p[1]], c2 = codes[p[2]];
      const float* rt = r + 3 * (t0 + i);
      x[0][i] = static_cast<float>((c1 & 7) - (c0 & 7)) - rt[0];
      x[1][i] = static_cast<float>((c2 & 7) - (c1 & 7)) - rt[1];
      x[2][i] = static_cast<float>((c0 & 7) - (c2 & 7)) - rt[2];
      zeroCorners[i] = static_cast<unsigned char>((c0 >> 3) + (c1 >> 3) + (c2 >> 3));
    }
    detail::OctantIndices(n, rows, transport.AllTurns() + t0, index, decided);
    for (int i = 0; i < n; ++i)
    {
      if (index[i] == 0 && decided[i] && zeroCorners[i] < 2)
      {
        continue;
      }
      const Id t = t0 + i;
      if (zeroCorners[i] >= 2)
      {
        zeroTriangles.push_back(t); // an edge with w = 0 at both ends
        continue;
      }
      const int sign =
        decided[i] ? index[i] : transport.TriangleIndex(field.u.data(), field.v.data(), t);
      if (sign != 0)
      {
        SurfaceZero z;
        PlaceZero(transport, field, t, sign, z);
        zeros.push_back(z);
      }
    }
  }
}

std::vector<SurfaceDegeneratePoint> ClassifySurfaceDegeneratePoints(
  const SurfaceTransport& transport, const SurfaceField& field,
  const std::vector<SurfaceZero>& zeros, const std::vector<Id>& zeroTriangles,
  const DegeneratePointOptions& options)
{
  const SurfaceMesh& mesh = transport.Mesh();
  std::vector<Item> items;
  items.reserve(zeros.size() + zeroTriangles.size());
  for (const SurfaceZero& z : zeros)
  {
    items.push_back({ { z.x, z.y, z.z }, z.barycentric, z.triangle, z.sign, false });
  }
  for (Id t : zeroTriangles)
  {
    const auto p = mesh.Triangle(t);
    Vector c = { 0.0, 0.0, 0.0 };
    for (int k = 0; k < 3; ++k)
    {
      for (int a = 0; a < 3; ++a)
      {
        c[a] += mesh.Point(p[k])[a] / 3.0;
      }
    }
    const int sign = transport.TriangleIndex(field.u.data(), field.v.data(), t);
    items.push_back({ c, { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 }, t, sign, true });
  }
  // As in the plane: zero triangles always join each other (one point per region), the others
  // when merging is on.
  const double h = mesh.TypicalEdgeLength();
  std::vector<std::size_t> label(items.size());
  std::iota(label.begin(), label.end(), 0);
  {
    const std::size_t first = options.merge ? 0 : zeros.size();
    std::vector<std::array<double, 3>> xyz;
    for (std::size_t i = first; i < items.size(); ++i)
    {
      xyz.push_back(items[i].at);
    }
    const std::vector<std::size_t> joined =
      CloseClusters(xyz, options.merge ? std::max(options.mergeRadius, 2.5) * h : 2.0 * h);
    for (std::size_t i = first; i < items.size(); ++i)
    {
      label[i] = first + joined[i - first];
    }
  }

  std::vector<SurfaceDegeneratePoint> points;
  // One point from the members [first, last) of a cluster (or one item).
  auto emit = [&](const std::size_t* first, const std::size_t* last) {
    SurfaceDegeneratePoint p;
    bool region = false;
    int winding = 0;
    std::vector<Id> seeds;
    Vector centre = { 0.0, 0.0, 0.0 };
    const double n = static_cast<double>(last - first);
    for (const std::size_t* m = first; m != last; ++m)
    {
      region = region || items[*m].region;
      winding += items[*m].sign;
      seeds.push_back(items[*m].triangle);
      for (int a = 0; a < 3; ++a)
      {
        centre[a] += items[*m].at[a] / n;
      }
    }
    p.index = 0.5 * winding;
    p.members = static_cast<int>(last - first);
    std::vector<Id> area;
    if (last - first == 1 && !region && std::abs(winding) == 1)
    {
      p.type = WindingType(winding, 0.0);
    }
    else
    {
      area = GrowTriangles(mesh, seeds, 2);
      p.type = region ? DegenerateType::Region
                      : WindingType(winding,
                          winding == 2 ? RadialAlignment(mesh, field, area, centre) : 0.0);
    }
    if (last - first == 1)
    {
      const Item& item = items[*first];
      p.x = item.at[0];
      p.y = item.at[1];
      p.z = item.at[2];
      p.barycentric = item.barycentric;
      p.triangle = item.triangle;
    }
    else
    {
      // The mean of the members, moved onto the nearest triangle around the cluster.
      double best = std::numeric_limits<double>::infinity();
      for (Id t : area)
      {
        std::array<double, 3> l;
        const double d2 = Project(mesh, t, centre, l);
        if (d2 < best)
        {
          best = d2;
          p.triangle = t;
          p.barycentric = l;
        }
      }
      const auto c = mesh.Triangle(p.triangle);
      Vector at = { 0.0, 0.0, 0.0 };
      for (int k = 0; k < 3; ++k)
      {
        for (int a = 0; a < 3; ++a)
        {
          at[a] += p.barycentric[k] * mesh.Point(c[k])[a];
        }
      }
      p.x = at[0];
      p.y = at[1];
      p.z = at[2];
    }
    points.push_back(p);
  };
  const ClusterLists clusters = GroupClusters(label);
  for (std::size_t k = 0; k < clusters.Count(); ++k)
  {
    const std::size_t* first = clusters.members.data() + clusters.begin[k];
    const std::size_t* last = clusters.members.data() + clusters.begin[k + 1];
    bool region = false;
    int winding = 0;
    for (const std::size_t* m = first; m != last; ++m)
    {
      region = region || items[*m].region;
      winding += items[*m].sign;
    }
    if (!region && winding == 0)
    {
      for (const std::size_t* m = first; m != last; ++m)
      {
        emit(m, m + 1); // a close pair that cancels: its members unmerged
      }
    }
    else
    {
      emit(first, last);
    }
  }
  return points;
}

std::vector<SurfaceDegeneratePoint> FindSurfaceDegeneratePoints(const SurfaceTransport& transport,
  const SurfaceField& field, const DegeneratePointOptions& options)
{
  // Fixed blocks, gathered in order, so that the result is the same for any number of threads.
  const Id nt = transport.Mesh().NumberOfTriangles(), block = 16384;
  const Id blocks = (nt + block - 1) / block;
  std::vector<std::vector<SurfaceZero>> zeros(static_cast<std::size_t>(blocks));
  std::vector<std::vector<Id>> zeroTriangles(static_cast<std::size_t>(blocks));
  const std::vector<unsigned char> octants = OctantCodes(field);
  ParallelForEach(0, blocks, [&](std::int64_t b) {
    FindSurfaceZeros(transport, field, octants, b * block, std::min(nt, (b + 1) * block),
      zeros[b], zeroTriangles[b]);
  });
  std::vector<SurfaceZero> allZeros;
  std::vector<Id> allZeroTriangles;
  for (Id b = 0; b < blocks; ++b)
  {
    allZeros.insert(allZeros.end(), zeros[b].begin(), zeros[b].end());
    allZeroTriangles.insert(
      allZeroTriangles.end(), zeroTriangles[b].begin(), zeroTriangles[b].end());
  }
  return ClassifySurfaceDegeneratePoints(transport, field, allZeros, allZeroTriangles, options);
}

} // namespace tfd
