#include "TopologicalEditing.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>
#include <sstream>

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
  bool Contains(Id t) const { return this->Marks[t] == this->Stamp; }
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

// The neighbours of points numbered 0 .. n - 1 (number(p) gives p's) along the edges of the
// given triangles, as compressed rows: each edge both ways, in the order the triangles list
// them (an edge of two triangles twice).
struct Neighbours
{
  std::vector<int> start, column;
  struct Row
  {
    const int *first, *last;
    const int* begin() const { return first; }
    const int* end() const { return last; }
  };
  Row operator()(int a) const
  {
    return { column.data() + start[a], column.data() + start[a + 1] };
  }
};

template <typename Number>
Neighbours NeighboursAlong(
  const TriangleMesh& mesh, const std::vector<Id>& triangles, int n, Number number)
{
  Neighbours around;
  around.start.assign(n + 1, 0);
  around.column.resize(6 * triangles.size());
  for (Id t : triangles)
  {
    const auto c = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      ++around.start[number(c[k]) + 1];
      ++around.start[number(c[(k + 1) % 3]) + 1];
    }
  }
  for (int k = 0; k < n; ++k)
  {
    around.start[k + 1] += around.start[k];
  }
  std::vector<int> next(around.start.begin(), around.start.end() - 1);
  for (Id t : triangles)
  {
    const auto c = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      const int a = number(c[k]), b = number(c[(k + 1) % 3]);
      around.column[next[a]++] = b;
      around.column[next[b]++] = a;
    }
  }
  return around;
}

// The region the edit changes: its triangles; the points that hold it (those on an edge shared
// with a triangle outside, along its outer edge and around its holes: the field is fixed
// there); and the points it changes: the rest, the inside and the stretches along the domain's
// edge, where the fill is free (its natural boundary condition) so that the edit fades out along
// the domain's edge as well.
struct Region
{
  std::vector<Id> triangles, fixed, interior;
};

bool MakeRegion(const TriangleMesh& mesh, std::vector<Id> triangles, Region& region)
{
  TriangleMarks inRegion(mesh);
  for (Id t : triangles)
  {
    inRegion.Insert(t);
  }
  // Each point's role, kept per thread over the mesh's points and put back to 0 before
  // returning: 0 not seen, 1 in the region, 2 fixed.
  static thread_local std::vector<char> role;
  if (role.size() < static_cast<std::size_t>(mesh.NumberOfPoints()))
  {
    role.assign(mesh.NumberOfPoints(), 0);
  }
  std::vector<Id> all;
  auto see = [&](Id p, char as) {
    if (role[p] == 0)
    {
      all.push_back(p);
    }
    role[p] = std::max(role[p], as);
  };
  for (Id t : triangles)
  {
    const auto p = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      const Id n = mesh.Neighbor(t, k);
      const char as = n >= 0 && !inRegion.Contains(n) ? 2 : 1;
      see(p[k], as);
      see(p[(k + 1) % 3], as);
    }
  }
  region.fixed.clear();
  region.interior.clear();
  for (Id p : all)
  {
    (role[p] == 2 ? region.fixed : region.interior).push_back(p);
    role[p] = 0;
  }
  if (region.fixed.empty())
  {
    return false; // nothing holds it: it covers a whole connected part of the field
  }
  std::sort(region.fixed.begin(), region.fixed.end());
  std::sort(region.interior.begin(), region.interior.end());
  region.triangles = std::move(triangles);
  return !region.interior.empty();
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

// The weight of the fill at distance d from a zero the edit keeps: 0 at the zero, 1 from
// `outer` on, 1 - (1 - t^2)^3 between (t = d / outer). It is smooth across the zero itself and
// above 0 everywhere else, so that the field changes, a little, all the way in: the edit has no
// edge there, and the zero stays, moved by a small fraction of its cell at most.
double HoleWeight(double d, double outer)
{
  if (d >= outer)
  {
    return 1.0;
  }
  const double rest = 1.0 - (d / outer) * (d / outer);
  return 1.0 - rest * rest * rest;
}

// A first-order zero of the old field that the edit keeps (of another degenerate point): the
// fill has it too, and fades into the old field towards it (HoleWeight).
struct Hole
{
  double x, y;
  int sign;            ///< the zero's vector index
  double outer;        ///< where the fade around it ends
  Id triangle;         ///< the zero's triangle
};

// Where the fill and the old field are blended: each point's weight of the fill (1 in the core,
// 0 outside R and at the kept zeros) and where it lies.
struct Blend
{
  double ax, ay, bx, by; ///< the segment
  double r, R;           ///< core and outer radius
  std::vector<Hole> holes;
  double Weight(const TriangleMesh& mesh, Id p) const
  {
    const auto x = mesh.Point(p);
    double s = FillWeight(DistanceToSegment(x[0], x[1], ax, ay, bx, by), r, R);
    for (const Hole& hole : holes)
    {
      const double dx = x[0] - hole.x, dy = x[1] - hole.y;
      if (s == 0.0)
      {
        break;
      }
      if (std::abs(dx) < hole.outer && std::abs(dy) < hole.outer)
      {
        s *= HoleWeight(std::hypot(dx, dy), hole.outer);
      }
    }
    return s;
  }
};

// z^n, or conj(z)^-n for negative n: a zero of vector index n.
Complex ZeroOfIndex(Complex z, int n)
{
  Complex value(1.0, 0.0);
  for (int k = 0; k < std::abs(n); ++k)
  {
    value *= n > 0 ? z : std::conj(z);
  }
  return value;
}

// Refills the region with w = g h, h having a zero of vector index `order` at (qx, qy) and one
// like each kept zero at its place; g matches w / h on the fixed points and is the exponential
// of a harmonic fill of log|g| + i arg g (so g has no zero, and w no zero but h's). Returns false
// when w / h vanishes on a fixed point or winds around zero.
//
// arg g is unwrapped breadth-first across the region, but not through the strip within `strip`
// of the segment, which holds the edited zeros: around each kept zero w and h wind alike, and
// around the strip the edited zeros sum to `order`, so that gives one value per point (checked
// on every edge), the same as unwrapping along the region's edge.
//
// Outside the blend's core the result is w_old (w_fill / w_old)^s, s the fill's weight: no zero
// where the old field has none, w_fill where s = 1, w_old where s = 0. The power takes the
// ratio's phase unwrapped from the fixed points, where the ratio is 1.
bool FillWithoutZeros(const TriangleMesh& mesh, const Region& region, double* u, double* v,
  int order, double qx, double qy, const Blend& blend, double strip, LaplacianWeights weights)
{
  // Scratch arrays over the mesh's points, kept per thread between edits: only the region's
  // entries are written and read, so they need no clearing (and fresh zeroed memory for a large
  // mesh costs more than the edit).
  static thread_local std::vector<double> phase, logMagnitude;
  static thread_local std::vector<int> localOf;
  const Id n = mesh.NumberOfPoints();
  if (static_cast<Id>(phase.size()) < n)
  {
    phase.resize(n);
    logMagnitude.resize(n);
    localOf.resize(n);
  }
  // The region's points numbered 0, 1, ...: the fixed ones first, then the interior; everything
  // below is a plain array over that numbering.
  const int fixedCount = static_cast<int>(region.fixed.size());
  const int m = fixedCount + static_cast<int>(region.interior.size());
  std::vector<Id> ids(region.fixed);
  ids.insert(ids.end(), region.interior.begin(), region.interior.end());
  for (int k = 0; k < m; ++k)
  {
    localOf[ids[k]] = k;
  }
  const Neighbours around =
    NeighboursAlong(mesh, region.triangles, m, [&](Id p) { return localOf[p]; });
  // h, g = w / h (its angle and magnitude) and whether a point is in the strip.
  std::vector<Complex> hAt(m);
  std::vector<double> angle(m), magnitude(m);
  std::vector<char> inStrip(m);
  for (int k = 0; k < m; ++k)
  {
    const auto x = mesh.Point(ids[k]);
    Complex value = ZeroOfIndex(Complex(x[0] - qx, x[1] - qy), order);
    for (const Hole& hole : blend.holes)
    {
      value *= ZeroOfIndex(Complex(x[0] - hole.x, x[1] - hole.y), hole.sign);
    }
    hAt[k] = value;
    const Complex g = Complex(u[ids[k]], v[ids[k]]) / value;
    angle[k] = std::arg(g);
    magnitude[k] = std::abs(g);
    inStrip[k] = DistanceToSegment(x[0], x[1], blend.ax, blend.ay, blend.bx, blend.by) < strip;
  }
  // arg g unwrapped: first around the strip, from one fixed point; then, if some fixed points
  // are cut off from it (the strip reaches the domain's edge), through the strip as well.
  std::vector<double> unwrapped(m);
  std::vector<char> known(m, 0);
  int knownCount = 0;
  std::vector<int> front, next;
  for (int k = 0; k < fixedCount; ++k)
  {
    if (!inStrip[k])
    {
      unwrapped[k] = angle[k];
      known[k] = 1;
      ++knownCount;
      front.push_back(k);
      break;
    }
  }
  for (int pass = 0; pass < 2 && knownCount < m; ++pass)
  {
    if (pass == 1)
    {
      front.clear();
      for (int k = 0; k < m; ++k)
      {
        if (known[k])
        {
          front.push_back(k);
        }
      }
    }
    while (!front.empty())
    {
      next.clear();
      for (int p : front)
      {
        for (int q : around(p))
        {
          if (known[q] || (pass == 0 && inStrip[q]))
          {
            continue;
          }
          unwrapped[q] = unwrapped[p] + std::remainder(angle[q] - angle[p], 2.0 * Pi);
          known[q] = 1;
          ++knownCount;
          next.push_back(q);
        }
      }
      front.swap(next);
    }
    if (std::all_of(known.begin(), known.begin() + fixedCount, [](char k) { return k != 0; }))
    {
      break;
    }
  }
  for (int p = 0; p < m; ++p)
  {
    if (!known[p] || inStrip[p])
    {
      continue;
    }
    for (int q : around(p))
    {
      if (known[q] && !inStrip[q] &&
        std::abs(unwrapped[q] - unwrapped[p] - std::remainder(angle[q] - angle[p], 2.0 * Pi)) >
          1.0)
      {
        return false; // winds around zero: the zeros inside do not sum to what h has there
      }
    }
  }
  for (int k = 0; k < m; ++k)
  {
    const bool usable = magnitude[k] > 0.0 && std::isfinite(magnitude[k]);
    if (k < fixedCount && (!known[k] || !usable))
    {
      return false;
    }
    // Inside, a start for the solver: the old field's own values where they are defined.
    phase[ids[k]] = known[k] ? unwrapped[k] : 0.0;
    logMagnitude[ids[k]] = usable ? std::log(magnitude[k]) : 0.0;
  }
  SmoothingOptions options;
  options.weights = weights;
  // Every triangle around an interior point belongs to the region.
  if (!SmoothRegion(mesh, region.interior, { phase.data(), logMagnitude.data() }, options,
        &region.triangles)
         .empty())
  {
    return false;
  }
  // log(w_fill / w_old) at the blended points (those with s < 1), its phase unwrapped
  // breadth-first over them and the fixed points, where the ratio is 1: one start per connected
  // part, a fixed point where the part has one (phase 0), so that every edge inside a part is
  // unwrapped alike; several fixed stretches of one part (the region cut by the domain's edge)
  // may then be whole turns apart, which the blend turns through smoothly. Not through the core,
  // where the ratio has the edited zeros' poles.
  std::vector<double> weight(m, 1.0), ratioAngle(m, 0.0), ratioPhase(m);
  std::vector<Complex> ratio(m, Complex(1.0, 0.0)), logRatio(m);
  std::vector<char> blended(m, 0), reached(m, 0);
  for (int k = fixedCount; k < m; ++k)
  {
    weight[k] = blend.Weight(mesh, ids[k]);
    if (weight[k] < 1.0)
    {
      const Id p = ids[k];
      blended[k] = 1;
      ratio[k] = std::polar(std::exp(logMagnitude[p]), phase[p]) * hAt[k] / Complex(u[p], v[p]);
      ratioAngle[k] = std::arg(ratio[k]);
    }
  }
  auto usableRatio = [&](int k) {
    const double r = std::abs(ratio[k]);
    return r > 0.0 && std::isfinite(r);
  };
  auto unwrapFrom = [&](int seed, double seedPhase) {
    ratioPhase[seed] = seedPhase;
    reached[seed] = 1;
    front.assign(1, seed);
    while (!front.empty())
    {
      next.clear();
      for (int p : front)
      {
        for (int q : around(p))
        {
          if (!blended[q] && q >= fixedCount)
          {
            continue; // the core
          }
          if (!usableRatio(q))
          {
            return false; // the old field vanishes where it is blended
          }
          const double unwrappedPhase =
            ratioPhase[p] + std::remainder(ratioAngle[q] - ratioAngle[p], 2.0 * Pi);
          if (reached[q])
          {
            if (std::abs(ratioPhase[q] - unwrappedPhase) > 1.0)
            {
              return false; // the ratio winds around a loop of blended points
            }
            continue;
          }
          ratioPhase[q] = unwrappedPhase;
          reached[q] = 1;
          if (blended[q])
          {
            logRatio[q] = Complex(std::log(std::abs(ratio[q])), unwrappedPhase);
          }
          next.push_back(q);
        }
      }
      front.swap(next);
    }
    return true;
  };
  for (int k = 0; k < fixedCount; ++k)
  {
    if (!reached[k] && !unwrapFrom(k, 0.0))
    {
      return false;
    }
  }
  for (int k = fixedCount; k < m; ++k)
  {
    if (blended[k] && !reached[k])
    {
      if (!usableRatio(k))
      {
        return false;
      }
      logRatio[k] = std::log(ratio[k]);
      if (!unwrapFrom(k, ratioAngle[k]))
      {
        return false;
      }
    }
  }
  for (int k = fixedCount; k < m; ++k)
  {
    const Id p = ids[k];
    if (!blended[k])
    {
      const Complex w = std::polar(std::exp(logMagnitude[p]), phase[p]) * hAt[k];
      u[p] = w.real();
      v[p] = w.imag();
    }
    else if (weight[k] > 0.0)
    {
      const Complex w = Complex(u[p], v[p]) * std::exp(weight[k] * logRatio[k]);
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

bool IsMine(const DegeneratePoint& p, const std::vector<const DegeneratePoint*>& mine)
{
  for (const DegeneratePoint* m : mine)
  {
    if (Same(p, *m))
    {
      return true;
    }
  }
  return false;
}

// Whether a degenerate point other than the given ones lies in one of the (sorted) triangles.
bool OtherInside(const std::vector<DegeneratePoint>& all,
  const std::vector<const DegeneratePoint*>& mine, const std::vector<Id>& triangles)
{
  for (const DegeneratePoint& p : all)
  {
    if (!IsMine(p, mine) && std::binary_search(triangles.begin(), triangles.end(), p.triangle))
    {
      return true;
    }
  }
  return false;
}

// The zeros of the old field in the given triangles: the first-order zeros of the edited points
// (in one's triangle, or nearest to one of them among all the degenerate points: a merged
// point's zeros are around it) in `own`, the others as holes (fade unset), each with the point
// it belongs to. Returns false if the triangles hold part of a degenerate region (w = 0 along an
// edge), which a fill cannot keep.
bool FindZeros(const TriangleMesh& mesh, const double* u, const double* v,
  const std::vector<Id>& triangles, const std::vector<DegeneratePoint>& all,
  const std::vector<const DegeneratePoint*>& mine, std::vector<FirstOrderZero>& own,
  std::vector<Hole>& holes, std::vector<const DegeneratePoint*>& owners)
{
  own.clear();
  holes.clear();
  owners.clear();
  auto nearest = [&](double x, double y) {
    const DegeneratePoint* found = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const DegeneratePoint& p : all)
    {
      const double d = std::hypot(p.x - x, p.y - y);
      if (d < best)
      {
        best = d;
        found = &p;
      }
    }
    for (const DegeneratePoint* m : mine)
    {
      if (std::hypot(m->x - x, m->y - y) < best)
      {
        return m;
      }
    }
    return found;
  };
  std::vector<FirstOrderZero> zeros;
  std::vector<Id> zeroTriangles;
  for (Id t : triangles)
  {
    FindFirstOrderZeros(mesh, u, v, t, t + 1, zeros, zeroTriangles);
  }
  for (const FirstOrderZero& z : zeros)
  {
    bool isOwn = false;
    for (const DegeneratePoint* m : mine)
    {
      isOwn = isOwn || m->triangle == z.triangle;
    }
    const DegeneratePoint* owner = nearest(z.x, z.y);
    if (isOwn || !owner || IsMine(*owner, mine))
    {
      own.push_back(z);
    }
    else
    {
      holes.push_back({ z.x, z.y, z.sign, 0.0, z.triangle });
      owners.push_back(owner);
    }
  }
  return zeroTriangles.empty();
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
  // (The numbers over the mesh's points, kept per thread: -1 for a point not numbered, and put
  // back to -1 before returning.)
  static thread_local std::vector<int> local;
  if (local.size() < static_cast<std::size_t>(mesh.NumberOfPoints()))
  {
    local.assign(mesh.NumberOfPoints(), -1);
  }
  std::vector<Id> ids;
  for (Id t : triangles)
  {
    for (Id p : mesh.Triangle(t))
    {
      if (local[p] < 0)
      {
        local[p] = static_cast<int>(ids.size());
        ids.push_back(p);
      }
    }
  }
  const std::size_t n = ids.size();
  const Neighbours around = NeighboursAlong(
    mesh, triangles, static_cast<int>(n), [&](Id p) { return local[p]; });
  for (Id p : ids)
  {
    local[p] = -1;
  }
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
  // (Both angles are in [-pi, pi], so one turn brings their difference into [-pi, pi]: cheaper
  // than std::remainder, which this is the most called part of an edit.)
  auto change = [&](int a, int b) {
    const double d = std::abs(angle[a] - angle[b]);
    return 0.5 * (d > Pi ? 2.0 * Pi - d : d);
  };
  auto distance2 = [&](int a, int b) {
    return (x[a] - x[b]) * (x[a] - x[b]) + (y[a] - y[b]) * (y[a] - y[b]);
  };
  std::vector<double> variation(n, -1.0);
  auto variationAt = [&](int a) {
    if (variation[a] < 0.0)
    {
      double largest = 0.0;
      for (int b : around(a))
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
    for (int q : around(p))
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
        for (int b : around(a))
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
    const double d = DistanceToSegment(p.x, p.y, ax, ay, bx, by);
    if (!IsMine(p, mine) && d < distance)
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
// lengths wide where there is room. Around R, radii a few edge lengths either way are tried for
// the smoothest edge (BoundaryRoughness).
//
// First the region keeps clear of the other degenerate points, 2 edge lengths outside R, by
// narrowing the core and the band when they are near; those points and the field around them
// stay bit for bit. When no such region meets the field smoothly (the others hem it in), the
// region grows past them: the fill has each of their zeros, in place, and fades back to the old
// field within 8 edge lengths of each (less near the segment; a point too near for 3 is refused),
// so that they stay, within a fraction of a cell, and the region has no edge there. That second
// pass runs only where another point lies within reach of the tries: elsewhere it would repeat
// the first pass's tries one for one.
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
  const double band = 8.0 * h, leastBand = 3.0 * h, clearance = 2.0 * h;
  const double holeBand = 8.0 * h, leastHoleBand = 3.0 * h;
  const double hold = std::min(options.initialRadius, 1.0) * h; // a core that holds the points
  double others = 0.0;
  NearestOther(all, mine, ax, ay, bx, by, others);
  // The radius grows by half each try up to the bound. Both are finite and positive on usual
  // meshes; on one whose edges are near the doubles' range the bound overflows to infinity, and
  // r with it, and inf <= inf would try forever.
  const double largest = options.maximumRadius * h;
  const double first = std::min(largest,
    std::max({ options.initialRadius * h, 0.5 * options.minimumRadius,
      0.5 * std::hypot(bx - ax, by - ay) }));
  struct
  {
    double roughness = std::numeric_limits<double>::infinity();
    std::vector<Id> points;
    std::vector<double> u, v;
    TopologicalEditResult result;
  } roughest;
  std::vector<FirstOrderZero> own;
  std::vector<Hole> holes;
  std::vector<const DegeneratePoint*> owners;
  const bool roomBetween = std::max(others - clearance, options.minimumRadius) - leastBand >= hold;
  // The farthest from the segment any try looks (the triangles it gathers at the widest core):
  // with no other point within it, growing past them would repeat the first pass's tries.
  const double widest = std::max({ 3.0 * largest, largest + band, options.minimumRadius });
  const bool othersInReach = others <= widest + 8.0 * h + holeBand + clearance;
  for (int pass = roomBetween ? 0 : 1; pass < 2; ++pass)
  {
    const bool pastOthers = pass == 1;
    if (pastOthers && !othersInReach)
    {
      break;
    }
    double previous = 0.0, previousR = 0.0;
    for (double tried = first; tried > 0.0 && std::isfinite(tried) && tried <= largest;
         tried *= 1.5)
    {
      double r = tried, R = std::max({ 2.0 * r, r + band, options.minimumRadius });
      if (!pastOthers && R > others - clearance)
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
      const double upper =
        pastOthers ? std::max(R, 3.0 * r) : std::max(R, std::min(3.0 * r, others - clearance));
      // Every triangle the tries below look at: out to where the widest radius tried below (at
      // most R + 6 edge lengths), and the fade around the zeros there, reach; the edges looked at
      // for roughness lie within 5 edge lengths of a radius tried, nearer than that.
      const double widestTried = std::min(upper, R + 6.0 * h);
      const std::vector<Near> nearby =
        Capsule(mesh, start, ax, ay, bx, by, widestTried + std::max(holeBand + h, 5.0 * h));
      // The zeros there. The strip around the segment that holds the edited zeros (the fill's
      // phase is not unwrapped through it) and the fades keep clear of each other.
      const bool noRegion =
        FindZeros(mesh, u, v, Within(nearby, 0.0, widestTried + holeBand + h), all, mine, own,
          holes, owners);
      double strip = 1.5 * h;
      for (const FirstOrderZero& z : own)
      {
        strip = std::max(strip, DistanceToSegment(z.x, z.y, ax, ay, bx, by) + 1.5 * h);
      }
      if (!pastOthers)
      {
        holes.clear(); // the region keeps clear of them
      }
      else
      {
        const DegeneratePoint* tooNear = nullptr;
        for (std::size_t k = 0; k < holes.size() && !tooNear; ++k)
        {
          holes[k].outer = std::min(holeBand,
            DistanceToSegment(holes[k].x, holes[k].y, ax, ay, bx, by) - strip);
          if (holes[k].outer < leastHoleBand)
          {
            tooNear = owners[k];
          }
        }
        if (tooNear || !noRegion)
        {
          if (!roughest.points.empty())
          {
            break; // found on a wider try: keep what the narrower ones gave
          }
          result.why = (tooNear ? "the " + Describe(*tooNear) + " is too near"
                                : std::string("a degenerate region lies in the way")) +
            " for a smooth edit; edit it first, or choose other points";
          return result;
        }
      }
      // Where the field turns calmly enough along the edge: R or the first of R -+ 2, 4, 6 edge
      // lengths (the core narrowed to keep the band) whose roughness is at most 1.3, else the
      // least rough.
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
          const Blend b{ ax, ay, bx, by, core, candidate, holes };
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
      const std::vector<Id> triangles = Reach(mesh, start,
        [&](Id t) { return std::binary_search(within.begin(), within.end(), t); });
      if (!pastOthers && OtherInside(all, mine, triangles))
      {
        continue; // the minimum radius reaches past another point
      }
      Region region;
      if (!MakeRegion(mesh, triangles, region))
      {
        continue;
      }
      // Try, check on the piecewise-linear model, and put the values back if it did not work.
      std::vector<double> oldU, oldV;
      for (Id p : region.interior)
      {
        oldU.push_back(u[p]);
        oldV.push_back(v[p]);
      }
      const Blend blend{ ax, ay, bx, by, r, R, holes };
      if (FillWithoutZeros(mesh, region, u, v, order, qx, qy, blend, strip, options.weights))
      {
        std::vector<FirstOrderZero> zeros;
        std::vector<Id> zeroTriangles;
        for (Id t : region.triangles)
        {
          FindFirstOrderZeros(mesh, u, v, t, t + 1, zeros, zeroTriangles);
        }
        // The edge as drawn now: the new field inside against the untouched one around.
        std::vector<char> changed(mesh.NumberOfPoints(), 0);
        std::size_t changedCount = 0;
        for (std::size_t k = 0; k < region.interior.size(); ++k)
        {
          const Id p = region.interior[k];
          if (u[p] != oldU[k] || v[p] != oldV[k])
          {
            changed[p] = 1;
            ++changedCount;
          }
        }
        // The kept zeros in the region are still there: each the same sign, within a cell or so.
        bool kept = true;
        std::size_t keptInside = 0;
        for (const Hole& hole : holes)
        {
          if (!std::binary_search(region.triangles.begin(), region.triangles.end(), hole.triangle))
          {
            continue;
          }
          ++keptInside;
          auto same = std::find_if(zeros.begin(), zeros.end(), [&](const FirstOrderZero& z) {
            return z.sign == hole.sign && std::hypot(z.x - hole.x, z.y - hole.y) <= 1.5 * h;
          });
          if (same == zeros.end())
          {
            kept = false;
            break;
          }
          zeros.erase(same);
        }
        const double roughness = kept && zeroTriangles.empty() && accept(zeros)
          ? BoundaryRoughness(mesh, u, v, Within(nearby, 0.0, R + 5.0 * h),
              [&](Id p) { return changed[p] != 0; })
          : std::numeric_limits<double>::infinity();
        if (std::isfinite(roughness) && roughness < roughest.roughness)
        {
          // The smoothest edit so far, kept in case no region is smooth enough.
          roughest.roughness = roughness;
          roughest.points = region.interior;
          roughest.u.clear();
          roughest.v.clear();
          for (Id p : region.interior)
          {
            roughest.u.push_back(u[p]);
            roughest.v.push_back(v[p]);
          }
          roughest.result.regionTriangles = region.triangles.size();
          roughest.result.regionPoints = changedCount;
          roughest.result.radius = r;
          roughest.result.outerRadius = R;
          roughest.result.roughness = roughness;
          roughest.result.keptInside = keptInside;
        }
        if (roughness <= smoothEnough)
        {
          result.regionTriangles = region.triangles.size();
          result.regionPoints = changedCount;
          result.radius = r;
          result.outerRadius = R;
          result.roughness = roughness;
          result.keptInside = keptInside;
          return result;
        }
        if (!std::isfinite(roughness))
        {
          lastWhy = "the refilled field kept unwanted degenerate points in every region tried";
        }
      }
      for (std::size_t k = 0; k < region.interior.size(); ++k)
      {
        u[region.interior[k]] = oldU[k];
        v[region.interior[k]] = oldV[k];
      }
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
