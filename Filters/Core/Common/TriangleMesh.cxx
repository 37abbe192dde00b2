#include "TriangleMesh.h"

#include "Error.h"

#include <algorithm>
#include <cmath>
#include <tuple>

namespace tfd
{

namespace
{
constexpr double InsideTolerance = 1e-12;
}

TriangleMesh TriangleMesh::FromGrid(const Grid& grid)
{
  TriangleMesh m;
  m.Grid_ = grid;
  m.EdgeLength = std::min(grid.spacing[0], grid.spacing[1]);
  return m;
}

TriangleMesh::Id TriangleMesh::GridNeighbor(Id t, int k) const
{
  const Id cx = this->Grid_.size[0] - 1, cy = this->Grid_.size[1] - 1;
  const Id c = t / 2, i = c % cx, j = c / cx;
  if ((t & 1) == 0) // lower: corners (i, j), (i + 1, j), (i + 1, j + 1)
  {
    switch (k)
    {
      case 0:
        return j > 0 ? 2 * (c - cx) + 1 : -1; // bottom
      case 1:
        return i + 1 < cx ? 2 * (c + 1) + 1 : -1; // right
      default:
        return 2 * c + 1; // diagonal
    }
  }
  switch (k) // upper: corners (i, j), (i + 1, j + 1), (i, j + 1)
  {
    case 0:
      return 2 * c; // diagonal
    case 1:
      return j + 1 < cy ? 2 * (c + cx) : -1; // top
    default:
      return i > 0 ? 2 * (c - 1) : -1; // left
  }
}

TriangleMesh TriangleMesh::FromTriangles(
  std::vector<double> xy, std::vector<Id> triangles, bool counterclockwise)
{
  TriangleMesh m;
  m.OwnedXY = std::move(xy);
  m.OwnedTriangles = std::move(triangles);
  m.PointAtOwned();
  const Id np = m.NumberOfPoints();
  if (!counterclockwise)
  {
    for (Id id : m.OwnedTriangles)
    {
      if (id < 0 || id >= np)
      {
        throw Error("triangle point id " + std::to_string(id) +
          " is out of range (the mesh has " + std::to_string(np) + " points)");
      }
    }
    for (Id t = 0; t < m.NumberOfTriangles(); ++t)
    {
      Id* v = &m.OwnedTriangles[3 * t];
      const auto a = m.Point(v[0]);
      const auto b = m.Point(v[1]);
      const auto c = m.Point(v[2]);
      if ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) < 0.0)
      {
        std::swap(v[1], v[2]);
      }
    }
  }
  m.MeasureEdges();
  return m;
}

void TriangleMesh::MeasureEdges()
{
  // The median of a sample of at most about 4096 edges (triangles' first edges, evenly spread).
  std::vector<double> lengths;
  const Id step = std::max<Id>(1, this->TriangleCount / 4096);
  for (Id t = 0; t < this->TriangleCount; t += step)
  {
    const auto a = this->Point(this->Triangles[3 * t]);
    const auto b = this->Point(this->Triangles[3 * t + 1]);
    lengths.push_back(std::sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1])));
  }
  if (!lengths.empty())
  {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    this->EdgeLength = lengths[lengths.size() / 2];
  }
}

void TriangleMesh::PointAtOwned()
{
  this->Coordinates = this->OwnedXY.data();
  this->Stride = 2;
  this->PointCount = static_cast<Id>(this->OwnedXY.size() / 2);
  this->Triangles = this->OwnedTriangles.data();
  this->TriangleCount = static_cast<Id>(this->OwnedTriangles.size() / 3);
}

TriangleMesh TriangleMesh::View(const double* coordinates, int stride, Id numberOfPoints,
  const Id* triangles, Id numberOfTriangles)
{
  TriangleMesh m;
  m.Coordinates = coordinates;
  m.Stride = stride;
  m.PointCount = numberOfPoints;
  m.Triangles = triangles;
  m.TriangleCount = numberOfTriangles;
  m.MeasureEdges();
  return m;
}

TriangleMesh::TriangleMesh(const TriangleMesh& other)
{
  *this = other;
}

TriangleMesh& TriangleMesh::operator=(const TriangleMesh& other)
{
  if (this == &other)
  {
    return *this;
  }
  const bool owned = other.Coordinates == other.OwnedXY.data() && other.PointCount > 0;
  this->OwnedXY = other.OwnedXY;
  this->OwnedTriangles = other.OwnedTriangles;
  this->Coordinates = other.Coordinates;
  this->Stride = other.Stride;
  this->PointCount = other.PointCount;
  this->Triangles = other.Triangles;
  this->TriangleCount = other.TriangleCount;
  if (owned)
  {
    this->PointAtOwned();
  }
  this->Grid_ = other.Grid_;
  this->EdgeLength = other.EdgeLength;
  this->Cache = other.Cache; // same triangles, same adjacency
  return *this;
}

const std::vector<TriangleMesh::Id>& TriangleMesh::MeshNeighbors() const
{
  Lazy& lazy = *this->Cache;
  std::call_once(lazy.neighborsBuilt, [&] { this->BuildNeighbors(lazy); });
  return lazy.neighbors;
}

void TriangleMesh::BuildNeighbors(Lazy& lazy) const
{
  // Triangles around each point (counting sort), then for edge (a, b) of t the other triangle
  // around a that has b: linear in the mesh size, no global sort.
  const Id nt = this->NumberOfTriangles(), np = this->NumberOfPoints();
  std::vector<Id> start(np + 1, 0);
  const std::size_t ids = 3 * static_cast<std::size_t>(nt);
  for (std::size_t k = 0; k < ids; ++k)
  {
    const Id id = this->Triangles[k];
    ++start[id + 1];
  }
  for (Id p = 0; p < np; ++p)
  {
    start[p + 1] += start[p];
  }
  std::vector<Id> around(ids);
  {
    std::vector<Id> fill(start.begin(), start.end() - 1);
    for (std::size_t k = 0; k < ids; ++k)
    {
      around[fill[this->Triangles[k]]++] = static_cast<Id>(k / 3);
    }
  }
  lazy.neighbors.assign(3 * nt, -1);
  for (Id t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Id a = this->Triangles[3 * t + k], b = this->Triangles[3 * t + (k + 1) % 3];
      Id found = -1;
      int count = 0;
      for (Id s = start[a]; s < start[a + 1]; ++s)
      {
        const Id o = around[s];
        if (o == t)
        {
          continue;
        }
        const Id* q = this->Triangles + 3 * o;
        if (q[0] == b || q[1] == b || q[2] == b)
        {
          found = o;
          ++count;
        }
      }
      // Exactly one other triangle makes an interior edge; more (non-manifold) stay a border.
      lazy.neighbors[3 * t + k] = count == 1 ? found : -1;
    }
  }
}

namespace
{
// The bucket an offset from the buckets' origin falls in, clamped to [0, count - 1] while still
// a double: a point far outside the buckets (a near-flat mesh makes them tiny) or a NaN offset
// (from infinite bounds) must not reach the conversion to int, which would be undefined.
int ClampedBucket(double offset, double size, int count)
{
  const double b = offset / size;
  return b >= 0.0 ? (b < count - 1 ? static_cast<int>(b) : count - 1) : 0;
}
} // namespace

void TriangleMesh::BuildBuckets(Lazy& lazy) const
{
  const Id nt = this->NumberOfTriangles();
  if (nt == 0)
  {
    return;
  }
  const std::array<double, 4> b = this->Bounds();
  const double lo[2] = { b[0], b[2] }, hi[2] = { b[1], b[3] };
  // About two triangles per bucket.
  const double area = std::max((hi[0] - lo[0]) * (hi[1] - lo[1]), 1e-300);
  lazy.bucketSize = std::max(std::sqrt(2.0 * area / nt), 1e-300);
  for (int k = 0; k < 2; ++k)
  {
    lazy.bucketOrigin[k] = lo[k];
    lazy.bucketCount[k] = ClampedBucket(hi[k] - lo[k], lazy.bucketSize, 1 << 15) + 1;
  }
  const Id nb = static_cast<Id>(lazy.bucketCount[0]) * lazy.bucketCount[1];
  auto range = [&](Id t, int box[4]) {
    double tlo[2] = { 1e300, 1e300 }, thi[2] = { -1e300, -1e300 };
    for (int c = 0; c < 3; ++c)
    {
      const auto p = this->Point(this->Triangles[3 * t + c]);
      for (int k = 0; k < 2; ++k)
      {
        tlo[k] = std::min(tlo[k], p[k]);
        thi[k] = std::max(thi[k], p[k]);
      }
    }
    for (int k = 0; k < 2; ++k)
    {
      box[2 * k] =
        ClampedBucket(tlo[k] - lazy.bucketOrigin[k], lazy.bucketSize, lazy.bucketCount[k]);
      box[2 * k + 1] =
        ClampedBucket(thi[k] - lazy.bucketOrigin[k], lazy.bucketSize, lazy.bucketCount[k]);
    }
  };
  lazy.bucketStart.assign(nb + 1, 0);
  int box[4];
  for (Id t = 0; t < nt; ++t)
  {
    range(t, box);
    for (int by = box[2]; by <= box[3]; ++by)
    {
      for (int bx = box[0]; bx <= box[1]; ++bx)
      {
        ++lazy.bucketStart[static_cast<Id>(by) * lazy.bucketCount[0] + bx + 1];
      }
    }
  }
  for (Id b = 0; b < nb; ++b)
  {
    lazy.bucketStart[b + 1] += lazy.bucketStart[b];
  }
  lazy.bucketTriangles.resize(lazy.bucketStart[nb]);
  std::vector<Id> fill(lazy.bucketStart.begin(), lazy.bucketStart.end() - 1);
  for (Id t = 0; t < nt; ++t)
  {
    range(t, box);
    for (int by = box[2]; by <= box[3]; ++by)
    {
      for (int bx = box[0]; bx <= box[1]; ++bx)
      {
        lazy.bucketTriangles[fill[static_cast<Id>(by) * lazy.bucketCount[0] + bx]++] = t;
      }
    }
  }
}

std::array<double, 4> TriangleMesh::Bounds() const
{
  if (this->IsGrid())
  {
    const Grid& g = this->Grid_;
    const double x1 = g.origin[0] + (g.size[0] - 1) * g.spacing[0];
    const double y1 = g.origin[1] + (g.size[1] - 1) * g.spacing[1];
    return { std::min(g.origin[0], x1), std::max(g.origin[0], x1), std::min(g.origin[1], y1),
      std::max(g.origin[1], y1) };
  }
  std::array<double, 4> b = { 0.0, 0.0, 0.0, 0.0 };
  if (this->PointCount > 0)
  {
    const auto p0 = this->Point(0);
    b = { p0[0], p0[0], p0[1], p0[1] };
    for (Id p = 1; p < this->PointCount; ++p)
    {
      const auto q = this->Point(p);
      b[0] = std::min(b[0], q[0]);
      b[1] = std::max(b[1], q[0]);
      b[2] = std::min(b[2], q[1]);
      b[3] = std::max(b[3], q[1]);
    }
  }
  return b;
}

std::array<double, 3> TriangleMesh::Barycentric(Id t, double x, double y) const
{
  const auto v = this->Triangle(t);
  const auto a = this->Point(v[0]);
  const auto b = this->Point(v[1]);
  const auto c = this->Point(v[2]);
  const double det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  const double l1 = ((x - a[0]) * (c[1] - a[1]) - (y - a[1]) * (c[0] - a[0])) / det;
  const double l2 = ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])) / det;
  return { 1.0 - l1 - l2, l1, l2 };
}

TriangleMesh::Id TriangleMesh::LocateInBuckets(double x, double y) const
{
  Lazy& lazy = *this->Cache;
  std::call_once(lazy.bucketsBuilt, [&] { this->BuildBuckets(lazy); });
  if (lazy.bucketCount[0] == 0)
  {
    return -1;
  }
  // Compared as doubles first: a point far away (or NaN) has no bucket and no int of its own.
  const double fx = std::floor((x - lazy.bucketOrigin[0]) / lazy.bucketSize);
  const double fy = std::floor((y - lazy.bucketOrigin[1]) / lazy.bucketSize);
  if (!(fx >= 0.0 && fy >= 0.0 && fx < lazy.bucketCount[0] && fy < lazy.bucketCount[1]))
  {
    return -1;
  }
  const int bx = static_cast<int>(fx), by = static_cast<int>(fy);
  const Id b = static_cast<Id>(by) * lazy.bucketCount[0] + bx;
  for (Id k = lazy.bucketStart[b]; k < lazy.bucketStart[b + 1]; ++k)
  {
    const Id t = lazy.bucketTriangles[k];
    const auto l = this->Barycentric(t, x, y);
    if (l[0] >= -InsideTolerance && l[1] >= -InsideTolerance && l[2] >= -InsideTolerance)
    {
      return t;
    }
  }
  return -1;
}

TriangleMesh::Id TriangleMesh::Locate(double x, double y, Id hint) const
{
  const Grid& g = this->Grid_;
  if (this->IsGrid())
  {
    const double fx = (x - g.origin[0]) / g.spacing[0];
    const double fy = (y - g.origin[1]) / g.spacing[1];
    const double eps = 1e-9;
    if (!(fx >= -eps && fy >= -eps && fx <= g.size[0] - 1 + eps && fy <= g.size[1] - 1 + eps))
    {
      return -1;
    }
    const Id i = std::clamp<Id>(static_cast<Id>(fx), 0, g.size[0] - 2);
    const Id j = std::clamp<Id>(static_cast<Id>(fy), 0, g.size[1] - 2);
    const Id c = j * (g.size[0] - 1) + i;
    // Below the diagonal from (i, j) to (i + 1, j + 1): the lower triangle.
    return (fy - j) <= (fx - i) ? 2 * c : 2 * c + 1;
  }
  Id t = hint >= 0 && hint < this->NumberOfTriangles() ? hint : this->LocateInBuckets(x, y);
  for (int steps = 0; t >= 0 && steps < 4096; ++steps)
  {
    const auto l = this->Barycentric(t, x, y);
    // Corner k's coordinate is negative beyond the edge opposite k, which is edge k + 1.
    int worst = 0;
    for (int k = 1; k < 3; ++k)
    {
      worst = l[k] < l[worst] ? k : worst;
    }
    if (l[worst] >= -InsideTolerance)
    {
      return t;
    }
    const Id next = this->Neighbor(t, (worst + 1) % 3);
    if (next < 0)
    {
      break;
    }
    t = next;
  }
  return this->LocateInBuckets(x, y);
}

} // namespace tfd
