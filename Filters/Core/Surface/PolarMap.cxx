#include "PolarMap.h"

#include "Error.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <complex>
#include <queue>
#include <string>
#include <utility>

namespace tfd
{

namespace
{
constexpr double Pi = 3.14159265358979323846;

using Id = SurfaceMesh::Id;
using Vector3 = Eigen::Vector3d;

Vector3 ToEigen(const SurfaceMesh::Vector& a)
{
  return { a[0], a[1], a[2] };
}

SurfaceMesh::Vector FromEigen(const Vector3& a)
{
  return { a[0], a[1], a[2] };
}

double WrapAngle(double angle) // to (-pi, pi]
{
  angle = std::remainder(angle, 2.0 * Pi);
  return angle <= -Pi ? angle + 2.0 * Pi : angle;
}

// The polar angle at corner k of triangle t of a direction `turn` radians counterclockwise
// from the corner's edge to its next corner (truly, in the triangle's plane). The direction is
// taken to lie within the corner: a turn a rounding error outside it is the nearer edge's.
double CornerDirection(const SurfaceMesh& m, Id t, int k, double turn)
{
  const double corner = m.CornerAngle(t, k);
  return m.EdgeAngle(t, k) + std::clamp(turn, 0.0, corner) * m.PolarCornerAngle(t, k) / corner;
}

// The closest point of triangle (a, b, c) to p, as barycentric weights (by regions of the
// triangle: a corner, an edge or the inside).
std::array<double, 3> ClosestOnTriangle(const Vector3& p, const Vector3& a, const Vector3& b,
  const Vector3& c)
{
  const Vector3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0)
  {
    return { 1.0, 0.0, 0.0 };
  }
  const Vector3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3)
  {
    return { 0.0, 1.0, 0.0 };
  }
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double s = d1 / (d1 - d3);
    return { 1.0 - s, s, 0.0 };
  }
  const Vector3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6)
  {
    return { 0.0, 0.0, 1.0 };
  }
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double s = d2 / (d2 - d6);
    return { 1.0 - s, 0.0, s };
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && d4 - d3 >= 0.0 && d5 - d6 >= 0.0)
  {
    const double s = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return { 0.0, 1.0 - s, s };
  }
  const double sum = va + vb + vc;
  return { va / sum, vb / sum, vc / sum };
}

// One vertex's state during propagation: the best candidate so far.
struct Reached
{
  double r = std::numeric_limits<double>::infinity();
  double theta = 0.0, phi = 0.0;
  int settled = 0; // how many times it was taken from the queue
};

using Entry = std::pair<double, Id>;
using Queue = std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>>;

// A vertex settled this many times takes no more improvements: a guard, never reached on
// the meshes of the tests.
constexpr int MaximumSettles = 8;
} // namespace

SurfacePoint VertexPoint(const SurfaceMesh& mesh, Id p)
{
  SurfacePoint point;
  point.triangle = mesh.VertexTriangle(p);
  point.barycentric = { 0.0, 0.0, 0.0 };
  point.barycentric[mesh.VertexCorner(p)] = 1.0;
  return point;
}

Id PointVertex(const SurfaceMesh& mesh, const SurfacePoint& point)
{
  for (int k = 0; k < 3; ++k)
  {
    if (point.barycentric[k] > 1.0 - 1e-12)
    {
      return mesh.Triangle(point.triangle)[k];
    }
  }
  return -1;
}

SurfaceMesh::Vector PointPosition(const SurfaceMesh& mesh, const SurfacePoint& point)
{
  const auto v = mesh.Triangle(point.triangle);
  Vector3 x = Vector3::Zero();
  for (int k = 0; k < 3; ++k)
  {
    x += point.barycentric[k] * ToEigen(mesh.Point(v[k]));
  }
  return FromEigen(x);
}

SurfaceMesh::Vector PointNormal(const SurfaceMesh& mesh, const SurfacePoint& point)
{
  const Id p = PointVertex(mesh, point);
  return p >= 0 ? mesh.VertexNormal(p) : mesh.TriangleNormal(point.triangle);
}

SurfacePoint ClosestSurfacePoint(const SurfaceMesh& mesh, const SurfaceMesh::Vector& position,
  double* distance)
{
  const Vector3 p = ToEigen(position);
  // The nearest vertex bounds the distance; a triangle is tested only where its bounding
  // sphere comes closer than the best so far.
  double best = std::numeric_limits<double>::infinity();
  SurfacePoint closest;
  for (Id q = 0; q < mesh.NumberOfPoints(); ++q)
  {
    const double d = (ToEigen(mesh.Point(q)) - p).norm();
    if (d < best)
    {
      best = d;
      closest = VertexPoint(mesh, q);
    }
  }
  for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const auto v = mesh.Triangle(t);
    const Vector3 a = ToEigen(mesh.Point(v[0])), b = ToEigen(mesh.Point(v[1])),
                  c = ToEigen(mesh.Point(v[2]));
    const Vector3 centroid = (a + b + c) / 3.0;
    const double radius = std::sqrt(std::max({ (a - centroid).squaredNorm(),
      (b - centroid).squaredNorm(), (c - centroid).squaredNorm() }));
    if ((p - centroid).norm() - radius >= best)
    {
      continue;
    }
    const std::array<double, 3> w = ClosestOnTriangle(p, a, b, c);
    const double d = (w[0] * a + w[1] * b + w[2] * c - p).norm();
    if (d < best)
    {
      best = d;
      closest.triangle = t;
      closest.barycentric = w;
    }
  }
  if (distance)
  {
    *distance = best;
  }
  return closest;
}

PolarMapper::PolarMapper(const SurfaceMesh& mesh)
  : Surface(&mesh)
{
  const Id np = mesh.NumberOfPoints(), nc = 3 * mesh.NumberOfTriangles();
  const std::vector<Id>& ids = mesh.Connectivity();
  this->CornerStart.assign(static_cast<std::size_t>(np + 1), 0);
  for (Id c = 0; c < nc; ++c)
  {
    ++this->CornerStart[ids[c] + 1];
  }
  for (Id p = 0; p < np; ++p)
  {
    this->CornerStart[p + 1] += this->CornerStart[p];
  }
  this->Corners.resize(static_cast<std::size_t>(nc));
  std::vector<Id> fill(this->CornerStart.begin(), this->CornerStart.end() - 1);
  for (Id c = 0; c < nc; ++c)
  {
    this->Corners[fill[ids[c]]++] = c;
  }
}

PolarMap PolarMapper::Map(
  const SurfacePoint& source, const SurfaceMesh::Vector& reference, double reach) const
{
  const SurfaceMesh& m = *this->Surface;
  if (source.triangle < 0 || source.triangle >= m.NumberOfTriangles())
  {
    throw Error("the polar map's source is in triangle " + std::to_string(source.triangle) +
      ", which the surface (" + std::to_string(m.NumberOfTriangles()) + " triangles) lacks");
  }
  const Vector3 ref = ToEigen(reference);
  const Vector3 normal = ToEigen(PointNormal(m, source));
  const Vector3 tangent = ref - ref.dot(normal) * normal;
  if (!(tangent.norm() > 1e-9 * ref.norm()))
  {
    throw Error("the polar map's reference direction has no part along the surface at its source");
  }

  std::vector<Reached> state(static_cast<std::size_t>(m.NumberOfPoints()));
  Queue queue;
  // Improvements of a settled vertex smaller than this are rounding, not a better path.
  const double slack = 1e-10 * m.TypicalEdgeLength();
  const auto offer = [&](Id q, double r, double theta, double phi) {
    Reached& s = state[q];
    if (!(r < s.r - (s.settled ? slack : 0.0)) || s.settled >= MaximumSettles)
    {
      return;
    }
    s.r = r;
    s.theta = theta;
    s.phi = phi;
    queue.emplace(r, q);
  };

  const Id vertex = PointVertex(m, source);
  if (vertex >= 0)
  {
    // At a vertex the polar angles are its own (scaled) ones, turned to start at the reference.
    offer(vertex, 0.0, 0.0, m.PolarAngle(vertex, reference));
  }
  else
  {
    // Inside a triangle: its corners are seen straight from the source, in its plane.
    const Id t = source.triangle;
    const Vector3 p = ToEigen(PointPosition(m, source));
    const Vector3 e1 = tangent.normalized(), e2 = normal.cross(e1);
    const auto v = m.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      const Vector3 corner = ToEigen(m.Point(v[k]));
      const Vector3 d = corner - p;
      const double theta = std::atan2(d.dot(e2), d.dot(e1));
      // The direction from the corner back to the source, in the corner's polar angles.
      const Vector3 next = ToEigen(m.Point(v[(k + 1) % 3])) - corner;
      const double back =
        CornerDirection(m, t, k, std::atan2(normal.dot(next.cross(-d)), next.dot(-d)));
      offer(v[k], d.norm(), WrapAngle(theta), WrapAngle(back + Pi - theta));
    }
  }

  // Reached through vertex q along edge k -> kb of triangle t (kb the next or previous corner).
  const auto throughVertex = [&](Id q, Id t, int k, int kb) {
    const bool next = kb == (k + 1) % 3;
    const Id b = m.Triangle(t)[kb];
    const Reached& s = state[q];
    const double length = (ToEigen(m.Point(b)) - ToEigen(m.Point(q))).norm();
    const double gamma = m.EdgeAngle(t, k) + (next ? 0.0 : m.PolarCornerAngle(t, k));
    const double rho = next ? m.Connection(t, k) : -m.Connection(t, kb);
    // The exponential map's step: U_b = U_q + (b - q), seen in the source's frame.
    const std::complex<double> u =
      std::polar(s.r, s.theta) + std::polar(length, gamma - s.phi);
    offer(b, s.r + length, std::arg(u), WrapAngle(s.phi + rho));
  };

  // Corner kc of triangle t from the two others, both settled: unfold and find the virtual
  // source (see PolarMap.h).
  const auto acrossEdge = [&](Id t, int kc) {
    const auto v = m.Triangle(t);
    const int ka = (kc + 1) % 3, kb = (kc + 2) % 3;
    const Reached &sa = state[v[ka]], &sb = state[v[kb]];
    const Vector3 a = ToEigen(m.Point(v[ka]));
    const Vector3 e = ToEigen(m.Point(v[kb])) - a, w = ToEigen(m.Point(v[kc])) - a;
    const double length = e.norm();
    // Unfolded: a at the origin, b at (length, 0), c at (cx, cy) with cy > 0.
    const double cx = w.dot(e) / length;
    const double cy = std::sqrt(std::max(0.0, w.squaredNorm() - cx * cx));
    const double sx = (sa.r * sa.r - sb.r * sb.r + length * length) / (2.0 * length);
    double sy2 = sa.r * sa.r - sx * sx;
    if (sy2 < 0.0)
    {
      if (sy2 < -1e-12 * length * length)
      {
        return; // the two distances admit no source: reached through a vertex instead
      }
      sy2 = 0.0;
    }
    const double sy = -std::sqrt(sy2);
    const double dx = cx - sx, dy = cy - sy;
    if (!(dy > 0.0))
    {
      return;
    }
    const double along = (sx + dx * (-sy) / dy) / length; // where S c crosses ab
    if (along < -1e-12 || along > 1.0 + 1e-12)
    {
      return;
    }
    // The turn from the unfolded plane to the source's polar plane, seen from a and from b.
    const double psiA = sa.theta - std::atan2(-sy, -sx);
    const double psiB = sb.theta - std::atan2(-sy, length - sx);
    double psi = psiA + std::clamp(along, 0.0, 1.0) * WrapAngle(psiB - psiA);
    if (sa.r < 1e-12 * length)
    {
      psi = psiB;
    }
    else if (sb.r < 1e-12 * length)
    {
      psi = psiA;
    }
    const double theta = WrapAngle(std::atan2(dy, dx) + psi);
    // The frame: the direction from c back to S, counterclockwise from c's edge to a.
    const double back =
      CornerDirection(m, t, kc, WrapAngle(std::atan2(-dy, -dx) - std::atan2(-cy, -cx)));
    offer(v[kc], std::hypot(dx, dy), theta, WrapAngle(back + Pi - theta));
  };

  PolarMap map;
  while (!queue.empty())
  {
    const auto [r, q] = queue.top();
    queue.pop();
    Reached& s = state[q];
    if (r != s.r)
    {
      continue; // an older candidate
    }
    if (r > reach)
    {
      break;
    }
    if (s.settled++ == 0)
    {
      map.vertices.push_back(q);
    }
    for (Id i = this->CornerStart[q]; i < this->CornerStart[q + 1]; ++i)
    {
      const Id t = this->Corners[i] / 3;
      const int k = static_cast<int>(this->Corners[i] % 3), k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      const auto v = m.Triangle(t);
      throughVertex(q, t, k, k1);
      if (m.Neighbor(t, k2) < 0)
      {
        throughVertex(q, t, k, k2); // the boundary edge no other triangle of q's fan has
      }
      if (state[v[k1]].settled)
      {
        acrossEdge(t, k2);
      }
      if (state[v[k2]].settled)
      {
        acrossEdge(t, k1);
      }
    }
  }
  map.distance.reserve(map.vertices.size());
  map.angle.reserve(map.vertices.size());
  map.frame.reserve(map.vertices.size());
  for (Id q : map.vertices)
  {
    map.distance.push_back(state[q].r);
    map.angle.push_back(state[q].theta);
    map.frame.push_back(state[q].phi);
  }
  return map;
}

} // namespace tfd
