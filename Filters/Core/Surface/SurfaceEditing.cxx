#include "SurfaceEditing.h"

#include "SurfaceDesign.h"
#include "SurfaceRegion.h"
#include "SurfaceSmoothing.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <functional>
#include <limits>
#include <sstream>

namespace tfd
{

namespace
{
using Id = SurfaceMesh::Id;
using Vector = SurfaceMesh::Vector;
using Complex = std::complex<double>;

double Distance(const Vector& a, const Vector& b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) +
    (a[2] - b[2]) * (a[2] - b[2]));
}

Vector Position(const SurfaceDegeneratePoint& p)
{
  return { p.x, p.y, p.z };
}

std::string Describe(const SurfaceDegeneratePoint& p)
{
  std::ostringstream s;
  s << DegenerateTypeName(p.type) << " at (" << p.x << ", " << p.y << ", " << p.z << ")";
  return s.str();
}

bool Same(const SurfaceDegeneratePoint& a, const SurfaceDegeneratePoint& b)
{
  return a.triangle == b.triangle && a.x == b.x && a.y == b.y && a.z == b.z;
}

// A geodesic polar map laid flat: the triangles within the reach, at (r cos theta, r sin theta),
// with each vertex's frame angle (the carried reference direction in the vertex's frame).
struct Chart
{
  std::vector<Id> vertex;            ///< chart point -> surface vertex
  std::vector<double> xy, frame;     ///< per chart point
  std::vector<TriangleMesh::Id> triangles; ///< chart point ids, three per kept triangle
  std::vector<Id> slot;              ///< surface vertex -> chart point, or -1
  std::vector<char> kept;            ///< per surface triangle
  std::vector<char> edge; ///< per chart point: on an edge of the chart inside the surface
};

Chart MakeChart(const PolarMapper& mapper, const SurfacePoint& source, const Vector& reference,
  double reach)
{
  const SurfaceMesh& mesh = mapper.Mesh();
  const PolarMap map = mapper.Map(source, reference, reach);
  std::vector<Id> mapped(static_cast<std::size_t>(mesh.NumberOfPoints()), -1);
  for (std::size_t j = 0; j < map.vertices.size(); ++j)
  {
    mapped[map.vertices[j]] = static_cast<Id>(j);
  }
  const auto flat = [&](Id j) {
    return std::array<double, 2>{ map.distance[j] * std::cos(map.angle[j]),
      map.distance[j] * std::sin(map.angle[j]) };
  };
  // Where the map folds a triangle over (or flattens it), the chart stops short of it.
  const Id nt = mesh.NumberOfTriangles();
  double fold = std::numeric_limits<double>::infinity();
  std::vector<char> whole(static_cast<std::size_t>(nt), 0);
  for (Id t = 0; t < nt; ++t)
  {
    const auto v = mesh.Triangle(t);
    if (mapped[v[0]] < 0 || mapped[v[1]] < 0 || mapped[v[2]] < 0)
    {
      continue;
    }
    whole[t] = 1;
    const auto a = flat(mapped[v[0]]), b = flat(mapped[v[1]]), c = flat(mapped[v[2]]);
    const double area2 = (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]);
    if (!(area2 > 0.0))
    {
      fold = std::min({ fold, map.distance[mapped[v[0]]], map.distance[mapped[v[1]]],
        map.distance[mapped[v[2]]] });
    }
  }
  Chart chart;
  chart.slot.assign(mapped.size(), -1);
  chart.kept.assign(static_cast<std::size_t>(nt), 0);
  for (Id t = 0; t < nt; ++t)
  {
    if (!whole[t])
    {
      continue;
    }
    const auto v = mesh.Triangle(t);
    bool inside = true;
    for (int k = 0; k < 3; ++k)
    {
      inside = inside && map.distance[mapped[v[k]]] < fold;
    }
    if (!inside)
    {
      continue;
    }
    chart.kept[t] = 1;
    for (int k = 0; k < 3; ++k)
    {
      if (chart.slot[v[k]] < 0)
      {
        const Id j = mapped[v[k]];
        chart.slot[v[k]] = static_cast<Id>(chart.vertex.size());
        chart.vertex.push_back(v[k]);
        const auto p = flat(j);
        chart.xy.insert(chart.xy.end(), p.begin(), p.end());
        chart.frame.push_back(map.frame[j]);
      }
      chart.triangles.push_back(chart.slot[v[k]]);
    }
  }
  chart.edge.assign(chart.vertex.size(), 0);
  for (Id t = 0; t < nt; ++t)
  {
    if (!chart.kept[t])
    {
      continue;
    }
    const auto v = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      const Id n = mesh.Neighbor(t, k);
      if (n >= 0 && !chart.kept[n])
      {
        chart.edge[chart.slot[v[k]]] = chart.edge[chart.slot[v[(k + 1) % 3]]] = 1;
      }
    }
  }
  return chart;
}

// Where a surface point lies on the chart; false if its triangle is not on it.
bool ChartPosition(const SurfaceMesh& mesh, const Chart& chart, Id triangle,
  const std::array<double, 3>& barycentric, double& x, double& y)
{
  if (triangle < 0 || !chart.kept[triangle])
  {
    return false;
  }
  const auto v = mesh.Triangle(triangle);
  x = y = 0.0;
  for (int k = 0; k < 3; ++k)
  {
    x += barycentric[k] * chart.xy[2 * chart.slot[v[k]]];
    y += barycentric[k] * chart.xy[2 * chart.slot[v[k]] + 1];
  }
  return true;
}

// The chart's degenerate point that stands for the surface's point p: the nearest to p's place
// on the chart, of the same index, within two edge lengths.
int ChartPoint(const SurfaceMesh& mesh, const Chart& chart, const std::vector<DegeneratePoint>& planar,
  const SurfaceDegeneratePoint& p, std::string& why)
{
  double x = 0.0, y = 0.0;
  if (!ChartPosition(mesh, chart, p.triangle, p.barycentric, x, y))
  {
    why = "the " + Describe(p) + " is beyond the flat chart of the surface around the edit";
    return -1;
  }
  const int k = NearestDegeneratePoint(planar, x, y);
  if (k < 0 || planar[k].index != p.index ||
    std::hypot(planar[k].x - x, planar[k].y - y) > 2.0 * mesh.TypicalEdgeLength())
  {
    why = "the " + Describe(p) + " has no counterpart on the flat chart around the edit (the "
          "surface is too curved there)";
    return -1;
  }
  return k;
}

// The planar edit's result, its reason (if any) saying that the places it names are on the chart.
TopologicalEditResult OnChart(TopologicalEditResult r)
{
  if (r.why.find(" at (") != std::string::npos)
  {
    r.why = "on the flat chart around the edit (positions in its coordinates): " + r.why;
  }
  return r;
}

// The planar edit on the chart: the chart mesh, its field (u, v, in the carried frame) and its
// degenerate points; returns the planar result (why set where it cannot be done).
using PlanarEdit = std::function<TopologicalEditResult(const TriangleMesh&, const Chart&,
  double*, double*, const std::vector<DegeneratePoint>&)>;
// What the surface's own degenerate points after the edit must be: "" or why not.
using SurfaceCheck = std::function<std::string(const std::vector<SurfaceDegeneratePoint>&)>;

SurfaceEditResult EditOnChart(const SurfaceTransport& transport, const PolarMapper& mapper,
  SurfaceField& field, const Vector& centre, double reach, const PlanarEdit& edit,
  const SurfaceCheck& check)
{
  const SurfaceMesh& mesh = transport.Mesh();
  SurfaceEditResult result;
  const SurfacePoint source = ClosestSurfacePoint(mesh, centre);
  const Vector reference = DefaultReferenceAxis(PointNormal(mesh, source));
  std::size_t previous = 0;
  for (int attempt = 0;; ++attempt, reach *= 2.0)
  {
    const Chart chart = MakeChart(mapper, source, reference, reach);
    const std::size_t m = chart.vertex.size();
    if (m < 3)
    {
      result.why = "the surface gives no flat chart around the edit";
      return result;
    }
    const TriangleMesh flat = TriangleMesh::FromTriangles(chart.xy, chart.triangles, true);
    std::vector<double> u(m), v(m);
    for (std::size_t c = 0; c < m; ++c)
    {
      const Id p = chart.vertex[c];
      const Complex w = SurfaceMesh::Transport({ field.u[p], field.v[p] }, -chart.frame[c]);
      u[c] = w.real();
      v[c] = w.imag();
    }
    const std::vector<double> u0 = u, v0 = v;
    const std::vector<DegeneratePoint> planar = FindDegeneratePoints(flat, u.data(), v.data());
    const TopologicalEditResult r = edit(flat, chart, u.data(), v.data(), planar);
    if (!r.why.empty())
    {
      result.why = r.why;
      return result;
    }
    std::vector<std::size_t> changed;
    bool atEdge = false;
    for (std::size_t c = 0; c < m; ++c)
    {
      if (u[c] != u0[c] || v[c] != v0[c])
      {
        changed.push_back(c);
        atEdge = atEdge || chart.edge[c];
      }
    }
    if (atEdge)
    {
      if (m > previous && attempt < 5)
      {
        previous = m;
        continue; // a wider chart
      }
      result.why = "the edit needs a wider region than the surface can be laid flat around it "
                   "(its geodesic polar map folds over)";
      return result;
    }
    SurfaceField edited = field;
    for (std::size_t c : changed)
    {
      const Complex w = SurfaceMesh::Transport({ u[c], v[c] }, chart.frame[c]);
      edited.u[chart.vertex[c]] = w.real();
      edited.v[chart.vertex[c]] = w.imag();
    }
    result.why = check(FindSurfaceDegeneratePoints(transport, edited));
    if (!result.why.empty())
    {
      return result;
    }
    field = std::move(edited);
    result.regionPoints = changed.size();
    result.radius = r.radius;
    result.outerRadius = r.outerRadius;
    result.roughness = r.roughness;
    result.keptInside = r.keptInside;
    result.chartReach = reach;
    return result;
  }
}

// Whether every point of `expected` has its own point of `found` with the same index within
// `tolerance`; the found points left over go to `extra`.
bool MatchPoints(const std::vector<SurfaceDegeneratePoint>& expected,
  const std::vector<SurfaceDegeneratePoint>& found, double tolerance,
  std::vector<SurfaceDegeneratePoint>& extra, std::string& why)
{
  std::vector<char> used(found.size(), 0);
  for (const SurfaceDegeneratePoint& e : expected)
  {
    int best = -1;
    double nearest = tolerance;
    for (std::size_t k = 0; k < found.size(); ++k)
    {
      const double d = Distance(Position(e), Position(found[k]));
      if (!used[k] && found[k].index == e.index && d <= nearest)
      {
        best = static_cast<int>(k);
        nearest = d;
      }
    }
    if (best < 0)
    {
      why = "on the surface the edit did not keep the " + Describe(e);
      return false;
    }
    used[best] = 1;
  }
  for (std::size_t k = 0; k < found.size(); ++k)
  {
    if (!used[k])
    {
      extra.push_back(found[k]);
    }
  }
  return true;
}

std::string CheckInputs(const SurfaceTransport& transport, const PolarMapper& mapper,
  const SurfaceField& field, const TopologicalEditOptions& options)
{
  if (&mapper.Mesh() != &transport.Mesh())
  {
    return "the polar mapper is on another mesh than the transport";
  }
  if (std::string why = CheckSurfaceField(transport.Mesh(), field); !why.empty())
  {
    return why;
  }
  return CheckMinimumRadius(options.minimumRadius);
}

// The chart's first reach: the planar edit's core (at least half the points' distance, and 2
// edge lengths) and its fading band (about as wide again, and 8 edge lengths more) around the
// segment between the points, from its midpoint; or the least radius asked for.
double FirstReach(double distance, double h, const TopologicalEditOptions& options)
{
  return 0.5 * distance +
    std::max(2.0 * std::max(0.5 * distance, options.initialRadius * h) + 16.0 * h,
      options.minimumRadius + 10.0 * h);
}
} // namespace

int NearestSurfaceDegeneratePoint(
  const std::vector<SurfaceDegeneratePoint>& points, const Vector& position)
{
  int best = -1;
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    const double d = Distance(Position(points[k]), position);
    if (best < 0 || d < nearest)
    {
      best = static_cast<int>(k);
      nearest = d;
    }
  }
  return best;
}

std::string ApplySurfaceMatrixAction(const PolarMapper& mapper, MatrixActionKind kind,
  double theta, const std::vector<Id>& region, SurfaceField& field,
  const SurfaceReflectionAxis& axis)
{
  const SurfaceMesh& mesh = mapper.Mesh();
  if (std::string why = CheckSurfaceField(mesh, field); !why.empty())
  {
    return why;
  }
  if (!std::isfinite(theta))
  {
    return "the angle must be a finite number";
  }
  std::vector<Id> vertices;
  if (!region.empty())
  {
    if (std::string why = SurfaceRegionOfVertices(mesh, region, vertices); !why.empty())
    {
      return why;
    }
  }
  const std::size_t n = static_cast<std::size_t>(mesh.NumberOfPoints());
  if (kind == MatrixActionKind::Rotate)
  {
    ApplyMatrixAction(kind, theta, field.u.data(), field.v.data(), n, vertices);
    return {};
  }
  if (vertices.empty())
  {
    vertices.resize(n);
    for (std::size_t p = 0; p < n; ++p)
    {
      vertices[p] = static_cast<Id>(p);
    }
  }
  // The axis's point: given (snapped to the surface), or the region's vertex nearest its mean.
  SurfacePoint source;
  if (axis.point)
  {
    double distance = 0.0;
    source = ClosestSurfacePoint(mesh, *axis.point, &distance);
    if (!(distance <= 0.05 * mesh.BoundingDiagonal()))
    {
      std::ostringstream s;
      s << "the reflection axis's point (" << (*axis.point)[0] << ", " << (*axis.point)[1] << ", "
        << (*axis.point)[2] << ") is not on the surface (" << distance << " from it)";
      return s.str();
    }
  }
  else
  {
    Vector mean = { 0.0, 0.0, 0.0 };
    for (Id p : vertices)
    {
      for (int c = 0; c < 3; ++c)
      {
        mean[c] += mesh.Point(p)[c] / static_cast<double>(vertices.size());
      }
    }
    Id nearest = vertices[0];
    for (Id p : vertices)
    {
      nearest = Distance(mesh.Point(p), mean) < Distance(mesh.Point(nearest), mean) ? p : nearest;
    }
    source = VertexPoint(mesh, nearest);
  }
  const Vector normal = PointNormal(mesh, source);
  const Vector direction = axis.direction ? *axis.direction : DefaultReferenceAxis(normal);
  const double along = direction[0] * normal[0] + direction[1] * normal[1] + direction[2] * normal[2];
  const double length = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] +
    direction[2] * direction[2]);
  const double tangent = std::sqrt(std::max(0.0, length * length - along * along));
  if (!(tangent > 1e-9 * length))
  {
    return "the reflection axis's direction is zero or along the surface normal at its point";
  }
  const PolarMap map = mapper.Map(source, direction);
  std::vector<double> frame(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t j = 0; j < map.vertices.size(); ++j)
  {
    frame[map.vertices[j]] = map.frame[j];
  }
  for (Id p : vertices)
  {
    if (std::isnan(frame[p]))
    {
      return "region vertex " + std::to_string(p) +
        " is on another part of the surface than the reflection axis's point";
    }
  }
  for (Id p : vertices)
  {
    // The planar action is w -> e^{2 i theta} conj(w) in the frame of the axis; in p's frame,
    // where the carried axis is at angle `frame`, that is e^{2 i (theta + 2 frame)} conj(w).
    ApplyMatrixAction(kind, theta + 2.0 * frame[p], &field.u[p], &field.v[p], 1);
  }
  return {};
}

SurfaceEditResult CancelSurfacePair(const SurfaceTransport& transport, const PolarMapper& mapper,
  SurfaceField& field, const SurfaceDegeneratePoint& a, const SurfaceDegeneratePoint& b,
  const std::vector<SurfaceDegeneratePoint>& all, const TopologicalEditOptions& options)
{
  SurfaceEditResult result;
  result.why = CheckInputs(transport, mapper, field, options);
  if (result.why.empty() && Same(a, b))
  {
    result.why = "a point cannot be cancelled with itself";
  }
  if (result.why.empty() && a.index + b.index != 0.0)
  {
    std::ostringstream s;
    s << "the " << Describe(a) << " and the " << Describe(b)
      << " do not cancel: their indices sum to " << a.index + b.index << ", not 0";
    result.why = s.str();
  }
  if (result.why.empty() &&
    (a.type == DegenerateType::Region || b.type == DegenerateType::Region))
  {
    result.why = "degenerate regions cannot be cancelled";
  }
  if (!result.why.empty())
  {
    return result;
  }
  const SurfaceMesh& mesh = transport.Mesh();
  const double h = mesh.TypicalEdgeLength();
  std::vector<SurfaceDegeneratePoint> others;
  for (const SurfaceDegeneratePoint& p : all)
  {
    if (!Same(p, a) && !Same(p, b))
    {
      others.push_back(p);
    }
  }
  const Vector pa = Position(a), pb = Position(b);
  const Vector middle = { 0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2]) };
  return EditOnChart(transport, mapper, field, middle,
    FirstReach(Distance(pa, pb), h, options),
    [&](const TriangleMesh& flat, const Chart& chart, double* u, double* v,
      const std::vector<DegeneratePoint>& planar) {
      TopologicalEditResult r;
      const int ia = ChartPoint(mesh, chart, planar, a, r.why);
      const int ib = ia < 0 ? -1 : ChartPoint(mesh, chart, planar, b, r.why);
      if (ib >= 0 && ia == ib)
      {
        r.why = "on the flat chart around them the two points are one";
      }
      return r.why.empty() ? OnChart(CancelPair(flat, u, v, planar[ia], planar[ib], planar, options))
                           : r;
    },
    [&](const std::vector<SurfaceDegeneratePoint>& after) {
      std::vector<SurfaceDegeneratePoint> extra;
      std::string why;
      if (!MatchPoints(others, after, 1.5 * h, extra, why))
      {
        return why;
      }
      if (!extra.empty())
      {
        return "on the surface the edit left the " + Describe(extra[0]) + " (" +
          std::to_string(extra.size()) + " unexpected point(s))";
      }
      return std::string();
    });
}

SurfaceEditResult MoveSurfacePoint(const SurfaceTransport& transport, const PolarMapper& mapper,
  SurfaceField& field, const SurfaceDegeneratePoint& p, const Vector& target,
  const std::vector<SurfaceDegeneratePoint>& all, const TopologicalEditOptions& options)
{
  SurfaceEditResult result;
  result.why = CheckInputs(transport, mapper, field, options);
  const SurfaceMesh& mesh = transport.Mesh();
  double off = 0.0;
  const SurfacePoint to = result.why.empty() && std::isfinite(target[0]) &&
      std::isfinite(target[1]) && std::isfinite(target[2])
    ? ClosestSurfacePoint(mesh, target, &off)
    : SurfacePoint{};
  if (result.why.empty() &&
    (!std::isfinite(off) || !std::isfinite(target[0]) || !std::isfinite(target[1]) ||
      !std::isfinite(target[2]) || off > 0.05 * mesh.BoundingDiagonal()))
  {
    std::ostringstream s;
    s << "the target (" << target[0] << ", " << target[1] << ", " << target[2]
      << ") is not on the surface";
    result.why = s.str();
  }
  if (result.why.empty() && (p.type == DegenerateType::Region || p.index == 0.0))
  {
    result.why = "only isolated degenerate points can be moved";
  }
  if (!result.why.empty())
  {
    return result;
  }
  const double h = mesh.TypicalEdgeLength();
  const Vector from = Position(p), at = PointPosition(mesh, to);
  const Vector middle = { 0.5 * (from[0] + at[0]), 0.5 * (from[1] + at[1]),
    0.5 * (from[2] + at[2]) };
  std::vector<SurfaceDegeneratePoint> others;
  for (const SurfaceDegeneratePoint& q : all)
  {
    if (!Same(q, p))
    {
      others.push_back(q);
    }
  }
  const int order = static_cast<int>(std::lround(2.0 * p.index));
  return EditOnChart(transport, mapper, field, middle, FirstReach(Distance(from, at), h, options),
    [&](const TriangleMesh& flat, const Chart& chart, double* u, double* v,
      const std::vector<DegeneratePoint>& planar) {
      TopologicalEditResult r;
      const int ip = ChartPoint(mesh, chart, planar, p, r.why);
      double x = 0.0, y = 0.0;
      if (ip >= 0 && !ChartPosition(mesh, chart, to.triangle, to.barycentric, x, y))
      {
        r.why = "the target is beyond the flat chart of the surface around the edit";
      }
      return r.why.empty() ? OnChart(MovePoint(flat, u, v, planar[ip], x, y, planar, options)) : r;
    },
    [&](const std::vector<SurfaceDegeneratePoint>& after) {
      std::vector<SurfaceDegeneratePoint> extra;
      std::string why;
      if (!MatchPoints(others, after, 1.5 * h, extra, why))
      {
        return why;
      }
      if (extra.size() != 1 || extra[0].index != p.index ||
        Distance(Position(extra[0]), at) > (2.0 + std::abs(order)) * h)
      {
        return std::string("on the surface the moved point did not arrive at the target alone");
      }
      return std::string();
    });
}

std::string ApplySurfaceEdits(const std::vector<FieldEdit>& edits,
  const SurfaceTransport& transport, const PolarMapper& mapper, SurfaceField& field)
{
  const SurfaceMesh& mesh = transport.Mesh();
  for (std::size_t k = 0; k < edits.size(); ++k)
  {
    const FieldEdit& e = edits[k];
    std::string why;
    std::vector<Id> region;
    if (!e.surfaceRegion.empty())
    {
      why = SurfaceRegionInsidePolygon(mesh, e.surfaceRegion, region);
    }
    if (why.empty())
    {
      switch (e.type)
      {
        case EditType::Rotate:
        case EditType::Reflect:
          why = ApplySurfaceMatrixAction(mapper,
            e.type == EditType::Rotate ? MatrixActionKind::Rotate : MatrixActionKind::Reflect,
            e.angle, region, field);
          break;
        case EditType::Smooth:
        {
          SmoothingOptions options;
          options.iterations = e.iterations;
          options.weights = e.uniform ? LaplacianWeights::Uniform : LaplacianWeights::Cotangent;
          why = SmoothSurfaceRegion(transport, region, field, options);
          break;
        }
        case EditType::Cancel:
        case EditType::Move:
        {
          const auto points = FindSurfaceDegeneratePoints(transport, field);
          if (points.empty())
          {
            why = "the field has no degenerate points";
            break;
          }
          TopologicalEditOptions options;
          options.minimumRadius = e.radius;
          const SurfaceDegeneratePoint& a = points[NearestSurfaceDegeneratePoint(points, e.surfaceFirst)];
          why = e.type == EditType::Cancel
            ? CancelSurfacePair(transport, mapper, field, a,
                points[NearestSurfaceDegeneratePoint(points, e.surfaceSecond)], points, options)
                .why
            : MoveSurfacePoint(transport, mapper, field, a, e.surfaceSecond, points, options).why;
          break;
        }
      }
    }
    if (!why.empty())
    {
      return "edits[" + std::to_string(k) + "]: " + why;
    }
  }
  return {};
}

} // namespace tfd
