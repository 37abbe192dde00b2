#include "Remeshing.h"

#include "Error.h"
#include "detail/Vector3.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace tfd
{

namespace
{
using Id = SurfaceMesh::Id;
using Vector = SurfaceMesh::Vector;
using detail::Cross;
using detail::Dot;
using detail::Sub;

Vector At(const std::vector<double>& xyz, std::size_t k)
{
  return { xyz[3 * k], xyz[3 * k + 1], xyz[3 * k + 2] };
}

// The closest points of segments p0-p1 and q0-q1 as fractions s, t along them; false when the
// segments are (nearly) parallel, which a major and a minor piece never are where they cross.
bool ClosestFractions(const Vector& p0, const Vector& p1, const Vector& q0, const Vector& q1,
  double& s, double& t)
{
  const Vector d1 = Sub(p1, p0), d2 = Sub(q1, q0), r = Sub(p0, q0);
  const double a = Dot(d1, d1), e = Dot(d2, d2), b = Dot(d1, d2), c = Dot(d1, r), f = Dot(d2, r);
  const double den = a * e - b * b;
  if (!(a > 0.0) || !(e > 0.0) || !(den > 1e-12 * a * e))
  {
    return false;
  }
  s = std::clamp((b * f - c * e) / den, 0.0, 1.0);
  t = (b * s + f) / e;
  if (t < 0.0 || t > 1.0)
  {
    t = std::clamp(t, 0.0, 1.0);
    s = std::clamp((b * t - c) / a, 0.0, 1.0);
  }
  return true;
}

// Where a major line crosses a minor line.
struct Crossing
{
  std::size_t major = 0, minor = 0; // line indices
  double majorAt = 0.0, minorAt = 0.0; // arc length along each
  Vector point{};
  int turn = 1; // sign of (major forward x minor forward) . n
  Vector normal{}; // of the triangle it was found in
};

// One line's arc length at each of its points.
std::vector<double> ArcLengths(const SurfaceTrace& line)
{
  const std::size_t n = line.triangles.size();
  std::vector<double> s(n, 0.0);
  for (std::size_t k = 1; k < n; ++k)
  {
    const Vector d = Sub(At(line.xyz, k), At(line.xyz, k - 1));
    s[k] = s[k - 1] + std::sqrt(Dot(d, d));
  }
  return s;
}

// Every crossing of a major and a minor piece. A piece lies in the triangle of its first or its
// last point (a tracing step stops on the edge it leaves by), so two pieces that cross share one
// of those triangles; a crossing found from both (at a shared end) is kept once.
std::vector<Crossing> FindCrossings(const SurfaceMesh& mesh,
  const std::vector<SurfaceTrace>& major, const std::vector<SurfaceTrace>& minor)
{
  const double tolerance = 1e-6 * mesh.TypicalEdgeLength();
  // Minor pieces by triangle: (triangle, line, piece) sorted.
  std::vector<std::array<std::size_t, 3>> pieces;
  for (std::size_t l = 0; l < minor.size(); ++l)
  {
    const auto& tri = minor[l].triangles;
    for (std::size_t k = 1; k < tri.size(); ++k)
    {
      pieces.push_back({ static_cast<std::size_t>(tri[k - 1]), l, k });
      if (tri[k] != tri[k - 1])
      {
        pieces.push_back({ static_cast<std::size_t>(tri[k]), l, k });
      }
    }
  }
  std::sort(pieces.begin(), pieces.end());
  std::vector<std::vector<double>> minorLengths(minor.size());
  for (std::size_t l = 0; l < minor.size(); ++l)
  {
    minorLengths[l] = ArcLengths(minor[l]);
  }
  std::vector<Crossing> crossings;
  for (std::size_t m = 0; m < major.size(); ++m)
  {
    const SurfaceTrace& line = major[m];
    const std::vector<double> along = ArcLengths(line);
    for (std::size_t k = 1; k < line.triangles.size(); ++k)
    {
      const Vector p0 = At(line.xyz, k - 1), p1 = At(line.xyz, k);
      for (const Id t : { line.triangles[k - 1], line.triangles[k] })
      {
        auto it = std::lower_bound(pieces.begin(), pieces.end(),
          std::array<std::size_t, 3>{ static_cast<std::size_t>(t), 0, 0 });
        for (; it != pieces.end() && (*it)[0] == static_cast<std::size_t>(t); ++it)
        {
          const SurfaceTrace& other = minor[(*it)[1]];
          const std::size_t j = (*it)[2];
          const Vector q0 = At(other.xyz, j - 1), q1 = At(other.xyz, j);
          double s, u;
          if (!ClosestFractions(p0, p1, q0, q1, s, u))
          {
            continue;
          }
          const Vector dp = Sub(p1, p0), dq = Sub(q1, q0);
          const Vector a = { p0[0] + s * dp[0], p0[1] + s * dp[1], p0[2] + s * dp[2] };
          const Vector b = { q0[0] + u * dq[0], q0[1] + u * dq[1], q0[2] + u * dq[2] };
          const Vector gap = Sub(a, b);
          if (Dot(gap, gap) > tolerance * tolerance)
          {
            continue;
          }
          Crossing c;
          c.major = m;
          c.minor = (*it)[1];
          c.majorAt = along[k - 1] + s * (along[k] - along[k - 1]);
          const auto& ml = minorLengths[c.minor];
          c.minorAt = ml[j - 1] + u * (ml[j] - ml[j - 1]);
          c.point = { 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) };
          c.normal = mesh.TriangleNormal(t);
          c.turn = Dot(Cross(dp, dq), c.normal) >= 0.0 ? 1 : -1;
          crossings.push_back(c);
        }
        if (line.triangles[k] == line.triangles[k - 1])
        {
          break;
        }
      }
    }
  }
  // The same crossing seen from two pieces or two triangles: one vertex.
  std::sort(crossings.begin(), crossings.end(), [](const Crossing& a, const Crossing& b) {
    return std::tie(a.major, a.minor, a.majorAt) < std::tie(b.major, b.minor, b.majorAt);
  });
  std::vector<Crossing> unique;
  const double same = 1e-5 * mesh.TypicalEdgeLength();
  for (const Crossing& c : crossings)
  {
    bool seen = false;
    for (std::size_t k = unique.size(); k-- > 0;)
    {
      const Crossing& u = unique[k];
      if (u.major != c.major || u.minor != c.minor)
      {
        break;
      }
      const Vector d = Sub(u.point, c.point);
      seen = seen || Dot(d, d) < same * same;
    }
    if (!seen)
    {
      unique.push_back(c);
    }
  }
  return unique;
}

// The line graph: per vertex four slots, the major line forward and backward, the minor line
// forward and backward, each the neighbour along it (or -1) and the slot it arrives by there.
constexpr int MajorForward = 0, MajorBackward = 1, MinorForward = 2, MinorBackward = 3;

struct LineGraph
{
  std::vector<Vector> points;
  std::vector<int> turn;
  std::vector<Id> next;       // 4 per vertex
  std::vector<signed char> back; // 4 per vertex

  void Link(Id a, int slotA, Id b, int slotB)
  {
    this->next[4 * a + slotA] = b;
    this->back[4 * a + slotA] = static_cast<signed char>(slotB);
    this->next[4 * b + slotB] = a;
    this->back[4 * b + slotB] = static_cast<signed char>(slotA);
  }
  int Degree(Id v) const
  {
    int d = 0;
    for (int s = 0; s < 4; ++s)
    {
      d += this->next[4 * v + s] >= 0 ? 1 : 0;
    }
    return d;
  }
  // The slots of v counterclockwise around its normal: the minor forward direction is a quarter
  // turn counterclockwise from the major forward one when turn > 0.
  std::array<int, 4> Order(Id v) const
  {
    return this->turn[v] > 0
      ? std::array<int, 4>{ MajorForward, MinorForward, MajorBackward, MinorBackward }
      : std::array<int, 4>{ MajorForward, MinorBackward, MajorBackward, MinorForward };
  }
  // The slot of v next clockwise from `slot` that has an edge.
  int Clockwise(Id v, int slot) const
  {
    const auto order = this->Order(v);
    const int at = static_cast<int>(std::find(order.begin(), order.end(), slot) - order.begin());
    for (int k = 1; k <= 4; ++k)
    {
      const int s = order[(at + 4 - k) % 4];
      if (this->next[4 * v + s] >= 0)
      {
        return s;
      }
    }
    return slot;
  }
};

// Links the vertices along each line of one family in the order of arc length (and the last to
// the first on a closed line).
void LinkAlong(LineGraph& graph, const std::vector<SurfaceTrace>& lines,
  const std::vector<std::vector<std::pair<double, Id>>>& onLine, int forward, int backward)
{
  for (std::size_t l = 0; l < lines.size(); ++l)
  {
    auto stops = onLine[l];
    std::sort(stops.begin(), stops.end());
    for (std::size_t k = 1; k < stops.size(); ++k)
    {
      graph.Link(stops[k - 1].second, forward, stops[k].second, backward);
    }
    if (lines[l].end == Termination::Closed && stops.size() >= 3)
    {
      graph.Link(stops.back().second, forward, stops.front().second, backward);
    }
  }
}

// Removes vertices of degree one until none is left, with their edges; returns the edges gone.
std::size_t RemoveDangling(LineGraph& graph)
{
  const Id n = static_cast<Id>(graph.points.size());
  std::vector<Id> queue;
  for (Id v = 0; v < n; ++v)
  {
    if (graph.Degree(v) == 1)
    {
      queue.push_back(v);
    }
  }
  std::size_t removed = 0;
  while (!queue.empty())
  {
    const Id v = queue.back();
    queue.pop_back();
    for (int s = 0; s < 4; ++s)
    {
      const Id w = graph.next[4 * v + s];
      if (w < 0)
      {
        continue;
      }
      graph.next[4 * w + graph.back[4 * v + s]] = -1;
      graph.next[4 * v + s] = -1;
      ++removed;
      if (graph.Degree(w) == 1)
      {
        queue.push_back(w);
      }
    }
  }
  return removed;
}

Vector FaceArea(const std::vector<Vector>& points, const std::vector<Id>& face)
{
  Vector area = { 0.0, 0.0, 0.0 };
  for (std::size_t k = 0; k < face.size(); ++k)
  {
    const Vector c = Cross(points[face[k]], points[face[(k + 1) % face.size()]]);
    area = { area[0] + c[0], area[1] + c[1], area[2] + c[2] };
  }
  return area;
}

} // namespace

SurfaceTrace CloseSelfApproach(const SurfaceTrace& line, double closing, double test, double lag)
{
  const std::size_t n = line.triangles.size();
  if (line.end == Termination::Closed || n < 3 || !(test > 0.0))
  {
    return line;
  }
  const std::vector<double> along = ArcLengths(line);
  // Earlier points, in cells of the test distance, entered once the walk is `lag` past them.
  std::unordered_map<long long, std::vector<std::size_t>> cells;
  const auto key = [test](const Vector& q, int dx, int dy, int dz) {
    const auto c = [test](double v, int d) { return static_cast<long long>(std::floor(v / test)) + d; };
    return (c(q[0], dx) * 73856093LL) ^ (c(q[1], dy) * 19349663LL) ^ (c(q[2], dz) * 83492791LL);
  };
  std::size_t entered = 0;
  for (std::size_t k = 0; k < n; ++k)
  {
    const Vector q = At(line.xyz, k);
    for (; entered < k && along[entered] <= along[k] - lag; ++entered)
    {
      cells[key(At(line.xyz, entered), 0, 0, 0)].push_back(entered);
    }
    std::size_t nearest = n;
    double best = test * test;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
        {
          const auto it = cells.find(key(q, dx, dy, dz));
          if (it == cells.end())
          {
            continue;
          }
          for (const std::size_t j : it->second)
          {
            const Vector d = Sub(At(line.xyz, j), q);
            if (Dot(d, d) < best)
            {
              best = Dot(d, d);
              nearest = j;
            }
          }
        }
    if (nearest == n)
    {
      continue;
    }
    SurfaceTrace cut;
    const std::size_t first = best <= closing * closing ? nearest : 0;
    cut.xyz.assign(line.xyz.begin() + 3 * first, line.xyz.begin() + 3 * (k + 1));
    cut.triangles.assign(line.triangles.begin() + first, line.triangles.begin() + k + 1);
    cut.length = along[k] - along[first];
    cut.end = first == nearest ? Termination::Closed : Termination::Cycle;
    return cut;
  }
  return line;
}

Vector PolygonMesh::Centroid(Id f) const
{
  Vector c = { 0.0, 0.0, 0.0 };
  for (Id k = this->offsets[f]; k < this->offsets[f + 1]; ++k)
  {
    for (int i = 0; i < 3; ++i)
    {
      c[i] += this->xyz[3 * this->connectivity[k] + i];
    }
  }
  const double n = static_cast<double>(this->Sides(f));
  return { c[0] / n, c[1] / n, c[2] / n };
}

std::string CheckRemeshingOptions(const RemeshingOptions& options, const SurfaceMesh& mesh)
{
  if (!std::isfinite(options.stepSize) || !(options.stepSize > 0.0))
  {
    return "the tracing step must be a positive number of edge lengths";
  }
  const double step = options.stepSize * mesh.TypicalEdgeLength();
  if (!std::isfinite(options.spacing) || !(options.spacing > 0.0))
  {
    return "the spacing must be a positive number (the distance between neighbouring lines)";
  }
  if (options.spacing < step)
  {
    return "the spacing " + std::to_string(options.spacing) +
      " is below a tracing step of this mesh (" + std::to_string(step) + ")";
  }
  double area = 0.0;
  for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    area += mesh.TriangleArea(t);
  }
  if (area / (options.spacing * options.spacing) > 1e7)
  {
    return "the spacing " + std::to_string(options.spacing) +
      " would make more than 10^7 vertices on this surface";
  }
  if (!(options.test > 0.0) || !(options.test <= 1.0))
  {
    return "the test distance must be a fraction of the spacing in (0, 1]";
  }
  if (options.maximumSides < 4)
  {
    return "faces must be allowed at least four sides";
  }
  return "";
}

PolygonMesh LineGraphFaces(const SurfaceMesh& mesh, const std::vector<SurfaceTrace>& major,
  const std::vector<SurfaceTrace>& minor, int maximumSides, RemeshingStatistics* statistics)
{
  const std::vector<Crossing> crossings = FindCrossings(mesh, major, minor);
  LineGraph graph;
  const Id n = static_cast<Id>(crossings.size());
  graph.next.assign(4 * crossings.size(), -1);
  graph.back.assign(4 * crossings.size(), 0);
  std::vector<std::vector<std::pair<double, Id>>> onMajor(major.size()), onMinor(minor.size());
  for (Id v = 0; v < n; ++v)
  {
    const Crossing& c = crossings[v];
    graph.points.push_back(c.point);
    graph.turn.push_back(c.turn);
    onMajor[c.major].push_back({ c.majorAt, v });
    onMinor[c.minor].push_back({ c.minorAt, v });
  }
  LinkAlong(graph, major, onMajor, MajorForward, MajorBackward);
  LinkAlong(graph, minor, onMinor, MinorForward, MinorBackward);
  RemeshingStatistics stats;
  stats.majorLines = major.size();
  stats.minorLines = minor.size();
  stats.intersections = crossings.size();
  stats.danglingEdges = RemoveDangling(graph);

  // The face walks: each edge once each way.
  std::vector<char> walked(4 * crossings.size(), 0);
  std::vector<Id> index(crossings.size(), -1);
  PolygonMesh out;
  std::vector<Id> face;
  for (Id v0 = 0; v0 < n; ++v0)
  {
    for (int s0 = 0; s0 < 4; ++s0)
    {
      if (graph.next[4 * v0 + s0] < 0 || walked[4 * v0 + s0])
      {
        continue;
      }
      face.clear();
      Id v = v0;
      int s = s0;
      do
      {
        walked[4 * v + s] = 1;
        face.push_back(v);
        const Id w = graph.next[4 * v + s];
        const int arrive = graph.back[4 * v + s];
        v = w;
        s = graph.Clockwise(w, arrive);
      } while ((v != v0 || s != s0) && !walked[4 * v + s]);
      bool simple = v == v0 && s == s0;
      std::vector<Id> sorted = face;
      std::sort(sorted.begin(), sorted.end());
      simple = simple && std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
      const int sides = static_cast<int>(face.size());
      bool keep = simple && sides >= 3 && sides <= maximumSides;
      if (keep)
      {
        // Counterclockwise around the surface's normals at its vertices (a walk around a hole
        // turns the other way).
        Vector normal = { 0.0, 0.0, 0.0 };
        for (const Id p : face)
        {
          const Vector& q = crossings[p].normal;
          normal = { normal[0] + q[0], normal[1] + q[1], normal[2] + q[2] };
        }
        keep = Dot(FaceArea(graph.points, face), normal) > 0.0;
      }
      if (!keep)
      {
        ++stats.droppedWalks;
        continue;
      }
      for (const Id p : face)
      {
        if (index[p] < 0)
        {
          index[p] = out.NumberOfPoints();
          out.xyz.insert(out.xyz.end(), graph.points[p].begin(), graph.points[p].end());
        }
        out.connectivity.push_back(index[p]);
      }
      out.offsets.push_back(static_cast<Id>(out.connectivity.size()));
    }
  }
  if (statistics)
  {
    *statistics = stats;
  }
  return out;
}

PolygonMesh AnisotropicRemeshing(const SurfaceEigenvectors& field,
  const std::vector<SurfaceDegeneratePoint>& points, const RemeshingOptions& options,
  RemeshingStatistics* statistics, std::vector<SurfaceTrace>* lines)
{
  const SurfaceMesh& mesh = field.Mesh();
  const std::string why = CheckRemeshingOptions(options, mesh);
  if (!why.empty())
  {
    throw Error(why);
  }
  std::vector<Vector> stopPoints;
  std::vector<Id> stopTriangles;
  for (const auto& p : points)
  {
    stopPoints.push_back({ p.x, p.y, p.z });
    stopTriangles.push_back(p.triangle);
  }
  TraceOptions trace;
  trace.stepSize = options.stepSize;
  const SurfaceStops stops(stopPoints, stopTriangles, trace.stopRadius * mesh.TypicalEdgeLength());
  trace.family = EigenFamily::Major;
  std::vector<SurfaceTrace> major = EvenlySpacedSurfaceHyperstreamlines(
    field, options.spacing, options.test * options.spacing, trace, stops);
  trace.family = EigenFamily::Minor;
  std::vector<SurfaceTrace> minor = EvenlySpacedSurfaceHyperstreamlines(
    field, options.spacing, options.test * options.spacing, trace, stops);
  // A line that comes back to itself goes round once (the tracing closes a line only within half
  // a step of its start, which drift on a coarse estimate misses).
  const double test = options.test * options.spacing;
  for (auto* family : { &major, &minor })
  {
    for (SurfaceTrace& line : *family)
    {
      line = CloseSelfApproach(line, 0.5 * test, test, 2.0 * options.spacing);
    }
  }
  PolygonMesh out = LineGraphFaces(mesh, major, minor, options.maximumSides, statistics);
  if (lines)
  {
    *lines = std::move(major);
    lines->insert(lines->end(), std::make_move_iterator(minor.begin()),
      std::make_move_iterator(minor.end()));
  }
  return out;
}

double QuadFraction(const PolygonMesh& mesh)
{
  const Id faces = mesh.NumberOfFaces();
  Id quads = 0;
  for (Id f = 0; f < faces; ++f)
  {
    quads += mesh.Sides(f) == 4 ? 1 : 0;
  }
  return faces > 0 ? static_cast<double>(quads) / static_cast<double>(faces) : 0.0;
}

std::size_t IrregularFacesNear(
  const PolygonMesh& mesh, const std::vector<Vector>& points, double radius)
{
  std::size_t count = 0;
  for (Id f = 0; f < mesh.NumberOfFaces(); ++f)
  {
    if (mesh.Sides(f) == 4)
    {
      continue;
    }
    const Vector c = mesh.Centroid(f);
    count += std::any_of(points.begin(), points.end(), [&](const Vector& p) {
      const Vector d = Sub(c, p);
      return Dot(d, d) <= radius * radius;
    }) ? 1 : 0;
  }
  return count;
}

} // namespace tfd
