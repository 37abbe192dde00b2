// The tensor fields of stroke-driven design (paper 2, IV-B) and paper 1's image edge fields.
#include "CircleArc.h"
#include "DegeneratePoints.h"

#include "Error.h"
#include "ImageEdgeField.h"
#include "PointTree.h"
#include "StrokeFields.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

namespace
{
const double Pi = 3.14159265358979323846;

// The angle in degrees between the major eigenvector of t and the direction (dx, dy), in [0, 90].
double MajorAngle(const tfd::SymmetricTensor& t, double dx, double dy)
{
  const tfd::EigenStructure e = tfd::Decompose(t);
  const double dot = e.major[0] * dx + e.major[1] * dy;
  const double cross = e.major[0] * dy - e.major[1] * dx;
  return std::atan2(std::abs(cross), std::abs(dot)) * 180.0 / Pi;
}

// Sinusoidal stripes of the given period whose crests run along direction angle `along`, with a
// different phase in each colour channel.
tfd::Raster<float> Stripes(int w, int h, double along, double period)
{
  tfd::Raster<float> image(w, h, 3);
  const double nx = -std::sin(along), ny = std::cos(along);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const double s = 2.0 * Pi * (nx * x + ny * y) / period;
      for (int c = 0; c < 3; ++c)
      {
        image(x, y, c) = static_cast<float>(128.0 + 100.0 * std::sin(s + 0.7 * c));
      }
    }
  }
  return image;
}


tfd::Stroke Segment(double x0, double y0, double x1, double y1)
{
  tfd::Stroke s;
  s.points = { { x0, y0 }, { x1, y1 } };
  return s;
}

// A disk region (label 1) of radius 30 in a 100 x 100 image over stripes, its boundary as eight
// cubic pieces with the given side continuity, a straight stroke across it at 45 degrees.
struct DiskScene
{
  static constexpr double Cx = 50.0, Cy = 50.0, R = 30.0;
  tfd::Raster<float> image = Stripes(100, 100, 0.3, 9.0);
  tfd::Raster<int> regions{ 100, 100, 1, 0 };
  std::vector<tfd::LineSingularitySpline> splines;
  std::vector<tfd::Stroke> strokes{ Segment(40.0, 40.0, 60.0, 60.0) };
  std::vector<int> strokeRegions{ 1 };

  DiskScene(bool inward, bool outward)
  {
    for (int y = 0; y < 100; ++y)
    {
      for (int x = 0; x < 100; ++x)
      {
        regions(x, y) = std::hypot(x - Cx, y - Cy) <= R ? 1 : 0;
      }
    }
    for (int i = 0; i < 8; ++i)
    {
      splines.push_back(tfdtest::CircleArc(Cx, Cy, R, i * Pi / 4.0, (i + 1) * Pi / 4.0, 1));
      splines.back().inwardContinuous = inward;
      splines.back().outwardContinuous = outward;
    }
  }
  tfd::CombinedTensorField Field() const
  {
    return tfd::StrokeTensorField(image, regions, splines, strokes, strokeRegions);
  }
  // The field the same data give with no line singularity at all: "its own data".
  tfd::CombinedTensorField OwnData() const
  {
    return tfd::StrokeTensorField(image, regions, {}, strokes, strokeRegions);
  }
};

enum class Side
{
  Inward,
  Outward
};

// The largest angle between the combined field's major eigenvector and the circle's tangent over
// the pixels of one side within 3 pixels of the circle (but not on the rasterised line itself).
double WorstTangentAngle(const tfd::CombinedTensorField& f, Side side)
{
  double worst = 0.0;
  for (int y = 0; y < f.height; ++y)
  {
    for (int x = 0; x < f.width; ++x)
    {
      const double dx = x - DiskScene::Cx, dy = y - DiskScene::Cy;
      const double r = std::hypot(dx, dy);
      const bool band = side == Side::Inward ? (r >= DiskScene::R - 3.0 && r <= DiskScene::R - 1.0)
                                             : (r >= DiskScene::R + 1.0 && r <= DiskScene::R + 3.0);
      if (band)
      {
        worst = std::max(worst, MajorAngle(f.tensors[static_cast<std::size_t>(y) * f.width + x], -dy, dx));
      }
    }
  }
  return worst;
}

// The largest difference between two fields' tensors over one side's band (0 to 3 pixels away).
double WorstDifference(
  const tfd::CombinedTensorField& a, const tfd::CombinedTensorField& b, Side side, int& count)
{
  double worst = 0.0;
  count = 0;
  for (int y = 0; y < a.height; ++y)
  {
    for (int x = 0; x < a.width; ++x)
    {
      const double r = std::hypot(x - DiskScene::Cx, y - DiskScene::Cy);
      const bool band = side == Side::Inward ? (r >= DiskScene::R - 3.0 && r <= DiskScene::R)
                                             : (r > DiskScene::R && r <= DiskScene::R + 3.0);
      if (!band)
      {
        continue;
      }
      ++count;
      const std::size_t k = static_cast<std::size_t>(y) * a.width + x;
      worst = std::max({ worst, std::abs(a.tensors[k].xx - b.tensors[k].xx),
        std::abs(a.tensors[k].xy - b.tensors[k].xy), std::abs(a.tensors[k].yy - b.tensors[k].yy) });
    }
  }
  return worst;
}
} // namespace

TEST(PointTree, FindsTheExactNearestPointsWithAndWithoutABound)
{
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 100.0);
  std::vector<std::array<double, 2>> points(500);
  for (auto& p : points)
  {
    p = { u(rng), u(rng) };
  }
  const tfd::PointTree tree(points);
  for (int q = 0; q < 200; ++q)
  {
    const std::array<double, 2> x{ u(rng) * 1.2 - 10.0, u(rng) * 1.2 - 10.0 };
    std::vector<double> d;
    for (const auto& p : points)
    {
      d.push_back(std::hypot(p[0] - x[0], p[1] - x[1]));
    }
    std::sort(d.begin(), d.end());
    for (double bound : { std::numeric_limits<double>::infinity(), d[4] + 0.5, 0.1 })
    {
      tfd::PointTree::Neighbours n;
      tree.Nearest(x, 5, bound, n);
      ASSERT_EQ(n.count, 5);
      for (int i = 0; i < 5; ++i)
      {
        EXPECT_DOUBLE_EQ(n.distance[i], d[static_cast<std::size_t>(i)]);
        const auto& p = points[static_cast<std::size_t>(n.index[i])];
        EXPECT_DOUBLE_EQ(std::hypot(p[0] - x[0], p[1] - x[1]), n.distance[i]);
      }
    }
  }
}

TEST(PointTree, BoxCandidatesHoldEveryPointsNearestOnes)
{
  // Points along two wavy polylines at unit steps, as the user field's strokes are, plus a random
  // cloud with exact repeats (ties); boxes near, on and far from them. For every integer point of
  // each box, the k nearest among the candidates have the same distances as the k nearest of all.
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 200.0);
  std::vector<std::array<double, 2>> points;
  for (int j = 0; j < 300; ++j)
  {
    points.push_back({ 20.0 + 0.5 * j, 60.0 + 15.0 * std::sin(j / 17.0) });
    points.push_back({ 150.0 + 10.0 * std::cos(j / 9.0), 10.0 + 0.6 * j });
  }
  for (int j = 0; j < 40; ++j)
  {
    points.push_back({ std::floor(u(rng)), std::floor(u(rng)) });
    points.push_back(points.back()); // the same point twice
  }
  const tfd::PointTree tree(points);
  std::vector<int> candidates;
  long total = 0, boxes = 0;
  for (const int k : { 1, 5, 9 })
  {
    for (int b = 0; b < 30; ++b)
    {
      const int x0 = static_cast<int>(u(rng) * 1.5) - 50, y0 = static_cast<int>(u(rng) * 1.5) - 50;
      const int side = 1 + b % 13;
      tree.BoxCandidates({ double(x0), double(y0), double(x0 + side - 1), double(y0 + side - 1) },
        k, candidates);
      total += static_cast<long>(candidates.size());
      ++boxes;
      for (int y = y0; y < y0 + side; ++y)
      {
        for (int x = x0; x < x0 + side; ++x)
        {
          std::vector<double> all, some;
          for (const auto& p : points)
          {
            all.push_back(std::hypot(p[0] - x, p[1] - y));
          }
          for (const int i : candidates)
          {
            const auto& p = points[static_cast<std::size_t>(i)];
            some.push_back(std::hypot(p[0] - x, p[1] - y));
          }
          ASSERT_GE(some.size(), static_cast<std::size_t>(k));
          std::sort(all.begin(), all.end());
          std::sort(some.begin(), some.end());
          for (int m = 0; m < k; ++m)
          {
            ASSERT_EQ(some[static_cast<std::size_t>(m)], all[static_cast<std::size_t>(m)])
              << "k " << k << " box " << x0 << " " << y0 << " " << side << " at " << x << " " << y;
          }
        }
      }
    }
  }
  // And the lists are short: a few dozen of the 1280 points on average.
  EXPECT_LT(static_cast<double>(total) / boxes, 60.0);
}

TEST(UserField, AgreesWithTheSumOverTheNearestPointsFoundByScanningThemAll)
{
  // A curved stroke and a straight one in one region, a third stroke in another: T_U and w_U of
  // every pixel against eq. 5 evaluated from a brute-force scan of the region's resampled points.
  tfd::Raster<int> regions(90, 70, 1, 0);
  for (int y = 0; y < 70; ++y)
  {
    for (int x = 0; x < 90; ++x)
    {
      regions(x, y) = x + y < 70 ? 1 : (x > 50 ? 2 : 0);
    }
  }
  tfd::Stroke curved;
  for (int j = 0; j <= 12; ++j)
  {
    curved.points.push_back({ 5.0 + 3.0 * j, 20.0 + 8.0 * std::sin(j / 3.0) });
  }
  const std::vector<tfd::Stroke> strokes{ curved, Segment(10.0, 50.0, 30.0, 35.0),
    Segment(60.0, 65.0, 85.0, 40.0) };
  const std::vector<int> strokeRegions{ 1, 1, 2 };
  const tfd::WeightedTensorRaster user = tfd::UserTensorField(regions, strokes, strokeRegions);
  // The same resampling and tangents as the field (unit steps, offset 3), written out here.
  std::vector<std::vector<std::array<double, 2>>> points(3);
  std::vector<std::vector<tfd::SymmetricTensor>> tensors(3);
  for (std::size_t i = 0; i < strokes.size(); ++i)
  {
    std::vector<std::array<double, 2>> q{ strokes[i].points.front() };
    double carried = 0.0;
    for (std::size_t j = 1; j < strokes[i].points.size(); ++j)
    {
      const auto a = strokes[i].points[j - 1], b = strokes[i].points[j];
      const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
      double s = 1.0 - carried;
      for (; s <= len; s += 1.0)
      {
        q.push_back({ a[0] + (b[0] - a[0]) * s / len, a[1] + (b[1] - a[1]) * s / len });
      }
      carried = len - (s - 1.0);
    }
    if (carried > 1e-9)
    {
      q.push_back(strokes[i].points.back());
    }
    const int n = static_cast<int>(q.size());
    for (int j = 0; j < n; ++j)
    {
      const auto& a = q[static_cast<std::size_t>(std::min(n - 1, j + 3))];
      const auto& b = q[static_cast<std::size_t>(std::max(0, j - 3))];
      const double vx = -(a[1] - b[1]), vy = a[0] - b[0], m = vx * vx + vy * vy;
      points[static_cast<std::size_t>(strokeRegions[i])].push_back(q[static_cast<std::size_t>(j)]);
      tensors[static_cast<std::size_t>(strokeRegions[i])].push_back(
        { vx * vx / m, vx * vy / m, vy * vy / m });
    }
  }
  std::vector<double> nearest(regions.data.size(), -1.0);
  double dmax[3] = { 0.0, 0.0, 0.0 };
  double worst = 0.0;
  for (int y = 0; y < 70; ++y)
  {
    for (int x = 0; x < 90; ++x)
    {
      const int r = regions(x, y);
      if (r == 0)
      {
        continue;
      }
      std::vector<std::pair<double, int>> d;
      const auto& p = points[static_cast<std::size_t>(r)];
      for (std::size_t j = 0; j < p.size(); ++j)
      {
        d.push_back({ std::hypot(p[j][0] - x, p[j][1] - y), static_cast<int>(j) });
      }
      std::sort(d.begin(), d.end());
      tfd::SymmetricTensor t;
      double w = 0.0;
      for (int m = 0; m < 5; ++m)
      {
        const double b = std::exp(-(d[static_cast<std::size_t>(m)].first - d[0].first) / 5.0);
        const tfd::SymmetricTensor& tj =
          tensors[static_cast<std::size_t>(r)][static_cast<std::size_t>(d[static_cast<std::size_t>(m)].second)];
        t.xx += b * tj.xx;
        t.xy += b * tj.xy;
        t.yy += b * tj.yy;
        w += b;
      }
      const std::size_t k = static_cast<std::size_t>(y) * 90 + x;
      const tfd::SymmetricTensor& got = user.tensors[k];
      worst = std::max({ worst, std::abs(got.xx - t.xx / w), std::abs(got.xy - t.xy / w),
        std::abs(got.yy - t.yy / w) });
      nearest[k] = d[0].first;
      dmax[r] = std::max(dmax[r], d[0].first);
    }
  }
  EXPECT_LT(worst, 1e-12);
  for (std::size_t k = 0; k < nearest.size(); ++k)
  {
    const int r = regions.data[k];
    // w_U = 1 - d_U / d_U^max (d_U kept in single precision by the field)
    EXPECT_NEAR(user.weights[k], r == 0 ? 0.0 : 1.0 - nearest[k] / dmax[r], 1e-6) << k;
  }
}

TEST(UserField, CombinedFieldKeepsTheUserFieldOfTheExactSum)
{
  // The combination evaluates eq. 5 with the five nearest, their distances and b in float lanes;
  // on a flat image without splines its field is T_U turned, which must match the
  // double-precision sum of UserTensorField to that precision, weights included.
  tfd::Raster<int> regions(120, 90, 1, 0);
  for (int y = 0; y < 90; ++y)
  {
    for (int x = 0; x < 120; ++x)
    {
      regions(x, y) = x < 70 ? 1 : (y < 50 ? 2 : 0);
    }
  }
  tfd::Stroke curved;
  for (int j = 0; j <= 14; ++j)
  {
    curved.points.push_back({ 4.0 + 4.3 * j, 40.0 + 15.0 * std::sin(j / 2.5) });
  }
  const std::vector<tfd::Stroke> strokes{ curved, Segment(80.0, 10.0, 110.0, 40.0),
    Segment(90.0, 45.0, 115.0, 20.0) };
  const std::vector<int> strokeRegions{ 1, 2, 2 };
  const tfd::WeightedTensorRaster user = tfd::UserTensorField(regions, strokes, strokeRegions);
  const tfd::Raster<float> flat(120, 90, 3, 0.25f);
  const tfd::CombinedTensorField f = tfd::StrokeTensorField(flat, regions, {}, strokes, strokeRegions);
  double worst = 0.0, worstWeight = 0.0;
  int count = 0;
  for (std::size_t k = 0; k < user.tensors.size(); ++k)
  {
    worstWeight = std::max(worstWeight, std::abs(f.userWeights[k] - user.weights[k]));
    if (user.weights[k] > 0.0)
    {
      const tfd::SymmetricTensor turned = tfd::TurnQuarter(user.tensors[k]);
      worst = std::max({ worst, std::abs(f.tensors[k].xx - turned.xx),
        std::abs(f.tensors[k].xy - turned.xy), std::abs(f.tensors[k].yy - turned.yy) });
      ++count;
    }
  }
  EXPECT_GT(count, 8000);
  EXPECT_LT(worst, 1e-6);
  EXPECT_LT(worstWeight, 1e-6); // d_U from the float lanes
}

TEST(UserField, StraightStrokeGivesItsPerpendicularExactly)
{
  // A stroke at 30 degrees across a region covering the whole image: T_U's major eigenvector is
  // the stroke's perpendicular everywhere (to double rounding: 1e-6 degrees), and the combined
  // field's major eigenvector is the stroke direction itself (to float rounding, in which the
  // combination evaluates and keeps T_U: 1e-5 degrees, about 2e-7 radians).
  tfd::Raster<int> regions(64, 48, 1, 1);
  const double a = 30.0 * Pi / 180.0;
  const std::vector<tfd::Stroke> strokes{ Segment(
    20.0, 20.0, 20.0 + 25.0 * std::cos(a), 20.0 + 25.0 * std::sin(a)) };
  const tfd::WeightedTensorRaster user = tfd::UserTensorField(regions, strokes, { 1 });
  double worstPerpendicular = 0.0, lo = 1.0, hi = 0.0;
  for (std::size_t k = 0; k < user.tensors.size(); ++k)
  {
    worstPerpendicular =
      std::max(worstPerpendicular, MajorAngle(user.tensors[k], -std::sin(a), std::cos(a)));
    lo = std::min(lo, user.weights[k]);
    hi = std::max(hi, user.weights[k]);
  }
  EXPECT_LT(worstPerpendicular, 1e-6);
  EXPECT_GE(lo, 0.0);
  EXPECT_DOUBLE_EQ(lo, 0.0); // the farthest pixel
  EXPECT_LE(hi, 1.0);
  EXPECT_GT(hi, 0.97); // pixels within a pixel of the stroke

  tfd::Raster<float> flat(64, 48, 1, 0.5f);
  const tfd::CombinedTensorField f = tfd::StrokeTensorField(flat, regions, {}, strokes, { 1 });
  double worstAlong = 0.0;
  for (std::size_t k = 0; k < f.tensors.size(); ++k)
  {
    if (f.userWeights[k] > 0.0)
    {
      worstAlong = std::max(worstAlong, MajorAngle(f.tensors[k], std::cos(a), std::sin(a)));
    }
  }
  EXPECT_LT(worstAlong, 1e-5);
}

TEST(UserField, AveragesOnlyTheNearestPointsOfTheOwnRegion)
{
  // Two regions side by side, a vertical stroke in the left one and a horizontal one in the right:
  // each region follows its own stroke only, and label 0 gets no user field.
  tfd::Raster<int> regions(60, 30, 1, 0);
  for (int y = 0; y < 30; ++y)
  {
    for (int x = 0; x < 60; ++x)
    {
      regions(x, y) = x < 28 ? 1 : (x >= 32 ? 2 : 0);
    }
  }
  const std::vector<tfd::Stroke> strokes{ Segment(10.0, 5.0, 10.0, 25.0),
    Segment(35.0, 15.0, 55.0, 15.0) };
  const tfd::WeightedTensorRaster user = tfd::UserTensorField(regions, strokes, { 1, 2 });
  for (int y = 0; y < 30; ++y)
  {
    for (int x = 0; x < 60; ++x)
    {
      const std::size_t k = static_cast<std::size_t>(y) * 60 + x;
      if (regions(x, y) == 0)
      {
        EXPECT_EQ(user.weights[k], 0.0);
        continue;
      }
      // perpendicular of a vertical stroke is horizontal, and the other way round
      const bool left = regions(x, y) == 1;
      EXPECT_LT(MajorAngle(user.tensors[k], left ? 1.0 : 0.0, left ? 0.0 : 1.0), 1e-6)
        << x << " " << y;
    }
  }
}

// Stripes at `along` with uniform noise of +-amplitude on every channel (a fixed seed).
tfd::Raster<float> NoisyStripes(int w, int h, double along, double period, double amplitude)
{
  tfd::Raster<float> image = Stripes(w, h, along, period);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> noise(-amplitude, amplitude);
  for (float& v : image.data)
  {
    v += static_cast<float>(noise(rng));
  }
  return image;
}

// The first-order zeros of a pixel field's deviator (the raster as a grid, y down).
std::size_t ZerosOf(const std::vector<tfd::SymmetricTensor>& tensors, int w, int h)
{
  tfd::Grid grid;
  grid.size[0] = w;
  grid.size[1] = h;
  std::vector<double> u(tensors.size()), v(tensors.size());
  for (std::size_t k = 0; k < tensors.size(); ++k)
  {
    u[k] = 0.5 * (tensors[k].xx - tensors[k].yy);
    v[k] = tensors[k].xy;
  }
  tfd::DegeneratePointOptions unmerged;
  unmerged.merge = false;
  return tfd::FindDegeneratePoints(tfd::TriangleMesh::FromGrid(grid), u.data(), v.data(), unmerged)
    .size();
}

// The share of a 200 x 150 field's pixels, 10 pixels in from its borders, whose major
// eigenvector is within `degrees` of (dx, dy).
double ShareWithin(const std::vector<tfd::SymmetricTensor>& tensors, double dx, double dy,
  double degrees)
{
  int within = 0, total = 0;
  for (int y = 10; y < 140; ++y)
  {
    for (int x = 10; x < 190; ++x)
    {
      within += MajorAngle(tensors[static_cast<std::size_t>(y) * 200 + x], dx, dy) < degrees;
      ++total;
    }
  }
  return static_cast<double>(within) / total;
}

TEST(ColorField, AveragedOverItsScaleNoisyStripesGiveTheirDirection)
{
  // A photograph's texture at the scale of a pixel: stripes under noise of four times their
  // contrast. Per pixel (colorScale 0, as paper 2 prints it) the field's direction is noise with
  // hundreds of zeros; averaged over 2% of the image (4 pixels) it follows the stripes.
  const double along = 25.0 * Pi / 180.0;
  const tfd::Raster<float> image = NoisyStripes(200, 150, along, 8.0, 400.0);
  tfd::StrokeFieldOptions perPixel;
  perPixel.colorScale = 0.0;
  const tfd::WeightedTensorRaster raw = tfd::ColorTensorField(image, perPixel);
  const tfd::WeightedTensorRaster averaged = tfd::ColorTensorField(image);
  EXPECT_GT(ZerosOf(raw.tensors, 200, 150), 200u);
  EXPECT_LT(ZerosOf(averaged.tensors, 200, 150), 10u);
  EXPECT_GT(ShareWithin(averaged.tensors, -std::sin(along), std::cos(along), 15.0), 0.9);
  for (double w : averaged.weights)
  {
    EXPECT_GE(w, 0.0);
    EXPECT_LE(w, 1.0);
  }
}

TEST(ColorField, StripesGiveTheStripeDirection)
{
  const double along = 25.0 * Pi / 180.0;
  const tfd::Raster<float> image = Stripes(80, 60, along, 10.0);
  // Per pixel, with paper 2's confidence e_1 / e_1^max.
  tfd::StrokeFieldOptions options;
  options.colorScale = 0.0;
  const tfd::WeightedTensorRaster c = tfd::ColorTensorField(image, options);
  // The combined field outside every region is the colour field turned: along the stripes.
  const tfd::Raster<int> none(80, 60, 1, 0);
  const tfd::CombinedTensorField f = tfd::StrokeTensorField(image, none, {}, {}, {}, options);
  double worstAcross = 0.0, worstAlong = 0.0, hi = 0.0;
  for (int y = 5; y < 55; ++y) // away from the replicated borders
  {
    for (int x = 5; x < 75; ++x)
    {
      const std::size_t k = static_cast<std::size_t>(y) * 80 + x;
      hi = std::max(hi, c.weights[k]);
      EXPECT_GE(c.weights[k], 0.0);
      EXPECT_LE(c.weights[k], 1.0);
      EXPECT_DOUBLE_EQ(f.colorWeights[k], c.weights[k]); // w_L = 0 here
      worstAcross = std::max(worstAcross, MajorAngle(c.tensors[k], -std::sin(along), std::cos(along)));
      worstAlong = std::max(worstAlong, MajorAngle(f.tensors[k], std::cos(along), std::sin(along)));
    }
  }
  EXPECT_LT(worstAcross, 0.5);
  EXPECT_LT(worstAlong, 0.5);
  EXPECT_GT(hi, 0.99);
}

TEST(LineField, StraightLineGivesItsNormalAndWeightsFallWithDistance)
{
  // A horizontal spline along y = 20 of a region covering the image: T_L is the normal (y)
  // everywhere, w_L is 1 on the line and falls linearly to 0 at the farthest row (to the
  // distance error of quarter-pixel samples, 1/8 pixel at most).
  tfd::Raster<int> regions(50, 40, 1, 1);
  tfd::LineSingularitySpline s;
  s.region = 1;
  s.coefficients[0] = { 0.0, 20.0 };
  s.coefficients[1] = { 49.0, 0.0 };
  const tfd::WeightedTensorRaster line = tfd::LineTensorField(regions, { s });
  for (int y = 0; y < 40; ++y)
  {
    for (int x = 0; x < 50; ++x)
    {
      const std::size_t k = static_cast<std::size_t>(y) * 50 + x;
      ASSERT_LT(MajorAngle(line.tensors[k], 0.0, 1.0), 0.2) << x << " " << y;
      ASSERT_NEAR(line.weights[k], 1.0 - std::abs(y - 20) / 20.0, 0.125 / 20.0) << x << " " << y;
    }
  }
  // The same spline flagged discontinuous inward imposes nothing on its region.
  s.inwardContinuous = false;
  const tfd::WeightedTensorRaster none = tfd::LineTensorField(regions, { s });
  EXPECT_EQ(*std::max_element(none.weights.begin(), none.weights.end()), 0.0);
}

TEST(CombinedField, DefaultSplineIsTangentInsideAndLeavesTheOutsideToItsData)
{
  // Default continuity: inward continuous, outward discontinuous (a single line singularity).
  const DiskScene scene(true, false);
  const tfd::CombinedTensorField f = scene.Field();
  EXPECT_LT(WorstTangentAngle(f, Side::Inward), 5.0);
  // Outside, the field is exactly what the data alone give (the colour field here), which is
  // far from tangent somewhere.
  int count = 0;
  EXPECT_EQ(WorstDifference(f, scene.OwnData(), Side::Outward, count), 0.0);
  EXPECT_GT(count, 100);
  EXPECT_GT(WorstTangentAngle(f, Side::Outward), 45.0);
  // And the inside is not its own data: the spline changed it.
  EXPECT_GT(WorstTangentAngle(scene.OwnData(), Side::Inward), 45.0);
}

TEST(CombinedField, EquationThreeAloneIsNotTangentWhereTheStrokeWeighsIn)
{
  // Without the continuity band (eq. 3 exactly as printed) the stroke's weight near the boundary
  // turns the field away from the tangent: the band is what makes the continuous side hold.
  const DiskScene scene(true, false);
  tfd::StrokeFieldOptions options;
  options.continuityBand = 0.0;
  const tfd::CombinedTensorField f = tfd::StrokeTensorField(
    scene.image, scene.regions, scene.splines, scene.strokes, scene.strokeRegions, options);
  EXPECT_GT(WorstTangentAngle(f, Side::Inward), 10.0);
}

TEST(CombinedField, EachSplineTypeConstrainsExactlyItsContinuousSides)
{
  struct Case
  {
    bool inward, outward;
    tfd::LineSingularityType type;
  };
  for (const Case& c : { Case{ true, true, tfd::LineSingularityType::Separatrix },
         Case{ false, false, tfd::LineSingularityType::Dual },
         Case{ false, true, tfd::LineSingularityType::Single },
         Case{ true, false, tfd::LineSingularityType::Single } })
  {
    const DiskScene scene(c.inward, c.outward);
    ASSERT_EQ(scene.splines[0].Type(), c.type);
    const tfd::CombinedTensorField f = scene.Field();
    const tfd::CombinedTensorField own = scene.OwnData();
    for (Side side : { Side::Inward, Side::Outward })
    {
      const bool continuous = side == Side::Inward ? c.inward : c.outward;
      SCOPED_TRACE(std::string(side == Side::Inward ? "inward" : "outward") + " side of " +
        (c.inward ? "C" : "D") + (c.outward ? "C" : "D"));
      if (continuous)
      {
        EXPECT_LT(WorstTangentAngle(f, side), 5.0);
      }
      else
      {
        int count = 0;
        EXPECT_EQ(WorstDifference(f, own, side, count), 0.0);
        EXPECT_GT(count, 100);
      }
    }
  }
}

TEST(CombinedField, WeightsLieInTheUnitIntervalAndFollowThePaper)
{
  const DiskScene scene(true, false);
  const tfd::WeightedTensorRaster line = tfd::LineTensorField(scene.regions, scene.splines);
  const tfd::WeightedTensorRaster color = tfd::ColorTensorField(scene.image);
  const tfd::CombinedTensorField f = scene.Field();
  for (std::size_t k = 0; k < f.tensors.size(); ++k)
  {
    for (double w : { f.lineWeights[k], f.userWeights[k], f.colorWeights[k] })
    {
      EXPECT_GE(w, 0.0);
      EXPECT_LE(w, 1.0);
    }
    // w_C = max(e_1 / e_1^max - w_L, 0), and w_U, w_C faded in over the continuity band.
    const double band = tfd::StrokeFieldOptions().continuityBand;
    const double fade = std::pow(std::min(1.0, line.distances[k] / band), 2.0);
    EXPECT_NEAR(
      f.colorWeights[k], fade * std::max(color.weights[k] - line.weights[k], 0.0), 1e-12);
    // Unit trace fields combine to unit trace (turning keeps the trace).
    const double s = f.lineWeights[k] + f.userWeights[k] + f.colorWeights[k];
    if (s > 0.0 && f.tensors[k].xx + f.tensors[k].yy > 0.0)
    {
      EXPECT_LE(f.tensors[k].xx + f.tensors[k].yy, 1.0 + 1e-9);
    }
  }
  // Line weight: 1 on the circle, 0 at the farthest point of the disk (its centre).
  EXPECT_NEAR(f.lineWeights[50 * 100 + 50], 0.0, 0.05);
  EXPECT_DOUBLE_EQ(*std::max_element(f.lineWeights.begin(), f.lineWeights.end()), 1.0);
}

TEST(StrokeFields, BadInputIsAnError)
{
  const tfd::Raster<int> regions(10, 10, 1, 1);
  const tfd::Raster<float> image(10, 10, 3, 1.0f);
  const std::vector<tfd::Stroke> strokes{ Segment(1.0, 1.0, 8.0, 8.0) };
  EXPECT_THROW(tfd::UserTensorField(regions, strokes, {}), tfd::Error);
  EXPECT_THROW(tfd::ColorTensorField(tfd::Raster<float>(10, 10, 2)), tfd::Error);
  EXPECT_THROW(tfd::ColorTensorField(tfd::Raster<float>()), tfd::Error);
  tfd::Raster<float> nan(10, 10, 1, 1.0f);
  nan(3, 4) = std::nanf("");
  EXPECT_THROW(tfd::ColorTensorField(nan), tfd::Error);
  // In colour, in the SIMD part of a band and in its last few values.
  for (const std::size_t at : { std::size_t{ 5 }, std::size_t{ 7 * 5 * 3 - 1 } })
  {
    tfd::Raster<float> colour(7, 5, 3, 1.0f);
    colour.data[at] = std::numeric_limits<float>::infinity();
    EXPECT_THROW(tfd::ColorTensorField(colour), tfd::Error) << at;
  }
  EXPECT_THROW(
    tfd::StrokeTensorField(tfd::Raster<float>(9, 10, 3), regions, {}, strokes, { 1 }), tfd::Error);
  tfd::Raster<int> negative(10, 10, 1, 0);
  negative(2, 2) = -1;
  EXPECT_THROW(tfd::LineTensorField(negative, {}), tfd::Error);
  tfd::Raster<int> huge(10, 10, 1, 0);
  huge(7, 1) = 2000000000; // more labels than pixels: an error, not a 2-billion-entry table
  EXPECT_THROW(tfd::LineTensorField(huge, {}), tfd::Error);
  EXPECT_THROW(tfd::StrokeTensorField(image, huge, {}, strokes, { 1 }), tfd::Error);
  tfd::Stroke bad = Segment(1.0, 1.0, std::nan(""), 3.0);
  EXPECT_THROW(tfd::UserTensorField(regions, { bad }, { 1 }), tfd::Error);
  tfd::StrokeFieldOptions options;
  options.colorSigma = 0.0;
  EXPECT_THROW(tfd::ColorTensorField(image, options), tfd::Error);
  // A stroke of one point has no tangent: no user field, no crash.
  tfd::Stroke dot;
  dot.points = { { 4.0, 4.0 } };
  const tfd::WeightedTensorRaster user = tfd::UserTensorField(regions, { dot }, { 1 });
  EXPECT_EQ(*std::max_element(user.weights.begin(), user.weights.end()), 0.0);
}

namespace
{
// A bright upright rectangle (x 40..59, y 10..89) on a dark 100 x 100 image.
tfd::Raster<float> TallRectangle()
{
  tfd::Raster<float> image(100, 100, 1, 20.0f);
  for (int y = 10; y < 90; ++y)
  {
    for (int x = 40; x < 60; ++x)
    {
      image(x, y) = 220.0f;
    }
  }
  return image;
}
} // namespace

TEST(ImageEdgeField, TensorFieldIsSmoothWhereTheVectorFieldCancels)
{
  // Paper 1, Fig. 3: on the two long walls the turned gradients point opposite ways, so VIEF
  // cancels in between; TIEF's tensors agree and stay vertical and anisotropic.
  const tfd::Raster<float> image = TallRectangle();
  tfd::ImageEdgeFieldOptions options;
  options.scale = 0.0; // the paper's per-pixel gradient, as in its Fig. 3
  const tfd::ImageEdgeField tief = tfd::ComputeImageEdgeField(image, options);
  options.kind = tfd::EdgeFieldKind::Vector;
  const tfd::ImageEdgeField vief = tfd::ComputeImageEdgeField(image, options);

  // On a wall both are tangent to it.
  for (const tfd::ImageEdgeField* f : { &tief, &vief })
  {
    const std::size_t wall = 50 * 100 + 40;
    ASSERT_EQ(f->strong[wall], 1);
    EXPECT_LT(MajorAngle(f->tensors[wall], 0.0, 1.0), 1e-6);
  }
  // At the centre: TIEF vertical with at least half the walls' anisotropy, VIEF nearly zero.
  const std::size_t centre = 50 * 100 + 50;
  EXPECT_EQ(tief.strong[centre], 0);
  EXPECT_LT(MajorAngle(tief.tensors[centre], 0.0, 1.0), 2.0);
  EXPECT_GT(tfd::Decompose(tief.tensors[centre]).anisotropy, 0.5);
  const double vx = vief.vectors[2 * centre], vy = vief.vectors[2 * centre + 1];
  EXPECT_LT(std::hypot(vx, vy), 0.1);
  // The two walls' VIEF vectors are opposite.
  const std::size_t left = 50 * 100 + 40, right = 50 * 100 + 59;
  EXPECT_LT(vief.vectors[2 * left + 1] * vief.vectors[2 * right + 1], -0.5);
}

TEST(ImageEdgeField, AveragedOverItsScaleNoisyStripesGiveTheirDirection)
{
  // TIEF of the noisy stripes: per pixel the strong gradients are the noise's and the fill
  // between them has hundreds of zeros; held where the averaged structure is coherent, the
  // field follows the stripes.
  const double along = -40.0 * Pi / 180.0;
  const tfd::Raster<float> image = NoisyStripes(200, 150, along, 8.0, 100.0);
  tfd::ImageEdgeFieldOptions perPixel;
  perPixel.scale = 0.0;
  const tfd::ImageEdgeField raw = tfd::ComputeImageEdgeField(image, perPixel);
  const tfd::ImageEdgeField averaged = tfd::ComputeImageEdgeField(image);
  EXPECT_GT(ZerosOf(raw.tensors, 200, 150), 100u);
  EXPECT_LT(ZerosOf(averaged.tensors, 200, 150), 10u);
  EXPECT_GT(ShareWithin(averaged.tensors, std::cos(along), std::sin(along), 10.0), 0.95);
  tfd::ImageEdgeFieldOptions bad;
  bad.confidence = 1.5;
  EXPECT_THROW(tfd::ComputeImageEdgeField(image, bad), tfd::Error);
}

TEST(ImageEdgeField, FlatImageAndBadOptionsAreErrors)
{
  EXPECT_THROW(tfd::ComputeImageEdgeField(tfd::Raster<float>(20, 20, 1, 3.0f)), tfd::Error);
  tfd::ImageEdgeFieldOptions options;
  options.strongFraction = 0.0;
  EXPECT_THROW(tfd::ComputeImageEdgeField(TallRectangle(), options), tfd::Error);
  EXPECT_THROW(tfd::ComputeImageEdgeField(tfd::Raster<float>(1, 1, 1)), tfd::Error);
}
