#include "Hyperstreamlines.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace tfd
{

namespace
{
using Id = TriangleMesh::Id;

// Spatial hash of a trace's points, to notice when it runs into itself.
class PointHash
{
public:
  explicit PointHash(double cell)
    : Cell(cell)
  {
  }
  void Add(double x, double y, std::size_t index) { this->Cells[this->Key(x, y)].push_back(index); }
  // Is any point with index < maxIndex within radius of (x, y)?
  bool Near(const std::vector<double>& xy, double x, double y, double radius, std::size_t maxIndex) const
  {
    const long long cx = static_cast<long long>(std::floor(x / this->Cell));
    const long long cy = static_cast<long long>(std::floor(y / this->Cell));
    for (long long dy = -1; dy <= 1; ++dy)
    {
      for (long long dx = -1; dx <= 1; ++dx)
      {
        auto it = this->Cells.find(Pack(cx + dx, cy + dy));
        if (it == this->Cells.end())
        {
          continue;
        }
        for (std::size_t k : it->second)
        {
          if (k < maxIndex && std::hypot(xy[2 * k] - x, xy[2 * k + 1] - y) < radius)
          {
            return true;
          }
        }
      }
    }
    return false;
  }

private:
  static long long Pack(long long x, long long y) { return x * 1000003LL ^ y; }
  long long Key(double x, double y) const
  {
    return Pack(static_cast<long long>(std::floor(x / this->Cell)),
      static_cast<long long>(std::floor(y / this->Cell)));
  }
  double Cell;
  std::unordered_map<long long, std::vector<std::size_t>> Cells;
};

// Distance from c to the segment a-b.
double SegmentDistance(const double* a, const double* b, const double* c)
{
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double len2 = ex * ex + ey * ey;
  double t = len2 > 0.0 ? ((c[0] - a[0]) * ex + (c[1] - a[1]) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(a[0] + t * ex - c[0], a[1] + t * ey - c[1]);
}
} // namespace

const char* TerminationName(Termination end)
{
  switch (end)
  {
    case Termination::Boundary:
      return "boundary";
    case Termination::DegeneratePoint:
      return "degenerate-point";
    case Termination::MaximumLength:
      return "maximum-length";
    case Termination::Closed:
      return "closed";
    case Termination::Cycle:
      return "cycle";
    case Termination::VanishingField:
      return "vanishing-field";
    case Termination::MaximumSteps:
      return "maximum-steps";
    case Termination::TooClose:
      return "too-close";
  }
  return "unknown";
}

EigenvectorField::EigenvectorField(
  const TriangleMesh& mesh, const double* u, const double* v, EigenFamily family)
  : Mesh_(mesh)
  , U(u)
  , V(v)
  , Family_(family)
{
  const std::array<double, 4> b = mesh.Bounds();
  this->Diagonal_ = std::hypot(b[1] - b[0], b[3] - b[2]);
}

void EigenvectorField::Deviator(Id t, double x, double y, double& u, double& v) const
{
  const auto l = this->Mesh_.Barycentric(t, x, y);
  const auto p = this->Mesh_.Triangle(t);
  u = l[0] * this->U[p[0]] + l[1] * this->U[p[1]] + l[2] * this->U[p[2]];
  v = l[0] * this->V[p[0]] + l[1] * this->V[p[1]] + l[2] * this->V[p[2]];
}

bool EigenvectorField::Direction(
  double x, double y, const double reference[2], Id& hint, double direction[2]) const
{
  const Id t = this->Mesh_.Locate(x, y, hint);
  if (t < 0)
  {
    return false;
  }
  hint = t;
  double u, v;
  this->Deviator(t, x, y, u, v);
  const double rho = std::sqrt(u * u + v * v);
  if (!(rho > 0.0))
  {
    return false;
  }
  // The unit vector at half the deviator's angle, without cancellation (see SymmetricTensor.cxx).
  double ex = u >= 0.0 ? rho + u : v;
  double ey = u >= 0.0 ? v : rho - u;
  const double n = std::sqrt(ex * ex + ey * ey);
  ex /= n;
  ey /= n;
  if (this->Family_ == EigenFamily::Minor)
  {
    const double t0 = ex;
    ex = -ey;
    ey = t0;
  }
  if (ex * reference[0] + ey * reference[1] < 0.0)
  {
    ex = -ex;
    ey = -ey;
  }
  direction[0] = ex;
  direction[1] = ey;
  return true;
}

Trace TraceHyperstreamline(const EigenvectorField& field, double x, double y,
  const double initial[2], const TraceOptions& options,
  const std::vector<std::array<double, 2>>& stops, std::size_t seedStop,
  const std::function<bool(double, double)>& tooClose)
{
  Trace trace;
  const TriangleMesh& mesh = field.Mesh();
  const double h = options.stepSize * mesh.TypicalEdgeLength();
  const double stopRadius = options.stopRadius * mesh.TypicalEdgeLength();
  const double maxLength =
    options.maximumLength > 0.0 ? options.maximumLength : 4.0 * field.Diagonal();
  Id hint = mesh.Locate(x, y);
  double dir[2];
  trace.xy = { x, y };
  if (hint < 0)
  {
    trace.end = Termination::Boundary;
    return trace;
  }
  if (!field.Direction(x, y, initial, hint, dir))
  {
    trace.end = Termination::VanishingField;
    return trace;
  }
  PointHash visited(h);
  visited.Add(x, y, 0);
  for (int step = 0; step < options.maximumSteps; ++step)
  {
    const double px = trace.xy[trace.xy.size() - 2], py = trace.xy.back();
    double k[4][2];
    const double offsets[4] = { 0.0, 0.5, 0.5, 1.0 };
    bool inside = true, vanished = false;
    const double* reference = dir;
    for (int s = 0; s < 4 && inside && !vanished; ++s)
    {
      const double sx = px + (s ? offsets[s] * h * k[s - 1][0] : 0.0);
      const double sy = py + (s ? offsets[s] * h * k[s - 1][1] : 0.0);
      Id stageHint = hint;
      if (mesh.Locate(sx, sy, stageHint) < 0)
      {
        inside = false;
        break;
      }
      if (!field.Direction(sx, sy, reference, stageHint, k[s]))
      {
        vanished = true;
        break;
      }
      reference = k[s];
    }
    if (vanished)
    {
      trace.end = Termination::VanishingField;
      return trace;
    }
    double nx, ny;
    if (inside)
    {
      const double mx = (k[0][0] + 2.0 * k[1][0] + 2.0 * k[2][0] + k[3][0]) / 6.0;
      const double my = (k[0][1] + 2.0 * k[1][1] + 2.0 * k[2][1] + k[3][1]) / 6.0;
      nx = px + h * mx;
      ny = py + h * my;
      inside = mesh.Locate(nx, ny, hint) >= 0;
    }
    if (!inside)
    {
      // End on the boundary: bisect the Euler step for the last point inside.
      double lo = 0.0, hi = h;
      for (int it = 0; it < 40; ++it)
      {
        const double mid = 0.5 * (lo + hi);
        (mesh.Locate(px + mid * dir[0], py + mid * dir[1], hint) >= 0 ? lo : hi) = mid;
      }
      if (tooClose && tooClose(px + lo * dir[0], py + lo * dir[1]))
      {
        trace.end = Termination::TooClose;
        return trace;
      }
      if (lo > 0.0)
      {
        trace.xy.push_back(px + lo * dir[0]);
        trace.xy.push_back(py + lo * dir[1]);
        trace.length += lo;
      }
      trace.end = Termination::Boundary;
      return trace;
    }
    const double stepLength = std::hypot(nx - px, ny - py);
    if (stepLength > 0.0)
    {
      dir[0] = (nx - px) / stepLength;
      dir[1] = (ny - py) / stepLength;
    }
    hint = mesh.Locate(nx, ny, hint);
    const double start[2] = { trace.xy[0], trace.xy[1] };
    const double from[2] = { px, py }, to[2] = { nx, ny };
    // Closed: back at the start after going somewhere.
    if (trace.length > 4.0 * h && SegmentDistance(from, to, start) < 0.5 * h)
    {
      trace.xy.push_back(start[0]);
      trace.xy.push_back(start[1]);
      trace.length += std::hypot(start[0] - px, start[1] - py);
      trace.end = Termination::Closed;
      return trace;
    }
    if (tooClose && tooClose(nx, ny))
    {
      trace.end = Termination::TooClose;
      return trace;
    }
    trace.xy.push_back(nx);
    trace.xy.push_back(ny);
    trace.length += stepLength;
    const std::size_t index = trace.xy.size() / 2 - 1;
    // Another degenerate point (or its own seed, once it has left it).
    for (std::size_t s = 0; s < stops.size(); ++s)
    {
      if (s == seedStop && trace.length < 2.0 * stopRadius)
      {
        continue;
      }
      if (SegmentDistance(from, to, stops[s].data()) < stopRadius)
      {
        if (tooClose && tooClose(stops[s][0], stops[s][1]))
        {
          trace.end = Termination::TooClose;
          return trace;
        }
        trace.xy.push_back(stops[s][0]);
        trace.xy.push_back(stops[s][1]);
        trace.length += std::hypot(stops[s][0] - nx, stops[s][1] - ny);
        trace.end = Termination::DegeneratePoint;
        return trace;
      }
    }
    // Running into itself, away from the last few steps: a cycle.
    if (index > 12 && visited.Near(trace.xy, nx, ny, 0.3 * h, index - 12))
    {
      trace.end = Termination::Cycle;
      return trace;
    }
    visited.Add(nx, ny, index);
    if (trace.length >= maxLength)
    {
      trace.end = Termination::MaximumLength;
      return trace;
    }
  }
  trace.end = Termination::MaximumSteps;
  return trace;
}

Trace TraceBothWays(const EigenvectorField& field, double x, double y, const TraceOptions& options,
  const std::vector<std::array<double, 2>>& stops, Termination end[2],
  const std::function<bool(double, double)>& tooClose)
{
  Id hint = -1;
  double dir[2];
  const double any[2] = { 1.0, 1e-7 };
  Trace joined;
  if (!field.Direction(x, y, any, hint, dir))
  {
    joined.xy = { x, y };
    end[0] = end[1] = field.Mesh().Locate(x, y) < 0 ? Termination::Boundary
                                                     : Termination::VanishingField;
    return joined;
  }
  const double back[2] = { -dir[0], -dir[1] };
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  Trace forward = TraceHyperstreamline(field, x, y, dir, options, stops, none, tooClose);
  Trace backward;
  backward.xy = { x, y };
  backward.end = Termination::Closed;
  if (forward.end != Termination::Closed) // a closed orbit is whole already
  {
    backward = TraceHyperstreamline(field, x, y, back, options, stops, none, tooClose);
  }
  end[0] = backward.end;
  end[1] = forward.end;
  const std::size_t nb = backward.xy.size() / 2;
  for (std::size_t k = nb; k-- > 1;)
  {
    joined.xy.push_back(backward.xy[2 * k]);
    joined.xy.push_back(backward.xy[2 * k + 1]);
  }
  joined.xy.insert(joined.xy.end(), forward.xy.begin(), forward.xy.end());
  joined.length = forward.length + backward.length;
  joined.end = forward.end;
  return joined;
}

std::vector<Trace> EvenlySpacedHyperstreamlines(const EigenvectorField& field, double separation,
  double x, double y, const TraceOptions& options, const std::vector<std::array<double, 2>>& stops)
{
  std::vector<Trace> lines;
  if (!(separation > 0.0))
  {
    return lines;
  }
  // Points of accepted lines, hashed by cells of the separation.
  std::vector<double> accepted;
  PointHash hash(separation);
  auto distanceAtLeast = [&](double px, double py, double d) {
    return !hash.Near(accepted, px, py, d, accepted.size() / 2);
  };
  const std::function<bool(double, double)> tooClose = [&](double px, double py) {
    return !distanceAtLeast(px, py, 0.5 * separation);
  };
  auto accept = [&](Trace&& t) {
    // Resample the hash densely enough that no gap between points exceeds the test distance.
    for (std::size_t k = 0; k < t.xy.size() / 2; ++k)
    {
      hash.Add(t.xy[2 * k], t.xy[2 * k + 1], accepted.size() / 2);
      accepted.push_back(t.xy[2 * k]);
      accepted.push_back(t.xy[2 * k + 1]);
    }
    lines.push_back(std::move(t));
  };
  Termination end[2];
  // Seeds: (x, y) first, then a lattice one separation apart, for parts of the domain that the
  // lines grown so far do not reach (and for a start point where the field vanishes).
  std::vector<std::array<double, 2>> lattice = { { x, y } };
  {
    const std::array<double, 4> b = field.Mesh().Bounds();
    const double lo[2] = { b[0], b[2] }, hi[2] = { b[1], b[3] };
    for (double sy = lo[1] + 0.5 * separation; sy < hi[1]; sy += separation)
    {
      for (double sx = lo[0] + 0.5 * separation; sx < hi[0]; sx += separation)
      {
        lattice.push_back({ sx, sy });
      }
    }
  }
  std::size_t nextLattice = 0;
  std::size_t line = 0;
  while (true)
  {
    if (line == lines.size())
    {
      // The queue is empty: start a new line from the next lattice seed that is free.
      bool started = false;
      while (!started && nextLattice < lattice.size())
      {
        const auto& s = lattice[nextLattice++];
        if (field.Mesh().Locate(s[0], s[1]) < 0 || !distanceAtLeast(s[0], s[1], separation))
        {
          continue;
        }
        Trace t = TraceBothWays(field, s[0], s[1], options, stops, end, tooClose);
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
    const std::vector<double> xy = lines[line].xy;
    double along = 0.0;
    for (std::size_t k = 1; k < xy.size() / 2; ++k)
    {
      const double dx = xy[2 * k] - xy[2 * k - 2], dy = xy[2 * k + 1] - xy[2 * k - 1];
      const double len = std::hypot(dx, dy);
      along += len;
      if (along < 0.5 * separation || len == 0.0)
      {
        continue;
      }
      along = 0.0;
      for (double side : { -1.0, 1.0 })
      {
        const double sx = xy[2 * k] - side * separation * dy / len;
        const double sy = xy[2 * k + 1] + side * separation * dx / len;
        if (field.Mesh().Locate(sx, sy) < 0 || !distanceAtLeast(sx, sy, 0.99 * separation))
        {
          continue;
        }
        Trace t = TraceBothWays(field, sx, sy, options, stops, end, tooClose);
        if (t.length >= separation)
        {
          accept(std::move(t));
        }
      }
    }
    ++line;
  }
  return lines;
}

} // namespace tfd
