// Stroke segmentation and line singularities (paper 2, IV-A): regions against the true shapes,
// key points at corners, spline fit, shared boundaries without gaps, and bad input.
#include "BoundarySplines.h"
#include "Error.h"
#include "detail/GeodesicSweep.h"
#include "StrokeImages.h"
#include "StrokeSegmentation.h"
#include "StrokesFile.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <queue>
#include <stdexcept>

namespace
{
using tfd::testing::InDisk;
using tfd::testing::PaintImage;
using tfd::testing::RegionIoU;
using tfd::testing::StraightStroke;

tfd::SegmentationOptions WithTau(double tau)
{
  tfd::SegmentationOptions o;
  o.tau = tau;
  return o;
}

double WorstFit(const tfd::RegionBoundary& b)
{
  double worst = 0.0;
  const std::size_t m = b.keyPoints.size();
  for (std::size_t k = 0; k < m; ++k)
  {
    worst = std::max(
      worst, tfd::FitError(b.points, b.keyPoints[k], b.keyPoints[(k + 1) % m], b.splines[k]));
  }
  return worst;
}

// Every spline starts at its key point and ends where the next one starts.
void ExpectJoined(const tfd::RegionBoundary& b)
{
  const std::size_t m = b.keyPoints.size();
  ASSERT_EQ(b.splines.size(), m);
  for (std::size_t k = 0; k < m; ++k)
  {
    const tfd::PixelPoint end = b.splines[k].Evaluate(1.0);
    const tfd::PixelPoint next = b.splines[(k + 1) % m].Evaluate(0.0);
    EXPECT_NEAR(end[0], next[0], 1e-9);
    EXPECT_NEAR(end[1], next[1], 1e-9);
    const tfd::PixelPoint& key = b.points[b.keyPoints[k]];
    EXPECT_NEAR(b.splines[k].Evaluate(0.0)[0], key[0], 1e-9);
    EXPECT_NEAR(b.splines[k].Evaluate(0.0)[1], key[1], 1e-9);
  }
}

TEST(StrokeSegmentation, DiskRegionMatchesTheDisk)
{
  const auto disk = [](int x, int y) { return InDisk(x, y, 64.0, 60.0, 35.0); };
  const tfd::Raster<float> image = PaintImage(
    128, 128, [&](int x, int y) { return disk(x, y) ? 230.0f : 20.0f; }, 3.0f);
  const tfd::Segmentation s =
    tfd::SegmentStrokes(image, { StraightStroke(50, 62, 78, 58) }, WithTau(120));
  EXPECT_GE(RegionIoU(s.regions, 1, disk), 0.95);
  ASSERT_EQ(s.boundaries.size(), 1u);
  ASSERT_EQ(s.strokeRegions, std::vector<int>{ 1 });
  const tfd::RegionBoundary& b = s.boundaries[0];
  EXPECT_GT(b.points.size(), 200u);
  // No key point interval longer than 30 points, every piece within a pixel of its points.
  for (std::size_t k = 0; k < b.keyPoints.size(); ++k)
  {
    const int next = b.keyPoints[(k + 1) % b.keyPoints.size()];
    const int gap = (next - b.keyPoints[k] + static_cast<int>(b.points.size())) %
      static_cast<int>(b.points.size());
    EXPECT_LE(gap, 30);
  }
  EXPECT_LT(WorstFit(b), 1.0);
  ExpectJoined(b);
  // Defaults: inward continuous, outward discontinuous: single line singularities.
  for (const tfd::LineSingularitySpline& sp : b.splines)
  {
    EXPECT_EQ(sp.Type(), tfd::LineSingularityType::Single);
    EXPECT_EQ(sp.neighbourRegion, 0);
  }
}

TEST(StrokeSegmentation, RectangleKeyPointsSitAtItsCorners)
{
  // Pixels x 40..119, y 30..89: the region's corners are the pixel corners around them.
  const auto rect = [](int x, int y) { return x >= 40 && x <= 119 && y >= 30 && y <= 89; };
  const tfd::Raster<float> image =
    PaintImage(160, 120, [&](int x, int y) { return rect(x, y) ? 255.0f : 0.0f; });
  const tfd::Segmentation s =
    tfd::SegmentStrokes(image, { StraightStroke(55, 45, 105, 75) }, WithTau(150));
  EXPECT_GE(RegionIoU(s.regions, 1, rect), 0.95);
  ASSERT_EQ(s.boundaries.size(), 1u);
  const tfd::RegionBoundary& b = s.boundaries[0];
  EXPECT_EQ(b.points.size(), 2u * (80 + 60));
  const tfd::PixelPoint corners[4] = { { 39.5, 29.5 }, { 119.5, 29.5 }, { 119.5, 89.5 },
    { 39.5, 89.5 } };
  for (const tfd::PixelPoint& c : corners)
  {
    double nearest = std::numeric_limits<double>::infinity();
    for (int k : b.keyPoints)
    {
      nearest = std::min(nearest, std::hypot(b.points[k][0] - c[0], b.points[k][1] - c[1]));
    }
    EXPECT_LE(nearest, 1.5) << "corner " << c[0] << ", " << c[1];
  }
  // The sides are straight: every piece reproduces them to well under a pixel.
  EXPECT_LT(WorstFit(b), 0.75);
  ExpectJoined(b);
}

TEST(StrokeSegmentation, TwoTouchingShapesShareOneBoundaryWithoutGap)
{
  // Two 40 x 40 squares side by side (x 30..69 and 70..109), of different grey.
  const auto left = [](int x, int y) { return x >= 30 && x <= 69 && y >= 40 && y <= 79; };
  const auto right = [](int x, int y) { return x >= 70 && x <= 109 && y >= 40 && y <= 79; };
  const tfd::Raster<float> image = PaintImage(
    140, 120, [&](int x, int y) { return left(x, y) ? 128.0f : (right(x, y) ? 255.0f : 0.0f); });
  const tfd::Segmentation s = tfd::SegmentStrokes(
    image, { StraightStroke(40, 50, 58, 70), StraightStroke(80, 70, 98, 50) }, WithTau(90));
  ASSERT_EQ(s.boundaries.size(), 2u);
  EXPECT_EQ(s.strokeRegions, (std::vector<int>{ 1, 2 }));
  EXPECT_GE(RegionIoU(s.regions, 1, left), 0.95);
  EXPECT_GE(RegionIoU(s.regions, 2, right), 0.95);

  // Exactly the pieces on the shared side have a neighbour, each the other's reverse.
  const tfd::RegionBoundary& a = s.boundaries[0];
  const tfd::RegionBoundary& b = s.boundaries[1];
  double sharedLength = 0.0;
  int shared = 0;
  for (const tfd::LineSingularitySpline& sa : a.splines)
  {
    if (sa.neighbourRegion == 0)
    {
      continue;
    }
    ++shared;
    ASSERT_EQ(sa.neighbourRegion, 2);
    ASSERT_GE(sa.neighbourSpline, 0);
    ASSERT_LT(static_cast<std::size_t>(sa.neighbourSpline), b.splines.size());
    const tfd::LineSingularitySpline& sb = b.splines[static_cast<std::size_t>(sa.neighbourSpline)];
    EXPECT_EQ(sb.neighbourRegion, 1);
    for (double t = 0.0; t <= 1.0; t += 0.125)
    {
      EXPECT_NEAR(sa.Evaluate(t)[0], sb.Evaluate(1.0 - t)[0], 1e-9);
      EXPECT_NEAR(sa.Evaluate(t)[1], sb.Evaluate(1.0 - t)[1], 1e-9);
    }
    // The shared side lies on the crack x = 69.5 between the squares.
    EXPECT_NEAR(sa.Evaluate(0.5)[0], 69.5, 0.75);
    sharedLength += std::hypot(
      sa.Evaluate(1.0)[0] - sa.Evaluate(0.0)[0], sa.Evaluate(1.0)[1] - sa.Evaluate(0.0)[1]);
    // Types unified: inward kept, outward the neighbour's inward (continuous by default).
    EXPECT_TRUE(sa.inwardContinuous);
    EXPECT_TRUE(sa.outwardContinuous);
    EXPECT_EQ(sa.Type(), tfd::LineSingularityType::Separatrix);
  }
  EXPECT_GE(shared, 2);
  EXPECT_NEAR(sharedLength, 39.0, 2.0);
  int sharedB = 0;
  for (const tfd::LineSingularitySpline& sb : b.splines)
  {
    sharedB += sb.neighbourRegion != 0;
  }
  EXPECT_EQ(sharedB, shared);
  ExpectJoined(a);
  ExpectJoined(b);
  EXPECT_LT(WorstFit(a), 1.0);
  EXPECT_LT(WorstFit(b), 1.0);

  // A user change to the outward side of a shared piece is the neighbour's inward side.
  tfd::Segmentation edited = s;
  int sharedIndex = -1;
  for (std::size_t k = 0; k < a.splines.size() && sharedIndex < 0; ++k)
  {
    if (a.splines[k].neighbourRegion == 2)
    {
      sharedIndex = static_cast<int>(k);
    }
  }
  tfd::SplineContinuityChange change;
  change.region = 1;
  change.spline = sharedIndex;
  change.setOutward = true;
  change.outwardContinuous = false;
  tfd::ApplySplineChanges({ change }, edited);
  const tfd::LineSingularitySpline& ea = edited.boundaries[0].splines[sharedIndex];
  const tfd::LineSingularitySpline& eb =
    edited.boundaries[1].splines[static_cast<std::size_t>(ea.neighbourSpline)];
  EXPECT_FALSE(ea.outwardContinuous);
  EXPECT_FALSE(eb.inwardContinuous);
  EXPECT_TRUE(eb.outwardContinuous);
  EXPECT_EQ(ea.Type(), tfd::LineSingularityType::Single);
}

TEST(StrokeSegmentation, ANewRegionCoversAnEarlierOneItMostlyOverlaps)
{
  const auto disk = [](int x, int y) { return InDisk(x, y, 50.0, 50.0, 30.0); };
  const tfd::Raster<float> image =
    PaintImage(100, 100, [&](int x, int y) { return disk(x, y) ? 200.0f : 10.0f; });
  const tfd::Segmentation s = tfd::SegmentStrokes(
    image, { StraightStroke(40, 40, 60, 40), StraightStroke(40, 60, 60, 60) }, WithTau(100));
  EXPECT_EQ(s.boundaries.size(), 1u);
  EXPECT_EQ(s.strokeRegions, (std::vector<int>{ 1, 1 }));
  EXPECT_GE(RegionIoU(s.regions, 1, disk), 0.95);
}

TEST(StrokeSegmentation, ANewRegionKeepsOutOfAnEarlierOneItOverlapsLittle)
{
  // A weak edge (grey 200 | 150) between two squares: each stroke's {D <= tau} spills across it.
  // The second region overlaps less than half of the first, so it takes none of its pixels.
  const auto left = [](int x, int y) { return x >= 30 && x <= 69 && y >= 40 && y <= 79; };
  const auto right = [](int x, int y) { return x >= 70 && x <= 109 && y >= 40 && y <= 79; };
  const tfd::Raster<float> image = PaintImage(
    140, 120, [&](int x, int y) { return left(x, y) ? 200.0f : (right(x, y) ? 150.0f : 0.0f); });
  const std::vector<tfd::Stroke> strokes = { StraightStroke(40, 50, 58, 70),
    StraightStroke(80, 70, 98, 50) };
  const tfd::SegmentationOptions o = WithTau(90);
  const tfd::Raster<int> first = tfd::SegmentStrokes(image, { strokes[0] }, o).regions;
  const tfd::Raster<int> second = tfd::SegmentStrokes(image, { strokes[1] }, o).regions;
  std::size_t firstSize = 0, overlap = 0;
  for (std::size_t i = 0; i < first.data.size(); ++i)
  {
    firstSize += first.data[i] == 1;
    overlap += first.data[i] == 1 && second.data[i] == 1;
  }
  ASSERT_GT(overlap, 50u);           // the second region alone reaches into the first
  ASSERT_LT(overlap, firstSize / 2); // but over less than CoverFraction of it
  const tfd::Segmentation both = tfd::SegmentStrokes(image, strokes, o);
  ASSERT_EQ(both.boundaries.size(), 2u);
  std::size_t kept = 0, taken = 0;
  for (std::size_t i = 0; i < first.data.size(); ++i)
  {
    kept += first.data[i] == 1 && both.regions.data[i] == 1;
    taken += first.data[i] == 1 && both.regions.data[i] == 2;
  }
  EXPECT_EQ(kept, firstSize);
  EXPECT_EQ(taken, 0u);
  EXPECT_GT(RegionIoU(both.regions, 2, right), 0.5);
  // With a lower cover fraction the same overlap is "much": the second region covers it.
  tfd::SegmentationOptions eager = o;
  eager.coverFraction = 0.01;
  const tfd::Segmentation covered = tfd::SegmentStrokes(image, strokes, eager);
  std::size_t coveredTaken = 0;
  for (std::size_t i = 0; i < first.data.size(); ++i)
  {
    coveredTaken += first.data[i] == 1 && covered.regions.data[i] == 2;
  }
  EXPECT_GE(coveredTaken, overlap);
}

TEST(StrokeSegmentation, GeodesicDistanceIsEuclideanOnAFlatImage)
{
  const tfd::Raster<float> flat(64, 64, 2, 0.0f);
  const tfd::Raster<float> grey(64, 64, 1, 7.0f);
  const tfd::GeodesicSteps steps = tfd::MakeGeodesicSteps(grey, flat, 1.0);
  tfd::Raster<unsigned char> mask(64, 64, 1, 0);
  mask(10, 10) = 1;
  tfd::Raster<float> d;
  tfd::GeodesicDistance(mask, steps, d);
  EXPECT_FLOAT_EQ(d(10, 10), 0.0f);
  EXPECT_FLOAT_EQ(d(40, 10), 30.0f);
  EXPECT_NEAR(d(40, 40), 30.0f * std::sqrt(2.0f), 1e-3);
  // The 8-neighbourhood overestimates off the axes and diagonals by at most 8 %.
  EXPECT_LT(tfd::GeodesicDistance(mask, steps, d, 20.0f), 64 * 64);
  EXPECT_TRUE(std::isinf(d(40, 10)));
  EXPECT_FLOAT_EQ(d(30, 10), 20.0f);
  tfd::GeodesicDistance(mask, steps, d);
  const double e = std::hypot(30.0, 12.0);
  EXPECT_GE(d(40, 22), e - 1e-3);
  EXPECT_LE(d(40, 22), 1.09 * e);
}

// Dijkstra's algorithm with a binary heap over the 8-neighbour graph, each step's cost written
// out from GeodesicSteps' documentation in the order of its operations: an implementation that
// shares nothing with the bucket sweep.
tfd::Raster<float> HeapDijkstra(const tfd::Raster<unsigned char>& mask,
  const tfd::Raster<float>& grey, const tfd::Raster<float>& gradient, float gamma2, float maximum)
{
  const int w = grey.width, h = grey.height;
  tfd::Raster<float> d(w, h, 1, std::numeric_limits<float>::infinity());
  using Item = std::pair<float, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> heap;
  for (std::size_t i = 0; i < mask.data.size(); ++i)
  {
    if (mask.data[i])
    {
      d.data[i] = 0.0f;
      heap.push({ 0.0f, i });
    }
  }
  while (!heap.empty())
  {
    const auto [di, i] = heap.top();
    heap.pop();
    if (di > d.data[i])
    {
      continue;
    }
    const int x = static_cast<int>(i % static_cast<std::size_t>(w));
    const int y = static_cast<int>(i / static_cast<std::size_t>(w));
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int u = x + dx, v = y + dy;
        if ((dx == 0 && dy == 0) || u < 0 || v < 0 || u >= w || v >= h)
        {
          continue;
        }
        const float mx = 0.5f * (gradient(x, y, 0) + gradient(u, v, 0));
        const float my = 0.5f * (gradient(x, y, 1) + gradient(u, v, 1));
        const float fx = static_cast<float>(dx), fy = static_cast<float>(dy);
        const float along =
          std::max(std::abs(mx * fx + my * fy), std::abs(grey(u, v) - grey(x, y)));
        const float cost = std::sqrt((fx * fx + fy * fy) + gamma2 * along * along);
        const float dj = di + cost;
        float& target = d(u, v);
        if (dj <= maximum && dj < target)
        {
          target = dj;
          heap.push({ dj, static_cast<std::size_t>(v) * static_cast<std::size_t>(w) +
              static_cast<std::size_t>(u) });
        }
      }
    }
  }
  return d;
}

// The sweep gives the heap's distances to the last bit: on a noisy image of shapes whose size is a multiple of neither the tile nor a vector, with and
// without a maximum, for two gammas.
TEST(StrokeSegmentation, GeodesicDistanceIsThatOfAPlainDijkstra)
{
  struct Case
  {
    int w, h;
    tfd::Stroke stroke;
  };
  const Case cases[] = { { 203, 157, StraightStroke(60, 70, 120, 90) },
    { 7, 150, StraightStroke(3, 20, 3, 60) } };
  for (const Case& c : cases)
  {
    const tfd::Raster<float> image = PaintImage(
      c.w, c.h,
      [&](int x, int y)
      {
        if (InDisk(x, y, 0.45 * c.w, 0.5 * c.h, 0.3 * c.h))
        {
          return 200.0f;
        }
        return y > c.h / 2 ? 90.0f : 20.0f;
      },
      12.0f);
    tfd::SegmentationOptions o;
    const tfd::Raster<float> grey = tfd::SmoothGrey(tfd::GreyImage(image), o);
    const tfd::Raster<float> gradient = tfd::SobelGradient(grey);
    const tfd::Raster<unsigned char> mask = tfd::StrokeMask(c.stroke, c.w, c.h);
    for (const double gamma : { 1.0, 0.3 })
    {
      const tfd::GeodesicSteps steps = tfd::MakeGeodesicSteps(grey, gradient, gamma);
      for (const float maximum : { 120.0f, std::numeric_limits<float>::infinity() })
      {
        const tfd::Raster<float> expected =
          HeapDijkstra(mask, grey, gradient, steps.gamma2, maximum);
        std::size_t finite = 0;
        for (float v : expected.data)
        {
          finite += std::isfinite(v);
        }
        tfd::GeodesicQueue q;
        tfd::Raster<float> d;
        EXPECT_EQ(tfd::GeodesicDistance(mask, steps, d, maximum, &q), static_cast<int>(finite));
        ASSERT_EQ(d.data.size(), expected.data.size());
        std::size_t differ = 0;
        for (std::size_t i = 0; i < d.data.size(); ++i)
        {
          differ += std::memcmp(&d.data[i], &expected.data[i], sizeof(float)) != 0;
        }
        EXPECT_EQ(differ, 0u) << c.w << " x " << c.h << ", gamma " << gamma << ", maximum "
                              << maximum;
        // Not a trivial agreement: the maximum cuts the distances off inside the image.
        const std::size_t all = static_cast<std::size_t>(c.w) * static_cast<std::size_t>(c.h);
        if (std::isinf(maximum))
        {
          EXPECT_EQ(finite, all);
        }
        else
        {
          EXPECT_GT(finite, all / 20);
          EXPECT_LT(finite, all);
        }
      }
    }
  }
}

TEST(StrokeSegmentation, GeodesicDistanceFollowsAWindingCorridor)
{
  // A bright wall with a gap at alternating ends: the cheapest path snakes round.
  const tfd::Raster<float> image = PaintImage(60, 60,
    [](int x, int y)
    {
      for (int wall = 10; wall < 60; wall += 10)
      {
        const bool gapRight = (wall / 10) % 2 == 1;
        if (y == wall && (gapRight ? x < 55 : x > 4))
        {
          return 255.0f;
        }
      }
      return 0.0f;
    });
  tfd::SegmentationOptions o;
  o.bilateralDiameter = 0;
  const tfd::Raster<float> grey = tfd::SmoothGrey(image, o);
  const tfd::Raster<float> gradient = tfd::SobelGradient(grey);
  const tfd::GeodesicSteps steps = tfd::MakeGeodesicSteps(grey, gradient, 1.0);
  tfd::Raster<unsigned char> mask(60, 60, 1, 0);
  mask(2, 2) = 1;
  tfd::Raster<float> d;
  EXPECT_EQ(tfd::GeodesicDistance(mask, steps, d), 60 * 60);
  // Down the corridors without crossing a wall: more than 5 * 50 pixels of path, far less than
  // the cost of crossing one wall (255 grey levels).
  EXPECT_GT(d(2, 57), 250.0f);
  EXPECT_LT(d(2, 57), 400.0f);
}

// SegmentImage smooths and differentiates only the tiles the distance reaches and works in the
// box it reaches: the regions must be those of the whole-image steps, pixel for pixel, for 8-bit
// grey levels (smoothed per tile), other ranges (smoothed whole), no smoothing, and strokes
// whose regions cross tiles, overlap and leave gaps, segmented twice with one workspace.
TEST(StrokeSegmentation, SegmentImageMatchesTheWholeImageSteps)
{
  const auto shapes = [](int x, int y)
  {
    if (InDisk(x, y, 70.0, 80.0, 50.0))
    {
      return 220.0f;
    }
    if (x >= 125 && x <= 190 && y >= 30 && y <= 140)
    {
      return 120.0f;
    }
    return 30.0f;
  };
  const std::vector<tfd::Stroke> strokes = { StraightStroke(50, 80, 95, 85),
    StraightStroke(140, 40, 170, 130), StraightStroke(20, 150, 60, 150) };
  tfd::SegmentationWorkspace ws;
  for (const auto& [scale, channels] : { std::make_pair(1.0f, 1), std::make_pair(1.5f, 1),
         std::make_pair(1.0f, 3), std::make_pair(1.5f, 3) })
  {
    const tfd::Raster<float> painted =
      PaintImage(210, 170, [&](int x, int y) { return scale * shapes(x, y); }, 8.0f);
    // Three channels take the colour path of the grey image and of its 0..255 test.
    tfd::Raster<float> image(210, 170, channels);
    for (std::size_t i = 0; i < painted.data.size(); ++i)
    {
      for (int c = 0; c < channels; ++c)
      {
        image.data[i * channels + c] = painted.data[i] * (c == 1 ? 1.0f : 0.9f);
      }
    }
    for (const int diameter : { 5, 0 })
    {
      tfd::SegmentationOptions o = WithTau(90);
      o.bilateralDiameter = diameter;
      const tfd::Raster<float> grey = tfd::SmoothGrey(tfd::GreyImage(image), o);
      const tfd::Raster<float> gradient = tfd::SobelGradient(grey);
      tfd::Raster<int> whole, lazy;
      std::vector<int> wholeStrokes, lazyStrokes;
      ASSERT_TRUE(tfd::SegmentRegions(strokes, tfd::MakeGeodesicSteps(grey, gradient, o.gamma), o,
        whole, wholeStrokes));
      for (int pass = 0; pass < 2; ++pass)
      {
        ASSERT_TRUE(tfd::SegmentImage(image, strokes, o, lazy, lazyStrokes, {}, &ws));
        EXPECT_EQ(lazyStrokes, wholeStrokes);
        ASSERT_EQ(lazy.data.size(), whole.data.size());
        std::size_t differ = 0, labelled = 0;
        for (std::size_t i = 0; i < whole.data.size(); ++i)
        {
          differ += lazy.data[i] != whole.data[i];
          labelled += whole.data[i] != 0;
        }
        EXPECT_EQ(differ, 0u) << "scale " << scale << ", " << channels << " channels, diameter "
                              << diameter;
        EXPECT_GT(labelled, 10000u); // three real regions, not an empty match
      }
    }
  }
}

// The box a sweep reports is that of the pixels it reached, exactly, and a queue and workspace
// reused for later sweeps give the same distances and regions as fresh ones: on an image whose
// width is a multiple of neither the tile size nor a vector width, with strokes whose regions
// cross many tiles.
TEST(StrokeSegmentation, ReusedQueuesGiveTheSameDistancesAndRegions)
{
  const tfd::Raster<float> image = PaintImage(
    333, 251,
    [](int x, int y)
    {
      if (InDisk(x, y, 120.0, 120.0, 90.0))
      {
        return 200.0f;
      }
      return x > 230 ? 90.0f : 20.0f;
    },
    10.0f);
  const std::vector<tfd::Stroke> strokes = { StraightStroke(90, 110, 150, 130),
    StraightStroke(250, 30, 300, 220), StraightStroke(10, 240, 200, 245) };
  tfd::SegmentationOptions o = WithTau(150);
  const tfd::Raster<float> grey = tfd::SmoothGrey(tfd::GreyImage(image), o);
  const tfd::Raster<float> gradient = tfd::SobelGradient(grey);
  const tfd::GeodesicSteps steps = tfd::MakeGeodesicSteps(grey, gradient, o.gamma);
  const tfd::Raster<unsigned char> mask = tfd::StrokeMask(strokes[0], 333, 251);
  tfd::Raster<float> one, many;
  tfd::GeodesicQueue q1, qn;
  const int reached = tfd::GeodesicDistance(mask, steps, one, 150.0f, &q1);
  EXPECT_GT(reached, 20000);
  // The box is that of the pixels reached, exactly.
  int box[4] = { 333, -1, 251, -1 }, finite = 0;
  for (int y = 0; y < 251; ++y)
  {
    for (int x = 0; x < 333; ++x)
    {
      if (std::isfinite(one(x, y)))
      {
        ++finite;
        box[0] = std::min(box[0], x), box[1] = std::max(box[1], x);
        box[2] = std::min(box[2], y), box[3] = std::max(box[3], y);
      }
    }
  }
  EXPECT_EQ(finite, reached);
  EXPECT_EQ(std::vector<int>(box, box + 4), std::vector<int>(q1.box, q1.box + 4));
  // The same queue, first used for another stroke's sweep.
  const tfd::Raster<unsigned char> other = tfd::StrokeMask(strokes[1], 333, 251);
  EXPECT_GT(tfd::GeodesicDistance(other, steps, many, 150.0f, &qn), 0);
  many = tfd::Raster<float>();
  EXPECT_EQ(tfd::GeodesicDistance(mask, steps, many, 150.0f, &qn), reached);
  ASSERT_EQ(many.data.size(), one.data.size());
  EXPECT_EQ(std::memcmp(many.data.data(), one.data.data(), one.data.size() * sizeof(float)), 0);
  EXPECT_EQ(std::vector<int>(qn.box, qn.box + 4), std::vector<int>(q1.box, q1.box + 4));
  tfd::Raster<int> single, shared;
  std::vector<int> singleStrokes, sharedStrokes;
  tfd::SegmentationWorkspace ws2;
  ASSERT_TRUE(tfd::SegmentImage(image, strokes, o, single, singleStrokes, {}, nullptr));
  for (int pass = 0; pass < 2; ++pass)
  {
    ASSERT_TRUE(tfd::SegmentImage(image, strokes, o, shared, sharedStrokes, {}, &ws2));
    EXPECT_EQ(shared.data, single.data);
    EXPECT_EQ(sharedStrokes, singleStrokes);
  }
  EXPECT_EQ(singleStrokes.size(), 3u);
}

// A tile's Sobel gradient holds the
// whole image's gradient at every position inside the image, to the bit, in the image's
// interior and at its edges and corners.
TEST(StrokeSegmentation, TileSobelIsTheWholeImagesGradient)
{
  const int w = 100, h = 77;
  const tfd::Raster<float> grey = PaintImage(
    w, h, [](int x, int y) { return InDisk(x, y, 40.0, 35.0, 25.0) ? 180.0f : 30.0f; }, 20.0f);
  const tfd::Raster<float> gradient = tfd::SobelGradient(grey);
  constexpr int G = tfd::StepTile::GradientStride;
  for (const auto& corner : { std::make_pair(0, 0), std::make_pair(32, 32), std::make_pair(96, 64),
         std::make_pair(64, 0) })
  {
    tfd::StepTile tile;
    tile.X = corner.first;
    tile.Y = corner.second;
    tfd::FillTileGrey(tile, grey.data.data(), w, h);
    tfd::TileSobel(tile);
    int compared = 0, differ = 0;
    for (int j = 0; j < G; ++j)
    {
      for (int i = 0; i < G; ++i)
      {
        const int x = tile.X - 1 + i, y = tile.Y - 1 + j;
        if (x < 0 || y < 0 || x >= w || y >= h)
        {
          continue;
        }
        ++compared;
        differ += std::memcmp(&tile.Gx[j * G + i], &gradient(x, y, 0), sizeof(float)) != 0;
        differ += std::memcmp(&tile.Gy[j * G + i], &gradient(x, y, 1), sizeof(float)) != 0;
      }
    }
    EXPECT_GT(compared, 0);
    EXPECT_EQ(differ, 0) << "tile at " << tile.X << ", " << tile.Y;
  }
}

// An error while making a tile's step costs ends the sweep and reaches the caller; the same
// queue then serves a full sweep.
TEST(StrokeSegmentation, ATileErrorEndsTheSweep)
{
  const tfd::Raster<float> grey(300, 260, 1, 50.0f);
  const tfd::Raster<float> gradient(300, 260, 2, 0.0f);
  const std::vector<std::size_t> seeds = { 130 * 300 + 150 };
  {
    tfd::GeodesicQueue q;
    tfd::Raster<float> d;
    int made = 0;
    auto failing = [&](tfd::StepTile& tile)
    {
      if (++made == 4)
      {
        throw std::runtime_error("no memory for this tile");
      }
      tfd::FillTileGrey(tile, grey.data.data(), 300, 260);
      tfd::FillTileGradient(tile, gradient.data.data(), 300, 260);
    };
    tfd::ResetGeodesicDistance(300, 260, d, q, true);
    EXPECT_THROW(tfd::GeodesicSweep(300, 260, seeds, 1.0f, 500.0f, d, q, failing),
      std::runtime_error);
    made = 100;
    tfd::ResetGeodesicDistance(300, 260, d, q, true);
    EXPECT_EQ(tfd::GeodesicSweep(300, 260, seeds, 1.0f, 500.0f, d, q, failing), 300 * 260);
    EXPECT_FLOAT_EQ(d(150, 130), 0.0f);
    EXPECT_FLOAT_EQ(d(250, 130), 100.0f);
    EXPECT_NEAR(d(250, 230), 100.0f * std::sqrt(2.0f), 1e-3);
  }
}

TEST(StrokeSegmentation, BadInputIsRejected)
{
  const tfd::Raster<float> image = PaintImage(50, 40, [](int, int) { return 0.0f; });
  auto message = [&](const std::vector<tfd::Stroke>& strokes, const tfd::SegmentationOptions& o)
  {
    try
    {
      tfd::SegmentStrokes(image, strokes, o);
    }
    catch (const tfd::Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  const tfd::Stroke fine = StraightStroke(10, 10, 20, 20);
  EXPECT_NE(message({}, {}).find("no strokes"), std::string::npos);
  EXPECT_NE(message({ tfd::Stroke{} }, {}).find("stroke 0 has no points"), std::string::npos);
  EXPECT_NE(message({ fine, StraightStroke(10, 10, 60, 20) }, {}).find("stroke 1, point"),
    std::string::npos);
  EXPECT_NE(message({ fine, StraightStroke(10, 10, 60, 20) }, {}).find("outside the 50 x 40 image"),
    std::string::npos);
  EXPECT_NE(message({ StraightStroke(-3, 10, 5, 5) }, {}).find("outside"), std::string::npos);
  EXPECT_NE(
    message({ fine }, WithTau(0.0)).find("tau must be a positive number"), std::string::npos);
  EXPECT_NE(message({ fine }, WithTau(-1.0)).find("tau"), std::string::npos);
  EXPECT_NE(message({ fine }, WithTau(std::nan(""))).find("tau"), std::string::npos);
  tfd::SegmentationOptions g;
  g.gamma = -1.0;
  EXPECT_NE(message({ fine }, g).find("gamma"), std::string::npos);
  tfd::Stroke nan;
  nan.points.push_back({ std::nan(""), 3.0 });
  EXPECT_NE(message({ nan }, {}).find("outside"), std::string::npos);
  EXPECT_THROW(tfd::SegmentStrokes(tfd::Raster<float>(), { fine }, {}), tfd::Error);
  EXPECT_THROW(tfd::SegmentStrokes(tfd::Raster<float>(8, 8, 2), { fine }, {}), tfd::Error);
}

TEST(StrokeSegmentation, AbortLeavesAnEmptyResult)
{
  const tfd::Raster<float> image = PaintImage(40, 40, [](int, int) { return 0.0f; });
  const tfd::Segmentation s = tfd::SegmentStrokes(
    image, { StraightStroke(5, 5, 30, 30) }, {}, {}, [](double f) { return f < 0.5; });
  EXPECT_TRUE(s.boundaries.empty());
  EXPECT_TRUE(s.regions.data.empty());
}

TEST(BoundarySplines, FitThroughTheEndsAndExactForACubic)
{
  std::vector<tfd::PixelPoint> points;
  for (int j = 0; j <= 20; ++j)
  {
    const double t = j / 20.0;
    points.push_back({ 1.0 + 2.0 * t - 3.0 * t * t + 4.0 * t * t * t, -2.0 + t * t * t });
  }
  for (int j = 1; j < 10; ++j)
  {
    points.push_back({ 4.0 - 0.3 * j, -1.0 - 0.1 * j }); // closes the loop
  }
  const tfd::LineSingularitySpline s = tfd::FitSpline(points, 0, 20);
  EXPECT_NEAR(s.coefficients[1][0], 2.0, 1e-9);
  EXPECT_NEAR(s.coefficients[2][0], -3.0, 1e-9);
  EXPECT_NEAR(s.coefficients[3][0], 4.0, 1e-9);
  EXPECT_NEAR(s.coefficients[3][1], 1.0, 1e-9);
  EXPECT_LT(tfd::FitError(points, 0, 20, s), 1e-9);
  const tfd::LineSingularitySpline r = tfd::ReversedSpline(s);
  EXPECT_NEAR(r.Evaluate(0.3)[0], s.Evaluate(0.7)[0], 1e-12);
  // Wrapping round the loop's start.
  const tfd::LineSingularitySpline w = tfd::FitSpline(points, 25, 5);
  EXPECT_NEAR(w.Evaluate(0.0)[0], points[25][0], 1e-12);
  EXPECT_NEAR(w.Evaluate(1.0)[1], points[5][1], 1e-12);
}

TEST(BoundarySplines, TraceGoesClockwiseOnScreenAlongTheCracks)
{
  tfd::Raster<int> r(6, 5, 1, 0);
  for (int y = 1; y <= 2; ++y)
  {
    for (int x = 1; x <= 3; ++x)
    {
      r(x, y) = 1;
    }
  }
  const tfd::RegionBoundary b = tfd::TraceBoundary(r, 1);
  ASSERT_EQ(b.points.size(), 10u); // perimeter 2 * (3 + 2)
  EXPECT_DOUBLE_EQ(b.points[0][0], 1.0);
  EXPECT_DOUBLE_EQ(b.points[0][1], 0.5); // top edge of pixel (1, 1)
  EXPECT_DOUBLE_EQ(b.points[1][0], 2.0);
  EXPECT_DOUBLE_EQ(b.points[3][0], 3.5); // then down the right side
  EXPECT_DOUBLE_EQ(b.points[3][1], 1.0);
  for (int o : b.outsideRegions)
  {
    EXPECT_EQ(o, 0);
  }
  // Pixels touching only at a corner are not one 4-connected region: the trace keeps to one.
  tfd::Raster<int> d(4, 4, 1, 0);
  d(1, 1) = 1;
  d(2, 2) = 1;
  EXPECT_EQ(tfd::TraceBoundary(d, 1).points.size(), 4u);
  // Absurd labels are refused rather than allocated for.
  d(0, 0) = 1000;
  EXPECT_THROW(tfd::ExtractLineSingularities(d), tfd::Error);
}

} // namespace
