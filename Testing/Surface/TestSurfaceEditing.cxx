// Editing on surfaces (paper 1, VI-B on the surfaces of VII): pair cancellation removes exactly
// the pair on closed surfaces (the index sum stays the Euler characteristic, the field outside
// the edited region keeps its bits), movement brings a point to its target, smoothing is harmonic
// under the connection and is the planar smoothing on a flat sheet anywhere in 3D, reflection is
// the planar one on a flat sheet and negates indices on a curved one, regions, and bad input.
#include "SurfaceFields.h"

#include "MatrixAction.h"
#include "PolarMap.h"
#include "Region.h"
#include "RegionSmoothing.h"
#include "SurfaceDegeneratePoints.h"
#include "SurfaceEditing.h"
#include "SurfaceRegion.h"
#include "SurfaceSmoothing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <random>

using tfd::SurfaceDegeneratePoint;
using tfd::SurfaceMesh;

namespace
{
using Id = SurfaceMesh::Id;

double IndexSum(const std::vector<SurfaceDegeneratePoint>& points)
{
  double s = 0.0;
  for (const auto& p : points)
  {
    s += p.index;
  }
  return s;
}

double Distance(const SurfaceDegeneratePoint& a, const SurfaceDegeneratePoint& b)
{
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y) + (a.z - b.z) * (a.z - b.z));
}

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// The vertices within geodesic distance r of vertex c (its polar map).
std::vector<Id> Disc(const tfd::PolarMapper& mapper, Id c, double r)
{
  const tfd::PolarMap map = mapper.Map(tfd::VertexPoint(mapper.Mesh(), c), { 1.0, 0.3, 0.2 }, r);
  std::vector<Id> region = map.vertices;
  std::sort(region.begin(), region.end());
  return region;
}

// The closest pair of points whose indices sum to zero, if any.
bool ClosestOppositePair(const std::vector<SurfaceDegeneratePoint>& points, int& a, int& b)
{
  double best = 1e300;
  a = b = -1;
  for (std::size_t i = 0; i < points.size(); ++i)
  {
    for (std::size_t j = i + 1; j < points.size(); ++j)
    {
      if (points[i].index + points[j].index == 0.0 && Distance(points[i], points[j]) < best)
      {
        best = Distance(points[i], points[j]);
        a = static_cast<int>(i);
        b = static_cast<int>(j);
      }
    }
  }
  return a >= 0;
}

struct CancelCase
{
  const char* name;
  int euler;
};

tfd::TriangleSoup CancelSoup(const std::string& name)
{
  if (name == "icosphere")
  {
    return tfdtest::Icosphere(5);
  }
  if (name == "torus")
  {
    return tfdtest::Torus(160, 64);
  }
  return tfdtest::CgalMesh(name);
}

class SurfaceCancellation : public ::testing::TestWithParam<CancelCase>
{
};
} // namespace

TEST_P(SurfaceCancellation, RemovesExactlyThePairAndLeavesTheRestBitForBit)
{
  const tfd::TriangleSoup soup = CancelSoup(GetParam().name);
  if (soup.triangles.empty())
  {
    GTEST_SKIP() << "CGAL's data set was not found at configure time";
  }
  const SurfaceMesh mesh = tfdtest::Build(soup);
  ASSERT_EQ(mesh.EulerCharacteristic(), GetParam().euler);
  const tfd::SurfaceTransport transport(mesh);
  const tfd::PolarMapper mapper(mesh);
  const double h = mesh.TypicalEdgeLength();
  int done = 0, tried = 0;
  for (unsigned seed = 1; seed <= 6; ++seed)
  {
    std::mt19937 rng(seed);
    tfd::SurfaceField field =
      tfdtest::Restrict(mesh, tfdtest::RandomAmbientField(rng, mesh.BoundingDiagonal(), 6, 3.0));
    const auto before = tfd::FindSurfaceDegeneratePoints(transport, field);
    ASSERT_EQ(IndexSum(before), GetParam().euler);
    int a = -1, b = -1;
    if (!ClosestOppositePair(before, a, b))
    {
      continue;
    }
    ++tried;
    const tfd::SurfaceField old = field;
    const tfd::SurfaceEditResult r =
      tfd::CancelSurfacePair(transport, mapper, field, before[a], before[b], before);
    if (!r.why.empty())
    {
      // A refusal says why and changes nothing.
      for (std::size_t p = 0; p < field.u.size(); ++p)
      {
        ASSERT_TRUE(SameBits(field.u[p], old.u[p]) && SameBits(field.v[p], old.v[p]));
      }
      std::printf("seed %u: refused: %s\n", seed, r.why.c_str());
      continue;
    }
    ++done;
    // Outside the changed vertices every value keeps its bits; those changed are as many as the
    // edit says and lie within its outer radius (plus the chart's stretch) of the pair.
    std::size_t changed = 0;
    const SurfaceDegeneratePoint &pa = before[a], &pb = before[b];
    for (Id p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      if (SameBits(field.u[p], old.u[p]) && SameBits(field.v[p], old.v[p]))
      {
        continue;
      }
      ++changed;
      SurfaceDegeneratePoint at;
      const auto x = mesh.Point(p);
      at.x = x[0];
      at.y = x[1];
      at.z = x[2];
      EXPECT_LT(std::min(Distance(at, pa), Distance(at, pb)),
        r.outerRadius + Distance(pa, pb) + 2.0 * h);
    }
    EXPECT_EQ(changed, r.regionPoints);
    EXPECT_GT(changed, 0u);
    // On the transported piecewise-linear field: the pair is gone, every other point is where it
    // was with its index, and the indices still sum to the Euler characteristic.
    const auto after = tfd::FindSurfaceDegeneratePoints(transport, field);
    EXPECT_EQ(after.size() + 2, before.size());
    EXPECT_EQ(IndexSum(after), GetParam().euler);
    for (std::size_t k = 0; k < before.size(); ++k)
    {
      if (static_cast<int>(k) == a || static_cast<int>(k) == b)
      {
        continue;
      }
      double nearest = 1e300;
      for (const auto& q : after)
      {
        if (q.index == before[k].index)
        {
          nearest = std::min(nearest, Distance(q, before[k]));
        }
      }
      EXPECT_LT(nearest, 1.5 * h) << "point " << k << " of seed " << seed;
    }
    std::printf("%s seed %u: cancelled the %s and the %s %.3g apart: %zu of %lld vertices "
                "changed, chart reach %.3g\n",
      GetParam().name, seed, tfd::DegenerateTypeName(pa.type), tfd::DegenerateTypeName(pb.type),
      Distance(pa, pb), changed, static_cast<long long>(mesh.NumberOfPoints()), r.chartReach);
  }
  EXPECT_GE(tried, 4);
  EXPECT_GE(2 * done, tried) << "at most half refused (another point too near)";
  EXPECT_GE(done, 3);
}

INSTANTIATE_TEST_SUITE_P(Meshes, SurfaceCancellation,
  ::testing::Values(CancelCase{ "icosphere", 2 }, CancelCase{ "torus", 0 },
    CancelCase{ "bunny00", 2 }),
  [](const ::testing::TestParamInfo<CancelCase>& info) { return std::string(info.param.name); });

TEST(SurfaceEditing, MovementBringsAPointToItsTarget)
{
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Icosphere(5));
  const tfd::SurfaceTransport transport(mesh);
  const tfd::PolarMapper mapper(mesh);
  const double h = mesh.TypicalEdgeLength();
  int moved = 0;
  for (unsigned seed = 1; seed <= 4; ++seed)
  {
    std::mt19937 rng(seed);
    tfd::SurfaceField field = tfdtest::Restrict(mesh, tfdtest::RandomAmbientField(rng, 2.0, 6, 1.5));
    const auto before = tfd::FindSurfaceDegeneratePoints(transport, field);
    // The first half-index point, moved 6 edge lengths along the surface.
    int k = 0;
    while (k < static_cast<int>(before.size()) && std::abs(before[k].index) != 0.5)
    {
      ++k;
    }
    ASSERT_LT(k, static_cast<int>(before.size()));
    const SurfaceDegeneratePoint& p = before[k];
    const SurfaceMesh::Vector n = mesh.TriangleNormal(p.triangle);
    const SurfaceMesh::Vector side = { n[1], -n[0], 0.0 };
    const double ls = std::hypot(side[0], side[1]);
    SurfaceMesh::Vector target = { p.x + 6.0 * h * side[0] / ls, p.y + 6.0 * h * side[1] / ls, p.z };
    const tfd::SurfaceEditResult r = tfd::MoveSurfacePoint(transport, mapper, field, p, target, before);
    if (!r.why.empty())
    {
      std::printf("seed %u: refused: %s\n", seed, r.why.c_str());
      continue;
    }
    ++moved;
    const tfd::SurfacePoint at = tfd::ClosestSurfacePoint(mesh, target);
    const SurfaceMesh::Vector q = tfd::PointPosition(mesh, at);
    const auto after = tfd::FindSurfaceDegeneratePoints(transport, field);
    EXPECT_EQ(after.size(), before.size());
    EXPECT_EQ(IndexSum(after), 2.0);
    SurfaceDegeneratePoint goal;
    goal.x = q[0];
    goal.y = q[1];
    goal.z = q[2];
    double nearest = 1e300;
    for (const auto& a : after)
    {
      if (a.index == p.index)
      {
        nearest = std::min(nearest, Distance(a, goal));
      }
    }
    EXPECT_LT(nearest, 2.0 * h);
  }
  EXPECT_GE(moved, 3);
}

TEST(SurfaceEditing, SmoothingIsHarmonicUnderTheConnection)
{
  // A curved closed surface: the bunny if the data set is there, else an ellipsoid.
  tfd::TriangleSoup soup = tfdtest::CgalMesh("bunny00");
  if (soup.triangles.empty())
  {
    soup = tfdtest::Ellipsoid(5, 2.0, 1.0, 0.5);
  }
  const SurfaceMesh mesh = tfdtest::Build(soup);
  const tfd::SurfaceTransport transport(mesh);
  const tfd::PolarMapper mapper(mesh);
  std::mt19937 rng(7);
  tfd::SurfaceField field =
    tfdtest::Restrict(mesh, tfdtest::RandomAmbientField(rng, 0.2 * mesh.BoundingDiagonal(), 8, 3.0));
  field.mu.resize(field.u.size());
  for (std::size_t p = 0; p < field.mu.size(); ++p)
  {
    field.mu[p] = std::sin(3.0 * p);
  }
  const std::vector<Id> region = Disc(mapper, mesh.NumberOfPoints() / 3, 0.15 * mesh.BoundingDiagonal());
  ASSERT_GT(region.size(), 200u);
  EXPECT_GT(tfd::SurfaceHarmonicResidual(transport, region, field), 1e-3);
  const tfd::SurfaceField old = field;
  for (auto weights : { tfd::LaplacianWeights::Cotangent, tfd::LaplacianWeights::Uniform })
  {
    field = old;
    tfd::SmoothingOptions options;
    options.weights = weights;
    ASSERT_EQ(tfd::SmoothSurfaceRegion(transport, region, field, options), "");
    const double residual = tfd::SurfaceHarmonicResidual(transport, region, field, weights);
    EXPECT_LT(residual, 1e-10);
    // Componentwise smoothing ignores the connection: its result is not harmonic under it.
    std::printf("%zu vertices: connection-harmonic residual %.3g\n", region.size(), residual);
    for (Id p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      if (!std::binary_search(region.begin(), region.end(), p))
      {
        ASSERT_TRUE(SameBits(field.u[p], old.u[p]) && SameBits(field.v[p], old.v[p]) &&
          SameBits(field.mu[p], old.mu[p]));
      }
    }
  }
  // Gauss-Seidel sweeps head towards the same fill.
  tfd::SurfaceField swept = old;
  tfd::SmoothingOptions sweeps;
  sweeps.iterations = 30;
  ASSERT_EQ(tfd::SmoothSurfaceRegion(transport, region, swept, sweeps), "");
  EXPECT_LT(tfd::SurfaceHarmonicResidual(transport, region, swept),
    0.5 * tfd::SurfaceHarmonicResidual(transport, region, old));
}

TEST(SurfaceEditing, SmoothingAFlatSheetAnywhereIn3DIsThePlanarSmoothing)
{
  const int n = 41;
  std::mt19937 rng(3);
  const tfdtest::Matrix3 R = tfdtest::RandomRotation(rng);
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::FlatSheet(n, R, { 0.3, -2.0, 5.0 }));
  const tfd::SurfaceTransport transport(mesh);
  tfd::Grid grid;
  grid.size[0] = grid.size[1] = n;
  grid.origin[0] = grid.origin[1] = -1.0;
  grid.spacing[0] = grid.spacing[1] = 2.0 / (n - 1);
  const tfd::TriangleMesh plane = tfd::TriangleMesh::FromGrid(grid);
  // A planar field with many degenerate points, and the same one on the sheet.
  std::vector<double> u(n * n), v(n * n), mu(n * n);
  tfd::SurfaceField field;
  for (int k = 0; k < n * n; ++k)
  {
    const auto p = plane.Point(k);
    u[k] = std::sin(4.0 * p[0] + 1.0) * std::cos(3.0 * p[1]);
    v[k] = std::cos(5.0 * p[0] * p[1] - 0.5);
    mu[k] = p[0] * p[0] - p[1];
    const std::complex<double> w = tfdtest::PlanarToFrame(mesh, k, R, u[k], v[k]);
    field.u.push_back(w.real());
    field.v.push_back(w.imag());
    field.mu.push_back(mu[k]);
  }
  const std::vector<std::array<double, 2>> square = { { -0.5, -0.6 }, { 0.7, -0.5 }, { 0.6, 0.5 },
    { -0.6, 0.6 } };
  const std::vector<Id> region = tfd::PointsInPolygon(plane, square);
  ASSERT_GT(region.size(), 300u);
  for (auto weights : { tfd::LaplacianWeights::Cotangent, tfd::LaplacianWeights::Uniform })
  {
    tfd::SmoothingOptions options;
    options.weights = weights;
    std::vector<double> pu = u, pv = v, pmu = mu;
    ASSERT_EQ(tfd::SmoothRegion(plane, region, { pmu.data(), pu.data(), pv.data() }, options), "");
    tfd::SurfaceField s = field;
    ASSERT_EQ(tfd::SmoothSurfaceRegion(transport, region, s, options), "");
    double worst = 0.0;
    for (Id p : region)
    {
      const std::complex<double> expected = tfdtest::PlanarToFrame(mesh, p, R, pu[p], pv[p]);
      worst = std::max({ worst, std::abs(expected - std::complex<double>(s.u[p], s.v[p])),
        std::abs(pmu[p] - s.mu[p]) });
    }
    EXPECT_LT(worst, 1e-9);
    EXPECT_LT(tfd::SurfaceHarmonicResidual(transport, region, s, weights), 1e-10);
  }
}

TEST(SurfaceEditing, ReflectionIsPlanarOnAFlatSheetAndNegatesIndicesOnACurvedOne)
{
  // On a flat sheet with the axis along the sheet's own x: the planar reflection.
  const int n = 21;
  std::mt19937 rng(5);
  const tfdtest::Matrix3 R = tfdtest::RandomRotation(rng);
  const SurfaceMesh sheet = tfdtest::Build(tfdtest::FlatSheet(n, R, { 1.0, 2.0, 3.0 }));
  const tfd::PolarMapper sheetMapper(sheet);
  tfd::SurfaceField f;
  std::vector<double> u, v;
  for (Id k = 0; k < sheet.NumberOfPoints(); ++k)
  {
    u.push_back(std::sin(3.0 * k));
    v.push_back(std::cos(2.0 * k));
    const std::complex<double> w = tfdtest::PlanarToFrame(sheet, k, R, u.back(), v.back());
    f.u.push_back(w.real());
    f.v.push_back(w.imag());
  }
  tfd::SurfaceReflectionAxis axis;
  axis.direction = SurfaceMesh::Vector{ R[0], R[3], R[6] };
  const double theta = 0.4;
  ASSERT_EQ(tfd::ApplySurfaceMatrixAction(sheetMapper, tfd::MatrixActionKind::Reflect, theta, {}, f, axis), "");
  tfd::ApplyMatrixAction(tfd::MatrixActionKind::Reflect, theta, u.data(), v.data(), u.size());
  double worst = 0.0;
  for (Id k = 0; k < sheet.NumberOfPoints(); ++k)
  {
    worst = std::max(worst, std::abs(tfdtest::PlanarToFrame(sheet, k, R, u[k], v[k]) -
                              std::complex<double>(f.u[k], f.v[k])));
  }
  EXPECT_LT(worst, 1e-9);

  // On a sphere, a region around a wedge: reflected, it holds a trisector in its place; rotated,
  // it keeps the wedge; everything outside keeps its bits.
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Icosphere(5));
  const tfd::SurfaceTransport transport(mesh);
  const tfd::PolarMapper mapper(mesh);
  std::mt19937 frng(11);
  const tfd::SurfaceField field = tfdtest::Restrict(mesh, tfdtest::RandomAmbientField(frng, 2.0, 6, 1.5));
  const auto points = tfd::FindSurfaceDegeneratePoints(transport, field);
  int k = 0;
  while (k < static_cast<int>(points.size()) && points[k].index != 0.5)
  {
    ++k;
  }
  ASSERT_LT(k, static_cast<int>(points.size()));
  const Id centre = mesh.Triangle(points[k].triangle)[0];
  const std::vector<Id> region = Disc(mapper, centre, 0.12);
  for (auto kind : { tfd::MatrixActionKind::Reflect, tfd::MatrixActionKind::Rotate })
  {
    tfd::SurfaceField g = field;
    ASSERT_EQ(tfd::ApplySurfaceMatrixAction(mapper, kind, 0.3, region, g), "");
    const auto after = tfd::FindSurfaceDegeneratePoints(transport, g);
    const double expected = kind == tfd::MatrixActionKind::Reflect ? -0.5 : 0.5;
    double nearest = 1e300;
    for (const auto& q : after)
    {
      if (q.index == expected)
      {
        nearest = std::min(nearest, Distance(q, points[k]));
      }
    }
    EXPECT_LT(nearest, 1e-9 + 2.0 * mesh.TypicalEdgeLength());
    EXPECT_EQ(IndexSum(after), 2.0);
    for (Id p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      if (!std::binary_search(region.begin(), region.end(), p))
      {
        ASSERT_TRUE(SameBits(g.u[p], field.u[p]) && SameBits(g.v[p], field.v[p]));
      }
    }
  }
}

TEST(SurfaceEditing, RegionsOfVerticesTrianglesAndClosedPolylines)
{
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Icosphere(4));
  std::vector<Id> region;
  EXPECT_EQ(tfd::SurfaceRegionOfVertices(mesh, { 5, 3, 5 }, region), "");
  EXPECT_EQ(region, (std::vector<Id>{ 3, 5 }));
  EXPECT_EQ(tfd::SurfaceRegionOfTriangles(mesh, { 0 }, region), "");
  EXPECT_EQ(region.size(), 3u);
  // A square loop around the north pole: the cap above z = 0.8 or so, not the rest of the sphere.
  const double c = 0.4, z = std::sqrt(1.0 - 2.0 * c * c);
  const std::vector<std::array<double, 3>> loop = { { c, c, z }, { -c, c, z }, { -c, -c, z },
    { c, -c, z } };
  ASSERT_EQ(tfd::SurfaceRegionInsidePolygon(mesh, loop, region), "");
  EXPECT_GT(region.size(), 50u);
  EXPECT_LT(region.size(), static_cast<std::size_t>(mesh.NumberOfPoints()) / 4);
  for (Id p : region)
  {
    EXPECT_GT(mesh.Point(p)[2], z - 2.0 * mesh.TypicalEdgeLength());
  }
  EXPECT_NE(std::find_if(region.begin(), region.end(), [&](Id p) { return mesh.Point(p)[2] > 0.999; }),
    region.end())
    << "the pole is inside";
}

TEST(SurfaceEditing, BadInputGetsClearErrors)
{
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Icosphere(4));
  const tfd::SurfaceTransport transport(mesh);
  const tfd::PolarMapper mapper(mesh);
  std::mt19937 rng(2);
  tfd::SurfaceField field = tfdtest::Restrict(mesh, tfdtest::RandomAmbientField(rng, 2.0, 6, 1.5));
  const tfd::SurfaceField old = field;
  std::vector<Id> region;
  const auto contains = [](const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
  };
  // A region not on the mesh.
  EXPECT_TRUE(contains(tfd::SurfaceRegionOfVertices(mesh, { 0, mesh.NumberOfPoints() }, region),
    "is not on the mesh"));
  EXPECT_TRUE(contains(tfd::SurfaceRegionOfTriangles(mesh, { -1 }, region), "is not on the mesh"));
  EXPECT_TRUE(contains(tfd::SurfaceRegionInsidePolygon(mesh, { { 5, 5, 5 }, { 6, 5, 5 }, { 5, 6, 5 } },
                         region),
    "is not on the surface"));
  EXPECT_TRUE(contains(tfd::SmoothSurfaceRegion(transport, { mesh.NumberOfPoints() + 3 }, field),
    "is not on the mesh"));
  // An empty region; a loop that encloses nothing.
  EXPECT_TRUE(contains(tfd::SurfaceRegionOfVertices(mesh, {}, region), "empty"));
  EXPECT_TRUE(contains(tfd::SmoothSurfaceRegion(transport, {}, field), "empty"));
  const auto a0 = mesh.Point(0), a1 = mesh.Point(mesh.Triangle(0)[1]);
  EXPECT_TRUE(contains(tfd::SurfaceRegionInsidePolygon(mesh,
                         { { a0[0], a0[1], a0[2] }, { a1[0], a1[1], a1[2] }, { a0[0], a0[1], a0[2] } },
                         region),
    "encloses no patch"));
  // The whole surface: nothing holds it.
  std::vector<Id> all(static_cast<std::size_t>(mesh.NumberOfPoints()));
  for (Id p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    all[p] = p;
  }
  EXPECT_TRUE(contains(tfd::SmoothSurfaceRegion(transport, all, field), "nothing outside it"));
  // A pair whose indices do not sum to zero.
  const auto points = tfd::FindSurfaceDegeneratePoints(transport, field);
  int w1 = -1, w2 = -1;
  for (int k = 0; k < static_cast<int>(points.size()); ++k)
  {
    if (points[k].index == 0.5)
    {
      (w1 < 0 ? w1 : w2) = w2 < 0 ? k : w2;
    }
  }
  ASSERT_GE(w2, 0);
  const tfd::SurfaceEditResult same =
    tfd::CancelSurfacePair(transport, mapper, field, points[w1], points[w2], points);
  EXPECT_TRUE(contains(same.why, "do not cancel: their indices sum to 1, not 0")) << same.why;
  // A field on another mesh.
  const SurfaceMesh other = tfdtest::Build(tfdtest::Icosphere(3));
  const tfd::SurfaceTransport otherTransport(other);
  const tfd::PolarMapper otherMapper(other);
  EXPECT_TRUE(contains(tfd::SmoothSurfaceRegion(otherTransport, { 0, 1 }, field), "another mesh"));
  EXPECT_TRUE(contains(tfd::ApplySurfaceMatrixAction(otherMapper, tfd::MatrixActionKind::Rotate, 0.1,
                         {}, field),
    "another mesh"));
  EXPECT_TRUE(contains(
    tfd::CancelSurfacePair(otherTransport, otherMapper, field, points[0], points[1], points).why,
    "another mesh"));
  // A move target off the surface; an axis along the normal.
  EXPECT_TRUE(contains(
    tfd::MoveSurfacePoint(transport, mapper, field, points[0], { 9.0, 9.0, 9.0 }, points).why,
    "not on the surface"));
  tfd::SurfaceReflectionAxis axis;
  axis.point = mesh.Point(0);
  axis.direction = mesh.VertexNormal(0);
  EXPECT_TRUE(contains(tfd::ApplySurfaceMatrixAction(mapper, tfd::MatrixActionKind::Reflect, 0.1,
                         { 0, 1, 2 }, field, axis),
    "along the surface normal"));
  // Nothing was changed by any of them.
  for (std::size_t p = 0; p < field.u.size(); ++p)
  {
    ASSERT_TRUE(SameBits(field.u[p], old.u[p]) && SameBits(field.v[p], old.v[p]));
  }
}
