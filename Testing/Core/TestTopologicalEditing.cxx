// Pair cancellation and movement (paper 1, VI-B3): only the points asked for change (the others
// stay, exactly when the region keeps clear of them, within a quarter of a cell when it grows
// past them), the field outside the region stays bit for bit, and impossible edits say why and
// change nothing.
#include "TopologicalEditing.h"

#include "BasisField.h"
#include "RandomDesign.h"
#include "SampledField.h"
#include "Separatrices.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <tuple>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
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

// How near the points the edit keeps must stay: exactly where they were when the region kept
// clear of them, within a quarter of a cell (of edge length h) when it grew past them.
double KeptWithin(const tfd::TopologicalEditResult& result, double h)
{
  return result.keptInside == 0 ? 1e-12 : 0.25 * h;
}

double DistanceToSegment(double px, double py, double ax, double ay, double bx, double by)
{
  const double ex = bx - ax, ey = by - ay, len2 = ex * ex + ey * ey;
  const double t = len2 > 0.0 ? std::clamp(((px - ax) * ex + (py - ay) * ey) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(ax + t * ex - px, ay + t * ey - py);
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
  ExpectKept(before, after, { a, b }, KeptWithin(result, 0.02));
  // Only the region changes: every changed point lies within its outer radius of the segment
  // between the pair, and the rest is untouched, bit for bit. Around every other point the field
  // is as it was, exactly if the region kept clear of them; if it grew past them, nearly: the
  // major eigenvector there turned by less than 10 degrees.
  std::size_t changed = 0;
  double turned = 0.0;
  for (std::size_t p = 0; p < f.u.size(); ++p)
  {
    const bool same = std::memcmp(&f.u[p], &u0[p], sizeof(double)) == 0 &&
      std::memcmp(&f.v[p], &v0[p], sizeof(double)) == 0;
    changed += !same;
    const auto q = f.mesh.Point(static_cast<tfd::TriangleMesh::Id>(p));
    if (!same)
    {
      EXPECT_LE(DistanceToSegment(q[0], q[1], before[a].x, before[a].y, before[b].x, before[b].y),
        result.outerRadius);
    }
    for (std::size_t k = 0; k < before.size(); ++k)
    {
      if (k != a && k != b && std::hypot(q[0] - before[k].x, q[1] - before[k].y) < 0.03)
      {
        EXPECT_TRUE(same || result.keptInside > 0);
        turned = std::max(turned,
          0.5 * std::abs(std::remainder(std::atan2(f.v[p], f.u[p]) - std::atan2(v0[p], u0[p]),
                  2.0 * 3.14159265358979323846)));
      }
    }
  }
  EXPECT_LT(turned * 180.0 / 3.14159265358979323846, 10.0);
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
    ExpectKept(before, after, { a, b }, KeptWithin(result, 2.0 / 60));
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
    ExpectKept(before, after, { moving }, KeptWithin(result, 0.02));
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
// its own (total -2) between the elements. Those are not part of the edit and must stay where
// they are, as must the centers: exactly, or within a quarter of a cell where a region grew past
// them.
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
  bool grewPast = false; // whether an edit's region grew past other points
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
    ExpectKept(before, after, { trisector }, KeptWithin(moved, 1.0 / 30));
    grewPast = grewPast || moved.keptInside > 0;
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
    ExpectKept(before, after, { trisector, wedge }, KeptWithin(cancelled, 1.0 / 30));
    grewPast = grewPast || cancelled.keptInside > 0;
  }

  // What is left: the two centers, where they were designed, and the sum's own trisectors.
  const auto end = find();
  ASSERT_EQ(end.size(), 2 + own.size());
  EXPECT_EQ(Sum(end), 0.0);
  EXPECT_LT(near(end, DegenerateType::Center, -2.4, 0.0, 0.1), end.size());
  EXPECT_LT(near(end, DegenerateType::Center, 2.4, 0.0, 0.1), end.size());
  ExpectKept(own, end, {}, grewPast ? 0.25 / 30 : 1e-12);
}

} // namespace

// Issue: edits without kinks. Over random designs, cancellations and movements change the field
// in a region whose edge the field crosses as smoothly as it varies next to it, and separatrices
// drawn afterwards do not bend where they cross that edge.
namespace kinks
{
constexpr double Pi = 3.14159265358979323846;

// The angle between the major eigenvectors at grid points a and b, in [0, pi/2].
double DirectionChange(const tfdtest::SampledField& f, std::size_t a, std::size_t b)
{
  return std::abs(std::remainder(
    0.5 * (std::atan2(f.v[a], f.u[a]) - std::atan2(f.v[b], f.u[b])), Pi));
}

struct Measure
{
  /// The largest ratio, over the neighbours a (changed) and b (not) across the region's edge, of
  /// their direction change to the median change between the unchanged neighbours around b.
  double largestRatio = 0.0;
  double largestTurn = 0.0; ///< largest turn of a separatrix where it crosses the edge
  std::size_t changed = 0;
};

Measure Kinks(const tfdtest::SampledField& f, const std::vector<double>& u0,
  const std::vector<double>& v0, int n)
{
  Measure m;
  std::vector<char> changed(f.u.size());
  for (std::size_t p = 0; p < f.u.size(); ++p)
  {
    changed[p] = f.u[p] != u0[p] || f.v[p] != v0[p];
    m.changed += changed[p];
  }
  // The field's own variation at an unchanged point: its largest direction change to an
  // unchanged grid neighbour; and its median over the unchanged points within 3 cells (a disk).
  auto variation = [&](int i, int j) {
    const std::size_t a = static_cast<std::size_t>(j) * n + i;
    double largest = -1.0;
    for (const auto& [di, dj] :
      { std::pair(1, 0), std::pair(-1, 0), std::pair(0, 1), std::pair(0, -1) })
    {
      const int x = i + di, y = j + dj;
      if (!changed[a] && x >= 0 && x < n && y >= 0 && y < n && !changed[y * n + x])
      {
        largest = std::max(largest, DirectionChange(f, a, static_cast<std::size_t>(y) * n + x));
      }
    }
    return largest;
  };
  auto medianAround = [&](int i, int j) {
    std::vector<double> values;
    for (int y = std::max(0, j - 3); y <= std::min(n - 1, j + 3); ++y)
    {
      for (int x = std::max(0, i - 3); x <= std::min(n - 1, i + 3); ++x)
      {
        const int dx = x - i, dy = y - j;
        if (const double value = variation(x, y); value >= 0.0 && dx * dx + dy * dy <= 9)
        {
          values.push_back(value);
        }
      }
    }
    if (values.empty())
    {
      return 0.0;
    }
    std::nth_element(values.begin(), values.begin() + values.size() / 2, values.end());
    return values[values.size() / 2];
  };
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const std::size_t a = static_cast<std::size_t>(j) * n + i;
      for (const auto& [di, dj] : { std::pair(1, 0), std::pair(0, 1) })
      {
        if (i + di >= n || j + dj >= n)
        {
          continue;
        }
        const std::size_t b = a + di + static_cast<std::size_t>(dj) * n;
        if (changed[a] != changed[b])
        {
          const bool aOutside = !changed[a];
          m.largestRatio = std::max(m.largestRatio,
            DirectionChange(f, a, b) /
              medianAround(aOutside ? i : i + di, aOutside ? j : j + dj));
        }
      }
    }
  }
  // Separatrices: the turn between the steps before and after each crossing of the edge (a
  // position is inside when its nearest grid point changed).
  const double spacing = 2.0 / (n - 1);
  auto inside = [&](double x, double y) {
    const long i = std::lround((x + 1.0) / spacing), j = std::lround((y + 1.0) / spacing);
    return i >= 0 && i < n && j >= 0 && j < n && changed[j * n + i];
  };
  const auto points = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data());
  tfd::TraceOptions options;
  options.maximumLength = 3.0;
  for (const auto& s :
    tfd::TraceSeparatrices(f.mesh, f.u.data(), f.v.data(), points, true, false, options))
  {
    const auto& xy = s.trace.xy;
    for (std::size_t k = 1; 2 * k + 5 < xy.size(); ++k)
    {
      if (inside(xy[2 * k], xy[2 * k + 1]) == inside(xy[2 * k + 2], xy[2 * k + 3]))
      {
        continue;
      }
      const double before = std::atan2(xy[2 * k + 1] - xy[2 * k - 1], xy[2 * k] - xy[2 * k - 2]);
      const double after =
        std::atan2(xy[2 * k + 5] - xy[2 * k + 3], xy[2 * k + 4] - xy[2 * k + 2]);
      m.largestTurn = std::max(m.largestTurn, std::abs(std::remainder(after - before, 2.0 * Pi)));
    }
  }
  return m;
}
} // namespace kinks

TEST(EditsWithoutKinks, RandomCancellationsAndMovesMeetTheFieldSmoothly)
{
  using kinks::Pi;
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const int n = 101;
  int cancelled = 0, moved = 0, refused = 0, nothing = 0, grewPast = 0;
  double worstRatio = 0.0, worstTurn = 0.0;
  std::size_t smallest = std::numeric_limits<std::size_t>::max(), largest = 0;
  for (int trial = 0; trial < 100; ++trial)
  {
    Design d = tfdtest::RandomDesign(rng, 1 + trial % 4);
    for (auto& e : d.elements)
    {
      if (e.type == ElementType::Order)
      {
        e.order = 1 + e.order % 2;
      }
    }
    // And a wedge and a trisector 0.15 to 0.35 apart: a pair to cancel.
    d.decay = 4.0; // each element rules its neighbourhood
    DesignElement wedge, trisector;
    wedge.type = ElementType::Wedge;
    trisector.type = ElementType::Trisector;
    wedge.center = { 0.6 * unit(rng), 0.6 * unit(rng) };
    const double turn = Pi * unit(rng), apart = 0.25 + 0.1 * unit(rng);
    trisector.center = { wedge.center[0] + apart * std::cos(turn),
      wedge.center[1] + apart * std::sin(turn) };
    wedge.rotation = Pi * unit(rng);
    trisector.rotation = Pi * unit(rng);
    d.elements.push_back(wedge);
    d.elements.push_back(trisector);
    auto f = tfdtest::Sample(d, n);
    const auto before = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data(), Unmerged());
    const auto u0 = f.u, v0 = f.v;
    tfd::TopologicalEditResult result;
    result.why = "nothing to edit";
    std::vector<std::size_t> edited; // the points asked for, in `before`
    if (trial % 2 == 0)
    {
      // The closest pair whose indices cancel.
      std::size_t a = before.size(), b = before.size();
      double closest = std::numeric_limits<double>::infinity();
      for (std::size_t i = 0; i < before.size(); ++i)
      {
        for (std::size_t j = i + 1; j < before.size(); ++j)
        {
          const double distance = std::hypot(before[i].x - before[j].x, before[i].y - before[j].y);
          if (before[i].index + before[j].index == 0.0 && distance < closest &&
            before[i].type != DegenerateType::Region && before[j].type != DegenerateType::Region)
          {
            closest = distance;
            a = i;
            b = j;
          }
        }
      }
      if (a < before.size())
      {
        edited = { a, b };
        result = tfd::CancelPair(f.mesh, f.u.data(), f.v.data(), before[a], before[b], before);
        cancelled += result.why.empty();
      }
    }
    else if (!before.empty())
    {
      edited = { rng() % before.size() };
      const auto& p = before[edited[0]];
      const double angle = Pi * unit(rng), distance = 0.1 + 0.1 * (unit(rng) + 1.0);
      const double x = std::clamp(p.x + distance * std::cos(angle), -0.9, 0.9);
      const double y = std::clamp(p.y + distance * std::sin(angle), -0.9, 0.9);
      result = tfd::MovePoint(f.mesh, f.u.data(), f.v.data(), p, x, y, before);
      moved += result.why.empty();
    }
    if (!result.why.empty())
    {
      (edited.empty() ? nothing : refused) += 1;
      EXPECT_EQ(f.u, u0) << result.why;
      continue;
    }
    // Every other point is still there, with its index: exactly, or within a quarter of a cell
    // where the region grew past it.
    const auto after = tfd::FindDegeneratePoints(f.mesh, f.u.data(), f.v.data(), Unmerged());
    EXPECT_EQ(after.size() + (trial % 2 == 0 ? 2 : 0), before.size()) << "trial " << trial;
    if (trial % 2 == 0)
    {
      ExpectKept(before, after, { edited[0], edited[1] }, KeptWithin(result, 2.0 / (n - 1)));
    }
    else
    {
      ExpectKept(before, after, { edited[0] }, KeptWithin(result, 2.0 / (n - 1)));
    }
    grewPast += result.keptInside > 0;
    // The edit met the field as smoothly as it aims to, by its own measure, and by this one.
    EXPECT_LE(result.roughness, 1.8) << "trial " << trial;
    const auto m = kinks::Kinks(f, u0, v0, n);
    EXPECT_LE(m.largestRatio, 2.0) << "trial " << trial;
    EXPECT_LE(m.largestTurn, Pi / 6.0) << "trial " << trial;
    worstRatio = std::max(worstRatio, m.largestRatio);
    worstTurn = std::max(worstTurn, m.largestTurn);
    smallest = std::min(smallest, m.changed);
    largest = std::max(largest, m.changed);
  }
  EXPECT_GE(cancelled, 15);
  EXPECT_GE(moved, 30);
  RecordProperty("refused", refused);
  RecordProperty("worstRatio", std::to_string(worstRatio));
  RecordProperty("worstTurnDegrees", std::to_string(worstTurn * 180.0 / Pi));
  RecordProperty("changedPoints", std::to_string(smallest) + ".." + std::to_string(largest));
  std::printf("cancelled %d, moved %d (%d of them past other points), refused %d, nothing to "
              "edit in %d; largest change across the edge %.2f x the median beside it; largest "
              "separatrix turn there %.1f degrees; %zu to %zu points changed\n",
    cancelled, moved, grewPast, refused, nothing, worstRatio, worstTurn * 180.0 / Pi, smallest,
    largest);
}
