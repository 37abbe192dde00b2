#include "TopologicalEditing.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>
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

// Marks over the mesh's triangles for the searches below, kept per thread: a triangle is marked
// when its entry equals the current stamp, so a new search only moves the stamp on (clearing the
// array only when the stamp wraps around).
class TriangleMarks
{
public:
  explicit TriangleMarks(const TriangleMesh& mesh)
  {
    static thread_local std::vector<unsigned> marks;
    static thread_local unsigned stamp = 0;
    if (marks.size() < static_cast<std::size_t>(mesh.NumberOfTriangles()))
    {
      marks.assign(mesh.NumberOfTriangles(), 0);
      stamp = 0;
    }
    if (++stamp == 0)
    {
      std::fill(marks.begin(), marks.end(), 0);
      stamp = 1;
    }
    this->Marks = marks.data();
    this->Stamp = stamp;
  }
  /// Marks t; false if it was marked already.
  bool Insert(Id t)
  {
    if (this->Marks[t] == this->Stamp)
    {
      return false;
    }
    this->Marks[t] = this->Stamp;
    return true;
  }

private:
  unsigned* Marks;
  unsigned Stamp;
};

// The triangles reached from `start` (if `keep` takes it) through neighbours that `keep` takes.
// Sorted.
template <typename Keep>
std::vector<Id> Reach(const TriangleMesh& mesh, Id start, Keep keep)
{
  std::vector<Id> found, front;
  TriangleMarks seen(mesh);
  seen.Insert(start);
  if (keep(start))
  {
    found.push_back(start);
    front.push_back(start);
  }
  while (!front.empty())
  {
    std::vector<Id> next;
    for (Id t : front)
    {
      for (int k = 0; k < 3; ++k)
      {
        const Id n = mesh.Neighbor(t, k);
        if (n >= 0 && seen.Insert(n) && keep(n))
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

// A triangle near the edit, and how far its centroid is from the segment.
struct Near
{
  Id triangle;
  double distance;
};

// The triangles reached from `start` through neighbours whose centroids lie within r of the
// segment a-b (a connected capsule), sorted, with their distances.
std::vector<Near> Capsule(const TriangleMesh& mesh, Id start, double ax, double ay, double bx,
  double by, double r)
{
  auto centroidDistance = [&](Id t) {
    const auto p = mesh.Triangle(t);
    double cx = 0.0, cy = 0.0;
    for (int c = 0; c < 3; ++c)
    {
      cx += mesh.Point(p[c])[0] / 3.0;
      cy += mesh.Point(p[c])[1] / 3.0;
    }
    return DistanceToSegment(cx, cy, ax, ay, bx, by);
  };
  std::vector<Near> found;
  for (Id t : Reach(mesh, start, [&](Id t) { return centroidDistance(t) <= r; }))
  {
    found.push_back({ t, centroidDistance(t) });
  }
  return found;
}

// The triangles of a capsule whose centroid is from `from` to `to` away from the segment, sorted.
std::vector<Id> Within(const std::vector<Near>& capsule, double from, double to)
{
  std::vector<Id> found;
  for (const Near& n : capsule)
  {
    if (n.distance >= from && n.distance <= to)
    {
      found.push_back(n.triangle);
    }
  }
  return found;
}

// A region that is a topological disk: its boundary as one counterclockwise loop of points; the
// points of the loop that hold it (those on an edge shared with a triangle outside: the field is
// fixed there), and the points it changes: the rest, the inside and the stretches of the loop
// along the domain's edge, where the fill is free (its natural boundary condition) so that the
// edit fades out along the domain's edge as well.
struct Disk
{
  std::vector<Id> triangles, loop, fixed, interior;
};

bool MakeDisk(const TriangleMesh& mesh, std::vector<Id> triangles, Disk& disk)
{
  std::unordered_map<Id, Id> nextOnBoundary;
  std::unordered_set<Id> all, fixed;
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
      if (n >= 0)
      {
        fixed.insert(p[k]);
        fixed.insert(p[(k + 1) % 3]);
      }
    }
  }
  if (nextOnBoundary.empty() || fixed.empty())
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
  disk.fixed.assign(fixed.begin(), fixed.end());
  std::sort(disk.fixed.begin(), disk.fixed.end());
  disk.interior.clear();
  for (Id p : all)
  {
    if (!fixed.count(p))
    {
      disk.interior.push_back(p);
    }
  }
  std::sort(disk.interior.begin(), disk.interior.end());
  disk.triangles = std::move(triangles);
  return true;
}

// The weight of the fill at distance d from the segment: 1 out to r, falling to 0 at R along
// the smooth step f(1 - t) / (f(1 - t) + f(t)), t = (d - r) / (R - r), f(x) = exp(-1 / x). All its
// derivatives vanish at both ends, and it stays near 0 for the first tenths of the band, so the
// blended field leaves the untouched one without a kink.
double FillWeight(double d, double r, double R)
{
  if (d <= r)
  {
    return 1.0;
  }
  if (d >= R)
  {
    return 0.0;
  }
  const double t = (d - r) / (R - r);
  const double inner = std::exp(-1.0 / (1.0 - t)), outer = std::exp(-1.0 / t);
  return inner / (inner + outer);
}

// Where the fill and the old field are blended: each point's weight of the fill (1 in the core)
// and where it lies.
struct Blend
{
  double ax, ay, bx, by; ///< the segment
  double r, R;           ///< core and outer radius
  double Weight(const TriangleMesh& mesh, Id p) const
  {
    const auto x = mesh.Point(p);
    return FillWeight(DistanceToSegment(x[0], x[1], ax, ay, bx, by), r, R);
  }
};

// Refills the disk's inside with w = g h, where g matches w / h on the boundary loop and is the
// exponential of a harmonic fill of log|g| + i arg g (so g has no zero). Returns false when
// w / h vanishes on the loop or winds around zero along it.
//
// Outside the blend's core the result is w_old (w_fill / w_old)^s, s the fill's weight: no zero
// where the old field has none, w_fill where s = 1, w_old where s = 0. The power takes the
// ratio's phase unwrapped inwards from the fixed points, where the ratio is 1.
bool FillWithoutZeros(const TriangleMesh& mesh, const Disk& disk, double* u, double* v,
  int order, double qx, double qy, const Blend& blend, LaplacianWeights weights)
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
  // log(w_fill / w_old) at the blended points, its phase unwrapped breadth-first from the fixed
  // points (through the core too, where the ratio is finite).
  std::unordered_map<Id, Complex> logRatio;
  std::unordered_map<Id, double> weight;
  for (Id p : disk.interior)
  {
    const double s = blend.Weight(mesh, p);
    if (s < 1.0)
    {
      weight.emplace(p, s);
    }
  }
  std::unordered_map<Id, std::vector<Id>> neighbours;
  for (Id t : disk.triangles)
  {
    const auto c = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      neighbours[c[k]].push_back(c[(k + 1) % 3]);
      neighbours[c[(k + 1) % 3]].push_back(c[k]);
    }
  }
  auto ratioAt = [&](Id p) {
    return std::polar(std::exp(logMagnitude[p]), phase[p]) * h(p) / Complex(u[p], v[p]);
  };
  std::vector<Id> front;
  std::unordered_map<Id, double> ratioPhase;
  for (Id p : disk.fixed)
  {
    ratioPhase.emplace(p, 0.0);
    front.push_back(p);
  }
  while (!front.empty())
  {
    std::vector<Id> next;
    for (Id p : front)
    {
      const double at = ratioPhase[p];
      const double angle = logRatio.count(p) ? std::arg(ratioAt(p)) : 0.0;
      for (Id q : neighbours[p])
      {
        if (ratioPhase.count(q) || !std::binary_search(disk.interior.begin(), disk.interior.end(), q))
        {
          continue;
        }
        const Complex ratio = ratioAt(q);
        if (!(std::abs(ratio) > 0.0) || !std::isfinite(std::abs(ratio)))
        {
          if (weight.count(q))
          {
            return false; // the old field vanishes where it is blended
          }
          continue; // in the core, where only the fill counts: go round
        }
        const double unwrappedPhase = at + std::remainder(std::arg(ratio) - angle, 2.0 * Pi);
        ratioPhase.emplace(q, unwrappedPhase);
        logRatio.emplace(q, Complex(std::log(std::abs(ratio)), unwrappedPhase));
        next.push_back(q);
      }
    }
    front.swap(next);
  }
  for (const auto& [p, s] : weight)
  {
    if (!logRatio.count(p))
    {
      return false; // a blended point not reached from the fixed ones
    }
  }
  for (Id p : disk.interior)
  {
    const auto s = weight.find(p);
    if (s == weight.end())
    {
      const Complex w = std::polar(std::exp(logMagnitude[p]), phase[p]) * h(p);
      u[p] = w.real();
      v[p] = w.imag();
    }
    else if (s->second > 0.0)
    {
      const Complex w = Complex(u[p], v[p]) * std::exp(s->second * logRatio[p]);
      u[p] = w.real();
      v[p] = w.imag();
    }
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

// How much sharper the field turns across the edge of the points the edit changes (`inside`)
// than it does around there: the largest ratio, over the mesh edges
// that cross, of the direction change along the edge to the field's own variation next to it,
// the median over the unchanged points within 3 edge lengths of the edge's outer end of their
// largest direction change per edge length (times the typical edge length). The old field
// decides, before the edit: a boundary through a place where the field turns fast for a few
// edges only (near a near-zero of w) would meet the edit with a kink of the field's own.
//
// Only the given triangles are looked at: those around the region's edge, out to 5 edge lengths
// beyond it.
template <typename Inside>
double BoundaryRoughness(const TriangleMesh& mesh, const double* u, const double* v,
  const std::vector<Id>& triangles, Inside inside)
{
  const double h = mesh.TypicalEdgeLength();
  // The points looked at, numbered 0, 1, ... here, with their neighbours, whether they are
  // inside, and the direction of the field there (as the angle of w).
  std::unordered_map<Id, int> local;
  std::vector<Id> ids;
  std::vector<std::vector<int>> around;
  auto number = [&](Id p) {
    const auto entry = local.emplace(p, static_cast<int>(ids.size()));
    if (entry.second)
    {
      ids.push_back(p);
      around.emplace_back();
    }
    return entry.first->second;
  };
  for (Id t : triangles)
  {
    const auto c = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      const int a = number(c[k]), b = number(c[(k + 1) % 3]);
      around[a].push_back(b);
      around[b].push_back(a);
    }
  }
  const std::size_t n = ids.size();
  std::vector<char> in(n);
  std::vector<double> angle(n), x(n), y(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    in[k] = inside(ids[k]);
    angle[k] = std::atan2(v[ids[k]], u[ids[k]]);
    const auto point = mesh.Point(ids[k]);
    x[k] = point[0];
    y[k] = point[1];
  }
  // The angle between the major eigenvectors at two points, in [0, pi/2].
  auto change = [&](int a, int b) {
    return 0.5 * std::abs(std::remainder(angle[a] - angle[b], 2.0 * Pi));
  };
  auto distance2 = [&](int a, int b) {
    return (x[a] - x[b]) * (x[a] - x[b]) + (y[a] - y[b]) * (y[a] - y[b]);
  };
  std::vector<double> variation(n, -1.0);
  auto variationAt = [&](int a) {
    if (variation[a] < 0.0)
    {
      double largest = 0.0;
      for (int b : around[a])
      {
        if (!in[b])
        {
          largest = std::max(largest, change(a, b) * h / std::sqrt(distance2(a, b)));
        }
      }
      variation[a] = largest;
    }
    return variation[a];
  };
  std::vector<int> seen(n, -1); // the point whose neighbourhood a point was last counted in
  std::vector<double> values;
  std::vector<int> front, next;
  double roughness = 0.0;
  for (std::size_t k = 0; k < n; ++k)
  {
    const int p = static_cast<int>(k);
    if (in[p])
    {
      continue;
    }
    double largest = 0.0;
    for (int q : around[p])
    {
      if (in[q])
      {
        largest = std::max(largest, change(p, q));
      }
    }
    if (largest == 0.0)
    {
      continue;
    }
    // The unchanged points within 3 edge lengths of p, breadth-first.
    values.clear();
    front.assign(1, p);
    seen[p] = p;
    for (int hop = 0; hop < 6 && !front.empty(); ++hop)
    {
      next.clear();
      for (int a : front)
      {
        values.push_back(variationAt(a));
        for (int b : around[a])
        {
          if (!in[b] && seen[b] != p && distance2(p, b) <= 9.0 * h * h)
          {
            seen[b] = p;
            next.push_back(b);
          }
        }
      }
      front.swap(next);
    }
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    const double median = values[values.size() / 2];
    roughness = std::max(roughness, median > 0.0 ? largest / median
                                                  : std::numeric_limits<double>::infinity());
  }
  return roughness;
}

// The most the field may turn across the edited region's edge, relative to its own variation
// beside it (BoundaryRoughness), for the edit to count as smooth. Past it the region is widened;
// when none is smooth enough the smoothest one found is used, and its roughness reported.
constexpr double smoothEnough = 1.8;

// The degenerate point other than the given ones nearest to the segment (null if none), and its
// distance.
const DegeneratePoint* NearestOther(const std::vector<DegeneratePoint>& all,
  const std::vector<const DegeneratePoint*>& mine, double ax, double ay, double bx, double by,
  double& distance)
{
  const DegeneratePoint* nearest = nullptr;
  distance = std::numeric_limits<double>::infinity();
  for (const DegeneratePoint& p : all)
  {
    bool isMine = false;
    for (const DegeneratePoint* m : mine)
    {
      isMine = isMine || Same(p, *m);
    }
    const double d = DistanceToSegment(p.x, p.y, ax, ay, bx, by);
    if (!isMine && d < distance)
    {
      distance = d;
      nearest = &p;
    }
  }
  return nearest;
}

// The edit shared by cancellation and movement: a capsule from (ax, ay) to (bx, by), refilled
// with a field whose only zero is of vector index `order` at (qx, qy) (none for order 0), accepted
// when `accept` says the piecewise-linear zeros in the region are right.
//
// The capsule has a core of radius r, where the field is the fill, and a band out to R where the
// fill fades into the old field. r starts at the largest of half the pair's distance, the initial
// radius and half the minimum radius (within the bound); R is 2 r, the band at least 8 edge
// lengths wide where there is room. Other degenerate points are kept 2 edge lengths outside R,
// by narrowing the core and the band when they are near. Around R, radii a few edge lengths
// either way are tried for the smoothest edge (BoundaryRoughness).
template <typename Accept>
TopologicalEditResult Refill(const TriangleMesh& mesh, double* u, double* v, Id start, double ax,
  double ay, double bx, double by, Id mustReach, int order, double qx, double qy,
  const std::vector<DegeneratePoint>& all, const std::vector<const DegeneratePoint*>& mine,
  const TopologicalEditOptions& options, Accept accept)
{
  TopologicalEditResult result;
  result.why = CheckMinimumRadius(options.minimumRadius);
  if (!result.why.empty())
  {
    return result;
  }
  const double h = mesh.TypicalEdgeLength();
  std::string lastWhy = "no region around them within the bound could be refilled";
  double others = 0.0;
  const DegeneratePoint* nearest = NearestOther(all, mine, ax, ay, bx, by, others);
  const double band = 8.0 * h, leastBand = 3.0 * h, clearance = 2.0 * h;
  const double hold = std::min(options.initialRadius, 1.0) * h; // a core that holds the points
  if (nearest && std::max(others - clearance, options.minimumRadius) - leastBand < hold)
  {
    result.why = "the " + Describe(*nearest) +
      " is too near for a smooth edit; edit it first, or choose other points";
    return result;
  }
  // The radius grows by half each try up to the bound. Both are finite and positive on usual
  // meshes; on one whose edges are near the doubles' range the bound overflows to infinity, and
  // r with it, and inf <= inf would try forever.
  const double largest = options.maximumRadius * h;
  const double first = std::min(largest,
    std::max({ options.initialRadius * h, 0.5 * options.minimumRadius,
      0.5 * std::hypot(bx - ax, by - ay) }));
  double previous = 0.0, previousR = 0.0;
  struct
  {
    double roughness = std::numeric_limits<double>::infinity();
    std::vector<Id> points;
    std::vector<double> u, v;
    TopologicalEditResult result;
  } roughest;
  for (double tried = first; tried > 0.0 && std::isfinite(tried) && tried <= largest;
       tried *= 1.5)
  {
    double r = tried, R = std::max({ 2.0 * r, r + band, options.minimumRadius });
    if (R > others - clearance)
    {
      R = std::max(others - clearance, options.minimumRadius);
      r = std::max(hold, std::min(r, R - band));
    }
    if (r == previous && R == previousR)
    {
      break; // held by the other points: a wider try would be the same
    }
    previous = r;
    previousR = R;
    const double upper = std::max(R, std::min(3.0 * r, others - clearance));
    // Every triangle the try looks at: the capsule out to 5 edge lengths past the widest radius
    // tried below.
    const std::vector<Near> nearby = Capsule(mesh, start, ax, ay, bx, by, upper + 5.0 * h);
    // Where the field turns calmly enough along the edge: R or the first of R -+ 2, 4, 6 edge
    // lengths (the core narrowed to keep the band, the clearance kept) whose roughness is at
    // most 1.3, else the least rough.
    {
      double best = std::numeric_limits<double>::infinity(), chosenR = R, chosenr = r;
      for (double offset : { 0.0, -2.0, 2.0, -4.0, 4.0, -6.0, 6.0 })
      {
        const double candidate = R + offset * h;
        const double core = std::max(hold, std::min(r, candidate - band));
        if (offset != 0.0 && (candidate - core < leastBand || candidate > upper ||
                               candidate < options.minimumRadius))
        {
          continue;
        }
        const Blend b{ ax, ay, bx, by, core, candidate };
        // Only the points near R can be on the edge.
        const double roughness = BoundaryRoughness(mesh, u, v,
          Within(nearby, candidate - 5.0 * h, candidate + 5.0 * h),
          [&](Id p) { return b.Weight(mesh, p) > 0.0; });
        if (roughness < best)
        {
          best = roughness;
          chosenR = candidate;
          chosenr = core;
        }
        if (roughness <= 1.3)
        {
          break;
        }
      }
      R = chosenR;
      r = chosenr;
    }
    const std::vector<Id> core = Within(nearby, 0.0, r);
    if (!std::binary_search(core.begin(), core.end(), mustReach))
    {
      continue;
    }
    // The capsule out to R (the part of it connected to the edited points).
    const std::vector<Id> within = Within(nearby, 0.0, R);
    std::vector<Id> region = Reach(
      mesh, start, [&](Id t) { return std::binary_search(within.begin(), within.end(), t); });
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
    const Blend blend{ ax, ay, bx, by, r, R };
    if (FillWithoutZeros(mesh, disk, u, v, order, qx, qy, blend, options.weights))
    {
      std::vector<FirstOrderZero> zeros;
      std::vector<Id> zeroTriangles;
      for (Id t : disk.triangles)
      {
        FindFirstOrderZeros(mesh, u, v, t, t + 1, zeros, zeroTriangles);
      }
      // The edge as drawn now: the new field inside against the untouched one around.
      std::unordered_set<Id> changed;
      for (std::size_t k = 0; k < disk.interior.size(); ++k)
      {
        const Id p = disk.interior[k];
        if (u[p] != oldU[k] || v[p] != oldV[k])
        {
          changed.insert(p);
        }
      }
      const double roughness = zeroTriangles.empty() && accept(zeros)
        ? BoundaryRoughness(mesh, u, v, Within(nearby, 0.0, R + 5.0 * h),
            [&](Id p) { return changed.count(p) > 0; })
        : std::numeric_limits<double>::infinity();
      if (std::isfinite(roughness) && roughness < roughest.roughness)
      {
        // The smoothest edit so far, kept in case no region is smooth enough.
        roughest.roughness = roughness;
        roughest.points = disk.interior;
        roughest.u.clear();
        roughest.v.clear();
        for (Id p : disk.interior)
        {
          roughest.u.push_back(u[p]);
          roughest.v.push_back(v[p]);
        }
        roughest.result.regionTriangles = disk.triangles.size();
        roughest.result.regionPoints = changed.size();
        roughest.result.radius = r;
        roughest.result.outerRadius = R;
        roughest.result.roughness = roughness;
      }
      if (roughness <= smoothEnough)
      {
        result.regionTriangles = disk.triangles.size();
        result.regionPoints = changed.size();
        result.radius = r;
        result.outerRadius = R;
        result.roughness = roughness;
        return result;
      }
      if (!std::isfinite(roughness))
      {
        lastWhy = "the refilled field kept unwanted degenerate points in every region tried";
      }
    }
    for (std::size_t k = 0; k < disk.interior.size(); ++k)
    {
      u[disk.interior[k]] = oldU[k];
      v[disk.interior[k]] = oldV[k];
    }
  }
  if (!roughest.points.empty())
  {
    for (std::size_t k = 0; k < roughest.points.size(); ++k)
    {
      u[roughest.points[k]] = roughest.u[k];
      v[roughest.points[k]] = roughest.v[k];
    }
    return roughest.result;
  }
  result.why = lastWhy;
  return result;
}
} // namespace

std::string CheckMinimumRadius(double radius)
{
  if (radius >= 0.0 && std::isfinite(radius))
  {
    return {};
  }
  std::ostringstream text;
  text << "the radius must be a finite number, 0 or more, not " << radius;
  return text.str();
}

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
