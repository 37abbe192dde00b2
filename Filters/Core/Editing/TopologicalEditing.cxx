#include "TopologicalEditing.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <unordered_map>
#include <unordered_set>

namespace tfd
{

namespace
{
using Id = TriangleMesh::Id;
using Complex = std::complex<double>;
constexpr double Pi = 3.14159265358979323846;

double DistanceToSegment(double px, double py, double ax, double ay, double bx, double by)
{
  const double ex = bx - ax, ey = by - ay, len2 = ex * ex + ey * ey;
  const double t = len2 > 0.0 ? std::clamp(((px - ax) * ex + (py - ay) * ey) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(ax + t * ex - px, ay + t * ey - py);
}

// The triangles reached from `start` through neighbours whose centroids lie within r of the
// segment a-b: a connected capsule. Sorted.
std::vector<Id> Capsule(const TriangleMesh& mesh, Id start, double ax, double ay, double bx,
  double by, double r)
{
  std::vector<Id> found = { start }, front = { start };
  std::unordered_set<Id> seen = { start };
  while (!front.empty())
  {
    std::vector<Id> next;
    for (Id t : front)
    {
      for (int k = 0; k < 3; ++k)
      {
        const Id n = mesh.Neighbor(t, k);
        if (n < 0 || seen.count(n))
        {
          continue;
        }
        seen.insert(n);
        const auto p = mesh.Triangle(n);
        double cx = 0.0, cy = 0.0;
        for (int c = 0; c < 3; ++c)
        {
          cx += mesh.Point(p[c])[0] / 3.0;
          cy += mesh.Point(p[c])[1] / 3.0;
        }
        if (DistanceToSegment(cx, cy, ax, ay, bx, by) <= r)
        {
          next.push_back(n);
          found.push_back(n);
        }
      }
    }
    front.swap(next);
  }
  std::sort(found.begin(), found.end());
  return found;
}

// A region that is a topological disk: its boundary as one counterclockwise loop of points, and
// the points inside it (every triangle around them in the region).
struct Disk
{
  std::vector<Id> triangles, loop, interior;
};

bool MakeDisk(const TriangleMesh& mesh, std::vector<Id> triangles, Disk& disk)
{
  std::unordered_map<Id, Id> nextOnBoundary;
  std::unordered_set<Id> all;
  for (Id t : triangles)
  {
    const auto p = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      all.insert(p[k]);
      const Id n = mesh.Neighbor(t, k);
      if (n >= 0 && std::binary_search(triangles.begin(), triangles.end(), n))
      {
        continue;
      }
      if (!nextOnBoundary.emplace(p[k], p[(k + 1) % 3]).second)
      {
        return false; // a pinch point: two boundary edges leave one point
      }
    }
  }
  if (nextOnBoundary.empty())
  {
    return false;
  }
  disk.loop.clear();
  const Id start = nextOnBoundary.begin()->first;
  Id at = start;
  do
  {
    disk.loop.push_back(at);
    auto it = nextOnBoundary.find(at);
    if (it == nextOnBoundary.end() || disk.loop.size() > nextOnBoundary.size())
    {
      return false;
    }
    at = it->second;
  } while (at != start);
  if (disk.loop.size() != nextOnBoundary.size())
  {
    return false; // more than one boundary loop: the region has a hole
  }
  disk.interior.clear();
  for (Id p : all)
  {
    if (!nextOnBoundary.count(p))
    {
      disk.interior.push_back(p);
    }
  }
  std::sort(disk.interior.begin(), disk.interior.end());
  disk.triangles = std::move(triangles);
  return true;
}

// Refills the disk's inside with w = g h, where g matches w / h on the boundary loop and is the
// exponential of a harmonic fill of log|g| + i arg g (so g has no zero). Returns false when
// w / h vanishes on the loop or winds around zero along it.
bool FillWithoutZeros(const TriangleMesh& mesh, const Disk& disk, double* u, double* v,
  int order, double qx, double qy, LaplacianWeights weights)
{
  auto h = [&](Id p) {
    if (order == 0)
    {
      return Complex(1.0, 0.0);
    }
    const auto x = mesh.Point(p);
    Complex z(x[0] - qx, x[1] - qy);
    if (order < 0)
    {
      z = std::conj(z);
    }
    return std::pow(z, std::abs(order));
  };
  // Scratch arrays over the mesh's points, kept per thread between edits: only the disk's
  // entries are written and read, so they need no clearing (and fresh zeroed memory for a large
  // mesh costs more than the edit).
  static thread_local std::vector<double> phase, logMagnitude;
  const Id n = mesh.NumberOfPoints();
  if (static_cast<Id>(phase.size()) < n)
  {
    phase.resize(n);
    logMagnitude.resize(n);
  }
  double previous = 0.0, unwrapped = 0.0;
  for (std::size_t k = 0; k <= disk.loop.size(); ++k)
  {
    const Id p = disk.loop[k % disk.loop.size()];
    const Complex hp = h(p);
    const Complex g = Complex(u[p], v[p]) / hp;
    if (!(std::abs(g) > 0.0) || !std::isfinite(std::abs(g)))
    {
      return false;
    }
    const double angle = std::arg(g);
    if (k == 0)
    {
      unwrapped = angle;
    }
    else
    {
      unwrapped += std::remainder(angle - previous, 2.0 * Pi);
    }
    previous = angle;
    if (k < disk.loop.size())
    {
      phase[p] = unwrapped;
      logMagnitude[p] = std::log(std::abs(g));
    }
    else if (std::abs(unwrapped - phase[disk.loop[0]]) > Pi)
    {
      return false; // winds around zero: the points inside do not sum to the index asked for
    }
  }
  if (disk.interior.empty())
  {
    return false;
  }
  SmoothingOptions options;
  options.weights = weights;
  // Every triangle around an interior point belongs to the disk.
  if (!SmoothRegion(mesh, disk.interior, { phase.data(), logMagnitude.data() }, options,
        &disk.triangles)
         .empty())
  {
    return false;
  }
  for (Id p : disk.interior)
  {
    const Complex w = std::polar(std::exp(logMagnitude[p]), phase[p]) * h(p);
    u[p] = w.real();
    v[p] = w.imag();
  }
  return true;
}

bool Same(const DegeneratePoint& a, const DegeneratePoint& b)
{
  return a.triangle == b.triangle && a.x == b.x && a.y == b.y;
}

// The degenerate points other than the given ones whose triangle is in the region.
const DegeneratePoint* OtherInside(const std::vector<DegeneratePoint>& all,
  const std::vector<const DegeneratePoint*>& mine, const std::vector<Id>& region)
{
  for (const DegeneratePoint& p : all)
  {
    bool isMine = false;
    for (const DegeneratePoint* m : mine)
    {
      isMine = isMine || Same(p, *m);
    }
    if (!isMine && std::binary_search(region.begin(), region.end(), p.triangle))
    {
      return &p;
    }
  }
  return nullptr;
}

std::string Describe(const DegeneratePoint& p)
{
  return std::string(DegenerateTypeName(p.type)) + " at (" + std::to_string(p.x) + ", " +
    std::to_string(p.y) + ")";
}

// The edit shared by cancellation and movement: capsule from (ax, ay) to (bx, by), refilled with
// a field whose only zero is of vector index `order` at (qx, qy) (none for order 0), accepted when
// `accept` says the piecewise-linear zeros in the region are right.
template <typename Accept>
TopologicalEditResult Refill(const TriangleMesh& mesh, double* u, double* v, Id start, double ax,
  double ay, double bx, double by, Id mustReach, int order, double qx, double qy,
  const std::vector<DegeneratePoint>& all, const std::vector<const DegeneratePoint*>& mine,
  const TopologicalEditOptions& options, Accept accept)
{
  TopologicalEditResult result;
  const double h = mesh.TypicalEdgeLength();
  std::string lastWhy = "no region around them within the bound could be refilled";
  // The radius grows by half each try up to the bound. Both are finite and positive on usual
  // meshes; on one whose edges are near the doubles' range the bound overflows to infinity, and
  // r with it, and inf <= inf would try forever.
  const double largest = options.maximumRadius * h;
  for (double r = options.initialRadius * h; r > 0.0 && std::isfinite(r) && r <= largest;
       r *= 1.5)
  {
    std::vector<Id> region = Capsule(mesh, start, ax, ay, bx, by, r);
    if (!std::binary_search(region.begin(), region.end(), mustReach))
    {
      continue;
    }
    if (const DegeneratePoint* other = OtherInside(all, mine, region))
    {
      result.why = "the " + Describe(*other) +
        " lies in the region the edit needs; edit it first, or choose other points";
      return result;
    }
    Disk disk;
    if (!MakeDisk(mesh, region, disk))
    {
      continue;
    }
    // Try, check on the piecewise-linear model, and put the values back if it did not work.
    std::vector<double> oldU, oldV;
    for (Id p : disk.interior)
    {
      oldU.push_back(u[p]);
      oldV.push_back(v[p]);
    }
    if (FillWithoutZeros(mesh, disk, u, v, order, qx, qy, options.weights))
    {
      std::vector<FirstOrderZero> zeros;
      std::vector<Id> zeroTriangles;
      for (Id t : disk.triangles)
      {
        FindFirstOrderZeros(mesh, u, v, t, t + 1, zeros, zeroTriangles);
      }
      if (zeroTriangles.empty() && accept(zeros))
      {
        result.regionTriangles = disk.triangles.size();
        result.radius = r;
        return result;
      }
      lastWhy = "the refilled field kept unwanted degenerate points in every region tried";
    }
    for (std::size_t k = 0; k < disk.interior.size(); ++k)
    {
      u[disk.interior[k]] = oldU[k];
      v[disk.interior[k]] = oldV[k];
    }
  }
  result.why = lastWhy;
  return result;
}
} // namespace

TopologicalEditResult CancelPair(const TriangleMesh& mesh, double* u, double* v,
  const DegeneratePoint& a, const DegeneratePoint& b, const std::vector<DegeneratePoint>& all,
  const TopologicalEditOptions& options)
{
  TopologicalEditResult result;
  if (Same(a, b))
  {
    result.why = "a point cannot be cancelled with itself";
    return result;
  }
  if (a.index + b.index != 0.0)
  {
    result.why = "the " + Describe(a) + " and the " + Describe(b) +
      " do not cancel: their indices sum to " + std::to_string(a.index + b.index) +
      ", not 0";
    return result;
  }
  if (a.type == DegenerateType::Region || b.type == DegenerateType::Region)
  {
    result.why = "degenerate regions cannot be cancelled";
    return result;
  }
  return Refill(mesh, u, v, a.triangle, a.x, a.y, b.x, b.y, b.triangle, 0, 0.0, 0.0, all,
    { &a, &b }, options, [](const std::vector<FirstOrderZero>& zeros) { return zeros.empty(); });
}

TopologicalEditResult MovePoint(const TriangleMesh& mesh, double* u, double* v,
  const DegeneratePoint& p, double x, double y, const std::vector<DegeneratePoint>& all,
  const TopologicalEditOptions& options)
{
  TopologicalEditResult result;
  const Id target = mesh.Locate(x, y, p.triangle);
  if (target < 0)
  {
    result.why = "the target (" + std::to_string(x) + ", " + std::to_string(y) +
      ") is outside the field";
    return result;
  }
  if (p.type == DegenerateType::Region || p.index == 0.0)
  {
    result.why = "only isolated degenerate points can be moved";
    return result;
  }
  const int order = static_cast<int>(std::lround(2.0 * p.index)); // vector index of alpha(T)
  const double h = mesh.TypicalEdgeLength();
  return Refill(mesh, u, v, p.triangle, p.x, p.y, x, y, target, order, x, y, all, { &p }, options,
    [&](const std::vector<FirstOrderZero>& zeros) {
      // Exactly the moved point: its first-order zeros sum to its index, all near the target.
      int sum = 0;
      for (const FirstOrderZero& z : zeros)
      {
        sum += z.sign;
        if (std::hypot(z.x - x, z.y - y) > h * (1.0 + std::abs(order)))
        {
          return false;
        }
      }
      return !zeros.empty() && sum == order;
    });
}

} // namespace tfd
