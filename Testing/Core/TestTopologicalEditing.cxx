// Pair cancellation and movement (paper 1, VI-B3): only the points asked for change, the field
// outside the region stays bit for bit, and impossible edits say why and change nothing.
#include "TopologicalEditing.h"

#include "BasisField.h"
#include "RandomDesign.h"
#include "SampledField.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>
#include <cmath>
#include <cstring>
#include <random>

namespace
{
using tfd::DegeneratePoint;
using tfd::DegenerateType;
using tfd::Design;
using tfd::DesignElement;
using tfd::ElementType;

Design Elements(std::initializer_list<std::tuple<ElementType, double, double>> list)
{
  Design d;
  d.decay = 10.0; // each element rules its neighbourhood
  for (const auto& [type, x, y] : list)
  {
    DesignElement e;
    e.type = type;
    e.center = { x, y };
    d.elements.push_back(e);
  }
  return d;
}

tfd::DegeneratePointOptions Unmerged()
{
  tfd::DegeneratePointOptions o;
  o.merge = false;
  return o;
}

double Sum(const std::vector<DegeneratePoint>& points)
{
  double s = 0.0;
  for (const auto& p : points)
  {
    s += p.index;
  }
  return s;
}

// Every point of `before` except `skip` is in `after`, same type and index, at the same place.
void ExpectKept(const std::vector<DegeneratePoint>& before, const std::vector<DegeneratePoint>& after,
  std::initializer_list<std::size_t> skip, double tolerance)
{
  for (std::size_t k = 0; k < before.size(); ++k)
  {
    if (std::find(skip.begin(), skip.end(), k) != skip.end())
    {
      continue;
    }
    bool found = false;
    for (const auto& q : after)
    {
      found = found ||
        (q.index == before[k].index && std::hypot(q.x - before[k].x, q.y - before[k].y) < tolerance);
    }
    EXPECT_TRUE(found) << tfd::DegenerateTypeName(before[k].type) << " at " << before[k].x << ", "
                       << before[k].y;
  }
}

TEST(PairCancellation, RemovesExactlyThePair)
{
  auto f = tfdtest::Sample(Elements({ { ElementType::Wedge, -0.2, 0.05 },
    { ElementType::Trisector, 0.15, -0.05 }, { ElementType::Center, 0.6, 0.6 },
    { ElementType::Wedge, -0.65, -0.6 } }));
  const auto before = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data(), Unmerged());
  // The closest wedge-trisector pair (the sum of the basis fields puts the points near, not at,
  // the elements).
  std::size_t a = before.size(), b = before.size();
  double best = 1e9;
  for (std::size_t i = 0; i < before.size(); ++i)
  {
    for (std::size_t j = 0; j < before.size(); ++j)
    {
      const double d = std::hypot(before[i].x - before[j].x, before[i].y - before[j].y);
      if (before[i].index == 0.5 && before[j].index == -0.5 && d < best)
      {
        best = d;
        a = i;
        b = j;
      }
    }
  }
  ASSERT_LT(a, before.size());
  ASSERT_GT(before.size(), 4u);
  const auto u0 = f.u, v0 = f.v;
  const auto result =
    tfd::CancelPair(f.mesh, f.u.data(), f.v.data(), before[a], before[b], before);
  ASSERT_EQ(result.why, "");
  const auto after = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data(), Unmerged());
  EXPECT_EQ(after.size(), before.size() - 2);
  EXPECT_DOUBLE_EQ(Sum(after), Sum(before));
  ExpectKept(before, after, { a, b }, 1e-12);
  // Outside the region (far from both points) the field is untouched, bit for bit.
  std::size_t changed = 0;
  for (std::size_t p = 0; p < f.u.size(); ++p)
  {
    const bool same = std::memcmp(&f.u[p], &u0[p], sizeof(double)) == 0 &&
      std::memcmp(&f.v[p], &v0[p], sizeof(double)) == 0;
    changed += !same;
    const auto q = f.mesh.Point(static_cast<tfd::TriangleMesh::Id>(p));
    for (std::size_t k = 0; k < before.size(); ++k)
    {
      // Around every other point the field is as it was.
      if (k != a && k != b && std::hypot(q[0] - before[k].x, q[1] - before[k].y) < 0.03)
      {
        EXPECT_TRUE(same);
      }
    }
  }
  EXPECT_GT(changed, 0u);
  EXPECT_LE(changed, 2 * result.regionTriangles);
}

TEST(PairCancellation, RefusesWhatCannotBeDoneAndLeavesTheFieldAlone)
{
  auto f = tfdtest::Sample(Elements({ { ElementType::Wedge, -0.3, 0.0 },
    { ElementType::Wedge, 0.3, 0.0 }, { ElementType::Trisector, 0.0, 0.5 } }));
  const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data(), Unmerged());
  const auto u0 = f.u, v0 = f.v;
  std::vector<std::size_t> wedges;
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    if (points[k].type == DegenerateType::Wedge)
    {
      wedges.push_back(k);
    }
  }
  ASSERT_GE(wedges.size(), 2u);
  const auto same = tfd::CancelPair(
    f.mesh, f.u.data(), f.v.data(), points[wedges[0]], points[wedges[1]], points);
  EXPECT_NE(same.why.find("do not cancel"), std::string::npos) << same.why;
  EXPECT_EQ(f.u, u0);
  EXPECT_EQ(f.v, v0);
  const auto self = tfd::CancelPair(
    f.mesh, f.u.data(), f.v.data(), points[wedges[0]], points[wedges[0]], points);
  EXPECT_NE(self.why.find("itself"), std::string::npos);
}

TEST(PairCancellation, RandomDesignsSucceedOrSayWhy)
{
  std::mt19937 rng(61);
  int succeeded = 0, refused = 0;
  for (int trial = 0; trial < 100; ++trial)
  {
    Design d = tfdtest::RandomDesign(rng, 2 + trial % 5);
    for (auto& e : d.elements)
    {
      if (e.type == ElementType::Order)
      {
        e.order = 1 + e.order % 2; // keep the clouds small on this coarse grid
      }
    }
    auto f = tfdtest::Sample(d, 61);
    const auto before = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data(), Unmerged());
    std::vector<std::pair<std::size_t, std::size_t>> pairs;
    for (std::size_t a = 0; a < before.size(); ++a)
    {
      for (std::size_t b = a + 1; b < before.size(); ++b)
      {
        if (before[a].index + before[b].index == 0.0)
        {
          pairs.emplace_back(a, b);
        }
      }
    }
    if (pairs.empty())
    {
      continue;
    }
    const auto [a, b] = pairs[rng() % pairs.size()];
    const auto u0 = f.u, v0 = f.v;
    const auto result =
      tfd::CancelPair(f.mesh, f.u.data(), f.v.data(), before[a], before[b], before);
    if (!result.why.empty())
    {
      ++refused;
      EXPECT_EQ(f.u, u0) << result.why;
      EXPECT_EQ(f.v, v0);
      continue;
    }
    ++succeeded;
    const auto after = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data(), Unmerged());
    EXPECT_EQ(after.size(), before.size() - 2) << "trial " << trial;
    EXPECT_DOUBLE_EQ(Sum(after), Sum(before));
    ExpectKept(before, after, { a, b }, 1e-12);
  }
  EXPECT_GT(succeeded, 30);
  RecordProperty("refused", refused);
}

TEST(Movement, MovesOnePointAndNothingElse)
{
  for (ElementType type : { ElementType::Wedge, ElementType::Trisector, ElementType::Center })
  {
    auto f = tfdtest::Sample(
      Elements({ { type, -0.3, -0.2 }, { ElementType::Wedge, 0.6, 0.65 } }));
    const auto before = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
    std::size_t moving = 0;
    for (std::size_t k = 0; k < before.size(); ++k)
    {
      if (std::hypot(before[k].x + 0.3, before[k].y + 0.2) < 0.05)
      {
        moving = k;
      }
    }
    const double tx = 0.2, ty = 0.1;
    const auto result =
      tfd::MovePoint(f.mesh, f.u.data(), f.v.data(), before[moving], tx, ty, before);
    ASSERT_EQ(result.why, "") << tfd::ElementTypeName(type);
    const auto after = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
    ASSERT_EQ(after.size(), before.size());
    bool arrived = false;
    for (const auto& q : after)
    {
      // Same index, within one cell of the target; a wedge or trisector keeps its type (a center
      // may arrive as a node or focus: its boundary decides).
      const bool sameKind = std::abs(q.index) == 0.5 ? q.type == before[moving].type
                                                      : q.index == before[moving].index;
      arrived = arrived || (sameKind && std::hypot(q.x - tx, q.y - ty) < 0.02 /* one cell */);
    }
    std::string found;
    for (const auto& q : after)
    {
      found += std::string(" ") + tfd::DegenerateTypeName(q.type) + "(" + std::to_string(q.x) +
        "," + std::to_string(q.y) + ")";
    }
    EXPECT_TRUE(arrived) << tfd::ElementTypeName(type) << ":" << found;
    ExpectKept(before, after, { moving }, 1e-12);
  }
}

TEST(Movement, RefusesATargetOutsideTheField)
{
  auto f = tfdtest::Sample(Elements({ { ElementType::Wedge, 0.0, 0.0 } }));
  const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
  const auto u0 = f.u;
  EXPECT_NE(tfd::MovePoint(f.mesh, f.u.data(), f.v.data(), points[0], 3.0, 0.0, points)
              .why.find("outside the field"),
    std::string::npos);
  EXPECT_EQ(f.u, u0);
}

// Paper 1, Fig. 10: a design with two centers, two trisectors and two wedges; each trisector is
// moved next to a wedge, then cancelled with it, and only the centers are left of the design.
// Every element's field decays, so on the domain's boundary the field hardly turns and the
// points inside sum to index 0 (Poincare-Hopf): the sum of the basis fields adds trisectors of
// its own (total -2) between the elements. Those are not part of the edit and must stay exactly
// where they are, as must the centers.
TEST(FigureTen, MoveTrisectorsThenCancelEachWithAWedge)
{
  Design d;
  d.decay = 3.0;
  const std::vector<std::tuple<ElementType, double, double>> designed = {
    { ElementType::Center, -2.4, 0.0 }, { ElementType::Center, 2.4, 0.0 },
    { ElementType::Trisector, -0.6, 1.5 }, { ElementType::Trisector, 0.6, -1.5 },
    { ElementType::Wedge, -0.8, -0.6 }, { ElementType::Wedge, 0.8, 0.6 } };
  for (const auto& [type, x, y] : designed)
  {
    DesignElement e;
    e.type = type;
    e.center = { x, y };
    d.elements.push_back(e);
  }
  tfd::Domain domain;
  domain.bounds = { -4.0, 4.0, -3.0, 3.0 };
  domain.resolution = { 241, 181 };
  const tfd::Grid grid = tfd::DomainGrid(domain);
  const auto mesh = tfd::TriangleMesh::FromGrid(grid);
  std::vector<double> u(static_cast<std::size_t>(241) * 181), v(u.size());
  tfd::BasisField(d).EvaluateGrid(grid, u.data(), v.data());

  auto find = [&]() { return tfd::FindDegeneratePoints(mesh, u.data(), v.data()); };
  auto near = [](const std::vector<DegeneratePoint>& points, DegenerateType type, double x,
                double y, double within) {
    std::size_t found = points.size();
    for (std::size_t k = 0; k < points.size(); ++k)
    {
      if (points[k].type == type && std::hypot(points[k].x - x, points[k].y - y) < within)
      {
        found = k;
      }
    }
    return found;
  };
  const auto start = find();
  EXPECT_EQ(Sum(start), 0.0);
  // Every designed element is there, where it was placed.
  const DegenerateType designedType[6] = { DegenerateType::Center, DegenerateType::Center,
    DegenerateType::Trisector, DegenerateType::Trisector, DegenerateType::Wedge,
    DegenerateType::Wedge };
  std::vector<std::size_t> designedPoints;
  for (std::size_t k = 0; k < designed.size(); ++k)
  {
    const std::size_t at =
      near(start, designedType[k], std::get<1>(designed[k]), std::get<2>(designed[k]), 0.1);
    ASSERT_LT(at, start.size()) << "designed element " << k << " not found";
    designedPoints.push_back(at);
  }
  // The rest are the sum's own trisectors.
  std::vector<DegeneratePoint> own;
  for (std::size_t k = 0; k < start.size(); ++k)
  {
    if (std::find(designedPoints.begin(), designedPoints.end(), k) == designedPoints.end())
    {
      EXPECT_EQ(start[k].type, DegenerateType::Trisector);
      own.push_back(start[k]);
    }
  }
  EXPECT_EQ(own.size(), 4u);

  // Move each trisector next to a wedge: the upper one above the right wedge, the lower one
  // below the left wedge.
  const double targets[2][2] = { { 0.8, 1.0 }, { -0.8, -1.0 } };
  for (int t = 0; t < 2; ++t)
  {
    const auto before = find();
    const std::size_t trisector = near(before, DegenerateType::Trisector,
      std::get<1>(designed[2 + t]), std::get<2>(designed[2 + t]), 0.1);
    ASSERT_LT(trisector, before.size());
    const auto moved = tfd::MovePoint(
      mesh, u.data(), v.data(), before[trisector], targets[t][0], targets[t][1], before);
    ASSERT_EQ(moved.why, "") << "trisector " << t;
    const auto after = find();
    ASSERT_EQ(after.size(), before.size());
    EXPECT_LT(near(after, DegenerateType::Trisector, targets[t][0], targets[t][1], 1.0 / 30),
      after.size());
    ExpectKept(before, after, { trisector }, 1e-12);
  }

  // Cancel each moved trisector with the wedge next to it.
  const double wedges[2][2] = { { 0.8, 0.6 }, { -0.8, -0.6 } };
  for (int t = 0; t < 2; ++t)
  {
    const auto before = find();
    const std::size_t trisector =
      near(before, DegenerateType::Trisector, targets[t][0], targets[t][1], 0.1);
    const std::size_t wedge = near(before, DegenerateType::Wedge, wedges[t][0], wedges[t][1], 0.1);
    ASSERT_LT(trisector, before.size());
    ASSERT_LT(wedge, before.size());
    const auto cancelled = tfd::CancelPair(
      mesh, u.data(), v.data(), before[trisector], before[wedge], before);
    ASSERT_EQ(cancelled.why, "") << "pair " << t;
    const auto after = find();
    ASSERT_EQ(after.size(), before.size() - 2);
    ExpectKept(before, after, { trisector, wedge }, 1e-12);
  }

  // What is left: the two centers, where they were designed, and the sum's own trisectors.
  const auto end = find();
  ASSERT_EQ(end.size(), 2 + own.size());
  EXPECT_EQ(Sum(end), 0.0);
  EXPECT_LT(near(end, DegenerateType::Center, -2.4, 0.0, 0.1), end.size());
  EXPECT_LT(near(end, DegenerateType::Center, 2.4, 0.0, 0.1), end.size());
  ExpectKept(own, end, {}, 1e-12);
}

} // namespace
