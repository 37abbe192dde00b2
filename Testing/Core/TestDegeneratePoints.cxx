// Degenerate points of the piecewise-linear field: count, index, type and position for each
// element; the edge and vertex rule; clustering; invariance; Poincare-Hopf.
#include "DegeneratePoints.h"

#include "RandomDesign.h"
#include "SampledField.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <complex>
#include <limits>
#include <random>
#include <string>

namespace
{
using tfd::DegeneratePoint;
using tfd::DegenerateType;
using tfd::Design;
using tfd::ElementType;

constexpr double Pi = 3.14159265358979323846;
constexpr double H = 0.02; // grid spacing of tfdtest::Sample's default 101 x 101 grid

Design One(ElementType type, double x, double y, double rotation = 0.3)
{
  return tfdtest::OneElement(type, x, y, rotation);
}

double IndexSum(const std::vector<DegeneratePoint>& points)
{
  double s = 0.0;
  for (const DegeneratePoint& p : points)
  {
    s += p.index;
  }
  return s;
}

struct ElementCase
{
  ElementType element;
  DegenerateType type;
  double index;
};

class OneElement : public ::testing::TestWithParam<ElementCase>
{
};

TEST_P(OneElement, GivesExactlyOnePointOfItsTypeAndIndex)
{
  const ElementCase c = GetParam();
  // A generic position, exactly on a grid vertex, on a horizontal edge, on a diagonal edge.
  const double positions[][2] = { { 0.1234, -0.0771 }, { 0.2, -0.3 }, { 0.21, 0.4 },
    { 0.31, -0.09 } };
  for (const auto& at : positions)
  {
    for (double rotation : { 0.0, 0.3, 1.9 })
    {
      const auto f = tfdtest::Sample(One(c.element, at[0], at[1], rotation));
      const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
      ASSERT_EQ(points.size(), 1u) << "at " << at[0] << ", " << at[1] << " rotation " << rotation;
      EXPECT_EQ(points[0].type, c.type) << tfd::DegenerateTypeName(points[0].type);
      EXPECT_DOUBLE_EQ(points[0].index, c.index);
      const double distance = std::hypot(points[0].x - at[0], points[0].y - at[1]);
      const bool firstOrder = std::abs(c.index) == 0.5;
      EXPECT_LT(distance, firstOrder ? 1e-2 * H : H) << "at " << at[0] << ", " << at[1];
      // The reported triangle contains the point.
      const auto l = f.mesh.Barycentric(points[0].triangle, points[0].x, points[0].y);
      EXPECT_GE(std::min({ l[0], l[1], l[2] }), -1e-9);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Elements, OneElement,
  ::testing::Values(ElementCase{ ElementType::Wedge, DegenerateType::Wedge, 0.5 },
    ElementCase{ ElementType::Trisector, DegenerateType::Trisector, -0.5 },
    ElementCase{ ElementType::Node, DegenerateType::Node, 1.0 },
    ElementCase{ ElementType::Center, DegenerateType::Center, 1.0 },
    ElementCase{ ElementType::Saddle, DegenerateType::Saddle, -1.0 }),
  [](const auto& info) { return std::string(tfd::DegenerateTypeName(info.param.type)); });

TEST(DegeneratePoints, TwistedNodeIsAFocus)
{
  Design d = One(ElementType::Node, 0.05, 0.11);
  d.elements[0].twist = Pi / 8;
  const auto f = tfdtest::Sample(d);
  const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].type, DegenerateType::Focus);
  EXPECT_DOUBLE_EQ(points[0].index, 1.0);
}

TEST(DegeneratePoints, OrderNMergesToOnePointAndUnmergedSumsToTheSame)
{
  for (int n = 1; n <= 8; ++n)
  {
    for (double sign : { 1.0, -1.0 })
    {
      Design d = One(ElementType::Order, 0.0371, -0.0513, 0.4);
      d.elements[0].order = n;
      d.elements[0].matrix = { 1.0, 0.2, 0.1 * sign, 0.9 * sign };
      const auto f = tfdtest::Sample(d);
      const auto merged = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
      ASSERT_EQ(merged.size(), 1u) << "order " << n << " sign " << sign;
      EXPECT_DOUBLE_EQ(merged[0].index, sign * n / 2.0);
      EXPECT_LT(std::hypot(merged[0].x - 0.0371, merged[0].y + 0.0513), H);
      if (n >= 3)
      {
        EXPECT_EQ(merged[0].type,
          sign > 0 ? DegenerateType::HigherPositive : DegenerateType::HigherNegative);
      }
      tfd::DegeneratePointOptions unmerged;
      unmerged.merge = false;
      const auto all = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data(), unmerged);
      EXPECT_DOUBLE_EQ(IndexSum(all), sign * n / 2.0);
      for (const DegeneratePoint& p : all)
      {
        EXPECT_EQ(std::abs(p.index), 0.5);
      }
      if (n >= 2)
      {
        EXPECT_GE(all.size(), 2u); // a linear triangle holds at most one first-order zero
      }
    }
  }
}

// M^T T M on every tensor: w -> w e^{2i theta} (rotation R_theta), w -> e^{2i theta} conj(w)
// (reflection F_theta), section VI-B1.
void Act(std::vector<double>& u, std::vector<double>& v, double theta, bool reflect)
{
  const std::complex<double> turn = std::polar(1.0, 2.0 * theta);
  for (std::size_t k = 0; k < u.size(); ++k)
  {
    std::complex<double> w(u[k], v[k]);
    w = turn * (reflect ? std::conj(w) : w);
    u[k] = w.real();
    v[k] = w.imag();
  }
}

TEST(DegeneratePoints, RotationKeepsAndReflectionNegatesIndices)
{
  std::mt19937 rng(17);
  for (int trial = 0; trial < 20; ++trial)
  {
    const auto f = tfdtest::Sample(tfdtest::RandomDesign(rng, 6), 81);
    tfd::DegeneratePointOptions unmerged;
    unmerged.merge = false;
    const auto before = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data(), unmerged);
    for (bool reflect : { false, true })
    {
      auto u = f.u, v = f.v;
      Act(u, v, 0.7 + trial, reflect);
      const auto after = tfd::FindDegeneratePoints(f.mesh, u.data(), v.data(), unmerged);
      ASSERT_EQ(after.size(), before.size());
      for (std::size_t k = 0; k < before.size(); ++k)
      {
        // Same triangles, same order of discovery; positions agree to rounding.
        EXPECT_EQ(after[k].triangle, before[k].triangle);
        EXPECT_NEAR(after[k].x, before[k].x, 1e-9);
        EXPECT_NEAR(after[k].y, before[k].y, 1e-9);
        EXPECT_EQ(after[k].index, reflect ? -before[k].index : before[k].index);
      }
    }
  }
}

TEST(DegeneratePoints, PoincareHopfOnRandomDesigns)
{
  std::mt19937 rng(23);
  for (int trial = 0; trial < 200; ++trial)
  {
    Design d = tfdtest::RandomDesign(rng, 1 + trial % 9);
    const auto f = tfdtest::Sample(d, 61);
    const double boundary = 0.5 * tfd::DomainBoundaryWinding(f.mesh, f.u.data(), f.v.data());
    const auto merged = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
    tfd::DegeneratePointOptions unmerged;
    unmerged.merge = false;
    const auto all = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data(), unmerged);
    EXPECT_NEAR(IndexSum(all), boundary, 1e-9) << "trial " << trial;
    EXPECT_NEAR(IndexSum(merged), boundary, 1e-9) << "trial " << trial;
  }
}

TEST(DegeneratePoints, VanishingFieldIsOneRegionNotAFlood)
{
  const auto empty = tfdtest::Sample(Design(), 41);
  const auto points = tfd::FindDegeneratePoints(empty.mesh, empty.u.data(), empty.v.data());
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].type, DegenerateType::Region);

  // A wedge whose field is cut to zero on a patch away from it: the wedge plus one region.
  auto f = tfdtest::Sample(One(ElementType::Wedge, -0.5, -0.5), 41);
  for (tfd::TriangleMesh::Id p = 0; p < f.mesh.NumberOfPoints(); ++p)
  {
    const auto q = f.mesh.Point(p);
    if (q[0] > 0.3 && q[0] < 0.6 && q[1] > 0.2 && q[1] < 0.5)
    {
      f.u[p] = f.v[p] = 0.0;
    }
  }
  const auto two = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(two[0].type == DegenerateType::Region ? two[1].type : two[0].type,
    DegenerateType::Wedge);
}

TEST(DegeneratePoints, EdgeRuleCountsAZeroOnASharedEdgeOnce)
{
  // Hand-made: two triangles sharing the edge (1, 2); w vanishes exactly at that edge's middle.
  auto mesh = tfd::TriangleMesh::FromTriangles(
    { 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0, 1.0 }, { 0, 1, 2, 1, 3, 2 });
  // w = (x + y - 1, x - y): zero at (0.5, 0.5), on the shared diagonal.
  std::vector<double> u, v;
  for (tfd::TriangleMesh::Id p = 0; p < 4; ++p)
  {
    const auto q = mesh.Point(p);
    u.push_back(q[0] + q[1] - 1.0);
    v.push_back(q[0] - q[1]);
  }
  const auto points = tfd::FindDegeneratePoints(mesh, u.data(), v.data());
  ASSERT_EQ(points.size(), 1u);
  EXPECT_NEAR(points[0].x, 0.5, 1e-15);
  EXPECT_NEAR(points[0].y, 0.5, 1e-15);
  // At an interior vertex shared by six triangles: w = (x, y) vanishes at point 0.
  std::vector<double> xy = { 0.0, 0.0 };
  std::vector<tfd::TriangleMesh::Id> fan;
  for (int k = 0; k < 6; ++k)
  {
    xy.push_back(std::cos(k * Pi / 3));
    xy.push_back(std::sin(k * Pi / 3));
    fan.insert(fan.end(), { 0, 1 + k, 1 + (k + 1) % 6 });
  }
  auto star = tfd::TriangleMesh::FromTriangles(xy, fan);
  u.assign(7, 0.0);
  v.assign(7, 0.0);
  for (tfd::TriangleMesh::Id p = 1; p < 7; ++p)
  {
    u[p] = star.Point(p)[0];
    v[p] = star.Point(p)[1];
  }
  const auto atVertex = tfd::FindDegeneratePoints(star, u.data(), v.data());
  ASSERT_EQ(atVertex.size(), 1u);
  EXPECT_EQ(atVertex[0].type, DegenerateType::Wedge);
  EXPECT_EQ(atVertex[0].x, 0.0);
}

} // namespace

// Found by fuzzing (Testing/Fuzz/regressions/DesignFile/far_point_endless_refill.json): where
// every distance overflows to infinity, the nearest point used to be -1, which the edits indexed.
TEST(DegeneratePoints, NearestIsAPointEvenWhenDistancesOverflow)
{
  std::vector<tfd::DegeneratePoint> points(2);
  points[0].x = points[0].y = 1e308;
  points[1].x = 1e308;
  points[1].y = std::nan("");
  EXPECT_EQ(tfd::NearestDegeneratePoint(points, -1e308, -1e308), 0);
  EXPECT_EQ(tfd::NearestDegeneratePoint(points, 1e308, 1e308), 0);
  EXPECT_EQ(tfd::NearestDegeneratePoint({}, 0.0, 0.0), -1);
}

// --- clustering ----------------------------------------------------------------------------

namespace
{
// The plain definition: every pair compared, transitively joined; each point labelled with the
// first point of its cluster.
std::vector<std::size_t> ReferenceClusters(
  const std::vector<std::array<double, 2>>& xy, double radius)
{
  std::vector<std::size_t> label(xy.size());
  for (std::size_t i = 0; i < xy.size(); ++i)
  {
    label[i] = i;
  }
  bool changed = true;
  while (changed)
  {
    changed = false;
    for (std::size_t i = 0; i < xy.size(); ++i)
    {
      for (std::size_t j = i + 1; j < xy.size(); ++j)
      {
        const double dx = xy[j][0] - xy[i][0], dy = xy[j][1] - xy[i][1];
        if (dx * dx + dy * dy < radius * radius && label[i] != label[j])
        {
          label[i] = label[j] = std::min(label[i], label[j]);
          changed = true;
        }
      }
    }
  }
  return label;
}
} // namespace

TEST(CloseClusters, SameAsComparingEveryPair)
{
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int trial = 0; trial < 20; ++trial)
  {
    const double radius = 0.01 + 0.1 * unit(rng);
    std::vector<std::array<double, 2>> xy;
    // Scattered points, tight clouds, and chains with steps just under and over the radius.
    for (int k = 0; k < 150; ++k)
    {
      xy.push_back({ unit(rng), unit(rng) });
    }
    for (int c = 0; c < 5; ++c)
    {
      const double cx = unit(rng), cy = unit(rng);
      for (int k = 0; k < 30; ++k)
      {
        xy.push_back({ cx + 0.3 * radius * unit(rng), cy + 0.3 * radius * unit(rng) });
      }
    }
    const double x0 = unit(rng), y0 = unit(rng);
    for (int k = 0; k < 20; ++k)
    {
      xy.push_back({ x0 + k * radius * (k < 10 ? 0.999 : 1.001), y0 - 0.5 * k * radius });
    }
    const auto ours = tfd::CloseClusters(xy, radius);
    EXPECT_EQ(ours, ReferenceClusters(xy, radius)) << "trial " << trial;
    std::size_t clusters = 0;
    for (std::size_t i = 0; i < ours.size(); ++i)
    {
      clusters += ours[i] == i;
    }
    EXPECT_GT(clusters, 1u);
    EXPECT_LT(clusters, xy.size());
  }
}

TEST(CloseClusters, ExactRadiusApartIsApartAndFarOrNonFinitePointsStayApart)
{
  // A lattice with steps of exactly the radius: nothing is strictly closer, nothing joins.
  std::vector<std::array<double, 2>> lattice;
  for (int j = 0; j < 10; ++j)
  {
    for (int i = 0; i < 10; ++i)
    {
      lattice.push_back({ 0.5 * i, 0.5 * j });
    }
  }
  const auto apart = tfd::CloseClusters(lattice, 0.5);
  for (std::size_t i = 0; i < apart.size(); ++i)
  {
    EXPECT_EQ(apart[i], i);
  }
  // The same a hair larger: one cluster.
  for (std::size_t label : tfd::CloseClusters(lattice, 0.5000001))
  {
    EXPECT_EQ(label, 0u);
  }
  // Far beyond 2^52 cells (clamped into shared cells): only the truly close pair joins; a NaN
  // or infinite point joins nothing.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const std::vector<std::array<double, 2>> far = { { 1e20, 0.0 }, { 1e20, 1e5 },
    { 1e20 + 1e5, 0.0 }, { 1e20, 1e5 + 1e-3 }, { nan, 0.0 }, { 0.0, 0.0 }, { inf, 0.0 },
    { 0.0, 1e-3 } };
  const std::vector<std::size_t> expected = { 0, 1, 2, 1, 4, 5, 6, 5 };
  EXPECT_EQ(tfd::CloseClusters(far, 1e-2), expected);
  EXPECT_EQ(tfd::CloseClusters(far, 1e-2), ReferenceClusters(far, 1e-2));
}

// The points of lightly smoothed noise, as they were before clustering went from hash buckets to
// sorted cells (the same clusters, so the same points): count, members, coordinate sums and the
// sum of squared indices, merged or not, at two merge radii.
TEST(DegeneratePoints, NoiseFieldsGiveThePointsTheyGaveBefore)
{
  struct Row
  {
    unsigned seed;
    double sigma, radius;
    bool merge;
    std::size_t count;
    long members;
    double sx, sy, squares;
  };
  const Row rows[] = {
    { 1, 0.7, 3.0, true, 488, 2594, 32841.678333, 36728.687397, 129.00 },
    { 1, 0.7, 3.0, false, 2594, 2594, 195561.936550, 123636.383915, 648.50 },
    { 1, 1.0, 3.0, true, 774, 1224, 58541.485358, 40157.719099, 199.50 },
    { 2, 1.0, 6.0, true, 3, 1197, 76.581897, 53.927244, 2.75 },
    { 2, 1.5, 3.0, true, 420, 514, 31128.963121, 21053.768118, 106.50 },
    { 2, 1.5, 6.0, true, 76, 514, 5991.183001, 4177.996567, 22.00 },
    { 3, 1.0, 6.0, true, 39, 1196, 4808.074693, 3076.428642, 10.50 },
    { 3, 1.5, 3.0, false, 538, 538, 39900.772274, 26890.579586, 134.50 },
  };
  for (const Row& r : rows)
  {
    const auto f = tfdtest::SmoothedNoise(150, 100, r.sigma, r.seed);
    tfd::DegeneratePointOptions options;
    options.merge = r.merge;
    options.mergeRadius = r.radius;
    const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data(), options);
    double sx = 0.0, sy = 0.0, squares = 0.0;
    long members = 0;
    for (const DegeneratePoint& p : points)
    {
      sx += p.x;
      sy += p.y;
      squares += p.index * p.index;
      members += p.members;
    }
    const std::string where = "seed " + std::to_string(r.seed) + " sigma " +
      std::to_string(r.sigma) + " radius " + std::to_string(r.radius);
    EXPECT_EQ(points.size(), r.count) << where;
    EXPECT_EQ(members, r.members) << where;
    EXPECT_NEAR(sx, r.sx, 1e-5) << where;
    EXPECT_NEAR(sy, r.sy, 1e-5) << where;
    EXPECT_DOUBLE_EQ(squares, r.squares) << where;
    EXPECT_DOUBLE_EQ(IndexSum(points),
      0.5 * std::round(tfd::DomainBoundaryWinding(f.mesh, f.u.data(), f.v.data())))
      << where;
  }
}
