#include "Hatching.h"

#include "Error.h"
#include "Parallel.h"
#include "SurfaceDegeneratePoints.h"
#include "detail/Vector3.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <sstream>

namespace tfd
{

namespace
{
using Id = SurfaceMesh::Id;
using Vector = SurfaceMesh::Vector;
using detail::Dot;
using detail::Cross;

Vector Unit(const Vector& a)
{
  const double l = std::sqrt(Dot(a, a));
  return { a[0] / l, a[1] / l, a[2] / l };
}
} // namespace

HatchingLines TraceHatching(
  const SurfaceTransport& transport, const SurfaceField& field, const HatchingOptions& options)
{
  const SurfaceMesh& mesh = transport.Mesh();
  const double spacing = options.spacing, edge = mesh.TypicalEdgeLength();
  if (!std::isfinite(spacing) || !(spacing > 0.0))
  {
    throw Error("the hatching spacing must be a positive number (got " + std::to_string(spacing) +
      ")");
  }
  if (spacing < 0.25 * edge || mesh.BoundingDiagonal() / spacing > 20000.0)
  {
    throw Error("the hatching spacing " + std::to_string(spacing) +
      " is too small for this surface (at least " + std::to_string(0.25 * edge) +
      ", a quarter of its typical edge)");
  }
  if (!(options.testRatio > 0.0 && options.testRatio <= 1.0) || !(options.stepSize > 0.0))
  {
    throw Error("the hatching test ratio must be in (0, 1] and the step positive");
  }
  const std::size_t n = static_cast<std::size_t>(mesh.NumberOfPoints());
  if (field.u.size() != n || field.v.size() != n)
  {
    throw Error("the field has " + std::to_string(field.u.size()) + " values for a surface of " +
      std::to_string(n) + " vertices");
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    if (!std::isfinite(field.u[k]) || !std::isfinite(field.v[k]))
    {
      throw Error("the field is not finite at vertex " + std::to_string(k));
    }
  }
  std::vector<Vector> points;
  std::vector<Id> triangles;
  if (options.stopAtDegeneratePoints)
  {
    for (const SurfaceDegeneratePoint& p : FindSurfaceDegeneratePoints(transport, field))
    {
      points.push_back({ p.x, p.y, p.z });
      triangles.push_back(p.triangle);
    }
  }
  TraceOptions trace;
  trace.stepSize = options.stepSize;
  const SurfaceStops stops(std::move(points), std::move(triangles), trace.stopRadius * edge);
  const SurfaceEigenvectors eigen(transport, field);
  HatchingLines lines;
  // The families are independent: one per thread.
  ParallelForEach(0, 2, [&](std::int64_t f) {
    TraceOptions o = trace;
    o.family = f == 0 ? EigenFamily::Major : EigenFamily::Minor;
    (f == 0 ? lines.major : lines.minor) = EvenlySpacedSurfaceHyperstreamlines(
      eigen, spacing, options.testRatio * spacing, o, stops);
  });
  return lines;
}

namespace
{
// An orthographic camera: screen x along `right`, y along `up` (drawn downwards), depth along
// `eye` (larger is nearer), scaled and shifted to fit the surface in the picture.
struct Camera
{
  Vector right, up, eye, light;
  double scale = 1.0, x0 = 0.0, y0 = 0.0;
  int width = 0, height = 0;

  void Project(const Vector& p, double& sx, double& sy, double& depth) const
  {
    sx = (Dot(p, this->right) - this->x0) * this->scale;
    sy = (this->y0 - Dot(p, this->up)) * this->scale;
    depth = Dot(p, this->eye);
  }
};

Camera MakeCamera(const SurfaceMesh& mesh, const HatchingView& view)
{
  const double deg = 3.14159265358979323846 / 180.0;
  const double az = view.azimuth * deg, el = view.elevation * deg;
  Camera c;
  c.eye = { std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el) };
  c.right = { std::cos(az), 0.0, -std::sin(az) };
  c.up = Cross(c.eye, c.right);
  // The light from the viewer's upper left, in front.
  for (int a = 0; a < 3; ++a)
  {
    c.light[a] = -0.45 * c.right[a] + 0.55 * c.up[a] + 0.7 * c.eye[a];
  }
  c.light = Unit(c.light);
  double lo[2] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::max() };
  double hi[2] = { -lo[0], -lo[1] };
  for (Id p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const double s[2] = { Dot(mesh.Point(p), c.right), Dot(mesh.Point(p), c.up) };
    for (int a = 0; a < 2; ++a)
    {
      lo[a] = std::min(lo[a], s[a]);
      hi[a] = std::max(hi[a], s[a]);
    }
  }
  const double w = std::max(hi[0] - lo[0], 1e-300), h = std::max(hi[1] - lo[1], 1e-300);
  c.width = std::clamp(view.width, 16, 8192);
  c.height = view.height > 0 ? std::clamp(view.height, 16, 8192)
                             : std::clamp(static_cast<int>(std::lround(c.width * h / w)), 16, 8192);
  // A margin of 4% of the picture around the surface.
  c.scale = std::min(0.92 * c.width / w, 0.92 * c.height / h);
  c.x0 = 0.5 * (lo[0] + hi[0]) - 0.5 * c.width / c.scale;
  c.y0 = 0.5 * (lo[1] + hi[1]) + 0.5 * c.height / c.scale;
  return c;
}

// The nearest depth at every pixel centre, triangle by triangle.
std::vector<float> DepthBuffer(const SurfaceMesh& mesh, const Camera& c)
{
  std::vector<float> depth(
    static_cast<std::size_t>(c.width) * c.height, -std::numeric_limits<float>::infinity());
  for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const auto v = mesh.Triangle(t);
    double x[3], y[3], z[3];
    for (int k = 0; k < 3; ++k)
    {
      c.Project(mesh.Point(v[k]), x[k], y[k], z[k]);
    }
    const double area = (x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]);
    if (area == 0.0)
    {
      continue;
    }
    const int ix0 = std::max(0, static_cast<int>(std::ceil(std::min({ x[0], x[1], x[2] }))));
    const int ix1 = std::min(c.width - 1, static_cast<int>(std::floor(std::max({ x[0], x[1], x[2] }))));
    const int iy0 = std::max(0, static_cast<int>(std::ceil(std::min({ y[0], y[1], y[2] }))));
    const int iy1 = std::min(c.height - 1, static_cast<int>(std::floor(std::max({ y[0], y[1], y[2] }))));
    for (int py = iy0; py <= iy1; ++py)
    {
      for (int px = ix0; px <= ix1; ++px)
      {
        // Barycentric coordinates of the pixel centre (px, py).
        const double l1 = ((px - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (py - y[0])) / area;
        const double l2 = ((x[1] - x[0]) * (py - y[0]) - (px - x[0]) * (y[1] - y[0])) / area;
        const double l0 = 1.0 - l1 - l2;
        if (l0 < 0.0 || l1 < 0.0 || l2 < 0.0)
        {
          continue;
        }
        float& d = depth[static_cast<std::size_t>(py) * c.width + px];
        d = std::max(d, static_cast<float>(l0 * z[0] + l1 * z[1] + l2 * z[2]));
      }
    }
  }
  return depth;
}

// Whether a point at screen (sx, sy) and depth z is not behind the depth buffer, within tol.
bool Visible(const std::vector<float>& depth, const Camera& c, double sx, double sy, double z,
  double tol)
{
  const int px = static_cast<int>(std::lround(sx)), py = static_cast<int>(std::lround(sy));
  if (px < 0 || py < 0 || px >= c.width || py >= c.height)
  {
    return false;
  }
  const float d = depth[static_cast<std::size_t>(py) * c.width + px];
  return !(z < d - tol);
}
} // namespace

HatchingDrawing DrawHatching(
  const SurfaceMesh& mesh, const HatchingLines& lines, const HatchingView& view)
{
  const Camera c = MakeCamera(mesh, view);
  HatchingDrawing drawing;
  drawing.width = c.width;
  drawing.height = c.height;
  // Outward normals: flip everything for a mesh that encloses a negative volume.
  double volume = 0.0;
  for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const auto v = mesh.Triangle(t);
    volume += Dot(mesh.Point(v[0]), Cross(mesh.Point(v[1]), mesh.Point(v[2])));
  }
  const double outward = volume < 0.0 ? -1.0 : 1.0;
  std::vector<double> darkness(static_cast<std::size_t>(mesh.NumberOfPoints()));
  for (Id p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    darkness[p] = 1.0 - std::max(0.0, outward * Dot(mesh.VertexNormal(p), c.light));
  }
  std::vector<signed char> front(static_cast<std::size_t>(mesh.NumberOfTriangles()));
  for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    front[t] = outward * Dot(mesh.TriangleNormal(t), c.eye) > 0.0;
  }
  const std::vector<float> depth = DepthBuffer(mesh, c);
  // Depth slack: the lines lie on the triangles the buffer was drawn from, up to their own
  // chords across curved parts and the buffer's pixel sampling.
  const double tol = mesh.TypicalEdgeLength() + 2.0 / c.scale;

  auto ink = [&](const std::vector<SurfaceTrace>& family, InkLine::Kind kind, double threshold) {
    for (const SurfaceTrace& line : family)
    {
      InkLine piece;
      piece.kind = kind;
      auto flush = [&]() {
        if (piece.width.size() >= 2)
        {
          drawing.lines.push_back(piece);
        }
        piece.xy.clear();
        piece.width.clear();
      };
      for (std::size_t k = 0; k < line.triangles.size(); ++k)
      {
        const Vector q = { line.xyz[3 * k], line.xyz[3 * k + 1], line.xyz[3 * k + 2] };
        const Id t = line.triangles[k];
        double sx, sy, z;
        c.Project(q, sx, sy, z);
        const auto v = mesh.Triangle(t);
        const auto b = mesh.Barycentric(t, q);
        const double dark = b[0] * darkness[v[0]] + b[1] * darkness[v[1]] + b[2] * darkness[v[2]];
        if (!front[t] || dark <= threshold || !Visible(depth, c, sx, sy, z, tol))
        {
          flush();
          continue;
        }
        // Heavier with the darkness: from 0.3 of the width at the threshold to all of it.
        const double weight = std::min(1.0, (dark - threshold) / std::max(1e-6, 0.6 * (1.0 - threshold)));
        const std::size_t m = piece.width.size();
        if (m >= 2 && std::hypot(sx - piece.xy[2 * m - 2], sy - piece.xy[2 * m - 1]) < 0.3 &&
          k + 1 < line.triangles.size())
        {
          continue; // steps cut short at triangle edges: under a third of a pixel apart
        }
        piece.xy.insert(piece.xy.end(), { sx, sy });
        piece.width.push_back(view.lineWidth * (0.3 + 0.7 * weight));
      }
      flush();
    }
  };
  ink(lines.major, InkLine::Major, view.hatchTone);
  ink(lines.minor, InkLine::Minor, view.crossTone);

  // Silhouettes and boundaries: edges with a front-facing triangle on one side and a
  // back-facing one (or none) on the other, visible at their middles, chained at shared
  // vertices into polylines.
  std::multimap<Id, std::pair<Id, Id>> ends; // vertex -> (edge number, other vertex)
  std::vector<std::array<Id, 2>> edges;
  for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      const Id n = mesh.Neighbor(t, k);
      const bool contour = n < 0 ? front[t] != 0 : (n > t && front[t] != front[n]);
      if (!contour)
      {
        continue;
      }
      const auto v = mesh.Triangle(t);
      const Id a = v[k], b = v[(k + 1) % 3];
      const Vector pa = mesh.Point(a), pb = mesh.Point(b);
      double sx, sy, z;
      c.Project({ 0.5 * (pa[0] + pb[0]), 0.5 * (pa[1] + pb[1]), 0.5 * (pa[2] + pb[2]) }, sx, sy, z);
      // More slack than for the hatches: the depth buffer changes fastest at a contour.
      if (!Visible(depth, c, sx, sy, z, 3.0 * tol))
      {
        continue;
      }
      ends.insert({ a, { static_cast<Id>(edges.size()), b } });
      ends.insert({ b, { static_cast<Id>(edges.size()), a } });
      edges.push_back({ a, b });
    }
  }
  std::vector<char> used(edges.size(), 0);
  auto extend = [&](std::vector<Id>& chain) {
    while (true)
    {
      const Id at = chain.back();
      bool grown = false;
      for (auto it = ends.lower_bound(at); it != ends.end() && it->first == at; ++it)
      {
        if (!used[it->second.first])
        {
          used[it->second.first] = 1;
          chain.push_back(it->second.second);
          grown = true;
          break;
        }
      }
      if (!grown)
      {
        return;
      }
    }
  };
  for (std::size_t e = 0; e < edges.size(); ++e)
  {
    if (used[e])
    {
      continue;
    }
    used[e] = 1;
    std::vector<Id> forward = { edges[e][0], edges[e][1] }, backward = { edges[e][0] };
    extend(forward);
    extend(backward);
    InkLine line;
    line.kind = InkLine::Silhouette;
    std::vector<Id> chain(backward.rbegin(), backward.rend());
    chain.insert(chain.end(), forward.begin() + 1, forward.end());
    for (Id p : chain)
    {
      double sx, sy, z;
      c.Project(mesh.Point(p), sx, sy, z);
      line.xy.insert(line.xy.end(), { sx, sy });
      line.width.push_back(view.silhouetteWidth);
    }
    drawing.lines.push_back(std::move(line));
  }
  return drawing;
}

Raster<unsigned char> RasterizeDrawing(const HatchingDrawing& drawing)
{
  // Coverage of each segment as a capsule of its width, a pixel's ink the largest coverage
  // over the segments (so crossings do not blot), with a one-pixel ramp for anti-aliasing.
  std::vector<float> ink(static_cast<std::size_t>(drawing.width) * drawing.height, 0.0f);
  for (const InkLine& line : drawing.lines)
  {
    for (std::size_t k = 0; k + 1 < line.width.size(); ++k)
    {
      const double ax = line.xy[2 * k], ay = line.xy[2 * k + 1];
      const double bx = line.xy[2 * k + 2], by = line.xy[2 * k + 3];
      const double r = 0.25 * (line.width[k] + line.width[k + 1]);
      const double ex = bx - ax, ey = by - ay, len2 = ex * ex + ey * ey;
      const int x0 = std::max(0, static_cast<int>(std::floor(std::min(ax, bx) - r - 1.0)));
      const int x1 = std::min(drawing.width - 1, static_cast<int>(std::ceil(std::max(ax, bx) + r + 1.0)));
      const int y0 = std::max(0, static_cast<int>(std::floor(std::min(ay, by) - r - 1.0)));
      const int y1 = std::min(drawing.height - 1, static_cast<int>(std::ceil(std::max(ay, by) + r + 1.0)));
      for (int y = y0; y <= y1; ++y)
      {
        for (int x = x0; x <= x1; ++x)
        {
          const double s =
            len2 > 0.0 ? std::clamp(((x - ax) * ex + (y - ay) * ey) / len2, 0.0, 1.0) : 0.0;
          const double dx = ax + s * ex - x, dy = ay + s * ey - y;
          const double cover = std::clamp(r + 0.5 - std::sqrt(dx * dx + dy * dy), 0.0, 1.0);
          float& i = ink[static_cast<std::size_t>(y) * drawing.width + x];
          i = std::max(i, static_cast<float>(cover));
        }
      }
    }
  }
  Raster<unsigned char> out(drawing.width, drawing.height, 1, 255);
  for (std::size_t p = 0; p < ink.size(); ++p)
  {
    out.data[p] = static_cast<unsigned char>(std::lround(255.0 * (1.0 - ink[p])));
  }
  return out;
}

std::string DrawingSvg(const HatchingDrawing& drawing)
{
  std::ostringstream svg;
  svg << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << drawing.width << "\" height=\""
      << drawing.height << "\" viewBox=\"0 0 " << drawing.width << " " << drawing.height
      << "\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n"
      << "<g fill=\"none\" stroke=\"black\" stroke-linecap=\"round\" stroke-linejoin=\"round\">\n";
  char number[64];
  for (const InkLine& line : drawing.lines)
  {
    // One polyline per run of equal (quantized) width.
    std::size_t k = 0;
    while (k + 1 < line.width.size())
    {
      const double w = std::max(0.25, std::round(4.0 * line.width[k]) / 4.0);
      std::size_t end = k + 1;
      while (end + 1 < line.width.size() &&
        std::max(0.25, std::round(4.0 * line.width[end]) / 4.0) == w)
      {
        ++end;
      }
      svg << "<polyline stroke-width=\"" << w << "\" points=\"";
      for (std::size_t p = k; p <= end; ++p)
      {
        std::snprintf(number, sizeof number, "%s%.1f,%.1f", p == k ? "" : " ", line.xy[2 * p],
          line.xy[2 * p + 1]);
        svg << number;
      }
      svg << "\"/>\n";
      k = end;
    }
  }
  svg << "</g>\n</svg>\n";
  return svg.str();
}

} // namespace tfd
