#include "PolarMap.h"

#include "Error.h"
#include "Parallel.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <complex>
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

double WrapAngle(double angle) // to (-pi, pi]; the angles here are within a few turns
{
  while (angle > Pi)
  {
    angle -= 2.0 * Pi;
  }
  while (angle <= -Pi)
  {
    angle += 2.0 * Pi;
  }
  return angle;
}

// The polar angle at a corner of a direction `turn` radians counterclockwise from the corner's
// edge to its next corner (truly, in the triangle's plane), given the polar angle of that edge
// (edgeAngle), the corner's true angle and its polar angle over its true angle (scale). The
// direction is taken to lie within the corner: a turn a rounding error outside it is the nearer
// edge's.
double CornerDirection(double edgeAngle, double corner, double scale, double turn)
{
  return edgeAngle + std::clamp(turn, 0.0, corner) * scale;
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

// One vertex's state during propagation: the distance of the best candidate so far and its
// angles, together in 32 bytes, so that comparing a candidate and taking it read one place.
struct Reached
{
  double r = std::numeric_limits<double>::infinity();
  double theta = 0.0, phi = 0.0;
  int settled = 0; // how many times it was taken from the queue
  std::int32_t slot = -1; // where it is in the queue, or -1
};

// The queue: a binary heap of (distance, vertex), smallest first (ties by vertex), over a flat
// array, with each vertex's slot kept in its state so that an improved candidate moves up in
// place (decrease-key) instead of being pushed again: on the bunny a whole map then pops 38
// thousand entries, not 82 thousand of which half were stale.
class Heap
{
public:
  bool Empty() const { return this->Entries.empty(); }
  void Clear() { this->Entries.clear(); }

  /// Puts q in at distance r, or moves it up to r (never above its distance).
  void Offer(std::vector<Reached>& state, std::int32_t q, double r)
  {
    std::int32_t i = state[q].slot;
    if (i < 0)
    {
      i = static_cast<std::int32_t>(this->Entries.size());
      this->Entries.push_back({ r, q });
    }
    this->Up(state, i, { r, q });
  }

  /// Takes out the smallest entry's vertex.
  std::int32_t Pop(std::vector<Reached>& state)
  {
    const Entry top = this->Entries.front();
    const Entry last = this->Entries.back();
    this->Entries.pop_back();
    state[top.q].slot = -1;
    if (!this->Entries.empty())
    {
      this->Down(state, 0, last);
    }
    return top.q;
  }

private:
  struct Entry
  {
    double r;
    std::int32_t q;
  };

  static bool Before(const Entry& a, const Entry& b)
  {
    return a.r < b.r || (a.r == b.r && a.q < b.q);
  }

  void Place(std::vector<Reached>& state, std::int32_t i, const Entry& e)
  {
    this->Entries[i] = e;
    state[e.q].slot = i;
  }

  void Up(std::vector<Reached>& state, std::int32_t i, const Entry& e)
  {
    while (i > 0)
    {
      const std::int32_t parent = (i - 1) / 2;
      if (!Before(e, this->Entries[parent]))
      {
        break;
      }
      this->Place(state, i, this->Entries[parent]);
      i = parent;
    }
    this->Place(state, i, e);
  }

  void Down(std::vector<Reached>& state, std::int32_t i, const Entry& e)
  {
    const std::int32_t n = static_cast<std::int32_t>(this->Entries.size());
    for (;;)
    {
      std::int32_t child = 2 * i + 1;
      if (child >= n)
      {
        break;
      }
      if (child + 1 < n && Before(this->Entries[child + 1], this->Entries[child]))
      {
        ++child;
      }
      if (!Before(this->Entries[child], e))
      {
        break;
      }
      this->Place(state, i, this->Entries[child]);
      i = child;
    }
    this->Place(state, i, e);
  }

  std::vector<Entry> Entries;
};

// Each thread's propagation state: a map touches only the vertices it reaches, so its entries
// are reset one by one after each map instead of the arrays being made for every map.
struct Scratch
{
  std::vector<Reached> state;
  std::vector<std::int32_t> touched;
  Heap queue;
  std::vector<std::int32_t> reached;

  void Reset()
  {
    for (std::int32_t q : this->touched)
    {
      this->state[q] = Reached{};
    }
    this->touched.clear();
    this->queue.Clear();
    this->reached.clear();
  }
};

Scratch& ThreadScratch(std::size_t points)
{
  thread_local Scratch scratch;
  scratch.Reset();
  if (scratch.state.size() != points)
  {
    scratch.state.assign(points, Reached{});
  }
  return scratch;
}


// A vertex settled this many times takes no more improvements: a guard that bounds the work
// whatever rounding does (on the bunny, about one vertex in fifty is settled twice).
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

SurfaceLocator::SurfaceLocator(const SurfaceMesh& mesh)
  : Surface(&mesh)
{
  this->Spheres.resize(static_cast<std::size_t>(4 * mesh.NumberOfTriangles()));
  for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const auto v = mesh.Triangle(t);
    const Vector3 a = ToEigen(mesh.Point(v[0])), b = ToEigen(mesh.Point(v[1])),
                  c = ToEigen(mesh.Point(v[2]));
    const Vector3 centre = (a + b + c) / 3.0;
    const double radius = std::sqrt(std::max({ (a - centre).squaredNorm(),
      (b - centre).squaredNorm(), (c - centre).squaredNorm() }));
    double* sphere = this->Spheres.data() + 4 * t;
    sphere[0] = centre[0];
    sphere[1] = centre[1];
    sphere[2] = centre[2];
    sphere[3] = radius * (1.0 + 1e-12); // never below the true radius by rounding
  }
}

SurfacePoint SurfaceLocator::Closest(const SurfaceMesh::Vector& position, double* distance) const
{
  const SurfaceMesh& mesh = *this->Surface;
  const Vector3 p = ToEigen(position);
  // The nearest vertex bounds the distance; a triangle is tested only where its bounding
  // sphere comes closer than the best so far.
  double best = std::numeric_limits<double>::infinity();
  SurfacePoint closest;
  for (Id q = 0; q < mesh.NumberOfPoints(); ++q)
  {
    const double d = (ToEigen(mesh.Point(q)) - p).squaredNorm();
    if (d < best)
    {
      best = d;
      closest = VertexPoint(mesh, q);
    }
  }
  best = std::sqrt(best);
  for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const double* sphere = this->Spheres.data() + 4 * t;
    const double reach = best + sphere[3];
    const double dx = p[0] - sphere[0], dy = p[1] - sphere[1], dz = p[2] - sphere[2];
    if (dx * dx + dy * dy + dz * dz >= reach * reach)
    {
      continue;
    }
    const auto v = mesh.Triangle(t);
    const Vector3 a = ToEigen(mesh.Point(v[0])), b = ToEigen(mesh.Point(v[1])),
                  c = ToEigen(mesh.Point(v[2]));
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

SurfacePoint ClosestSurfacePoint(const SurfaceMesh& mesh, const SurfaceMesh::Vector& position,
  double* distance)
{
  return SurfaceLocator(mesh).Closest(position, distance);
}

PolarMapper::PolarMapper(const SurfaceMesh& mesh)
  : Surface(&mesh)
{
  const Id np = mesh.NumberOfPoints(), nc = 3 * mesh.NumberOfTriangles();
  if (nc > std::numeric_limits<Index>::max())
  {
    throw Error("polar maps take surfaces of at most " +
      std::to_string(std::numeric_limits<Index>::max() / 3) + " triangles");
  }
  const std::vector<Id>& ids = mesh.Connectivity();
  // Each vertex's corners, then the vertices in breadth-first order: a vertex's neighbours get
  // nearby numbers, so propagation reads nearby memory (mesh files often number at random).
  std::vector<Id> start(static_cast<std::size_t>(np + 1), 0), corners(static_cast<std::size_t>(nc));
  for (Id c = 0; c < nc; ++c)
  {
    ++start[ids[c] + 1];
  }
  for (Id p = 0; p < np; ++p)
  {
    start[p + 1] += start[p];
  }
  {
    std::vector<Id> fill(start.begin(), start.end() - 1);
    for (Id c = 0; c < nc; ++c)
    {
      corners[fill[ids[c]]++] = c;
    }
  }
  this->Order.clear();
  this->Order.reserve(static_cast<std::size_t>(np));
  this->Rank.assign(static_cast<std::size_t>(np), -1);
  for (Id seed = 0; seed < np; ++seed)
  {
    if (this->Rank[seed] >= 0)
    {
      continue;
    }
    this->Rank[seed] = static_cast<Index>(this->Order.size());
    this->Order.push_back(seed);
    for (std::size_t head = this->Order.size() - 1; head < this->Order.size(); ++head)
    {
      const Id p = this->Order[head];
      for (Id i = start[p]; i < start[p + 1]; ++i)
      {
        const Id q = ids[corners[i] - corners[i] % 3 + (corners[i] % 3 + 1) % 3];
        if (this->Rank[q] < 0)
        {
          this->Rank[q] = static_cast<Index>(this->Order.size());
          this->Order.push_back(q);
        }
      }
    }
  }
  // The spokes, vertex by vertex in that order; and where each corner's spoke went.
  this->SpokeStart.assign(static_cast<std::size_t>(np + 1), 0);
  std::vector<Index> spokeOf(static_cast<std::size_t>(nc));
  for (Index r = 0; r < np; ++r)
  {
    const Id p = this->Order[r];
    this->SpokeStart[r + 1] = this->SpokeStart[r] + static_cast<Index>(start[p + 1] - start[p]);
    for (Id i = start[p]; i < start[p + 1]; ++i)
    {
      spokeOf[corners[i]] = this->SpokeStart[r] + static_cast<Index>(i - start[p]);
    }
  }
  // Triangle by triangle, so that each triangle's points and edges are read once; each corner
  // writes its own spoke, so blocks of triangles fill the table in parallel.
  this->Spokes.reset(new Spoke[static_cast<std::size_t>(nc)]);
  this->BoundarySpokes.assign(static_cast<std::size_t>(nc), 0);
  ParallelFor(0, nc / 3, [&](std::int64_t first, std::int64_t last) {
    for (Id t = first; t < last; ++t)
    {
      this->FillSpokes(t, spokeOf);
    }
  }, 4096);
}

void PolarMapper::FillSpokes(Id t, const std::vector<Index>& spokeOf)
{
  const SurfaceMesh& mesh = *this->Surface;
  const std::vector<Id>& ids = mesh.Connectivity();
  const Vector3 x[3] = { ToEigen(mesh.Point(ids[3 * t])), ToEigen(mesh.Point(ids[3 * t + 1])),
    ToEigen(mesh.Point(ids[3 * t + 2])) };
  const Index rank[3] = { this->Rank[ids[3 * t]], this->Rank[ids[3 * t + 1]],
    this->Rank[ids[3 * t + 2]] };
  const Vector3 edge[3] = { x[1] - x[0], x[2] - x[1], x[0] - x[2] }; // from corner k to k + 1
  const double length[3] = { edge[0].norm(), edge[1].norm(), edge[2].norm() };
  // The mesh's corner and edge angles, read once per triangle; the connection from them as
  // SurfaceMesh::Connection has it, wrapped without its library remainder call.
  const double out[3] = { mesh.EdgeAngle(t, 0), mesh.EdgeAngle(t, 1), mesh.EdgeAngle(t, 2) };
  const double corner[3] = { mesh.CornerAngle(t, 0), mesh.CornerAngle(t, 1),
    mesh.CornerAngle(t, 2) };
  const double polar[3] = { mesh.PolarCornerAngle(t, 0), mesh.PolarCornerAngle(t, 1),
    mesh.PolarCornerAngle(t, 2) };
  for (int k = 0; k < 3; ++k)
  {
    const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
    const Index i = spokeOf[3 * t + k];
    Spoke& s = this->Spokes[i];
    s.next = rank[k1];
    s.previous = rank[k2];
    s.nextSpoke = spokeOf[3 * t + k1];
    s.previousSpoke = spokeOf[3 * t + k2];
    this->BoundarySpokes[i] = mesh.Neighbor(t, k2) < 0 ? 1 : 0;
    s.length = length[k];
    s.rho = WrapAngle(out[k1] + polar[k1] - out[k] + Pi);
    s.gamma = out[k];
    s.angle = corner[k];
    s.scale = polar[k] / corner[k];
    // The previous corner unfolded from q along the edge to the next.
    const Vector3& w = edge[k2];
    s.px = -w.dot(edge[k]) / s.length;
    s.py = std::sqrt(std::max(0.0, length[k2] * length[k2] - s.px * s.px));
    s.previousLength = length[k2];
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

  Scratch& scratch = ThreadScratch(static_cast<std::size_t>(m.NumberOfPoints()));
  std::vector<Reached>& state = scratch.state;
  Heap& queue = scratch.queue;
  // Improvements of a settled vertex smaller than this are rounding, not a better path.
  const double slack = 1e-10 * m.TypicalEdgeLength();
  const auto offer = [&](Index q, double r, double theta, double phi) {
    Reached& s = state[q];
    if (!(r < s.r - (s.settled ? slack : 0.0)) || s.settled >= MaximumSettles)
    {
      return;
    }
    if (s.r == std::numeric_limits<double>::infinity())
    {
      scratch.touched.push_back(q);
    }
    s.r = r;
    s.theta = theta;
    s.phi = phi;
    queue.Offer(state, q, r);
  };

  const Id vertex = PointVertex(m, source);
  if (vertex >= 0)
  {
    // At a vertex the polar angles are its own (scaled) ones, turned to start at the reference.
    offer(this->Rank[vertex], 0.0, 0.0, m.PolarAngle(vertex, reference));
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
        CornerDirection(m.EdgeAngle(t, k), m.CornerAngle(t, k),
          m.PolarCornerAngle(t, k) / m.CornerAngle(t, k),
          std::atan2(normal.dot(next.cross(-d)), next.dot(-d)));
      offer(this->Rank[v[k]], d.norm(), WrapAngle(theta), WrapAngle(back + Pi - theta));
    }
  }

  // Reached through vertex q along an edge of the given length, polar angle gamma at q and
  // connection rho. Most candidates lose: the distance is compared before the angles.
  const auto throughVertex = [&](Index q, Index b, double length, double gamma, double rho) {
    const double rq = state[q].r, r = rq + length;
    if (!(r < state[b].r))
    {
      return;
    }
    // The exponential map's step: U_b = U_q + (b - q), seen in the source's frame.
    // Turned by -theta_q, U_q is on the positive x axis: one sine and cosine, one arc tangent.
    const Reached& s = state[q];
    const double step = gamma - s.phi - s.theta;
    const double sine = std::sin(step), cosine = std::cos(step);
    offer(b, r, WrapAngle(s.theta + std::atan2(length * sine, rq + length * cosine)),
      WrapAngle(s.phi + rho));
  };

  // Corner c (its spoke: target) of a triangle from its two others a (the next corner of c)
  // and b, both settled, with the triangle unfolded: a at the origin, b at (length, 0), c at (cx, cy),
  // cy > 0. Finds the virtual source (see PolarMap.h).
  const auto acrossEdge = [&](const Spoke& target, Index a, Index b, Index c, double length,
                              double cx, double cy) {
    const Reached &sa = state[a], &sb = state[b];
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
    const double r = std::sqrt(dx * dx + dy * dy);
    if (along < -1e-12 || along > 1.0 + 1e-12 || !(r < state[c].r))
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
    // The frame: the direction from c back to S, counterclockwise from c's edge to a: the
    // turn from -(cx, cy) to -(dx, dy), that from (cx, cy) to (dx, dy), in one arc tangent.
    const double back = CornerDirection(target.gamma, target.angle, target.scale,
      std::atan2(cx * dy - cy * dx, cx * dx + cy * dy));
    offer(c, r, theta, WrapAngle(back + Pi - theta));
  };

  std::vector<Index>& reached = scratch.reached;
  while (!queue.Empty())
  {
    const Index q = queue.Pop(state);
    Reached& s = state[q];
    const double r = s.r;
    if (r > reach)
    {
      break;
    }
    if (s.settled++ == 0)
    {
      reached.push_back(q);
    }
    for (Index i = this->SpokeStart[q]; i < this->SpokeStart[q + 1]; ++i)
    {
      const Spoke& e = this->Spokes[i];
      throughVertex(q, e.next, e.length, e.gamma, e.rho);
      if (this->BoundarySpokes[i])
      {
        // The boundary edge to the previous corner, which no other triangle of q's fan has.
        throughVertex(q, e.previous, e.previousLength, e.gamma + e.angle * e.scale,
          -this->Spokes[e.previousSpoke].rho);
      }
      if (state[e.next].settled)
      {
        acrossEdge(this->Spokes[e.previousSpoke], q, e.next, e.previous, e.length, e.px, e.py);
      }
      if (state[e.previous].settled)
      {
        // The next corner unfolded from the previous, with q on the positive x axis.
        const double nx = ((e.length - e.px) * -e.px + e.py * e.py) / e.previousLength;
        const double ny = e.length * e.py / e.previousLength;
        acrossEdge(this->Spokes[e.nextSpoke], e.previous, q, e.next, e.previousLength, nx, ny);
      }
    }
  }
  PolarMap map;
  map.vertices.reserve(reached.size());
  map.distance.reserve(reached.size());
  map.angle.reserve(reached.size());
  map.frame.reserve(reached.size());
  for (Index q : reached)
  {
    map.vertices.push_back(this->Order[q]);
    map.distance.push_back(state[q].r);
    map.angle.push_back(state[q].theta);
    map.frame.push_back(state[q].phi);
  }
  scratch.Reset();
  return map;
}

} // namespace tfd
