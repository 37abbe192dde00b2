#include "SurfaceMesh.h"

#include "Error.h"
#include "detail/Vector3.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tfd
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

using Vector = SurfaceMesh::Vector;
using detail::Sub;
using detail::Cross;
using detail::Dot;

double Norm(const Vector& a)
{
  return std::sqrt(Dot(a, a));
}

double Wrap(double angle) // to (-pi, pi]
{
  angle = std::remainder(angle, 2.0 * Pi);
  return angle <= -Pi ? angle + 2.0 * Pi : angle;
}

std::string EdgeName(SurfaceMesh::Id a, SurfaceMesh::Id b)
{
  return "edge (" + std::to_string(std::min(a, b)) + ", " + std::to_string(std::max(a, b)) + ")";
}
} // namespace

double BoundingDiagonal(const std::vector<double>& xyz)
{
  double lo[3] = { 0.0, 0.0, 0.0 }, hi[3] = { 0.0, 0.0, 0.0 };
  for (std::size_t i = 0; i + 2 < xyz.size(); i += 3)
  {
    for (int c = 0; c < 3; ++c)
    {
      lo[c] = i == 0 ? xyz[i + c] : std::min(lo[c], xyz[i + c]);
      hi[c] = i == 0 ? xyz[i + c] : std::max(hi[c], xyz[i + c]);
    }
  }
  return std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) +
    (hi[2] - lo[2]) * (hi[2] - lo[2]));
}

SurfaceMesh SurfaceMesh::FromTriangles(std::vector<double> xyz, std::vector<Id> triangles)
{
  SurfaceMesh m;
  m.XYZ = std::move(xyz);
  m.Triangles = std::move(triangles);
  m.Check();
  m.Connect();
  m.Measure();
  m.BuildFans();
  return m;
}

void SurfaceMesh::Check() const
{
  if (this->XYZ.size() % 3 != 0)
  {
    throw Error("surface coordinates come in threes; got " + std::to_string(this->XYZ.size()));
  }
  if (this->Triangles.empty())
  {
    throw Error("the surface has no triangles");
  }
  if (this->Triangles.size() % 3 != 0)
  {
    throw Error("triangles have three corners; the connectivity has " +
      std::to_string(this->Triangles.size()) + " ids");
  }
  const Id np = this->NumberOfPoints();
  for (Id p = 0; p < np; ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (!std::isfinite(this->XYZ[3 * p + c]))
      {
        throw Error("vertex " + std::to_string(p) + " has a coordinate that is not finite");
      }
    }
  }
  std::vector<char> used(static_cast<std::size_t>(np), 0);
  for (Id t = 0; t < this->NumberOfTriangles(); ++t)
  {
    const auto v = this->Triangle(t);
    for (Id id : v)
    {
      if (id < 0 || id >= np)
      {
        throw Error("triangle " + std::to_string(t) + " has point id " + std::to_string(id) +
          ", out of range (the surface has " + std::to_string(np) + " points)");
      }
      used[id] = 1;
    }
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0])
    {
      throw Error("triangle " + std::to_string(t) + " repeats vertex " +
        std::to_string(v[0] == v[1] || v[0] == v[2] ? v[0] : v[1]));
    }
    const Vector a = this->Point(v[0]), b = this->Point(v[1]), c = this->Point(v[2]);
    const double longest =
      std::max({ Dot(Sub(b, a), Sub(b, a)), Dot(Sub(c, b), Sub(c, b)), Dot(Sub(a, c), Sub(a, c)) });
    if (!(Norm(Cross(Sub(b, a), Sub(c, a))) > 1e-12 * longest))
    {
      throw Error("triangle " + std::to_string(t) + " (vertices " + std::to_string(v[0]) + ", " +
        std::to_string(v[1]) + ", " + std::to_string(v[2]) + ") has zero area");
    }
  }
  for (Id p = 0; p < np; ++p)
  {
    if (!used[p])
    {
      throw Error("vertex " + std::to_string(p) + " belongs to no triangle");
    }
  }
}

void SurfaceMesh::Connect()
{
  const Id nt = this->NumberOfTriangles();
  struct HalfEdge
  {
    Id lo, hi, corner; // corner 3 t + k: the edge from corner k to k + 1
  };
  std::vector<HalfEdge> edges(static_cast<std::size_t>(3 * nt));
  for (Id c = 0; c < 3 * nt; ++c)
  {
    const Id a = this->Triangles[c], b = this->Triangles[c - c % 3 + (c % 3 + 1) % 3];
    edges[c] = { std::min(a, b), std::max(a, b), c };
  }
  std::sort(edges.begin(), edges.end(), [](const HalfEdge& x, const HalfEdge& y) {
    return x.lo != y.lo ? x.lo < y.lo : (x.hi != y.hi ? x.hi < y.hi : x.corner < y.corner);
  });
  this->Neighbors.assign(static_cast<std::size_t>(3 * nt), -1);
  this->NeighborEdges.assign(static_cast<std::size_t>(3 * nt), -1);
  Id unique = 0;
  for (std::size_t i = 0; i < edges.size();)
  {
    std::size_t j = i + 1;
    while (j < edges.size() && edges[j].lo == edges[i].lo && edges[j].hi == edges[i].hi)
    {
      ++j;
    }
    ++unique;
    if (j - i > 2)
    {
      throw Error(EdgeName(edges[i].lo, edges[i].hi) + " is shared by " + std::to_string(j - i) +
        " triangles (a non-manifold edge)");
    }
    if (j - i == 2)
    {
      const Id c0 = edges[i].corner, c1 = edges[i + 1].corner;
      if (this->Triangles[c0] == this->Triangles[c1])
      {
        throw Error("triangles " + std::to_string(c0 / 3) + " and " + std::to_string(c1 / 3) +
          " disagree in orientation across " + EdgeName(edges[i].lo, edges[i].hi));
      }
      this->Neighbors[c0] = c1 / 3;
      this->NeighborEdges[c0] = static_cast<signed char>(c1 % 3);
      this->Neighbors[c1] = c0 / 3;
      this->NeighborEdges[c1] = static_cast<signed char>(c0 % 3);
    }
    i = j;
  }
  this->Euler = static_cast<int>(this->NumberOfPoints() - unique + nt);

  // Components: union-find over triangles.
  std::vector<Id> parent(static_cast<std::size_t>(nt));
  std::iota(parent.begin(), parent.end(), Id(0));
  const auto find = [&parent](Id x) {
    while (parent[x] != x)
    {
      x = parent[x] = parent[parent[x]];
    }
    return x;
  };
  for (Id c = 0; c < 3 * nt; ++c)
  {
    if (this->Neighbors[c] >= 0)
    {
      const Id a = find(c / 3), b = find(this->Neighbors[c]);
      if (a != b)
      {
        parent[std::max(a, b)] = std::min(a, b);
      }
    }
  }
  this->Components = 0;
  for (Id t = 0; t < nt; ++t)
  {
    this->Components += find(t) == t;
  }
}

void SurfaceMesh::Measure()
{
  const Id nt = this->NumberOfTriangles(), np = this->NumberOfPoints();
  this->Angles.resize(static_cast<std::size_t>(3 * nt));
  this->Normals.assign(static_cast<std::size_t>(np), Vector{ 0.0, 0.0, 0.0 });
  std::vector<double> lengths(static_cast<std::size_t>(3 * nt));
  for (Id t = 0; t < nt; ++t)
  {
    const auto v = this->Triangle(t);
    const Vector n = this->TriangleNormal(t);
    for (int k = 0; k < 3; ++k)
    {
      const Vector p = this->Point(v[k]);
      const Vector e1 = Sub(this->Point(v[(k + 1) % 3]), p), e2 = Sub(this->Point(v[(k + 2) % 3]), p);
      const double angle = std::atan2(Norm(Cross(e1, e2)), Dot(e1, e2));
      this->Angles[3 * t + k] = angle;
      lengths[3 * t + k] = Norm(e1);
      for (int c = 0; c < 3; ++c)
      {
        this->Normals[v[k]][c] += angle * n[c];
      }
    }
  }
  for (Vector& n : this->Normals)
  {
    const double length = Norm(n);
    for (double& c : n)
    {
      c /= length > 0.0 ? length : 1.0;
    }
  }
  auto middle = lengths.begin() + static_cast<std::ptrdiff_t>(lengths.size() / 2);
  std::nth_element(lengths.begin(), middle, lengths.end());
  this->EdgeLength = *middle;
  this->Diagonal = tfd::BoundingDiagonal(this->XYZ);
}

void SurfaceMesh::BuildFans()
{
  const Id nt = this->NumberOfTriangles(), np = this->NumberOfPoints();
  // Each vertex's corners, and the one a fan starts from: a corner whose edge to the next corner
  // is on the boundary (the surface on its left), else any.
  std::vector<Id> corners(static_cast<std::size_t>(np), 0), start(static_cast<std::size_t>(np), -1);
  this->Boundary.assign(static_cast<std::size_t>(np), 0);
  for (Id c = 0; c < 3 * nt; ++c)
  {
    const Id p = this->Triangles[c];
    ++corners[p];
    if (this->Neighbors[c] < 0)
    {
      if (this->Boundary[p])
      {
        throw Error("vertex " + std::to_string(p) +
          " joins more than one fan of triangles (a non-manifold vertex)");
      }
      this->Boundary[p] = 1;
      start[p] = c;
    }
    else if (start[p] < 0)
    {
      start[p] = c;
    }
  }
  this->FirstCorner = start;
  this->OutAngles.assign(static_cast<std::size_t>(3 * nt), 0.0);
  this->Scale.assign(static_cast<std::size_t>(np), 1.0);
  this->FramesX.resize(static_cast<std::size_t>(np));
  int boundaryEdges = 0;
  for (Id p = 0; p < np; ++p)
  {
    Id c = start[p], visited = 0;
    double sum = 0.0;
    do
    {
      this->OutAngles[c] = sum;
      sum += this->Angles[c];
      ++visited;
      const Id t = c / 3;
      const int k = static_cast<int>(c % 3), previous = (k + 2) % 3;
      const Id next = this->Neighbors[3 * t + previous];
      if (next < 0)
      {
        break;
      }
      // In the next triangle counterclockwise, p is the start of the shared edge.
      c = 3 * next + this->NeighborEdges[3 * t + previous];
    } while (c != start[p] && visited <= corners[p]);
    if (visited != corners[p])
    {
      throw Error("vertex " + std::to_string(p) +
        " joins more than one fan of triangles (a non-manifold vertex)");
    }
    boundaryEdges += this->Boundary[p];
    if (!this->Boundary[p])
    {
      this->Scale[p] = 2.0 * Pi / sum;
    }
    // The frame: the first edge projected on the tangent plane (or, where that edge is along
    // the normal, the axis least along it).
    const Id t = start[p] / 3;
    const int k = static_cast<int>(start[p] % 3);
    const Vector& n = this->Normals[p];
    Vector x = Sub(this->Point(this->Triangles[3 * t + (k + 1) % 3]), this->Point(p));
    double along = Dot(x, n);
    Vector tangent = { x[0] - along * n[0], x[1] - along * n[1], x[2] - along * n[2] };
    if (!(Norm(tangent) > 1e-9 * Norm(x)))
    {
      const int axis = std::abs(n[0]) <= std::abs(n[1]) && std::abs(n[0]) <= std::abs(n[2])
        ? 0
        : (std::abs(n[1]) <= std::abs(n[2]) ? 1 : 2);
      x = { 0.0, 0.0, 0.0 };
      x[axis] = 1.0;
      along = Dot(x, n);
      tangent = { x[0] - along * n[0], x[1] - along * n[1], x[2] - along * n[2] };
    }
    const double length = Norm(tangent);
    this->FramesX[p] = { tangent[0] / length, tangent[1] / length, tangent[2] / length };
  }
  for (Id c = 0; c < 3 * nt; ++c)
  {
    this->OutAngles[c] *= this->Scale[this->Triangles[c]];
  }

  // Boundary loops: each boundary vertex has one outgoing boundary edge; follow them.
  std::vector<Id> nextOnBoundary(static_cast<std::size_t>(np), -1);
  for (Id c = 0; c < 3 * nt; ++c)
  {
    if (this->Neighbors[c] < 0)
    {
      nextOnBoundary[this->Triangles[c]] = this->Triangles[c - c % 3 + (c % 3 + 1) % 3];
    }
  }
  this->BoundaryLoops = 0;
  std::vector<char> seen(static_cast<std::size_t>(np), 0);
  for (Id p = 0; p < np && boundaryEdges > 0; ++p)
  {
    if (nextOnBoundary[p] < 0 || seen[p])
    {
      continue;
    }
    ++this->BoundaryLoops;
    for (Id q = p; q >= 0 && !seen[q]; q = nextOnBoundary[q])
    {
      seen[q] = 1;
    }
  }
}

SurfaceMesh::Vector SurfaceMesh::TriangleNormal(Id t) const
{
  const auto v = this->Triangle(t);
  const Vector a = this->Point(v[0]);
  Vector n = Cross(Sub(this->Point(v[1]), a), Sub(this->Point(v[2]), a));
  const double length = Norm(n);
  for (double& c : n)
  {
    c /= length;
  }
  return n;
}

SurfaceMesh::Id SurfaceMesh::NearestVertex(const Vector& p) const
{
  Id best = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (Id q = 0; q < this->NumberOfPoints(); ++q)
  {
    const Vector d = Sub(this->Point(q), p);
    const double squared = Dot(d, d);
    if (squared < nearest)
    {
      nearest = squared;
      best = q;
    }
  }
  return best;
}

std::array<double, 3> SurfaceMesh::Barycentric(Id t, const Vector& p) const
{
  const auto v = this->Triangle(t);
  const Vector a = this->Point(v[0]);
  const Vector e1 = Sub(this->Point(v[1]), a), e2 = Sub(this->Point(v[2]), a), d = Sub(p, a);
  // Least squares p - a = s e1 + t e2 (the projection onto the plane).
  const double g11 = Dot(e1, e1), g12 = Dot(e1, e2), g22 = Dot(e2, e2);
  const double r1 = Dot(d, e1), r2 = Dot(d, e2), det = g11 * g22 - g12 * g12;
  const double s = (g22 * r1 - g12 * r2) / det, u = (g11 * r2 - g12 * r1) / det;
  return { 1.0 - s - u, s, u };
}

double SurfaceMesh::TriangleArea(Id t) const
{
  const auto v = this->Triangle(t);
  const Vector a = this->Point(v[0]);
  return 0.5 * Norm(Cross(Sub(this->Point(v[1]), a), Sub(this->Point(v[2]), a)));
}

SurfaceMesh::Vector SurfaceMesh::FrameY(Id p) const
{
  return Cross(this->Normals[p], this->FramesX[p]);
}

double SurfaceMesh::Connection(Id t, int k) const
{
  const int next = (k + 1) % 3;
  // The angle at corner k + 1 of its edge back to corner k (its edge to its previous corner).
  const double back = this->OutAngles[3 * t + next] + this->PolarCornerAngle(t, next);
  return Wrap(back - this->OutAngles[3 * t + k] + Pi);
}

double SurfaceMesh::Curvature(Id t) const
{
  return Wrap(this->PolarCornerAngle(t, 0) + this->PolarCornerAngle(t, 1) +
    this->PolarCornerAngle(t, 2) - Pi);
}

std::complex<double> SurfaceMesh::ToFrame(Id p, const double tensor[9]) const
{
  const Vector& x = this->FramesX[p];
  const Vector y = this->FrameY(p);
  double xx = 0.0, yy = 0.0, xy = 0.0;
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      xx += x[r] * tensor[3 * r + c] * x[c];
      yy += y[r] * tensor[3 * r + c] * y[c];
      xy += 0.5 * (x[r] * tensor[3 * r + c] * y[c] + y[r] * tensor[3 * r + c] * x[c]);
    }
  }
  return { 0.5 * (xx - yy), xy };
}

void SurfaceMesh::FromFrame(Id p, std::complex<double> w, double mu, double tensor[9]) const
{
  const Vector& x = this->FramesX[p];
  const Vector y = this->FrameY(p);
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      tensor[3 * r + c] = mu * (x[r] * x[c] + y[r] * y[c]) + w.real() * (x[r] * x[c] - y[r] * y[c]) +
        w.imag() * (x[r] * y[c] + y[r] * x[c]);
    }
  }
}

SurfaceMesh::Vector SurfaceMesh::Direction(Id p, double theta) const
{
  const Vector& x = this->FramesX[p];
  const Vector y = this->FrameY(p);
  const double c = std::cos(theta), s = std::sin(theta);
  return { c * x[0] + s * y[0], c * x[1] + s * y[1], c * x[2] + s * y[2] };
}

double SurfaceMesh::PolarAngle(Id p, const Vector& direction) const
{
  return std::atan2(Dot(direction, this->FrameY(p)), Dot(direction, this->FramesX[p]));
}

std::array<double, 6> SurfaceMesh::Bounds() const
{
  std::array<double, 6> b = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  for (Id p = 0; p < this->NumberOfPoints(); ++p)
  {
    for (int c = 0; c < 3; ++c)
    {
      b[2 * c] = p == 0 ? this->XYZ[3 * p + c] : std::min(b[2 * c], this->XYZ[3 * p + c]);
      b[2 * c + 1] = p == 0 ? this->XYZ[3 * p + c] : std::max(b[2 * c + 1], this->XYZ[3 * p + c]);
    }
  }
  return b;
}

} // namespace tfd
