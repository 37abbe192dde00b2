// Field editing: matrix actions and region smoothing (paper 1, VI-B1 and VI-B2).
#include "DegeneratePoints.h"
#include "MatrixAction.h"
#include "Region.h"
#include "RegionSmoothing.h"
#include "SymmetricTensor.h"

#include "RandomDesign.h"
#include "SampledField.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>

namespace
{
using tfd::DegenerateType;
using tfd::ElementType;
using tfd::MatrixActionKind;

constexpr double Pi = 3.14159265358979323846;

TEST(MatrixAction, RotationTurnsEigenvectorsAndKeepsIndices)
{
  std::mt19937 rng(3);
  const auto f = tfdtest::Sample(tfdtest::RandomDesign(rng, 6), 61);
  auto u = f.u, v = f.v;
  const double theta = 0.6;
  tfd::ApplyMatrixAction(MatrixActionKind::Rotate, theta, u.data(), v.data(), u.size());
  for (std::size_t k = 0; k < u.size(); k += 97)
  {
    const auto before = tfd::Decompose(tfd::FromDeviator({ f.u[k], f.v[k] }));
    const auto after = tfd::Decompose(tfd::FromDeviator({ u[k], v[k] }));
    if (before.anisotropy < 1e-9)
    {
      continue;
    }
    // The major eigenvector turned by theta (as a line: modulo pi).
    const double turned = std::atan2(after.major[1], after.major[0]) -
      std::atan2(before.major[1], before.major[0]);
    EXPECT_NEAR(std::remainder(turned - theta, Pi), 0.0, 1e-9);
    EXPECT_NEAR(after.anisotropy, before.anisotropy, 1e-12);
  }
  tfd::DegeneratePointOptions unmerged;
  unmerged.merge = false;
  const auto p0 = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data(), unmerged);
  const auto p1 = tfd::FindDegeneratePoints(f.mesh, u.data(), v.data(), unmerged);
  ASSERT_EQ(p0.size(), p1.size());
  for (std::size_t k = 0; k < p0.size(); ++k)
  {
    EXPECT_EQ(p0[k].index, p1[k].index);
    EXPECT_NEAR(p0[k].x, p1[k].x, 1e-9);
  }
  // Reflection negates every index and keeps the points where they are.
  auto ru = f.u, rv = f.v;
  tfd::ApplyMatrixAction(MatrixActionKind::Reflect, 0.3, ru.data(), rv.data(), ru.size());
  const auto p2 = tfd::FindDegeneratePoints(f.mesh, ru.data(), rv.data(), unmerged);
  ASSERT_EQ(p0.size(), p2.size());
  for (std::size_t k = 0; k < p0.size(); ++k)
  {
    EXPECT_EQ(p2[k].index, -p0[k].index);
    EXPECT_NEAR(p0[k].y, p2[k].y, 1e-9);
  }
}

TEST(MatrixAction, RotationTurnsANodeIntoAFocusAndACenter)
{
  const auto f = tfdtest::Sample(tfdtest::OneElement(ElementType::Node, 0.11, -0.07, 0.0));
  for (const auto& [theta, type] : { std::make_pair(Pi / 2, DegenerateType::Center),
         std::make_pair(Pi / 8, DegenerateType::Focus), std::make_pair(Pi, DegenerateType::Node) })
  {
    auto u = f.u, v = f.v;
    tfd::ApplyMatrixAction(MatrixActionKind::Rotate, theta, u.data(), v.data(), u.size());
    const auto points = tfd::FindDegeneratePoints(f.mesh, u.data(), v.data());
    ASSERT_EQ(points.size(), 1u);
    EXPECT_EQ(points[0].type, type) << "theta " << theta;
  }
}

TEST(MatrixAction, InsideARegionOnly)
{
  const auto f = tfdtest::Sample(tfdtest::OneElement(ElementType::Center, 0.0, 0.0, 0.0), 41);
  const std::vector<std::array<double, 2>> square = { { -0.5, -0.5 }, { 0.5, -0.5 }, { 0.5, 0.5 },
    { -0.5, 0.5 } };
  const auto region = tfd::PointsInPolygon(f.mesh, square);
  ASSERT_FALSE(region.empty());
  auto u = f.u, v = f.v;
  tfd::ApplyMatrixAction(MatrixActionKind::Rotate, 0.4, u.data(), v.data(), u.size(), region);
  std::size_t changed = 0;
  for (tfd::TriangleMesh::Id p = 0; p < f.mesh.NumberOfPoints(); ++p)
  {
    const auto q = f.mesh.Point(p);
    const bool inside = tfd::InsidePolygon(square, q[0], q[1]);
    if (!inside)
    {
      EXPECT_EQ(std::memcmp(&u[p], &f.u[p], sizeof(double)), 0);
      EXPECT_EQ(std::memcmp(&v[p], &f.v[p], sizeof(double)), 0);
    }
    changed += inside && (u[p] != f.u[p] || v[p] != f.v[p]);
  }
  EXPECT_GT(changed, region.size() / 2);
}

TEST(RegionSmoothing, HarmonicInsideUnchangedOutsideFewerDegeneratePoints)
{
  // A noisy field: many degenerate points.
  tfd::Domain domain;
  domain.bounds = { -1.0, 1.0, -1.0, 1.0 };
  domain.resolution = { 81, 81 };
  const auto mesh = tfd::TriangleMesh::FromGrid(tfd::DomainGrid(domain));
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> u(81 * 81), v(u.size());
  for (std::size_t k = 0; k < u.size(); ++k)
  {
    u[k] = 0.3 + noise(rng);
    v[k] = noise(rng);
  }
  const std::vector<std::array<double, 2>> region = { { -0.6, -0.5 }, { 0.7, -0.6 },
    { 0.5, 0.6 }, { -0.4, 0.7 } };
  const auto inside = tfd::PointsInPolygon(mesh, region);
  auto countInside = [&](const std::vector<double>& a, const std::vector<double>& b) {
    tfd::DegeneratePointOptions unmerged;
    unmerged.merge = false;
    int n = 0;
    for (const auto& p : tfd::FindDegeneratePoints(mesh, a.data(), b.data(), unmerged))
    {
      n += tfd::InsidePolygon(region, p.x, p.y);
    }
    return n;
  };
  const int before = countInside(u, v);
  for (tfd::LaplacianWeights weights : { tfd::LaplacianWeights::Cotangent, tfd::LaplacianWeights::Uniform })
  {
    auto su = u, sv = v;
    tfd::SmoothingOptions options;
    options.weights = weights;
    ASSERT_EQ(tfd::SmoothRegion(mesh, inside, { su.data(), sv.data() }, options), "");
    for (tfd::TriangleMesh::Id p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      if (!std::binary_search(inside.begin(), inside.end(), p))
      {
        ASSERT_EQ(std::memcmp(&su[p], &u[p], sizeof(double)), 0);
        ASSERT_EQ(std::memcmp(&sv[p], &v[p], sizeof(double)), 0);
      }
    }
    EXPECT_LT(tfd::HarmonicResidual(mesh, inside, su.data(), weights), 1e-12);
    EXPECT_LT(tfd::HarmonicResidual(mesh, inside, sv.data(), weights), 1e-12);
    const int after = countInside(su, sv);
    EXPECT_LT(after, before / 4) << "before " << before << ", after " << after;
  }
  // A few Gauss-Seidel sweeps go part of the way.
  auto iu = u, iv = v;
  tfd::SmoothingOptions sweeps;
  sweeps.iterations = 20;
  ASSERT_EQ(tfd::SmoothRegion(mesh, inside, { iu.data(), iv.data() }, sweeps), "");
  EXPECT_LT(tfd::HarmonicResidual(mesh, inside, iu.data(), tfd::LaplacianWeights::Cotangent),
    tfd::HarmonicResidual(mesh, inside, u.data(), tfd::LaplacianWeights::Cotangent));
  EXPECT_LT(countInside(iu, iv), before);
}

// The grid path (multigrid conjugate gradients) and the general mesh path (sparse LDL^T) solve
// the same system: on a grid and on the same triangles given as a plain mesh they agree. The
// region is irregular, reaches the domain's edge (where edges have one triangle) and includes
// lone points, and the grid's cells are not square, so every special case of the stencil and of
// the multigrid levels is met.
TEST(RegionSmoothing, GridSolverAgreesWithSparseDirectSolve)
{
  tfd::Domain domain;
  domain.bounds = { -1.0, 1.0, -0.5, 0.9 };
  domain.resolution = { 157, 93 };
  const auto grid = tfd::TriangleMesh::FromGrid(tfd::DomainGrid(domain));
  std::vector<double> xy(2 * grid.NumberOfPoints());
  for (tfd::TriangleMesh::Id p = 0; p < grid.NumberOfPoints(); ++p)
  {
    xy[2 * p] = grid.Point(p)[0];
    xy[2 * p + 1] = grid.Point(p)[1];
  }
  std::vector<tfd::TriangleMesh::Id> triangles(3 * grid.NumberOfTriangles());
  for (tfd::TriangleMesh::Id t = 0; t < grid.NumberOfTriangles(); ++t)
  {
    for (int k = 0; k < 3; ++k)
    {
      triangles[3 * t + k] = grid.Triangle(t)[k];
    }
  }
  const auto mesh = tfd::TriangleMesh::FromTriangles(xy, triangles);
  ASSERT_FALSE(mesh.IsGrid());

  auto region = tfd::PointsInPolygon(grid,
    { { -1.2, -0.7 }, { 0.6, -0.3 }, { 0.2, 0.5 }, { 0.8, 1.1 }, { -0.5, 0.6 }, { -0.9, 0.2 } });
  for (tfd::TriangleMesh::Id lone : { 157 * 80 + 150, 157 * 10 + 140 })
  {
    region.push_back(lone);
  }
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  ASSERT_GT(region.size(), 4000u); // several multigrid levels

  std::mt19937 rng(21);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<double> a(grid.NumberOfPoints()), b(a.size()), c(a.size());
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    a[k] = noise(rng);
    b[k] = 5.0 + noise(rng);
    c[k] = 1e-3 * noise(rng);
  }
  for (tfd::LaplacianWeights weights : { tfd::LaplacianWeights::Cotangent, tfd::LaplacianWeights::Uniform })
  {
    tfd::SmoothingOptions options;
    options.weights = weights;
    auto ga = a, gb = b, gc = c, ma = a, mb = b, mc = c;
    ASSERT_EQ(tfd::SmoothRegion(grid, region, { ga.data(), gb.data(), gc.data() }, options), "");
    ASSERT_EQ(tfd::SmoothRegion(mesh, region, { ma.data(), mb.data(), mc.data() }, options), "");
    for (auto* f : { &ga, &gb, &gc })
    {
      EXPECT_LT(tfd::HarmonicResidual(grid, region, f->data(), weights), 1e-12);
    }
    double worst = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k)
    {
      worst = std::max({ worst, std::abs(ga[k] - ma[k]), std::abs(gb[k] - mb[k]),
        std::abs(gc[k] - mc[k]) / 1e-3 });
    }
    EXPECT_LT(worst, 1e-9);
    // A lone point ends as the weighted mean of its neighbours, which stay fixed.
    const tfd::TriangleMesh::Id lone = 157 * 80 + 150;
    if (weights == tfd::LaplacianWeights::Cotangent)
    {
      const double hx = 2.0 / 156, hy = 1.4 / 92, wx = hy / hx, wy = hx / hy;
      const double mean = (wx * (a[lone - 1] + a[lone + 1]) + wy * (a[lone - 157] + a[lone + 157])) /
        (2 * wx + 2 * wy);
      EXPECT_NEAR(ga[lone], mean, 1e-12);
    }
  }
}

TEST(RegionSmoothing, RefusesRegionsItCannotHold)
{
  const auto f = tfdtest::Sample(tfdtest::OneElement(ElementType::Wedge, 0.0, 0.0, 0.0), 11);
  auto u = f.u;
  std::vector<tfd::TriangleMesh::Id> all(f.mesh.NumberOfPoints());
  for (std::size_t k = 0; k < all.size(); ++k)
  {
    all[k] = static_cast<tfd::TriangleMesh::Id>(k);
  }
  EXPECT_NE(tfd::SmoothRegion(f.mesh, all, { u.data() }).find("covers the whole field"),
    std::string::npos);
  EXPECT_NE(tfd::SmoothRegion(f.mesh, {}, { u.data() }).find("no points"), std::string::npos);
  EXPECT_EQ(u, f.u);
}

} // namespace
