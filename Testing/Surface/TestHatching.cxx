// Pen-and-ink hatching (Hatching.h): the lines lie on the surface, follow their eigenvector
// field, keep their spacing and cover the surface; the curvature hatching of a cylinder is its
// rings and rulings; the drawing removes hidden lines, inks only the dark side and draws the
// silhouette; bad spacings and fields get their errors.
#include "Meshes.h"
#include "SurfaceFields.h"

#include "CurvatureTensor.h"
#include "Error.h"
#include "Hatching.h"
#include "detail/PointHash.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

namespace
{
using tfd::SurfaceMesh;
using tfd::SurfaceTrace;
using Vector = SurfaceMesh::Vector;

Vector At(const SurfaceTrace& t, std::size_t k)
{
  return { t.xyz[3 * k], t.xyz[3 * k + 1], t.xyz[3 * k + 2] };
}
double Dot(const Vector& a, const Vector& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
Vector Sub(const Vector& a, const Vector& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
double Distance(const Vector& a, const Vector& b)
{
  const Vector d = Sub(a, b);
  return std::sqrt(Dot(d, d));
}

struct Hatched
{
  SurfaceMesh mesh;
  std::unique_ptr<tfd::SurfaceTransport> transport;
  tfd::SurfaceField field;
  tfd::HatchingLines lines;
  double spacing = 0.0;
};

Hatched HatchCurvature(const tfd::TriangleSoup& soup, double spacing)
{
  Hatched h;
  h.mesh = tfdtest::Build(soup);
  h.transport = std::make_unique<tfd::SurfaceTransport>(h.mesh);
  h.field = tfd::CurvatureTensor(h.mesh).tensor;
  h.spacing = spacing;
  tfd::HatchingOptions o;
  o.spacing = spacing;
  h.lines = tfd::TraceHatching(*h.transport, h.field, o);
  return h;
}
} // namespace

// On an ellipsoid (three different axes: four umbilics, a smooth curvature field elsewhere):
// every point on its triangle, every segment within 2 degrees of its family's eigenvector at
// its middle (away from the umbilics), no two lines of a family closer than the test distance
// (half the spacing, less the 0.8% the sampled separation test allows), and every vertex within
// one spacing of a line of each family.
TEST(Hatching, LinesStayOnTheSurfaceFollowTheFieldAndKeepTheirSpacing)
{
  const Hatched h = HatchCurvature(tfdtest::Ellipsoid(5, 1.0, 0.7, 0.45), 0.06);
  const SurfaceMesh& mesh = h.mesh;
  const tfd::SurfaceEigenvectors eigen(*h.transport, h.field);
  std::vector<Vector> umbilics;
  for (const auto& p : tfd::FindSurfaceDegeneratePoints(*h.transport, h.field))
  {
    umbilics.push_back({ p.x, p.y, p.z });
  }
  EXPECT_EQ(umbilics.size(), 4u);
  const double edge = mesh.TypicalEdgeLength();
  const double deg = tfdtest::SurfacePi / 180.0;
  for (int f = 0; f < 2; ++f)
  {
    const auto& family = f == 0 ? h.lines.major : h.lines.minor;
    const tfd::EigenFamily which = f == 0 ? tfd::EigenFamily::Major : tfd::EigenFamily::Minor;
    ASSERT_GT(family.size(), 10u);
    int checked = 0;
    std::vector<std::pair<Vector, std::size_t>> samples;
    for (std::size_t l = 0; l < family.size(); ++l)
    {
      const SurfaceTrace& line = family[l];
      EXPECT_GE(line.length, h.spacing);
      for (std::size_t k = 0; k < line.triangles.size(); ++k)
      {
        const Vector q = At(line, k);
        samples.push_back({ q, l });
        const SurfaceMesh::Id t = line.triangles[k];
        const auto b = mesh.Barycentric(t, q);
        const Vector n = mesh.TriangleNormal(t);
        ASSERT_LT(std::abs(Dot(Sub(q, mesh.Point(mesh.Triangle(t)[0])), n)), 1e-9) << l << " " << k;
        ASSERT_GT(std::min({ b[0], b[1], b[2] }), -1e-7) << l << " " << k;
        if (k + 1 == line.triangles.size() || line.end == tfd::Termination::Closed)
        {
          continue;
        }
        const Vector r = At(line, k + 1), m = { 0.5 * (q[0] + r[0]), 0.5 * (q[1] + r[1]),
                                            0.5 * (q[2] + r[2]) };
        bool nearUmbilic = false;
        for (const Vector& u : umbilics)
        {
          nearUmbilic = nearUmbilic || Distance(u, m) < 3.0 * edge;
        }
        if (nearUmbilic || Distance(q, r) < 1e-3 * edge)
        {
          continue;
        }
        auto bm = mesh.Barycentric(t, m);
        for (double& c : bm)
        {
          c = std::clamp(c, 0.0, 1.0);
        }
        const double sum = bm[0] + bm[1] + bm[2];
        for (double& c : bm)
        {
          c /= sum;
        }
        double d2[2];
        const double any[2] = { 1.0, 0.0 };
        ASSERT_TRUE(eigen.Direction(eigen.At(t, bm), which, any, d2));
        const Vector e = eigen.ToWorld(t, d2), s = Sub(r, q);
        const double cosine = std::abs(Dot(e, s)) / std::sqrt(Dot(s, s));
        // The chord from a sample inside its triangle follows the field within 2 degrees; one
        // that starts on an edge (just carried into the triangle) within 3: the two triangles'
        // linear fields meet there only up to the connection's discretisation.
        const bool inside = std::min({ b[0], b[1], b[2] }) > 1e-9;
        EXPECT_GT(cosine, std::cos((inside ? 2.0 : 3.0) * deg))
          << "family " << f << " line " << l << " step " << k;
        checked += inside;
      }
    }
    EXPECT_GT(checked, 1000);
    // Separation: brute force over a subset of the samples.
    const double test = 0.5 * h.spacing * (1.0 - 0.008);
    for (std::size_t i = 0; i < samples.size(); i += 23)
    {
      for (std::size_t j = 0; j < samples.size(); ++j)
      {
        if (samples[i].second != samples[j].second)
        {
          ASSERT_GE(Distance(samples[i].first, samples[j].first), test) << i << " " << j;
        }
      }
    }
    // Coverage.
    // Coverage, through the hash that PointHashAgreesWithAScan holds to a scan.
    tfd::detail::PointHash all(h.spacing);
    for (const auto& s : samples)
    {
      all.Add(s.first);
    }
    int far = 0;
    for (SurfaceMesh::Id p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      far += !all.Near(mesh.Point(p), h.spacing);
    }
    EXPECT_LE(far, mesh.NumberOfPoints() / 100) << "family " << f;
  }
}

// The cylinder bends around its axis only: the major lines (of k1 = 1/r) are its rings, at one
// height each, closed; the minor ones (k2 = 0) its rulings, at one angle each.
TEST(Hatching, TheCurvatureHatchingOfACylinderIsRingsAndRulings)
{
  const double spacing = 0.15;
  const Hatched h = HatchCurvature(tfdtest::Cylinder(120, 40, 1.0, 2.0), spacing);
  // About height / spacing rings and circumference / spacing rulings.
  EXPECT_GE(h.lines.major.size(), 10u);
  EXPECT_LE(h.lines.major.size(), 16u);
  EXPECT_GE(h.lines.minor.size(), 35u);
  EXPECT_LE(h.lines.minor.size(), 48u);
  for (const SurfaceTrace& ring : h.lines.major)
  {
    double lo = 1e9, hi = -1e9;
    for (std::size_t k = 0; k < ring.triangles.size(); ++k)
    {
      lo = std::min(lo, At(ring, k)[2]);
      hi = std::max(hi, At(ring, k)[2]);
    }
    EXPECT_LT(hi - lo, 0.01);
    EXPECT_EQ(ring.end, tfd::Termination::Closed);
    EXPECT_NEAR(ring.length, 2.0 * tfdtest::SurfacePi, 0.05);
  }
  for (const SurfaceTrace& ruling : h.lines.minor)
  {
    const double a0 = std::atan2(At(ruling, 0)[1], At(ruling, 0)[0]);
    double spread = 0.0;
    for (std::size_t k = 0; k < ruling.triangles.size(); ++k)
    {
      const double a = std::atan2(At(ruling, k)[1], At(ruling, k)[0]);
      spread = std::max(spread, std::abs(std::remainder(a - a0, 2.0 * tfdtest::SurfacePi)));
    }
    EXPECT_LT(spread, 0.01);
    EXPECT_EQ(ruling.end, tfd::Termination::Boundary);
  }
}

// A unit sphere seen along -z, lit from the upper left front: lines on the back hemisphere and
// on a sphere hidden behind it draw no ink, a line on the lit side none either, a line on the
// dark lower right side is inked; the silhouette is the projected unit circle.
TEST(Hatching, TheDrawingRemovesHiddenLinesInksTheDarkSideAndDrawsTheSilhouette)
{
  tfd::TriangleSoup soup = tfdtest::Icosphere(4);
  const tfd::TriangleSoup behind = tfdtest::Icosphere(3, 0.3);
  const std::int64_t base = static_cast<std::int64_t>(soup.xyz.size() / 3);
  for (std::size_t k = 0; k < behind.xyz.size(); k += 3)
  {
    soup.xyz.insert(soup.xyz.end(), { behind.xyz[k], behind.xyz[k + 1], behind.xyz[k + 2] - 2.0 });
  }
  for (std::int64_t id : behind.triangles)
  {
    soup.triangles.push_back(id + base);
  }
  const SurfaceMesh mesh = tfdtest::Build(soup);
  // A short line: the points of a small circle about `centre`, each in the triangle nearest it.
  auto circle = [&](const Vector& centre, double radius, SurfaceMesh::Id first, SurfaceMesh::Id last) {
    SurfaceTrace t;
    const double r = std::sqrt(Dot(centre, centre));
    for (int k = 0; k <= 20; ++k)
    {
      const double a = 2.0 * tfdtest::SurfacePi * k / 20.0;
      Vector q = { centre[0] + radius * std::cos(a), centre[1] + radius * std::sin(a), centre[2] };
      SurfaceMesh::Id best = -1;
      double bestDistance = 1e9;
      for (SurfaceMesh::Id c = first; c < last; ++c)
      {
        const auto v = mesh.Triangle(c);
        Vector g = { 0.0, 0.0, 0.0 };
        for (int j = 0; j < 3; ++j)
        {
          for (int a2 = 0; a2 < 3; ++a2)
          {
            g[a2] += mesh.Point(v[j])[a2] / 3.0;
          }
        }
        if (Distance(g, q) < bestDistance)
        {
          bestDistance = Distance(g, q);
          best = c;
        }
      }
      // Onto the triangle's plane.
      const Vector n = mesh.TriangleNormal(best);
      const double off = Dot(Sub(q, mesh.Point(mesh.Triangle(best)[0])), n);
      q = { q[0] - off * n[0], q[1] - off * n[1], q[2] - off * n[2] };
      t.xyz.insert(t.xyz.end(), q.begin(), q.end());
      t.triangles.push_back(best);
    }
    (void)r;
    return t;
  };
  const SurfaceMesh::Id big = static_cast<SurfaceMesh::Id>(tfdtest::Icosphere(4).triangles.size() / 3);
  const double s = 1.0 / std::sqrt(3.0);
  tfd::HatchingLines lines;
  lines.major.push_back(circle({ 0.0, 0.0, -0.98 }, 0.15, 0, big));          // back
  lines.major.push_back(circle({ 0.0, 0.0, -1.72 }, 0.08, big, mesh.NumberOfTriangles())); // hidden
  lines.major.push_back(circle({ -0.4, 0.5, 0.75 }, 0.1, 0, big));           // lit
  lines.major.push_back(circle({ 0.75 * s * 1.2, -0.75 * s * 1.2, 0.6 }, 0.1, 0, big)); // dark
  tfd::HatchingView view;
  view.width = 400;
  view.height = 400;
  const tfd::HatchingDrawing drawing = tfd::DrawHatching(mesh, lines, view);
  int hatches = 0;
  double lo = 1e9, hi = -1e9;
  const double centre = 200.0, radius = 0.92 * 400 / 2.0;
  for (const tfd::InkLine& ink : drawing.lines)
  {
    if (ink.kind == tfd::InkLine::Silhouette)
    {
      for (std::size_t k = 0; k < ink.width.size(); ++k)
      {
        const double r = std::hypot(ink.xy[2 * k] - centre, ink.xy[2 * k + 1] - centre);
        lo = std::min(lo, r);
        hi = std::max(hi, r);
      }
      continue;
    }
    ++hatches;
    // Only the dark line: lower right of the centre (screen y grows downwards).
    for (std::size_t k = 0; k < ink.width.size(); ++k)
    {
      EXPECT_GT(ink.xy[2 * k], centre + 0.3 * radius);
      EXPECT_GT(ink.xy[2 * k + 1], centre + 0.3 * radius);
      EXPECT_GT(ink.width[k], 0.2 * view.lineWidth);
      EXPECT_LE(ink.width[k], view.lineWidth);
    }
  }
  EXPECT_GE(hatches, 1);
  EXPECT_GT(lo, radius - 2.0);
  EXPECT_LT(hi, radius + 1.0);
  // Pixels: ink on the silhouette's right end, paper at the middle; the SVG has the lines.
  const tfd::Raster<unsigned char> picture = tfd::RasterizeDrawing(drawing);
  ASSERT_EQ(picture.width, 400);
  EXPECT_LT(picture(static_cast<int>(std::lround(centre + hi)), 200), 128);
  EXPECT_EQ(picture(200, 200), 255);
  const std::string svg = tfd::DrawingSvg(drawing);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  std::size_t polylines = 0;
  for (std::size_t at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1))
  {
    ++polylines;
  }
  EXPECT_GE(polylines, drawing.lines.size());
}

TEST(Hatching, BadSpacingsAndFieldsGetTheirErrors)
{
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Icosphere(2));
  const tfd::SurfaceTransport transport(mesh);
  const tfd::SurfaceField field = tfd::CurvatureTensor(mesh).tensor;
  auto message = [&](double spacing, const tfd::SurfaceField& f) {
    tfd::HatchingOptions o;
    o.spacing = spacing;
    try
    {
      tfd::TraceHatching(transport, f, o);
    }
    catch (const tfd::Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message(0.0, field).find("positive number"), std::string::npos);
  EXPECT_NE(message(std::nan(""), field).find("positive number"), std::string::npos);
  EXPECT_NE(message(-0.1, field).find("positive number"), std::string::npos);
  EXPECT_NE(message(1e-6, field).find("too small"), std::string::npos);
  // A field of another mesh (another vertex count), and one with a NaN.
  const SurfaceMesh other = tfdtest::Build(tfdtest::Icosphere(3));
  EXPECT_NE(message(0.2, tfd::CurvatureTensor(other).tensor).find("values for a surface of"),
    std::string::npos);
  tfd::SurfaceField bad = field;
  bad.u[7] = std::nan("");
  EXPECT_NE(message(0.2, bad).find("not finite at vertex 7"), std::string::npos);
  EXPECT_EQ(message(0.2, field), "");
}
