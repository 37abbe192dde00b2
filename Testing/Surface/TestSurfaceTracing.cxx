// Lines on surfaces: separatrices and hyperstreamlines stay on the surface and tangent to their
// eigenvector field, leave first-order points along the planar code's directions on a flat
// sheet, and evenly spaced lines keep their distance.
#include "SurfaceFields.h"

#include "DegeneratePoints.h"
#include "Separatrices.h"
#include "TriangleMesh.h"
#include "SurfaceTracing.h"
#include "detail/PointHash.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

using tfd::SurfaceMesh;
using tfd::SurfaceTrace;

namespace
{
using Vector = SurfaceMesh::Vector;

Vector Sample(const SurfaceTrace& t, std::size_t k)
{
  return { t.xyz[3 * k], t.xyz[3 * k + 1], t.xyz[3 * k + 2] };
}

double Distance(const Vector& a, const Vector& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

// Every sample within a tiny distance of its triangle; every segment (away from the degenerate
// points) within 1 degree of the eigenvector at its middle. Returns the segments checked.
int CheckOnSurfaceAndTangent(const tfd::SurfaceEigenvectors& field, const SurfaceTrace& line,
  tfd::EigenFamily family, const std::vector<Vector>& degenerate)
{
  const SurfaceMesh& mesh = field.Mesh();
  const double h = mesh.TypicalEdgeLength(), tiny = 1e-9 * mesh.BoundingDiagonal();
  int checked = 0;
  for (std::size_t k = 0; k < line.triangles.size(); ++k)
  {
    const SurfaceMesh::Id t = line.triangles[k];
    Vector origin, x, y;
    field.Frame(t, origin, x, y);
    const Vector q = Sample(line, k);
    const Vector d = { q[0] - origin[0], q[1] - origin[1], q[2] - origin[2] };
    const Vector n = mesh.TriangleNormal(t);
    EXPECT_LT(std::abs(d[0] * n[0] + d[1] * n[1] + d[2] * n[2]), tiny) << "sample " << k;
    const tfd::SurfaceLocation at = { t, d[0] * x[0] + d[1] * x[1] + d[2] * x[2],
      d[0] * y[0] + d[1] * y[1] + d[2] * y[2] };
    // Inside the triangle: the unfolded point's barycentric coordinates are not negative.
    std::array<double, 3> l;
    {
      const tfd::SurfaceLocation b = field.At(t, { 0.0, 1.0, 0.0 }),
                                 c = field.At(t, { 0.0, 0.0, 1.0 });
      l[2] = at.y / c.y;
      l[1] = (at.x - c.x * l[2]) / b.x;
      l[0] = 1.0 - l[1] - l[2];
    }
    for (double c : l)
    {
      EXPECT_GT(c, -1e-9) << "sample " << k;
    }
    if (k + 1 >= line.triangles.size() || k == 0)
    {
      continue;
    }
    const Vector next = Sample(line, k + 1);
    const double length = Distance(q, next);
    bool nearPoint = false;
    for (const Vector& p : degenerate)
    {
      nearPoint = nearPoint || Distance(p, q) < 3.0 * h || Distance(p, next) < 3.0 * h;
    }
    if (nearPoint || length < 1e-6 * h || k + 2 == line.triangles.size())
    {
      continue;
    }
    double along[2];
    field.FromWorld(t, { next[0] - q[0], next[1] - q[1], next[2] - q[2] }, along);
    const tfd::SurfaceLocation mid = { t, at.x + 0.5 * along[0], at.y + 0.5 * along[1] };
    double e[2];
    if (!field.Direction(mid, family, along, e))
    {
      continue;
    }
    const double cosine = (along[0] * e[0] + along[1] * e[1]) / std::hypot(along[0], along[1]);
    EXPECT_GT(cosine, std::cos(tfdtest::SurfacePi / 180.0)) << "segment " << k;
    ++checked;
  }
  return checked;
}
} // namespace

TEST(SurfaceTracing, SeparatricesAndHyperstreamlinesStayOnTheSurfaceAndTangent)
{
  std::mt19937 rng(19);
  for (const tfd::TriangleSoup& soup : { tfdtest::Icosphere(4), tfdtest::Torus(80, 32) })
  {
    const SurfaceMesh mesh = tfdtest::Build(soup);
    const tfd::SurfaceTransport transport(mesh);
    const tfd::SurfaceField f =
      tfdtest::Restrict(mesh, tfdtest::RandomAmbientField(rng, mesh.BoundingDiagonal()));
    const tfd::SurfaceEigenvectors field(transport, f);
    const auto points = tfd::FindSurfaceDegeneratePoints(transport, f);
    std::vector<Vector> degenerate;
    for (const auto& p : points)
    {
      degenerate.push_back({ p.x, p.y, p.z });
    }
    tfd::TraceOptions o;
    o.maximumLength = 2.0 * mesh.BoundingDiagonal();
    const auto separatrices = tfd::TraceSurfaceSeparatrices(field, points, true, true, o);
    ASSERT_FALSE(separatrices.empty());
    int checked = 0;
    for (const auto& s : separatrices)
    {
      checked += CheckOnSurfaceAndTangent(field, s.trace, s.family, degenerate);
      // It leaves its own point.
      EXPECT_EQ(Sample(s.trace, 0)[0], points[s.seed].x);
    }
    for (int k = 0; k < 10; ++k)
    {
      std::uniform_int_distribution<SurfaceMesh::Id> any(0, mesh.NumberOfTriangles() - 1);
      for (tfd::EigenFamily family : { tfd::EigenFamily::Major, tfd::EigenFamily::Minor })
      {
        o.family = family;
        const double initial[2] = { 1.0, 0.3 };
        const auto line = tfd::TraceSurfaceHyperstreamline(
          field, field.At(any(rng), { 0.2, 0.3, 0.5 }), initial, o);
        EXPECT_GT(line.length, 2.0 * mesh.TypicalEdgeLength());
        checked += CheckOnSurfaceAndTangent(field, line, family, degenerate);
      }
    }
    EXPECT_GT(checked, 1000);
  }
}

TEST(SurfaceTracing, AFlatSheetsSeparatricesAreThePlanarOnesMovedRigidly)
{
  // A wedge and a trisector, w = (z - a) conj(z - b), on a flat sheet moved anywhere: the
  // surface separatrices leave along the planar code's rays (moved by the rotation) and follow
  // the planar separatrices.
  std::mt19937 rng(29);
  const int n = 61;
  const tfdtest::Matrix3 R = tfdtest::RandomRotation(rng);
  const std::array<double, 3> shift = { 4.0, -9.0, 2.5 };
  const SurfaceMesh sheet = tfdtest::Build(tfdtest::FlatSheet(n, R, shift));
  tfd::Grid grid;
  grid.size[0] = grid.size[1] = n;
  grid.origin[0] = grid.origin[1] = -1.0;
  grid.spacing[0] = grid.spacing[1] = 2.0 / (n - 1);
  const tfd::TriangleMesh plane = tfd::TriangleMesh::FromGrid(grid);
  const tfd::SurfaceTransport transport(sheet);
  tfd::SurfaceField f;
  std::vector<double> u, v;
  for (SurfaceMesh::Id p = 0; p < sheet.NumberOfPoints(); ++p)
  {
    const auto xy = plane.Point(p);
    const std::complex<double> z(xy[0], xy[1]), a(-0.31, 0.12), b(0.27, -0.18);
    const std::complex<double> w = (z - a) * std::conj(z - b);
    u.push_back(w.real());
    v.push_back(w.imag());
    const std::complex<double> framed = tfdtest::PlanarToFrame(sheet, p, R, w.real(), w.imag());
    f.u.push_back(framed.real());
    f.v.push_back(framed.imag());
  }
  const tfd::SurfaceEigenvectors field(transport, f);
  const auto points = tfd::FindSurfaceDegeneratePoints(transport, f);
  const auto planarPoints = tfd::FindDegeneratePoints(plane, u.data(), v.data());
  ASSERT_EQ(points.size(), 2u);
  ASSERT_EQ(planarPoints.size(), 2u);
  tfd::TraceOptions o;
  o.maximumLength = 0.6;
  const auto surface = tfd::TraceSurfaceSeparatrices(field, points, true, true, o);
  const auto planar =
    tfd::TraceSeparatrices(plane, u.data(), v.data(), planarPoints, true, true, o);
  ASSERT_EQ(surface.size(), planar.size());
  ASSERT_EQ(surface.size(), 8u); // (1 + 3) rays of each family
  const double h = 2.0 / (n - 1);
  for (std::size_t k = 0; k < surface.size(); ++k)
  {
    const SurfaceTrace& s3 = surface[k].trace;
    const tfd::Trace& s2 = planar[k].trace;
    EXPECT_EQ(surface[k].seed, planar[k].seed);
    EXPECT_EQ(surface[k].family, planar[k].family);
    // The surface samples back in the plane: R^T (q - shift).
    std::vector<std::array<double, 2>> back;
    for (std::size_t j = 0; j < s3.triangles.size(); ++j)
    {
      const Vector q = Sample(s3, j);
      const double d[3] = { q[0] - shift[0], q[1] - shift[1], q[2] - shift[2] };
      back.push_back(
        { R[0] * d[0] + R[3] * d[1] + R[6] * d[2], R[1] * d[0] + R[4] * d[1] + R[7] * d[2] });
      EXPECT_NEAR(R[2] * d[0] + R[5] * d[1] + R[8] * d[2], 0.0, 1e-9);
    }
    // The same start and first direction, to rounding.
    EXPECT_NEAR(back[0][0], s2.xy[0], 1e-9);
    EXPECT_NEAR(back[0][1], s2.xy[1], 1e-9);
    EXPECT_NEAR(std::atan2(back[1][1] - back[0][1], back[1][0] - back[0][0]),
      std::atan2(s2.xy[3] - s2.xy[1], s2.xy[2] - s2.xy[0]), 1e-7);
    // The same curve: each surface sample near the planar polyline (the two integrate the same
    // field with different steps).
    for (const auto& q : back)
    {
      double nearest = 1e9;
      for (std::size_t j = 0; j + 1 < s2.xy.size() / 2; ++j)
      {
        const double ax = s2.xy[2 * j], ay = s2.xy[2 * j + 1];
        const double ex = s2.xy[2 * j + 2] - ax, ey = s2.xy[2 * j + 3] - ay;
        const double len2 = ex * ex + ey * ey;
        const double t =
          len2 > 0.0 ? std::clamp(((q[0] - ax) * ex + (q[1] - ay) * ey) / len2, 0.0, 1.0) : 0.0;
        nearest = std::min(nearest, std::hypot(ax + t * ex - q[0], ay + t * ey - q[1]));
      }
      EXPECT_LT(nearest, 0.05 * h);
    }
  }
}

TEST(SurfaceTracing, EvenlySpacedLinesKeepTheirDistance)
{
  std::mt19937 rng(31);
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Torus(90, 36));
  const tfd::SurfaceTransport transport(mesh);
  const tfd::SurfaceField f =
    tfdtest::Restrict(mesh, tfdtest::RandomAmbientField(rng, mesh.BoundingDiagonal()));
  const tfd::SurfaceEigenvectors field(transport, f);
  const double separation = 0.12, test = 0.06;
  tfd::TraceOptions o;
  o.maximumLength = 3.0;
  const auto lines = tfd::EvenlySpacedSurfaceHyperstreamlines(field, separation, test, o);
  ASSERT_GT(lines.size(), 20u);
  std::vector<std::pair<Vector, std::size_t>> samples;
  for (std::size_t l = 0; l < lines.size(); ++l)
  {
    EXPECT_GE(lines[l].length, separation);
    for (std::size_t k = 0; k < lines[l].triangles.size(); ++k)
    {
      samples.push_back({ Sample(lines[l], k), l });
    }
  }
  // No two samples of different lines closer than the test distance (brute force on a subset).
  for (std::size_t i = 0; i < samples.size(); i += 7)
  {
    for (std::size_t j = 0; j < samples.size(); ++j)
    {
      if (samples[i].second != samples[j].second)
      {
        ASSERT_GE(Distance(samples[i].first, samples[j].first), test) << i << " " << j;
      }
    }
  }
  // And they cover the surface: every vertex is within two separations of a line.
  int far = 0;
  for (SurfaceMesh::Id p = 0; p < mesh.NumberOfPoints(); p += 5)
  {
    double nearest = 1e9;
    for (std::size_t i = 0; i < samples.size(); i += 2)
    {
      nearest = std::min(nearest, Distance(mesh.Point(p), samples[i].first));
    }
    far += nearest > 2.0 * separation;
  }
  EXPECT_LT(far, mesh.NumberOfPoints() / 5 / 50);
}

// The separation test's hash answers as a scan of every point does, for radii up to a cell and
// beyond it, on points clustered and spread over many cells (negative coordinates included).
TEST(SurfaceTracing, PointHashAgreesWithAScan)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> spread(-3.0, 3.0), jitter(-0.05, 0.05);
  tfd::detail::PointHash hash(0.2);
  std::vector<Vector> points;
  for (int k = 0; k < 3000; ++k)
  {
    const Vector q = k % 3 == 0 ? Vector{ 1.0 + jitter(rng), -2.0 + jitter(rng), jitter(rng) }
                                : Vector{ spread(rng), spread(rng), spread(rng) };
    points.push_back(q);
    hash.Add(q);
  }
  ASSERT_EQ(hash.Size(), points.size());
  int near = 0;
  for (int k = 0; k < 2000; ++k)
  {
    const Vector q = { spread(rng), spread(rng), spread(rng) };
    const double radius = k % 2 ? 0.1 : 0.35;
    bool scan = false;
    for (const Vector& p : points)
    {
      scan = scan || Distance(p, q) < radius;
    }
    ASSERT_EQ(hash.Near(q, radius), scan) << k;
    near += scan;
  }
  EXPECT_GT(near, 100); // both answers were asked
}
