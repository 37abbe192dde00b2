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
  const Id nx = grid.size[0], ny = grid.size[1];
  m.XY.resize(2 * nx * ny);
  for (Id j = 0; j < ny; ++j)
  {
    for (Id i = 0; i < nx; ++i)
    {
      m.XY[2 * (j * nx + i)] = grid.origin[0] + i * grid.spacing[0];
      m.XY[2 * (j * nx + i) + 1] = grid.origin[1] + j * grid.spacing[1];
    }
  }
  const Id cx = nx - 1, cy = ny - 1;
  m.Triangles.resize(6 * cx * cy);
  m.Neighbors.resize(6 * cx * cy);
  for (Id j = 0; j < cy; ++j)
  {
    for (Id i = 0; i < cx; ++i)
    {
      const Id c = j * cx + i;
      const Id a = j * nx + i, b = a + 1, d = a + nx, e = d + 1; // e = (i + 1, j + 1)
      Id* lower = &m.Triangles[6 * c];
      lower[0] = a;
      lower[1] = b;
      lower[2] = e;
      lower[3] = a;
      lower[4] = e;
      lower[5] = d;
      Id* n = &m.Neighbors[6 * c];
      n[0] = j > 0 ? 2 * (c - cx) + 1 : -1; // bottom
      n[1] = i + 1 < cx ? 2 * (c + 1) + 1 : -1; // right
      n[2] = 2 * c + 1; // diagonal
      n[3] = 2 * c; // diagonal
      n[4] = j + 1 < cy ? 2 * (c + cx) : -1; // top
      n[5] = i > 0 ? 2 * (c - 1) : -1; // left
    }
  }
  m.EdgeLength = std::min(grid.spacing[0], grid.spacing[1]);
  return m;
}

TriangleMesh TriangleMesh::FromTriangles(std::vector<double> xy, std::vector<Id> triangles)
{
  TriangleMesh m;
  m.XY = std::move(xy);
  m.Triangles = std::move(triangles);
  const Id np = m.NumberOfPoints();
  for (Id& id : m.Triangles)
  {
    if (id < 0 || id >= np)
    {
      throw Error("triangle point id " + std::to_string(id) + " is out of range (the mesh has " +
        std::to_string(np) + " points)");
    }
  }
  std::vector<double> lengths;
  for (Id t = 0; t < m.NumberOfTriangles(); ++t)
  {
    Id* v = &m.Triangles[3 * t];
    const double* a = m.Point(v[0]);
    const double* b = m.Point(v[1]);
    const double* c = m.Point(v[2]);
    if ((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]) < 0.0)
    {
      std::swap(v[1], v[2]);
    }
    if (t % 7 == 0)
    {
      lengths.push_back(std::hypot(b[0] - a[0], b[1] - a[1]));
    }
  }
  if (!lengths.empty())
  {
    std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
    m.EdgeLength = lengths[lengths.size() / 2];
  }
  m.BuildNeighbors();
  m.BuildBuckets();
  return m;
}

void TriangleMesh::BuildNeighbors()
{
  const Id nt = this->NumberOfTriangles();
  struct HalfEdge
  {
    Id lo, hi, slot;
    bool operator<(const HalfEdge& o) const { return std::tie(lo, hi) < std::tie(o.lo, o.hi); }
  };
  std::vector<HalfEdge> edges;
  edges.reserve(3 * nt);
  for (Id t = 0; t < nt; ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Id a = this->Triangles[3 * t + k], b = this->Triangles[3 * t + (k + 1) % 3];
      edges.push_back({ std::min(a, b), std::max(a, b), 3 * t + k });
    }
  }
  std::sort(edges.begin(), edges.end());
  this->Neighbors.assign(3 * nt, -1);
  for (std::size_t e = 0; e + 1 < edges.size(); ++e)
  {
    // Exactly two half-edges make an interior edge; three or more (non-manifold) stay borders.
    if (edges[e].lo == edges[e + 1].lo && edges[e].hi == edges[e + 1].hi &&
      (e + 2 >= edges.size() || edges[e + 2].lo != edges[e].lo || edges[e + 2].hi != edges[e].hi) &&
      (e == 0 || edges[e - 1].lo != edges[e].lo || edges[e - 1].hi != edges[e].hi))
    {
      this->Neighbors[edges[e].slot] = edges[e + 1].slot / 3;
      this->Neighbors[edges[e + 1].slot] = edges[e].slot / 3;
    }
  }
}

void TriangleMesh::BuildBuckets()
{
  const Id nt = this->NumberOfTriangles();
  if (nt == 0)
  {
    return;
  }
  double lo[2] = { this->XY[0], this->XY[1] }, hi[2] = { lo[0], lo[1] };
  for (std::size_t k = 0; k < this->XY.size(); k += 2)
  {
    lo[0] = std::min(lo[0], this->XY[k]);
    hi[0] = std::max(hi[0], this->XY[k]);
    lo[1] = std::min(lo[1], this->XY[k + 1]);
    hi[1] = std::max(hi[1], this->XY[k + 1]);
  }
  // About two triangles per bucket.
  const double area = std::max((hi[0] - lo[0]) * (hi[1] - lo[1]), 1e-300);
  this->BucketSize = std::max(std::sqrt(2.0 * area / nt), 1e-300);
  for (int k = 0; k < 2; ++k)
  {
    this->BucketOrigin[k] = lo[k];
    this->BucketCount[k] =
      std::clamp(static_cast<int>((hi[k] - lo[k]) / this->BucketSize) + 1, 1, 1 << 15);
  }
  const Id nb = static_cast<Id>(this->BucketCount[0]) * this->BucketCount[1];
  auto range = [&](Id t, int box[4]) {
    double tlo[2] = { 1e300, 1e300 }, thi[2] = { -1e300, -1e300 };
    for (int c = 0; c < 3; ++c)
    {
      const double* p = this->Point(this->Triangles[3 * t + c]);
      for (int k = 0; k < 2; ++k)
      {
        tlo[k] = std::min(tlo[k], p[k]);
        thi[k] = std::max(thi[k], p[k]);
      }
    }
    for (int k = 0; k < 2; ++k)
    {
      box[2 * k] = std::clamp(static_cast<int>((tlo[k] - this->BucketOrigin[k]) / this->BucketSize),
        0, this->BucketCount[k] - 1);
      box[2 * k + 1] = std::clamp(
        static_cast<int>((thi[k] - this->BucketOrigin[k]) / this->BucketSize), 0,
        this->BucketCount[k] - 1);
    }
  };
  this->BucketStart.assign(nb + 1, 0);
  int box[4];
  for (Id t = 0; t < nt; ++t)
  {
    range(t, box);
    for (int by = box[2]; by <= box[3]; ++by)
    {
      for (int bx = box[0]; bx <= box[1]; ++bx)
      {
        ++this->BucketStart[static_cast<Id>(by) * this->BucketCount[0] + bx + 1];
      }
    }
  }
  for (Id b = 0; b < nb; ++b)
  {
    this->BucketStart[b + 1] += this->BucketStart[b];
  }
  this->BucketTriangles.resize(this->BucketStart[nb]);
  std::vector<Id> fill(this->BucketStart.begin(), this->BucketStart.end() - 1);
  for (Id t = 0; t < nt; ++t)
  {
    range(t, box);
    for (int by = box[2]; by <= box[3]; ++by)
    {
      for (int bx = box[0]; bx <= box[1]; ++bx)
      {
        this->BucketTriangles[fill[static_cast<Id>(by) * this->BucketCount[0] + bx]++] = t;
      }
    }
  }
}

std::array<double, 3> TriangleMesh::Barycentric(Id t, double x, double y) const
{
  const Id* v = this->Triangle(t);
  const double* a = this->Point(v[0]);
  const double* b = this->Point(v[1]);
  const double* c = this->Point(v[2]);
  const double det = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
  const double l1 = ((x - a[0]) * (c[1] - a[1]) - (y - a[1]) * (c[0] - a[0])) / det;
  const double l2 = ((b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0])) / det;
  return { 1.0 - l1 - l2, l1, l2 };
}

TriangleMesh::Id TriangleMesh::LocateInBuckets(double x, double y) const
{
  if (this->BucketCount[0] == 0)
  {
    return -1;
  }
  const int bx = static_cast<int>(std::floor((x - this->BucketOrigin[0]) / this->BucketSize));
  const int by = static_cast<int>(std::floor((y - this->BucketOrigin[1]) / this->BucketSize));
  if (bx < 0 || by < 0 || bx >= this->BucketCount[0] || by >= this->BucketCount[1])
  {
    return -1;
  }
  const Id b = static_cast<Id>(by) * this->BucketCount[0] + bx;
  for (Id k = this->BucketStart[b]; k < this->BucketStart[b + 1]; ++k)
  {
    const Id t = this->BucketTriangles[k];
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
  if (g.size[0] > 1)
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
