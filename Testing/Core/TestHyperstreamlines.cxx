// Hyperstreamlines and separatrices: directions from the cubic, tangency, closing on circles,
// and every way a trace can end.
#include "Separatrices.h"

#include "SampledField.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
using tfd::DegenerateType;
using tfd::Design;
using tfd::DesignElement;
using tfd::EigenFamily;
using tfd::ElementType;
using tfd::Termination;

constexpr double Pi = 3.14159265358979323846;


// Smallest difference between two angles modulo 2 pi.
double AngleGap(double a, double b)
{
  return std::abs(std::remainder(a - b, 2 * Pi));
}

// The worst angle, in degrees, between a trace's segments and the eigenvector field at their
// midpoints.
double WorstTangencyDegrees(const tfd::EigenvectorField& field, const tfd::Trace& trace, int skip)
{
  double worst = 0.0;
  tfd::TriangleMesh::Id hint = -1;
  for (std::size_t k = skip; k + 1 < trace.xy.size() / 2; ++k)
  {
    const double* a = &trace.xy[2 * k];
    const double* b = &trace.xy[2 * k + 2];
    const double seg[2] = { b[0] - a[0], b[1] - a[1] };
    const double len = std::hypot(seg[0], seg[1]);
    if (len == 0.0)
    {
      continue;
    }
    double e[2];
    if (!field.Direction(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), seg, hint, e))
    {
      continue;
    }
    const double c = std::clamp((seg[0] * e[0] + seg[1] * e[1]) / len, -1.0, 1.0);
    worst = std::max(worst, std::acos(c) * 180.0 / Pi);
  }
  return worst;
}

struct SeparatrixCase
{
  ElementType type;
  int rays; // major separatrices
  double first; // angle of one ray for the unrotated element
};

class FirstOrderSeparatrices : public ::testing::TestWithParam<SeparatrixCase>
{
};

TEST_P(FirstOrderSeparatrices, LeaveAlongTheCubicsDirectionsAndStayTangent)
{
  const SeparatrixCase c = GetParam();
  for (double rotation : { 0.0, 0.7, -2.1 })
  {
    const auto f = tfdtest::Sample(tfdtest::OneElement(c.type, 0.0523, -0.0311, rotation));
    const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
    ASSERT_EQ(points.size(), 1u);
    // Expected rays: the unrotated ray turned by the rotation, every 2 pi / rays (a trisector's
    // three rays are 120 degrees apart).
    const auto angles = tfd::SeparatrixAngles(
      tfd::LinearField(f.mesh, f.u.data(), f.v.data(), points[0].triangle), EigenFamily::Major);
    ASSERT_EQ(angles.size(), static_cast<std::size_t>(c.rays));
    for (double a : angles)
    {
      double best = 1e9;
      for (int k = 0; k < c.rays; ++k)
      {
        best = std::min(best, AngleGap(a, c.first + rotation + 2 * Pi * k / c.rays));
      }
      EXPECT_LT(best * 180 / Pi, 1.0) << "rotation " << rotation;
    }
    tfd::TraceOptions options;
    const auto separatrices =
      tfd::TraceSeparatrices(f.mesh, f.u.data(), f.v.data(), points, true, true, options);
    ASSERT_EQ(separatrices.size(), 2u * c.rays); // one major and one minor ray per line
    for (const tfd::Separatrix& s : separatrices)
    {
      const tfd::EigenvectorField field(f.mesh, f.u.data(), f.v.data(), s.family);
      ASSERT_GE(s.trace.xy.size(), 8u);
      // Leaves its point along one of the cubic's rays...
      const double leave = std::atan2(s.trace.xy[5] - s.trace.xy[1], s.trace.xy[4] - s.trace.xy[0]);
      const auto rays = tfd::SeparatrixAngles(
        tfd::LinearField(f.mesh, f.u.data(), f.v.data(), points[0].triangle), s.family);
      double best = 1e9;
      for (double r : rays)
      {
        best = std::min(best, AngleGap(leave, r));
      }
      EXPECT_LT(best * 180 / Pi, 1.0);
      // ...and stays tangent to its eigenvector field (away from the point itself).
      EXPECT_LT(WorstTangencyDegrees(field, s.trace, 2), 1.0);
      EXPECT_EQ(s.trace.end, Termination::Boundary); // a lone element: out to the boundary
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Elements, FirstOrderSeparatrices,
  ::testing::Values(SeparatrixCase{ ElementType::Wedge, 1, 0.0 },
    SeparatrixCase{ ElementType::Trisector, 3, 0.0 }),
  [](const auto& info) { return std::string(tfd::ElementTypeName(info.param.type)); });

struct HyperbolicCase
{
  const char* name;
  int order; // N of the N-th order formula, matrix diag(1, -1): index -N/2
  DegenerateType type;
};

class MergedPointSeparatrices : public ::testing::TestWithParam<HyperbolicCase>
{
};

// w = D^N exp(-i N theta) turned by the rotation r: the major eigenvector is radial where
// -N (theta - r) = 2 (theta - r) mod 2 pi, so at r + 2 pi k / (N + 2); the minor one where the
// difference is pi, half a step further. N + 2 = 2 - 2i rays of each family.
TEST_P(MergedPointSeparatrices, LeaveAlongThePatternsDirectionsInBothFamilies)
{
  const HyperbolicCase c = GetParam();
  const int rays = c.order + 2;
  for (double rotation : { 0.0, 0.7, -2.1 })
  {
    Design d = tfdtest::OneElement(ElementType::Order, 0.0523, -0.0311, rotation);
    d.elements[0].order = c.order;
    d.elements[0].matrix = { 1.0, 0.0, 0.0, -1.0 };
    const auto f = tfdtest::Sample(d);
    const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
    ASSERT_EQ(points.size(), 1u);
    ASSERT_EQ(points[0].type, c.type);
    ASSERT_DOUBLE_EQ(points[0].index, -0.5 * c.order);
    tfd::TraceOptions options;
    const auto separatrices =
      tfd::TraceSeparatrices(f.mesh, f.u.data(), f.v.data(), points, true, true, options);
    ASSERT_EQ(separatrices.size(), 2u * rays) << "rotation " << rotation;
    // Each expected ray of each family is left along by exactly one separatrix.
    std::vector<int> hits(2 * rays, 0);
    const double h = f.mesh.TypicalEdgeLength();
    for (const tfd::Separatrix& s : separatrices)
    {
      EXPECT_EQ(s.trace.xy[0], points[0].x);
      EXPECT_EQ(s.trace.xy[1], points[0].y);
      // The trace's direction between where it is 6 and 12 edge lengths out (the merged point
      // lies up to a fraction of an edge off the element's center, so the direction seen from it
      // would be off by as much over a few edges).
      auto outTo = [&](double distance) {
        std::size_t k = 2;
        while (k + 2 < s.trace.xy.size() &&
          std::hypot(s.trace.xy[k] - points[0].x, s.trace.xy[k + 1] - points[0].y) < distance)
        {
          k += 2;
        }
        return k;
      };
      const std::size_t a = outTo(6 * h), b = outTo(12 * h);
      ASSERT_LT(a, b);
      const double leave =
        std::atan2(s.trace.xy[b + 1] - s.trace.xy[a + 1], s.trace.xy[b] - s.trace.xy[a]);
      const int family = s.family == EigenFamily::Major ? 0 : 1;
      int best = -1;
      double gap = 1e9;
      for (int r = 0; r < rays; ++r)
      {
        const double expected = rotation + 2 * Pi * (r + 0.5 * family) / rays;
        if (AngleGap(leave, expected) < gap)
        {
          gap = AngleGap(leave, expected);
          best = r;
        }
      }
      EXPECT_LT(gap * 180 / Pi, 1.0) << "rotation " << rotation << " family " << family;
      ++hits[family * rays + best];
      const tfd::EigenvectorField field(f.mesh, f.u.data(), f.v.data(), s.family);
      EXPECT_LT(WorstTangencyDegrees(field, s.trace, 2), 1.0);
      EXPECT_EQ(s.trace.end, Termination::Boundary);
    }
    for (int hit : hits)
    {
      EXPECT_EQ(hit, 1) << "rotation " << rotation;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Elements, MergedPointSeparatrices,
  ::testing::Values(HyperbolicCase{ "saddle", 2, DegenerateType::Saddle },
    HyperbolicCase{ "order_minus_3_2", 3, DegenerateType::HigherNegative }),
  [](const auto& info) { return std::string(info.param.name); });

TEST(MergedPointSeparatrices, TheNamedSaddleGivesFourRaysOfEachFamily)
{
  const auto f = tfdtest::Sample(tfdtest::OneElement(ElementType::Saddle, -0.0712, 0.0437, 0.4));
  const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
  ASSERT_EQ(points.size(), 1u);
  const auto separatrices =
    tfd::TraceSeparatrices(f.mesh, f.u.data(), f.v.data(), points, true, true, {});
  EXPECT_EQ(separatrices.size(), 8u);
  const auto majorOnly =
    tfd::TraceSeparatrices(f.mesh, f.u.data(), f.v.data(), points, true, false, {});
  EXPECT_EQ(majorOnly.size(), 4u);
}

TEST(MergedPointSeparatrices, NoneLeaveNodesCentersOrPositiveHigherOrderPoints)
{
  for (ElementType type : { ElementType::Node, ElementType::Center })
  {
    const auto f = tfdtest::Sample(tfdtest::OneElement(type, 0.0312, 0.0198, 0.2));
    const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
    ASSERT_EQ(points.size(), 1u);
    EXPECT_TRUE(
      tfd::TraceSeparatrices(f.mesh, f.u.data(), f.v.data(), points, true, true, {}).empty());
  }
  Design d = tfdtest::OneElement(ElementType::Order, 0.0312, 0.0198, 0.2);
  d.elements[0].order = 3;
  const auto f = tfdtest::Sample(d);
  const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
  ASSERT_EQ(points.size(), 1u);
  ASSERT_EQ(points[0].type, DegenerateType::HigherPositive);
  EXPECT_TRUE(
    tfd::TraceSeparatrices(f.mesh, f.u.data(), f.v.data(), points, true, true, {}).empty());
}

TEST(Hyperstreamline, AroundACenterIsAClosedCircle)
{
  const auto f = tfdtest::Sample(tfdtest::OneElement(ElementType::Center, 0.013, 0.021, 0.0), 121);
  const tfd::EigenvectorField field(f.mesh, f.u.data(), f.v.data(), EigenFamily::Major);
  for (double r : { 0.2, 0.45, 0.7 })
  {
    tfd::Termination end[2];
    const tfd::Trace t = tfd::TraceBothWays(field, 0.013 + r, 0.021, {}, {}, end);
    EXPECT_EQ(end[1], Termination::Closed) << "radius " << r;
    EXPECT_NEAR(t.length, 2 * Pi * r, 0.02 * r);
    for (std::size_t k = 0; k < t.xy.size(); k += 2)
    {
      EXPECT_NEAR(std::hypot(t.xy[k] - 0.013, t.xy[k + 1] - 0.021), r, 0.01 * r);
    }
    EXPECT_LT(WorstTangencyDegrees(field, t, 0), 1.0);
  }
  // The minor field of a center is radial: from the boundary to the center's neighbourhood.
  const tfd::EigenvectorField minor(f.mesh, f.u.data(), f.v.data(), EigenFamily::Minor);
  tfd::TraceOptions options;
  options.family = EigenFamily::Minor;
  const double inward[2] = { -1.0, 0.0 };
  const tfd::Trace in =
    tfd::TraceHyperstreamline(minor, 0.6, 0.021, inward, options, { { 0.013, 0.021 } });
  EXPECT_EQ(in.end, Termination::DegeneratePoint);
  EXPECT_NEAR(in.xy[in.xy.size() - 2], 0.013, 1e-12);
}

TEST(Hyperstreamline, EndsAtTheBoundaryAtMaximumLengthAndOnVanishingField)
{
  Design d;
  DesignElement e;
  e.type = ElementType::Regular;
  e.direction = { 1.0, 1.0 };
  d.elements.push_back(e);
  d.decay = 0.0;
  const auto f = tfdtest::Sample(d, 41);
  const tfd::EigenvectorField field(f.mesh, f.u.data(), f.v.data(), EigenFamily::Major);
  const double dir[2] = { 1.0, 0.9 };
  const tfd::Trace out = tfd::TraceHyperstreamline(field, 0.0, 0.0, dir, {}, {});
  EXPECT_EQ(out.end, Termination::Boundary);
  EXPECT_NEAR(out.xy[out.xy.size() - 2], 1.0, 1e-9); // ends on the corner diagonal x = y = 1
  EXPECT_NEAR(out.xy.back(), 1.0, 1e-9);
  EXPECT_NEAR(out.length, std::sqrt(2.0), 1e-6);

  tfd::TraceOptions shortTrace;
  shortTrace.maximumLength = 0.5;
  const tfd::Trace capped = tfd::TraceHyperstreamline(field, -0.5, -0.5, dir, shortTrace, {});
  EXPECT_EQ(capped.end, Termination::MaximumLength);
  EXPECT_NEAR(capped.length, 0.5, 0.02);

  const auto zero = tfdtest::Sample(Design(), 21);
  const tfd::EigenvectorField none(zero.mesh, zero.u.data(), zero.v.data(), EigenFamily::Major);
  EXPECT_EQ(tfd::TraceHyperstreamline(none, 0.1, 0.1, dir, {}, {}).end,
    Termination::VanishingField);
}

TEST(Hyperstreamline, RunningOntoALimitCycleEndsAsACycle)
{
  // Major eigenvector at angle theta + pi/2 + 2 (r - 0.5): tangent to the circle r = 0.5 and
  // spiralling towards it from both sides, so a line started off it winds onto it.
  tfd::Domain domain;
  domain.bounds = { -1.0, 1.0, -1.0, 1.0 };
  domain.resolution = { 161, 161 };
  const tfd::Grid grid = tfd::DomainGrid(domain);
  const auto mesh = tfd::TriangleMesh::FromGrid(grid);
  std::vector<double> u(161 * 161), v(u.size());
  for (tfd::TriangleMesh::Id p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const auto q = mesh.Point(p);
    const double r = std::hypot(q[0], q[1]);
    const double angle = std::atan2(q[1], q[0]) + Pi / 2 + 2.0 * (r - 0.5);
    u[p] = std::cos(2 * angle);
    v[p] = std::sin(2 * angle);
  }
  const tfd::EigenvectorField field(mesh, u.data(), v.data(), EigenFamily::Major);
  for (double r0 : { 0.62, 0.4 })
  {
    const double up[2] = { 0.0, 1.0 };
    tfd::TraceOptions options;
    options.maximumLength = 100.0;
    const tfd::Trace t = tfd::TraceHyperstreamline(field, r0, 0.0, up, options);
    EXPECT_EQ(t.end, Termination::Cycle) << "from r = " << r0;
    EXPECT_LT(t.length, 30.0); // caught within a few turns, long before the maximum length
    const double rEnd = std::hypot(t.xy[t.xy.size() - 2], t.xy.back());
    EXPECT_NEAR(rEnd, 0.5, 0.05);
  }
}

TEST(Hyperstreamline, EvenlySpacedLinesKeepTheirSeparationAndCoverTheDomain)
{
  std::mt19937 rng(31);
  Design d;
  d.decay = 1.0;
  for (ElementType type : { ElementType::Wedge, ElementType::Center, ElementType::Trisector })
  {
    DesignElement e;
    e.type = type;
    e.center = { std::uniform_real_distribution<double>(-0.6, 0.6)(rng),
      std::uniform_real_distribution<double>(-0.6, 0.6)(rng) };
    d.elements.push_back(e);
  }
  const auto f = tfdtest::Sample(d, 101);
  const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
  std::vector<std::array<double, 2>> stops;
  for (const auto& p : points)
  {
    stops.push_back({ p.x, p.y });
  }
  const double separation = 0.1;
  for (EigenFamily family : { EigenFamily::Major, EigenFamily::Minor })
  {
    tfd::TraceOptions options;
    options.family = family;
    const tfd::EigenvectorField field(f.mesh, f.u.data(), f.v.data(), family);
    const auto lines =
      tfd::EvenlySpacedHyperstreamlines(field, separation, 0.05, 0.05, options, stops);
    ASSERT_GT(lines.size(), 10u);
    // No two lines closer than half the separation (their own ends may approach by one step).
    for (std::size_t a = 0; a < lines.size(); ++a)
    {
      EXPECT_GE(lines[a].length, separation);
      for (std::size_t b = a + 1; b < lines.size(); ++b)
      {
        double closest = 1e9;
        for (std::size_t i = 0; i < lines[a].xy.size(); i += 2)
        {
          for (std::size_t j = 0; j < lines[b].xy.size(); j += 2)
          {
            closest = std::min(closest,
              std::hypot(lines[a].xy[i] - lines[b].xy[j], lines[a].xy[i + 1] - lines[b].xy[j + 1]));
          }
        }
        EXPECT_GE(closest, 0.5 * separation - 0.25 * 0.02 - 1e-9);
      }
    }
    // Coverage: away from the degenerate points, every grid point is near some line.
    int far = 0, tested = 0;
    for (tfd::TriangleMesh::Id p = 0; p < f.mesh.NumberOfPoints(); p += 37)
    {
      const auto q = f.mesh.Point(p);
      bool nearPoint = false;
      for (const auto& s : stops)
      {
        nearPoint = nearPoint || std::hypot(q[0] - s[0], q[1] - s[1]) < 2 * separation;
      }
      if (nearPoint)
      {
        continue;
      }
      double closest = 1e9;
      for (const auto& line : lines)
      {
        for (std::size_t i = 0; i < line.xy.size(); i += 2)
        {
          closest = std::min(closest, std::hypot(line.xy[i] - q[0], line.xy[i + 1] - q[1]));
        }
      }
      ++tested;
      far += closest > 1.5 * separation;
    }
    EXPECT_LT(far, tested / 50) << "uncovered grid points";
  }
}

} // namespace

// The stops a trace tests each step are looked up by cell: the same answer as testing them all,
// the lowest index first, for steps of every length and radii small and large.
TEST(StopPoints, FirstNearIsTheLowestIndexATestOfAllPointsFinds)
{
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<std::array<double, 2>> points;
  for (int k = 0; k < 3000; ++k)
  {
    points.push_back({ unit(rng), 0.5 * unit(rng) });
  }
  points.push_back(points[17]); // a duplicate: the lower index wins
  const tfd::StopPoints stops(points);
  int found = 0;
  for (int q = 0; q < 20000; ++q)
  {
    const double a[2] = { 1.1 * unit(rng), 0.6 * unit(rng) };
    const double length = q % 10 == 0 ? 0.5 : 0.01;
    const double b[2] = { a[0] + length * unit(rng), a[1] + length * unit(rng) };
    const double radius = q % 7 == 0 ? 0.3 : 0.02;
    const std::size_t skip = q % 3 == 0 ? 17 : tfd::StopPoints::None;
    std::size_t expected = tfd::StopPoints::None;
    for (std::size_t k = 0; k < points.size() && expected == tfd::StopPoints::None; ++k)
    {
      const double ex = b[0] - a[0], ey = b[1] - a[1];
      const double t = std::clamp(
        ((points[k][0] - a[0]) * ex + (points[k][1] - a[1]) * ey) / (ex * ex + ey * ey), 0.0, 1.0);
      if (k != skip &&
        std::hypot(a[0] + t * ex - points[k][0], a[1] + t * ey - points[k][1]) < radius)
      {
        expected = k;
      }
    }
    ASSERT_EQ(stops.FirstNear(a, b, radius, skip), expected) << "query " << q;
    found += expected != tfd::StopPoints::None;
  }
  EXPECT_GT(found, 2000);
  EXPECT_LT(found, 19000);
  const double a[2] = { points[17][0], points[17][1] };
  EXPECT_EQ(stops.FirstNear(a, a, 1e-9, 17), points.size() - 1);
  EXPECT_EQ(stops.FirstNear(a, a, 1e-9, tfd::StopPoints::None), 17u);
}
