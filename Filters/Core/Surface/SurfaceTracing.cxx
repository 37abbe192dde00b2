#include "SurfaceTracing.h"

#include "Separatrices.h"
#include "TriangleMesh.h"
#include "detail/PointHash.h"
#include "detail/TriangleIndex.h"
#include "detail/Vector3.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace tfd
{

namespace
{
using Id = SurfaceMesh::Id;
using Vector = SurfaceMesh::Vector;
using detail::Sub;
using detail::Dot;

double Distance(const Vector& a, const Vector& b)
{
  const Vector d = Sub(a, b);
  return std::sqrt(Dot(d, d));
}

// Distance from c to the segment a-b in 3D.
double SegmentDistance(const Vector& a, const Vector& b, const Vector& c)
{
  const Vector e = Sub(b, a);
  const double len2 = Dot(e, e);
  const double s = len2 > 0.0 ? std::clamp(Dot(Sub(c, a), e) / len2, 0.0, 1.0) : 0.0;
  return Distance({ a[0] + s * e[0], a[1] + s * e[1], a[2] + s * e[2] }, c);
}

// 3D cells of points: the key of the cell holding q.
unsigned long long CellKey3(long long i, long long j, long long k)
{
  return static_cast<unsigned long long>(i) * 73856093ULL ^
    static_cast<unsigned long long>(j) * 19349663ULL ^ static_cast<unsigned long long>(k) * 83492791ULL;
}
unsigned long long CellKey3(const Vector& q, double cell)
{
  return CellKey3(static_cast<long long>(std::floor(q[0] / cell)),
    static_cast<long long>(std::floor(q[1] / cell)), static_cast<long long>(std::floor(q[2] / cell)));
}
// The bit of a cell key in SurfaceStops::Occupied (65536 bits).
std::size_t OccupiedBit(unsigned long long key)
{
  return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> 48);
}

} // namespace

SurfaceEigenvectors::SurfaceEigenvectors(
  const SurfaceTransport& transport, const SurfaceField& field)
  : Transport(transport)
  , Field(field)
{
  const SurfaceMesh& mesh = transport.Mesh();
  const Id nt = mesh.NumberOfTriangles();
  this->Corners.resize(static_cast<std::size_t>(3 * nt));
  this->Turn.resize(static_cast<std::size_t>(nt));
  this->Axes.resize(static_cast<std::size_t>(9 * nt));
  this->Values.resize(static_cast<std::size_t>(3 * nt));
  for (Id t = 0; t < nt; ++t)
  {
    const auto p = mesh.Triangle(t);
    const Vector origin = mesh.Point(p[0]);
    Vector x = Sub(mesh.Point(p[1]), origin);
    const double length = std::sqrt(Dot(x, x));
    for (double& c : x)
    {
      c /= length;
    }
    const Vector n = mesh.TriangleNormal(t);
    const Vector y = { n[1] * x[2] - n[2] * x[1], n[2] * x[0] - n[0] * x[2],
      n[0] * x[1] - n[1] * x[0] };
    std::copy(origin.begin(), origin.end(), this->Axes.begin() + 9 * t);
    std::copy(x.begin(), x.end(), this->Axes.begin() + 9 * t + 3);
    std::copy(y.begin(), y.end(), this->Axes.begin() + 9 * t + 6);
    const Vector b = Sub(mesh.Point(p[1]), origin), c = Sub(mesh.Point(p[2]), origin);
    this->Corners[3 * t] = Dot(b, x);
    this->Corners[3 * t + 1] = Dot(c, x);
    this->Corners[3 * t + 2] = Dot(c, y);
    this->Turn[t] = mesh.EdgeAngle(t, 0);
    std::complex<double> w[3];
    transport.CornerValues(field.u.data(), field.v.data(), t, w);
    // From corner 0's frame to the triangle's plane: edge 01 is at polar angle Turn there.
    const std::complex<double> turn = std::polar(1.0, -2.0 * this->Turn[t]);
    for (int k = 0; k < 3; ++k)
    {
      this->Values[3 * t + k] = w[k] * turn;
    }
  }
}

void SurfaceEigenvectors::Frame(Id t, Vector& origin, Vector& x, Vector& y) const
{
  const double* a = &this->Axes[9 * t];
  origin = { a[0], a[1], a[2] };
  x = { a[3], a[4], a[5] };
  y = { a[6], a[7], a[8] };
}

std::complex<double> SurfaceEigenvectors::Deviator(const SurfaceLocation& at) const
{
  const double* c = &this->Corners[3 * at.triangle];
  const double l2 = at.y / c[2], l1 = (at.x - c[1] * l2) / c[0], l0 = 1.0 - l1 - l2;
  const std::complex<double>* w = &this->Values[3 * at.triangle];
  return l0 * w[0] + l1 * w[1] + l2 * w[2];
}

bool SurfaceEigenvectors::Direction(const SurfaceLocation& at, EigenFamily family,
  const double reference[2], double direction[2]) const
{
  const std::complex<double> w = this->Deviator(at);
  if (!(std::abs(w) > 0.0))
  {
    return false;
  }
  // The half angle of w without trigonometry: (|w| + a, b) and (b, |w| - a) both point along
  // 0.5 arg(w) (up to sign); take the one that does not cancel.
  const double a = w.real(), b = w.imag(), r = std::abs(w);
  double hx = a >= 0.0 ? r + a : b, hy = a >= 0.0 ? b : r - a;
  const double hl = std::sqrt(hx * hx + hy * hy);
  hx /= hl;
  hy /= hl;
  direction[0] = family == EigenFamily::Minor ? -hy : hx;
  direction[1] = family == EigenFamily::Minor ? hx : hy;
  if (direction[0] * reference[0] + direction[1] * reference[1] < 0.0)
  {
    direction[0] = -direction[0];
    direction[1] = -direction[1];
  }
  return true;
}

Vector SurfaceEigenvectors::Point(const SurfaceLocation& at) const
{
  Vector origin, x, y;
  this->Frame(at.triangle, origin, x, y);
  return { origin[0] + at.x * x[0] + at.y * y[0], origin[1] + at.x * x[1] + at.y * y[1],
    origin[2] + at.x * x[2] + at.y * y[2] };
}

SurfaceLocation SurfaceEigenvectors::At(Id t, const std::array<double, 3>& l) const
{
  const double* c = &this->Corners[3 * t];
  return { t, l[1] * c[0] + l[2] * c[1], l[2] * c[2] };
}

Vector SurfaceEigenvectors::ToWorld(Id t, const double d[2]) const
{
  Vector origin, x, y;
  this->Frame(t, origin, x, y);
  return { d[0] * x[0] + d[1] * y[0], d[0] * x[1] + d[1] * y[1], d[0] * x[2] + d[1] * y[2] };
}

void SurfaceEigenvectors::FromWorld(Id t, const Vector& v, double d[2]) const
{
  Vector origin, x, y;
  this->Frame(t, origin, x, y);
  d[0] = Dot(v, x);
  d[1] = Dot(v, y);
}

double SurfaceEigenvectors::Walk(
  SurfaceLocation& at, double d[2], double length, bool& boundary) const
{
  boundary = false;
  const double* c = &this->Corners[3 * at.triangle];
  const double P[3][2] = { { 0.0, 0.0 }, { c[0], 0.0 }, { c[1], c[2] } };
  // The first edge the ray leaves through: edge k's outward normal is (e_y, -e_x) (the corners
  // are counterclockwise).
  int exit = -1;
  double s = length;
  for (int k = 0; k < 3; ++k)
  {
    const double ex = P[(k + 1) % 3][0] - P[k][0], ey = P[(k + 1) % 3][1] - P[k][1];
    const double rate = d[0] * ey - d[1] * ex;
    if (rate > 0.0)
    {
      const double inside = -((at.x - P[k][0]) * ey - (at.y - P[k][1]) * ex);
      const double sk = std::max(0.0, inside / rate);
      if (sk < s)
      {
        s = sk;
        exit = k;
      }
    }
  }
  at.x += s * d[0];
  at.y += s * d[1];
  if (exit < 0)
  {
    return s;
  }
  const SurfaceMesh& mesh = this->Mesh();
  const Id n = mesh.Neighbor(at.triangle, exit);
  if (n < 0)
  {
    boundary = true;
    return s;
  }
  // Across the shared edge: the same fraction along it, the same angle to it.
  const double ex = P[(exit + 1) % 3][0] - P[exit][0], ey = P[(exit + 1) % 3][1] - P[exit][1];
  const double len = std::sqrt(ex * ex + ey * ey);
  const double lambda =
    std::clamp(((at.x - P[exit][0]) * ex + (at.y - P[exit][1]) * ey) / (len * len), 0.0, 1.0);
  const double along = (d[0] * ex + d[1] * ey) / len, across = (ex * d[1] - ey * d[0]) / len;
  const int k = mesh.NeighborEdge(at.triangle, exit);
  const double* m = &this->Corners[3 * n];
  const double Q[3][2] = { { 0.0, 0.0 }, { m[0], 0.0 }, { m[1], m[2] } };
  const double* q0 = Q[k];
  const double* q1 = Q[(k + 1) % 3];
  const double fx = q0[0] - q1[0], fy = q0[1] - q1[1]; // n's edge, reversed: t's edge direction
  const double flen = std::sqrt(fx * fx + fy * fy);
  const double ux = fx / flen, uy = fy / flen;
  at = { n, q1[0] + lambda * fx, q1[1] + lambda * fy };
  d[0] = along * ux - across * uy;
  d[1] = along * uy + across * ux;
  return s;
}

bool SurfaceEigenvectors::WalkFar(SurfaceLocation& at, double d[2], double length) const
{
  double left = length;
  for (int crossings = 0; left > 0.0 && crossings < 100000; ++crossings)
  {
    bool boundary;
    left -= this->Walk(at, d, left, boundary);
    if (boundary)
    {
      return false;
    }
  }
  return left <= 0.0;
}

SurfaceStops::SurfaceStops(std::vector<Vector> points, std::vector<Id> triangles, double cell)
  : Points_(std::move(points))
  , Triangles_(std::move(triangles))
  , Cell(cell > 0.0 ? cell : 1.0)
{
  this->Occupied.assign(1024, 0ULL);
  for (std::size_t k = 0; k < this->Points_.size(); ++k)
  {
    const unsigned long long key = CellKey3(this->Points_[k], this->Cell);
    this->Cells.push_back({ key, k });
    this->Occupied[OccupiedBit(key) / 64] |= 1ULL << (OccupiedBit(key) % 64);
  }
  std::sort(this->Cells.begin(), this->Cells.end());
}

std::size_t SurfaceStops::FirstNear(const Vector& q, double radius, std::size_t skip) const
{
  std::size_t best = None;
  if (this->Cells.empty())
  {
    return best;
  }
  // Only the cells the ball touches: two per axis most often, three at most (radius <= cell).
  long long lo[3], hi[3];
  for (int a = 0; a < 3; ++a)
  {
    lo[a] = static_cast<long long>(std::floor((q[a] - radius) / this->Cell));
    hi[a] = static_cast<long long>(std::floor((q[a] + radius) / this->Cell));
  }
  for (long long k = lo[2]; k <= hi[2]; ++k)
  {
    for (long long j = lo[1]; j <= hi[1]; ++j)
    {
      for (long long i = lo[0]; i <= hi[0]; ++i)
      {
        const unsigned long long key = CellKey3(i, j, k);
        const std::size_t bit = OccupiedBit(key);
        if (!(this->Occupied[bit / 64] >> (bit % 64) & 1ULL))
        {
          continue;
        }
        auto it = std::lower_bound(
          this->Cells.begin(), this->Cells.end(), std::make_pair(key, std::size_t(0)));
        for (; it != this->Cells.end() && it->first == key; ++it)
        {
          if (it->second < best && it->second != skip &&
            Distance(this->Points_[it->second], q) < radius)
          {
            best = it->second;
          }
        }
      }
    }
  }
  return best;
}

SurfaceTrace TraceSurfaceHyperstreamline(const SurfaceEigenvectors& field, SurfaceLocation at,
  const double initial[2], const TraceOptions& options, const SurfaceStops& stops,
  std::size_t seedStop, const std::function<bool(const Vector&)>& tooClose)
{
  const SurfaceMesh& mesh = field.Mesh();
  const double h = options.stepSize * mesh.TypicalEdgeLength();
  const double stopRadius = options.stopRadius * mesh.TypicalEdgeLength();
  const double maxLength =
    options.maximumLength > 0.0 ? options.maximumLength : 4.0 * mesh.BoundingDiagonal();
  SurfaceTrace trace;
  const Vector start = field.Point(at);
  auto push = [&](const Vector& q, Id t)
  {
    trace.xyz.insert(trace.xyz.end(), q.begin(), q.end());
    trace.triangles.push_back(t);
  };
  push(start, at.triangle);
  double dir[2];
  if (!field.Direction(at, options.family, initial, dir))
  {
    trace.end = Termination::VanishingField;
    return trace;
  }
  int stalled = 0;
  Vector last = start;
  for (int step = 0;; ++step)
  {
    if (step >= options.maximumSteps)
    {
      trace.end = Termination::MaximumSteps;
      return trace;
    }
    // Midpoint rule in the triangle's linear field, the step cut where it would leave the
    // triangle (so that the midpoint is the segment's).
    bool boundary;
    SurfaceLocation probe = at;
    double ahead[2] = { dir[0], dir[1] };
    const double length = field.Walk(probe, ahead, h, boundary);
    const SurfaceLocation mid = { at.triangle, at.x + 0.5 * length * dir[0],
      at.y + 0.5 * length * dir[1] };
    double next[2];
    if (!field.Direction(mid, options.family, dir, next))
    {
      trace.end = Termination::VanishingField;
      return trace;
    }
    const Vector from = last;
    const double gone = field.Walk(at, next, std::max(length, 1e-6 * h), boundary);
    dir[0] = next[0];
    dir[1] = next[1];
    stalled = gone > 1e-9 * h ? 0 : stalled + 1;
    if (stalled > 8)
    {
      trace.end = Termination::MaximumSteps; // caught in a corner where the field turns back
      return trace;
    }
    const Vector q = field.Point(at);
    last = q;
    if (tooClose && tooClose(q))
    {
      trace.end = Termination::TooClose;
      return trace;
    }
    if (trace.length > 4.0 * h && SegmentDistance(from, q, start) < 0.5 * h)
    {
      push(start, trace.triangles.front());
      trace.length += gone;
      trace.end = Termination::Closed;
      return trace;
    }
    push(q, at.triangle);
    trace.length += gone;
    if (boundary)
    {
      trace.end = Termination::Boundary;
      return trace;
    }
    const std::size_t s = stops.Points().empty()
      ? SurfaceStops::None
      : stops.FirstNear(
          q, stopRadius, trace.length < 2.0 * stopRadius ? seedStop : SurfaceStops::None);
    if (s != SurfaceStops::None)
    {
      const Vector& stop = stops.Points()[s];
      if (tooClose && tooClose(stop))
      {
        trace.end = Termination::TooClose;
        return trace;
      }
      push(stop, stops.Triangles()[s]);
      trace.length += Distance(stop, q);
      trace.end = Termination::DegeneratePoint;
      return trace;
    }
    if (trace.length >= maxLength)
    {
      trace.end = Termination::MaximumLength;
      return trace;
    }
  }
}

namespace
{
// The linear field of triangle t in its plane as a gradient {a, b, c, d} (Separatrices.h), from
// a one-triangle planar mesh of its unfolded corners.
std::array<double, 4> TriangleGradient(const SurfaceEigenvectors& field, Id t)
{
  Vector origin, x, y;
  field.Frame(t, origin, x, y);
  const auto p = field.Mesh().Triangle(t);
  std::vector<double> xy;
  double u[3], v[3];
  for (int k = 0; k < 3; ++k)
  {
    const Vector d = Sub(field.Mesh().Point(p[k]), origin);
    xy.insert(xy.end(), { Dot(d, x), Dot(d, y) });
    std::array<double, 3> l = { 0.0, 0.0, 0.0 };
    l[k] = 1.0;
    const std::complex<double> w = field.Deviator(field.At(t, l));
    u[k] = w.real();
    v[k] = w.imag();
  }
  const TriangleMesh one = TriangleMesh::FromTriangles(xy, { 0, 1, 2 }, true);
  return LinearField(one, u, v, 0);
}
} // namespace

std::vector<SurfaceSeparatrix> TraceSurfaceSeparatrices(const SurfaceEigenvectors& field,
  const std::vector<SurfaceDegeneratePoint>& points, bool major, bool minor,
  const TraceOptions& options)
{
  const SurfaceMesh& mesh = field.Mesh();
  const double h = mesh.TypicalEdgeLength();
  std::vector<Vector> xyz;
  std::vector<Id> triangles;
  for (const SurfaceDegeneratePoint& p : points)
  {
    xyz.push_back({ p.x, p.y, p.z });
    triangles.push_back(p.triangle);
  }
  const SurfaceStops stops(xyz, triangles, std::max(options.stopRadius, 1e-3) * h);
  std::vector<SurfaceSeparatrix> out;
  for (int f = 0; f < 2; ++f)
  {
    if ((f == 0 && !major) || (f == 1 && !minor))
    {
      continue;
    }
    TraceOptions o = options;
    o.family = f == 0 ? EigenFamily::Major : EigenFamily::Minor;
    for (std::size_t s = 0; s < points.size(); ++s)
    {
      const SurfaceDegeneratePoint& p = points[s];
      if (!HasSeparatrices(p.type))
      {
        continue;
      }
      const SurfaceLocation centre = field.At(p.triangle, p.barycentric);
      const bool firstOrder =
        p.type == DegenerateType::Wedge || p.type == DegenerateType::Trisector;
      const double eps = (firstOrder ? 0.05 : RadialSeparatrixRadius) * h;
      // Where a ray at angle theta of the point's triangle ends, eps out, and its direction there.
      auto ray = [&](double theta, SurfaceLocation& at, double d[2])
      {
        at = centre;
        d[0] = std::cos(theta);
        d[1] = std::sin(theta);
        return field.WalkFar(at, d, eps);
      };
      std::vector<double> rays;
      if (firstOrder)
      {
        rays = SeparatrixAngles(TriangleGradient(field, p.triangle), o.family);
      }
      else
      {
        // Radial where the deviator turned by the ray's direction is real: its imaginary part
        // changes sign, its real part says major (along the ray) or minor (across it).
        auto turned = [&](double theta)
        {
          SurfaceLocation at;
          double d[2];
          if (!ray(theta, at, d))
          {
            return std::complex<double>(std::numeric_limits<double>::quiet_NaN(), 0.0);
          }
          return field.Deviator(at) * std::polar(1.0, -2.0 * std::atan2(d[1], d[0]));
        };
        const std::vector<double> roots = SignChangeRoots(
          [&](double theta)
          {
            const std::complex<double> w = turned(theta);
            return std::isnan(w.real()) ? w.real() : w.imag();
          },
          2.0 * detail::SurfacePi, 720);
        for (double root : roots)
        {
          const double re = turned(root).real();
          if (re != 0.0 && (re > 0.0) == (o.family == EigenFamily::Major))
          {
            rays.push_back(root);
          }
        }
      }
      for (double angle : rays)
      {
        SurfaceLocation at;
        double d[2];
        SurfaceSeparatrix sep;
        sep.seed = s;
        sep.family = o.family;
        if (!ray(angle, at, d))
        {
          continue; // the ray leaves the surface before it starts
        }
        sep.trace = TraceSurfaceHyperstreamline(field, at, d, o, stops, s);
        sep.trace.xyz.insert(sep.trace.xyz.begin(), { p.x, p.y, p.z });
        sep.trace.triangles.insert(sep.trace.triangles.begin(), p.triangle);
        sep.trace.length += eps;
        out.push_back(std::move(sep));
      }
    }
  }
  return out;
}

std::vector<SurfaceTrace> EvenlySpacedSurfaceHyperstreamlines(const SurfaceEigenvectors& field,
  double separation, double test, const TraceOptions& options, const SurfaceStops& stops)
{
  std::vector<SurfaceTrace> lines;
  if (!(separation > 0.0) || !(test > 0.0))
  {
    return lines;
  }
  test = std::min(test, separation);
  const SurfaceMesh& mesh = field.Mesh();
  // Cells of twice the test distance: a test visits at most eight of them.
  detail::PointHash accepted(2.0 * test);
  const std::function<bool(const Vector&)> tooClose = [&](const Vector& q)
  { return accepted.Near(q, test); };
  // A whole line through a seed: the backward half reversed, then the forward half.
  auto traceBoth = [&](const SurfaceLocation& seed)
  {
    SurfaceTrace line;
    const double any[2] = { 1.0, 1e-7 };
    double d[2];
    if (!field.Direction(seed, options.family, any, d))
    {
      return line;
    }
    const double back[2] = { -d[0], -d[1] };
    SurfaceTrace forward =
      TraceSurfaceHyperstreamline(field, seed, d, options, stops, SurfaceStops::None, tooClose);
    if (forward.end == Termination::Closed)
    {
      return forward;
    }
    SurfaceTrace backward =
      TraceSurfaceHyperstreamline(field, seed, back, options, stops, SurfaceStops::None, tooClose);
    const std::size_t nb = backward.triangles.size();
    for (std::size_t k = nb; k-- > 0;)
    {
      line.xyz.insert(
        line.xyz.end(), backward.xyz.begin() + 3 * k, backward.xyz.begin() + 3 * k + 3);
      line.triangles.push_back(backward.triangles[k]);
    }
    line.xyz.insert(line.xyz.end(), forward.xyz.begin() + 3, forward.xyz.end());
    line.triangles.insert(
      line.triangles.end(), forward.triangles.begin() + 1, forward.triangles.end());
    line.length = forward.length + backward.length;
    line.end = forward.end;
    return line;
  };
  // An accepted line goes into the hash as samples at most a third of the test distance apart
  // along it (its ends included), not at every step: a point within `test` of the line is then
  // within sqrt(1 + 1/64) test < 1.008 test of a sample, and the tests visit a few times fewer
  // points.
  const double sampling = test / 4.0;
  auto accept = [&](SurfaceTrace&& line)
  {
    const std::size_t n = line.triangles.size();
    Vector last = { line.xyz[0], line.xyz[1], line.xyz[2] };
    accepted.Add(last);
    for (std::size_t k = 1; k < n; ++k)
    {
      const Vector q = { line.xyz[3 * k], line.xyz[3 * k + 1], line.xyz[3 * k + 2] };
      const Vector next = k + 1 < n ? Vector{ line.xyz[3 * k + 3], line.xyz[3 * k + 4],
                                        line.xyz[3 * k + 5] }
                                    : q;
      if (k + 1 == n || Distance(next, last) > sampling)
      {
        accepted.Add(q);
        last = q;
      }
    }
    lines.push_back(std::move(line));
  };
  auto free = [&](const SurfaceLocation& at, double distance)
  { return !accepted.Near(field.Point(at), distance); };
  Id nextSeed = 0;
  std::size_t line = 0;
  while (true)
  {
    if (line == lines.size())
    {
      // The queue is empty: a new line from the next triangle centroid that is free.
      bool started = false;
      for (; !started && nextSeed < mesh.NumberOfTriangles(); ++nextSeed)
      {
        const SurfaceLocation seed = field.At(nextSeed, { 1.0 / 3.0, 1.0 / 3.0, 1.0 / 3.0 });
        if (!free(seed, separation))
        {
          continue;
        }
        SurfaceTrace t = traceBoth(seed);
        if (t.length >= separation)
        {
          accept(std::move(t));
          started = true;
        }
      }
      if (!started)
      {
        break;
      }
    }
    // Candidate seeds one separation away on either side, every half separation along the line.
    const SurfaceTrace current = lines[line];
    double along = 0.0;
    for (std::size_t k = 1; k < current.triangles.size(); ++k)
    {
      const Vector a = { current.xyz[3 * k - 3], current.xyz[3 * k - 2], current.xyz[3 * k - 1] };
      const Vector b = { current.xyz[3 * k], current.xyz[3 * k + 1], current.xyz[3 * k + 2] };
      const double len = Distance(a, b);
      along += len;
      if (along < 0.5 * separation || len == 0.0)
      {
        continue;
      }
      along = 0.0;
      // The point a, in the triangle of the segment a-b, and the segment's direction there.
      const Id t = current.triangles[k - 1];
      Vector origin, x, y;
      field.Frame(t, origin, x, y);
      const SurfaceLocation from = { t, Dot(Sub(a, origin), x), Dot(Sub(a, origin), y) };
      double d[2];
      field.FromWorld(t, Sub(b, a), d);
      const double dl = std::hypot(d[0], d[1]);
      if (!(dl > 0.0))
      {
        continue;
      }
      for (double side : { -1.0, 1.0 })
      {
        SurfaceLocation seed = from;
        double across[2] = { -side * d[1] / dl, side * d[0] / dl };
        if (!field.WalkFar(seed, across, separation) || !free(seed, 0.99 * separation))
        {
          continue;
        }
        SurfaceTrace candidate = traceBoth(seed);
        if (candidate.length >= separation)
        {
          accept(std::move(candidate));
        }
      }
    }
    ++line;
  }
  return lines;
}

} // namespace tfd
