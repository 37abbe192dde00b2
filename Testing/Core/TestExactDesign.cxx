// Designs combined "exact": every singular element's centre is a degenerate point of the
// element's own index and type (the type the element has alone), on a grid and on an irregular
// triangle mesh; the plain sum is what it was; the grid and point evaluations agree.
#include "BasisField.h"
#include "DegeneratePoints.h"
#include "DesignedPoints.h"

#include "SampledField.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <sstream>
#include <string>

namespace
{
using tfd::DegeneratePoint;
using tfd::Design;
using tfd::DesignElement;
using tfd::ElementType;

constexpr int N = 201;              // grid points per axis over [-1, 1]^2
constexpr double H = 2.0 / (N - 1); // spacing

// 2 to 12 singular elements of every kind (wedges, trisectors, nodes, centers, saddles, foci,
// order 3 to 5 of both signs) at least 16 cells apart and 8 cells inside the domain, and up to
// two regular elements, with random rotations, scales and decays.
Design RandomExactDesign(std::mt19937& rng)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::uniform_int_distribution<int> count(2, 12), kind(0, 6), order(3, 5), regular(0, 2);
  Design d;
  d.combine = tfd::Combination::Exact;
  d.decay = 1.0 + 2.0 * unit(rng);
  const int singular = count(rng);
  const int regulars = regular(rng);
  for (int k = 0; k < singular + regulars; ++k)
  {
    DesignElement e;
    e.type = k < singular ? static_cast<ElementType>(1 + kind(rng) % 5) : ElementType::Regular;
    const int what = kind(rng);
    if (k < singular && what == 5) // a focus: a node twisted well inside (0, pi/2)
    {
      e.type = ElementType::Node;
      e.twist = 0.5 + 0.55 * unit(rng);
    }
    else if (k < singular && what == 6) // order 3 to 5, either sign
    {
      e.type = ElementType::Order;
      e.order = order(rng);
      const double sign = unit(rng) < 0.5 ? -1.0 : 1.0;
      e.matrix = { 1.0, 0.3 * unit(rng), 0.2 * unit(rng) * sign, (0.6 + 0.6 * unit(rng)) * sign };
    }
    bool apart = false;
    while (!apart)
    {
      e.center = { -0.92 + 1.84 * unit(rng), -0.92 + 1.84 * unit(rng) };
      apart = true;
      for (const DesignElement& other : d.elements)
      {
        apart = apart &&
          std::hypot(other.center[0] - e.center[0], other.center[1] - e.center[1]) > 16 * H;
      }
    }
    e.rotation = 6.28318 * unit(rng);
    e.scale = 0.5 + 1.5 * unit(rng);
    if (unit(rng) < 0.5)
    {
      e.decay = 0.5 + 3.0 * unit(rng);
    }
    e.direction = { unit(rng) - 0.5, unit(rng) + 0.2 };
    d.elements.push_back(e);
  }
  return d;
}

std::string Describe(const Design& d)
{
  std::ostringstream s;
  for (const DesignElement& e : d.elements)
  {
    s << tfd::ElementTypeName(e.type) << " (" << e.center[0] << ", " << e.center[1]
      << ") order " << e.order << " twist " << e.twist << "; ";
  }
  return s.str();
}

// The element alone, at the same place on the same grid: the point it stands for.
DegeneratePoint Alone(const DesignElement& e)
{
  Design d;
  d.elements.push_back(e);
  const auto f = tfdtest::Sample(d, N);
  const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
  EXPECT_EQ(points.size(), 1u) << tfd::ElementTypeName(e.type);
  return points.empty() ? DegeneratePoint{} : points[0];
}

// Every singular element's centre: exactly one merged point within three cells, of the lone
// element's index and type, within half a cell (a cell's diagonal for higher orders, whose
// point is the centroid of a cluster).
void ExpectElementsKept(const Design& d, const std::vector<DegeneratePoint>& points, int trial)
{
  std::vector<tfd::DesignedCentre> centres;
  for (std::size_t k = 0; k < d.elements.size(); ++k)
  {
    if (tfd::IsSingular(d.elements[k].type))
    {
      centres.push_back({ d.elements[k].center[0], d.elements[k].center[1],
        tfd::ElementIndex(d.elements[k]), static_cast<int>(k) });
    }
  }
  const std::vector<int> ids = tfd::DesignedElements(points, centres, 3 * H);
  int designed = 0;
  for (int id : ids)
  {
    designed += id >= 0;
  }
  EXPECT_EQ(designed, static_cast<int>(centres.size())) << "trial " << trial;
  for (std::size_t k = 0; k < d.elements.size(); ++k)
  {
    const DesignElement& e = d.elements[k];
    if (!tfd::IsSingular(e.type))
    {
      continue;
    }
    const DegeneratePoint alone = Alone(e);
    int near = 0;
    const DegeneratePoint* found = nullptr;
    for (const DegeneratePoint& p : points)
    {
      if (std::hypot(p.x - e.center[0], p.y - e.center[1]) < 3 * H)
      {
        ++near;
        found = &p;
      }
    }
    ASSERT_EQ(near, 1) << "trial " << trial << " element " << k << ": " << Describe(d);
    EXPECT_EQ(found->index, alone.index) << "trial " << trial << " element " << k;
    EXPECT_EQ(found->type, alone.type) << "trial " << trial << " element " << k << ": "
                                       << tfd::DegenerateTypeName(found->type) << " for "
                                       << tfd::DegenerateTypeName(alone.type);
    EXPECT_EQ(ids[found - points.data()], static_cast<int>(k)) << "trial " << trial;
    const double tolerance = std::abs(alone.index) == 0.5 ? 0.5 * H : std::sqrt(2.0) * H;
    EXPECT_LT(std::hypot(found->x - e.center[0], found->y - e.center[1]), tolerance)
      << "trial " << trial << " element " << k;
  }
}

TEST(DesignedElements, EachCentreClaimsTheNearestPointOfItsIndex)
{
  auto point = [](double x, double y, double index) {
    DegeneratePoint p;
    p.x = x;
    p.y = y;
    p.index = index;
    return p;
  };
  const std::vector<DegeneratePoint> points = { point(0.0, 0.0, 0.5), point(0.05, 0.0, -0.5),
    point(1.0, 1.0, 1.0), point(1.02, 1.0, 1.0), point(3.0, 3.0, 0.5), point(-2.0, 0.0, 0.5) };
  const std::vector<tfd::DesignedCentre> centres = {
    { 0.04, 0.0, 0.5, 7 },   // the wedge at 0.04, not the nearer trisector
    { 1.015, 1.0, 1.0, 2 },  // the nearer of two nodes
    { 3.5, 3.0, 0.5, 4 },    // too far away
    { -2.0, 0.0, -0.5, 5 } }; // an index the point does not have
  const std::vector<int> ids = tfd::DesignedElements(points, centres, 0.1);
  EXPECT_EQ(ids, (std::vector<int>{ 7, -1, -1, 2, -1, -1 }));
  // Two centres near one point: the nearer claims it.
  const std::vector<int> shared =
    tfd::DesignedElements(points, { { 0.09, 0.0, 0.5, 1 }, { 0.01, 0.0, 0.5, 3 } }, 0.1);
  EXPECT_EQ(shared[0], 3);
}

TEST(ExactDesign, EveryElementKeepsItsPointOnAGrid)
{
  std::mt19937 rng(15);
  for (int trial = 0; trial < 200; ++trial)
  {
    const Design d = RandomExactDesign(rng);
    const auto f = tfdtest::Sample(d, N);
    ExpectElementsKept(d, tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data()), trial);
    if (HasFatalFailure())
    {
      return;
    }
  }
}

TEST(ExactDesign, EveryElementKeepsItsPointOnATriangleMesh)
{
  // The grid's points moved by up to a fifth of a cell, triangulated the other way round.
  std::mt19937 rng(16);
  std::uniform_real_distribution<double> jitter(-0.2 * H, 0.2 * H);
  std::vector<double> xy;
  for (int j = 0; j < N; ++j)
  {
    for (int i = 0; i < N; ++i)
    {
      const bool inside = i > 0 && j > 0 && i < N - 1 && j < N - 1;
      xy.push_back(-1.0 + i * H + (inside ? jitter(rng) : 0.0));
      xy.push_back(-1.0 + j * H + (inside ? jitter(rng) : 0.0));
    }
  }
  std::vector<tfd::TriangleMesh::Id> triangles;
  for (int j = 0; j + 1 < N; ++j)
  {
    for (int i = 0; i + 1 < N; ++i)
    {
      const tfd::TriangleMesh::Id a = j * N + i, b = a + 1, c = a + N, e = c + 1;
      triangles.insert(triangles.end(), { a, b, c, b, e, c });
    }
  }
  const tfd::TriangleMesh mesh = tfd::TriangleMesh::FromTriangles(xy, triangles);
  std::vector<double> u(N * N), v(N * N);
  for (int trial = 0; trial < 50; ++trial)
  {
    const Design d = RandomExactDesign(rng);
    tfd::BasisField(d).EvaluatePoints(xy.data(), N * N, 2, u.data(), v.data());
    ExpectElementsKept(d, tfd::FindDegeneratePoints(mesh, u.data(), v.data()), trial);
    if (HasFatalFailure())
    {
      return;
    }
  }
}

TEST(ExactDesign, GridAndPointEvaluationsAgree)
{
  std::mt19937 rng(17);
  const Design d = RandomExactDesign(rng);
  tfd::Domain domain;
  domain.resolution = { 64, 48 };
  const tfd::Grid grid = tfd::DomainGrid(domain);
  std::vector<double> u(64 * 48), v(64 * 48);
  const tfd::BasisField field(d);
  ASSERT_FALSE(field.Factors().empty());
  field.EvaluateGrid(grid, u.data(), v.data());
  for (int j = 0; j < 48; ++j)
  {
    for (int i = 0; i < 64; ++i)
    {
      double pu, pv;
      field.Evaluate(grid.origin[0] + i * grid.spacing[0], grid.origin[1] + j * grid.spacing[1],
        pu, pv);
      EXPECT_NEAR(u[j * 64 + i], pu, 1e-12 * (1.0 + std::abs(pu)));
      EXPECT_NEAR(v[j * 64 + i], pv, 1e-12 * (1.0 + std::abs(pv)));
    }
  }
}

TEST(ExactDesign, FarFromEverySingularCentreTheFieldIsThePlainSum)
{
  std::mt19937 rng(18);
  Design exact = RandomExactDesign(rng);
  Design sum = exact;
  sum.combine = tfd::Combination::Sum;
  const tfd::BasisField fe(exact), fs(sum);
  int far = 0;
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (int k = 0; k < 2000; ++k)
  {
    const double x = unit(rng), y = unit(rng);
    bool outside = true;
    for (const tfd::IsolationFactor& f : fe.Factors())
    {
      outside = outside && (std::abs(x - f.x0) > f.cutoffRadius || std::abs(y - f.y0) > f.cutoffRadius);
    }
    if (!outside)
    {
      continue;
    }
    ++far;
    double ue, ve, us, vs;
    fe.Evaluate(x, y, ue, ve);
    fs.Evaluate(x, y, us, vs);
    EXPECT_EQ(ue, us);
    EXPECT_EQ(ve, vs);
  }
  EXPECT_GT(far, 0);
}

TEST(ExactDesign, ThePlainSumSplitsWhatExactKeeps)
{
  // A node beside a regular element: summed, the regular field's value at the node's centre
  // splits it into two wedges; exact, it stays one node there.
  Design d;
  DesignElement node;
  node.type = ElementType::Node;
  node.center = { 0.0, 0.0 };
  DesignElement regular;
  regular.type = ElementType::Regular;
  regular.center = { 0.5, 0.2 };
  d.elements = { node, regular };
  auto f = tfdtest::Sample(d, N);
  auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
  for (const DegeneratePoint& p : points)
  {
    EXPECT_FALSE(std::hypot(p.x, p.y) < H && p.index == 1.0) << "the sum kept the node";
  }
  d.combine = tfd::Combination::Exact;
  f = tfdtest::Sample(d, N);
  points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
  ExpectElementsKept(d, points, 0);
}
} // namespace
