#include "Hyperstreamlines.h"

#include "detail/SpatialHash.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

namespace tfd
{

namespace
{
using Id = TriangleMesh::Id;

// Spatial hash of points (open addressing, linear probing; several entries may share a cell), to
// notice when a trace runs into itself or into other lines.
class PointHash
{
public:
  explicit PointHash(double cell)
    : Cell(cell)
    , Slots(64)
  {
  }
  void Add(double x, double y, std::size_t index)
  {
    if (2 * (this->Used + 1) > this->Slots.size())
    {
      this->Grow();
    }
    this->Insert(this->Key(x, y), index);
  }
  // Is any point with index < maxIndex within radius (<= cell) of (x, y)?
  bool Near(const std::vector<double>& xy, double x, double y, double radius, std::size_t maxIndex) const
  {
    const long long cx = detail::CellOf(x, this->Cell);
    const long long cy = detail::CellOf(y, this->Cell);
    const double r2 = radius * radius;
    const std::size_t mask = this->Slots.size() - 1;
    for (long long dy = -1; dy <= 1; ++dy)
    {
      for (long long dx = -1; dx <= 1; ++dx)
      {
        const unsigned long long key = detail::CellKey(cx + dx, cy + dy);
        for (std::size_t s = Hash(key) & mask; this->Slots[s].used; s = (s + 1) & mask)
        {
          const Slot& slot = this->Slots[s];
          if (slot.key != key || slot.index >= maxIndex)
          {
            continue;
          }
          const double ex = xy[2 * slot.index] - x, ey = xy[2 * slot.index + 1] - y;
          if (ex * ex + ey * ey < r2)
          {
            return true;
          }
        }
      }
    }
    return false;
  }

private:
  struct Slot
  {
    unsigned long long key = 0;
    std::size_t index = 0;
    bool used = false;
  };
  static std::size_t Hash(unsigned long long key)
  {
    return static_cast<std::size_t>(key * 0x9E3779B97F4A7C15ULL >> 20);
  }
  unsigned long long Key(double x, double y) const
  {
    return detail::CellKey(detail::CellOf(x, this->Cell), detail::CellOf(y, this->Cell));
  }
  void Insert(unsigned long long key, std::size_t index)
  {
    const std::size_t mask = this->Slots.size() - 1;
    std::size_t s = Hash(key) & mask;
    while (this->Slots[s].used)
    {
      s = (s + 1) & mask;
    }
    this->Slots[s] = { key, index, true };
    ++this->Used;
  }
  void Grow()
  {
    std::vector<Slot> old(2 * this->Slots.size());
    old.swap(this->Slots);
    this->Used = 0;
    for (const Slot& slot : old)
    {
      if (slot.used)
      {
        this->Insert(slot.key, slot.index);
      }
    }
  }
  double Cell;
  std::vector<Slot> Slots;
  std::size_t Used = 0;
};

// Distance from c to the segment a-b.
double SegmentDistance(const double* a, const double* b, const double* c)
{
  const double ex = b[0] - a[0], ey = b[1] - a[1];
  const double len2 = ex * ex + ey * ey;
  double t = len2 > 0.0 ? ((c[0] - a[0]) * ex + (c[1] - a[1]) * ey) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double dx = a[0] + t * ex - c[0], dy = a[1] + t * ey - c[1];
  return std::sqrt(dx * dx + dy * dy);
}
} // namespace

StopPoints::StopPoints(std::initializer_list<std::array<double, 2>> points)
  : StopPoints(std::vector<std::array<double, 2>>(points))
{
}

StopPoints::StopPoints(std::vector<std::array<double, 2>> points)
  : Points_(std::move(points))
{
  // Cells of about one point each over the points' bounding box; none (a scan of all points)
  // for a few points or coordinates that are not finite.
  const std::size_t n = this->Points_.size();
  if (n < 16)
  {
    return;
  }
  double box[4] = { std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity(),
    -std::numeric_limits<double>::infinity() };
  for (const auto& p : this->Points_)
  {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
    {
      return;
    }
    box[0] = std::min(box[0], p[0]);
    box[1] = std::max(box[1], p[0]);
    box[2] = std::min(box[2], p[1]);
    box[3] = std::max(box[3], p[1]);
  }
  const double extent = std::max(box[1] - box[0], box[3] - box[2]);
  if (!(extent > 0.0) || !std::isfinite(extent))
  {
    return;
  }
  this->Cell = extent / std::sqrt(static_cast<double>(n));
  this->Cells.reserve(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    this->Cells.push_back({ detail::CellOf(this->Points_[k][0], this->Cell),
      detail::CellOf(this->Points_[k][1], this->Cell), k });
  }
  std::sort(this->Cells.begin(), this->Cells.end(), [](const Entry& a, const Entry& b) {
    return a.cy != b.cy ? a.cy < b.cy : (a.cx != b.cx ? a.cx < b.cx : a.point < b.point);
  });
}

std::size_t StopPoints::FirstNear(
  const double a[2], const double b[2], double radius, std::size_t skip) const
{
  std::size_t best = None;
  if (this->Points_.empty())
  {
    return best;
  }
  auto consider = [&](std::size_t k) {
    if (k < best && k != skip && SegmentDistance(a, b, this->Points_[k].data()) < radius)
    {
      best = k;
    }
  };
  // The cells the segment's box grown by the radius overlaps; all points where that is many
  // cells (a long segment or a large radius) or the segment is not finite.
  const long long x0 = detail::CellOf(std::min(a[0], b[0]) - radius, this->Cell);
  const long long x1 = detail::CellOf(std::max(a[0], b[0]) + radius, this->Cell);
  const long long y0 = detail::CellOf(std::min(a[1], b[1]) - radius, this->Cell);
  const long long y1 = detail::CellOf(std::max(a[1], b[1]) + radius, this->Cell);
  const bool finite = std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(b[0]) &&
    std::isfinite(b[1]) && std::isfinite(radius);
  if (this->Cells.empty() || !finite || x1 - x0 > 8 || y1 - y0 > 8)
  {
    for (std::size_t k = 0; k < this->Points_.size(); ++k)
    {
      consider(k);
    }
    return best;
  }
  for (long long cy = y0; cy <= y1; ++cy)
  {
    for (long long cx = x0; cx <= x1; ++cx)
    {
      const Entry key{ cx, cy, 0 };
      auto it = std::lower_bound(this->Cells.begin(), this->Cells.end(), key,
        [](const Entry& e, const Entry& k) { return e.cy != k.cy ? e.cy < k.cy : e.cx < k.cx; });
      for (; it != this->Cells.end() && it->cx == cx && it->cy == cy; ++it)
      {
        consider(it->point);
      }
    }
  }
  return best;
}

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
  if (mesh.IsGrid())
  {
    const Grid& g = mesh.SourceGrid();
    this->InverseSpacing[0] = 1.0 / g.spacing[0];
    this->InverseSpacing[1] = 1.0 / g.spacing[1];
    // The same tolerance as Sample's: 1e-9 of a cell beyond the outer points.
    this->GridBox[0] = g.origin[0] - 1e-9 * g.spacing[0];
    this->GridBox[1] = g.origin[0] + (g.size[0] - 1 + 1e-9) * g.spacing[0];
    this->GridBox[2] = g.origin[1] - 1e-9 * g.spacing[1];
    this->GridBox[3] = g.origin[1] + (g.size[1] - 1 + 1e-9) * g.spacing[1];
  }
}

void EigenvectorField::Deviator(Id t, double x, double y, double& u, double& v) const
{
  const auto l = this->Mesh_.Barycentric(t, x, y);
  const auto p = this->Mesh_.Triangle(t);
  u = l[0] * this->U[p[0]] + l[1] * this->U[p[1]] + l[2] * this->U[p[2]];
  v = l[0] * this->V[p[0]] + l[1] * this->V[p[1]] + l[2] * this->V[p[2]];
}

int EigenvectorField::Sample(
  double x, double y, const double reference[2], Id& hint, double direction[2]) const
{
  double u, v;
  const TriangleMesh& mesh = this->Mesh_;
  if (mesh.IsGrid())
  {
    // Straight from the cell: the split of TriangleMesh.h, interpolated without a search.
    const Grid& g = mesh.SourceGrid();
    const double fx = (x - g.origin[0]) * this->InverseSpacing[0];
    const double fy = (y - g.origin[1]) * this->InverseSpacing[1];
    const double eps = 1e-9;
    if (!(fx >= -eps && fy >= -eps && fx <= g.size[0] - 1 + eps && fy <= g.size[1] - 1 + eps))
    {
      return 1;
    }
    const Id i = std::clamp<Id>(static_cast<Id>(fx), 0, g.size[0] - 2);
    const Id j = std::clamp<Id>(static_cast<Id>(fy), 0, g.size[1] - 2);
    const double s = fx - i, t = fy - j;
    const Id a = j * g.size[0] + i, b = a + 1, d = a + g.size[0], e = d + 1;
    if (t <= s) // lower triangle (a, b, e)
    {
      u = this->U[a] + s * (this->U[b] - this->U[a]) + t * (this->U[e] - this->U[b]);
      v = this->V[a] + s * (this->V[b] - this->V[a]) + t * (this->V[e] - this->V[b]);
    }
    else // upper triangle (a, e, d)
    {
      u = this->U[a] + s * (this->U[e] - this->U[d]) + t * (this->U[d] - this->U[a]);
      v = this->V[a] + s * (this->V[e] - this->V[d]) + t * (this->V[d] - this->V[a]);
    }
  }
  else
  {
    const Id t = mesh.Locate(x, y, hint);
    if (t < 0)
    {
      return 1;
    }
    hint = t;
    this->Deviator(t, x, y, u, v);
  }
  const double rho = std::sqrt(u * u + v * v);
  if (!(rho > 0.0))
  {
    return 2;
  }
  // The unit vector at half the deviator's angle, without cancellation (see SymmetricTensor.cxx).
  double ex = u >= 0.0 ? rho + u : v;
  double ey = u >= 0.0 ? v : rho - u;
  const double inverse = 1.0 / std::sqrt(ex * ex + ey * ey);
  ex *= inverse;
  ey *= inverse;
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
  return 0;
}

bool EigenvectorField::Direction(
  double x, double y, const double reference[2], Id& hint, double direction[2]) const
{
  return this->Sample(x, y, reference, hint, direction) == 0;
}

namespace
{
// One trace being integrated. A step is split into its four Runge-Kutta stages so that two lanes
// (the two halves of a hyperstreamline) can be advanced in lockstep: their square roots and
// divisions then overlap in the processor instead of waiting on each other.
class Lane
{
public:
  Lane(const EigenvectorField& field, double x, double y, const double initial[2],
    const TraceOptions& options, const StopPoints& stops,
    std::size_t seedStop, const std::function<bool(double, double)>& tooClose)
    : Field(field)
    , Mesh(field.Mesh())
    , Options(options)
    , Stops(stops)
    , SeedStop(seedStop)
    , TooClose(tooClose)
    , H(options.stepSize * field.Mesh().TypicalEdgeLength())
    , StopRadius(options.stopRadius * field.Mesh().TypicalEdgeLength())
    , MaxLength(options.maximumLength > 0.0 ? options.maximumLength : 4.0 * field.Diagonal())
    , Visited(2.0 * H)
  {
    // Room for the expected length up front (growing a long trace's buffer is costly).
    const double expectedSteps = std::min(this->MaxLength / this->H, double(options.maximumSteps));
    this->Result.xy.reserve(2 * static_cast<std::size_t>(std::min(expectedSteps + 2.0, 8192.0)));
    this->Result.xy = { x, y };
    this->Hint = this->Mesh.Locate(x, y);
    if (this->Hint < 0)
    {
      this->End(Termination::Boundary);
    }
    else if (!field.Direction(x, y, initial, this->Hint, this->Dir))
    {
      this->End(Termination::VanishingField);
    }
  }

  bool Active() const { return this->Running; }
  Trace& Output() { return this->Result; }

  // Stage s (0 to 3) of the current step.
  void Stage(int s)
  {
    if (s == 0)
    {
      this->Px = this->Result.xy[this->Result.xy.size() - 2];
      this->Py = this->Result.xy.back();
      this->Status = 0;
    }
    if (this->Status != 0)
    {
      return;
    }
    static constexpr double Offsets[4] = { 0.0, 0.5, 0.5, 1.0 };
    const double sx = this->Px + (s ? Offsets[s] * this->H * this->K[s - 1][0] : 0.0);
    const double sy = this->Py + (s ? Offsets[s] * this->H * this->K[s - 1][1] : 0.0);
    const double* reference = s ? this->K[s - 1] : this->Dir;
    Id stageHint = this->Hint;
    this->Status = this->Field.Sample(sx, sy, reference, stageHint, this->K[s]);
  }

  // After the four stages: the new point and every termination test.
  void Finish()
  {
    Trace& trace = this->Result;
    const double px = this->Px, py = this->Py, h = this->H;
    const double(&k)[4][2] = this->K;
    if (this->Status == 2)
    {
      this->End(Termination::VanishingField);
      return;
    }
    bool inside = this->Status == 0;
    double nx = 0.0, ny = 0.0;
    if (inside)
    {
      const double mx = (k[0][0] + 2.0 * k[1][0] + 2.0 * k[2][0] + k[3][0]) / 6.0;
      const double my = (k[0][1] + 2.0 * k[1][1] + 2.0 * k[2][1] + k[3][1]) / 6.0;
      nx = px + h * mx;
      ny = py + h * my;
      if (this->Mesh.IsGrid())
      {
        inside = this->Field.InsideGrid(nx, ny); // no triangle needed: sampling finds its own
      }
      else
      {
        const Id at = this->Mesh.Locate(nx, ny, this->Hint);
        inside = at >= 0;
        this->Hint = inside ? at : this->Hint;
      }
    }
    if (!inside)
    {
      // End on the boundary: bisect the Euler step for the last point inside.
      double lo = 0.0, hi = h;
      for (int it = 0; it < 40; ++it)
      {
        const double mid = 0.5 * (lo + hi);
        (this->Mesh.Locate(px + mid * this->Dir[0], py + mid * this->Dir[1], this->Hint) >= 0
            ? lo
            : hi) = mid;
      }
      if (this->TooClose && this->TooClose(px + lo * this->Dir[0], py + lo * this->Dir[1]))
      {
        this->End(Termination::TooClose);
        return;
      }
      if (lo > 0.0)
      {
        trace.xy.push_back(px + lo * this->Dir[0]);
        trace.xy.push_back(py + lo * this->Dir[1]);
        trace.length += lo;
      }
      this->End(Termination::Boundary);
      return;
    }
    const double stepLength = std::sqrt((nx - px) * (nx - px) + (ny - py) * (ny - py));
    if (stepLength > 0.0)
    {
      this->Dir[0] = (nx - px) / stepLength;
      this->Dir[1] = (ny - py) / stepLength;
    }
    const double start[2] = { trace.xy[0], trace.xy[1] };
    const double from[2] = { px, py }, to[2] = { nx, ny };
    // Closed: back at the start after going somewhere.
    if (trace.length > 4.0 * h && SegmentDistance(from, to, start) < 0.5 * h)
    {
      trace.xy.push_back(start[0]);
      trace.xy.push_back(start[1]);
      trace.length += std::hypot(start[0] - px, start[1] - py);
      this->End(Termination::Closed);
      return;
    }
    if (this->TooClose && this->TooClose(nx, ny))
    {
      this->End(Termination::TooClose);
      return;
    }
    trace.xy.push_back(nx);
    trace.xy.push_back(ny);
    trace.length += stepLength;
    const std::size_t index = trace.xy.size() / 2 - 1;
    // Another degenerate point (or its own seed, once it has left it).
    const std::size_t s = this->Stops.FirstNear(from, to, this->StopRadius,
      trace.length < 2.0 * this->StopRadius ? this->SeedStop : StopPoints::None);
    if (s != StopPoints::None)
    {
      const std::array<double, 2>& stop = this->Stops.Points()[s];
      if (this->TooClose && this->TooClose(stop[0], stop[1]))
      {
        this->End(Termination::TooClose);
        return;
      }
      trace.xy.push_back(stop[0]);
      trace.xy.push_back(stop[1]);
      trace.length += std::hypot(stop[0] - nx, stop[1] - ny);
      this->End(Termination::DegeneratePoint);
      return;
    }
    // Running into itself, away from the last steps: a cycle. Every fourth point is hashed and
    // checked, with a radius of two steps; the first steps are left out, so that coming back to
    // the start is a closed line, not a cycle.
    if (index % 4 == 0)
    {
      if (this->Visited.Near(trace.xy, nx, ny, 2.0 * h, index > 16 ? index - 16 : 0))
      {
        this->End(Termination::Cycle);
        return;
      }
      if (index >= 16)
      {
        this->Visited.Add(nx, ny, index);
      }
    }
    if (trace.length >= this->MaxLength)
    {
      this->End(Termination::MaximumLength);
      return;
    }
    if (++this->Steps >= this->Options.maximumSteps)
    {
      this->End(Termination::MaximumSteps);
    }
  }

  // One whole step.
  void Step()
  {
    for (int s = 0; s < 4; ++s)
    {
      this->Stage(s);
    }
    this->Finish();
  }

private:
  void End(Termination why)
  {
    this->Result.end = why;
    this->Running = false;
  }

  const EigenvectorField& Field;
  const TriangleMesh& Mesh;
  const TraceOptions& Options;
  const StopPoints& Stops;
  std::size_t SeedStop;
  const std::function<bool(double, double)>& TooClose;
  double H, StopRadius, MaxLength;
  PointHash Visited;
  Trace Result;
  bool Running = true;
  int Steps = 0;
  Id Hint = -1;
  double Dir[2] = { 1.0, 0.0 };
  // The current step.
  double Px = 0.0, Py = 0.0;
  double K[4][2] = {};
  int Status = 0;
};

const std::function<bool(double, double)> NoTooClose;
} // namespace

Trace TraceHyperstreamline(const EigenvectorField& field, double x, double y,
  const double initial[2], const TraceOptions& options,
  const StopPoints& stops, std::size_t seedStop,
  const std::function<bool(double, double)>& tooClose)
{
  Lane lane(field, x, y, initial, options, stops, seedStop, tooClose ? tooClose : NoTooClose);
  while (lane.Active())
  {
    lane.Step();
  }
  return std::move(lane.Output());
}

namespace
{
// One seed's two halves, advanced together with other seeds' halves.
struct SeedWork
{
  std::optional<Lane> forward, backward;
  Trace result;
  Termination end[2] = { Termination::Boundary, Termination::Boundary };
};

void StartSeed(SeedWork& w, const EigenvectorField& field, double x, double y,
  const TraceOptions& options, const StopPoints& stops,
  const std::function<bool(double, double)>& close)
{
  Id hint = -1;
  double dir[2];
  const double any[2] = { 1.0, 1e-7 };
  if (!field.Direction(x, y, any, hint, dir))
  {
    w.result.xy = { x, y };
    w.end[0] = w.end[1] =
      field.Mesh().Locate(x, y) < 0 ? Termination::Boundary : Termination::VanishingField;
    return;
  }
  const double back[2] = { -dir[0], -dir[1] };
  const std::size_t none = std::numeric_limits<std::size_t>::max();
  w.forward.emplace(field, x, y, dir, options, stops, none, close);
  w.backward.emplace(field, x, y, back, options, stops, none, close);
}

// Advances every running half stage by stage in lockstep: independent chains of square roots and
// divisions then overlap in the processor instead of waiting on each other.
void RunLockstep(SeedWork* work, std::size_t count)
{
  Lane* lanes[8];
  while (true)
  {
    int n = 0;
    for (std::size_t k = 0; k < count; ++k)
    {
      if (!work[k].forward)
      {
        continue;
      }
      // A closed orbit is whole once the forward half closes: the backward half can stop.
      if (!work[k].forward->Active() && work[k].forward->Output().end == Termination::Closed)
      {
        continue;
      }
      for (Lane* lane : { &*work[k].forward, &*work[k].backward })
      {
        if (lane->Active())
        {
          lanes[n++] = lane;
        }
      }
    }
    if (n == 0)
    {
      return;
    }
    for (int s = 0; s < 4; ++s)
    {
      for (int l = 0; l < n; ++l)
      {
        lanes[l]->Stage(s);
      }
    }
    for (int l = 0; l < n; ++l)
    {
      lanes[l]->Finish();
    }
  }
}

// The seed's polyline: the backward half reversed, then the forward half.
void JoinSeed(SeedWork& w)
{
  if (!w.forward)
  {
    return; // nothing traced: result and end are set
  }
  Trace& f = w.forward->Output();
  Trace& b = w.backward->Output();
  if (f.end == Termination::Closed)
  {
    w.end[0] = w.end[1] = Termination::Closed;
    w.result = std::move(f);
    return;
  }
  w.end[0] = b.end;
  w.end[1] = f.end;
  Trace& joined = w.result;
  joined.xy = std::move(b.xy);
  const std::size_t nb = joined.xy.size() / 2;
  for (std::size_t a = 0, c = nb - 1; a < c; ++a, --c)
  {
    std::swap(joined.xy[2 * a], joined.xy[2 * c]);
    std::swap(joined.xy[2 * a + 1], joined.xy[2 * c + 1]);
  }
  joined.xy.insert(joined.xy.end(), f.xy.begin() + 2, f.xy.end());
  joined.length = f.length + b.length;
  joined.end = f.end;
}
} // namespace

Trace TraceBothWays(const EigenvectorField& field, double x, double y, const TraceOptions& options,
  const StopPoints& stops, Termination end[2],
  const std::function<bool(double, double)>& tooClose)
{
  SeedWork w;
  StartSeed(w, field, x, y, options, stops, tooClose ? tooClose : NoTooClose);
  RunLockstep(&w, 1);
  JoinSeed(w);
  end[0] = w.end[0];
  end[1] = w.end[1];
  return std::move(w.result);
}

void TraceSeedsBothWays(const EigenvectorField& field, const std::array<double, 2>* seeds,
  std::size_t count, const TraceOptions& options,
  const StopPoints& stops, Trace* traces,
  std::array<Termination, 2>* ends)
{
  // Two seeds (four halves) at a time.
  for (std::size_t k = 0; k < count; k += 2)
  {
    const std::size_t group = std::min<std::size_t>(2, count - k);
    SeedWork work[2];
    for (std::size_t g = 0; g < group; ++g)
    {
      StartSeed(work[g], field, seeds[k + g][0], seeds[k + g][1], options, stops, NoTooClose);
    }
    RunLockstep(work, group);
    for (std::size_t g = 0; g < group; ++g)
    {
      JoinSeed(work[g]);
      traces[k + g] = std::move(work[g].result);
      ends[k + g] = { work[g].end[0], work[g].end[1] };
    }
  }
}

std::vector<Trace> EvenlySpacedHyperstreamlines(const EigenvectorField& field, double separation,
  double x, double y, const TraceOptions& options, const StopPoints& stops)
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
