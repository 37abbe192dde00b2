// Painterly rendering (Filters/Core/Painterly): strokes follow the field, the painting keeps the
// image's colours, detail gets small strokes, a seed fixes the bytes, and the stroke list draws
// the painting again.
#include "PainterlyRendering.h"
#include "StrokeRendering.h"
#include "detail/GaussianSmoothing.h"
#include "detail/LineField.h"
#include "detail/StrokeCompositing.h"

#include "Error.h"
#include "Parallel.h"

#include "PaintingImages.h"
#include "TextureOrientation.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace
{
constexpr double Pi = 3.14159265358979323846;

// The fraction of the pixels `usable` accepts where the painting's streaks (its structure
// tensor's minor eigenvector, TextureOrientation.h) lie within 15 degrees of theta(x, y).
template <typename Theta, typename Usable>
double Agreement(const tfd::Raster<unsigned char>& painting, Theta theta, Usable usable)
{
  const std::vector<double> streaks =
    tfdtest::StreakAngles(tfdtest::GreyOf(painting), painting.width, painting.height);
  long n = 0, good = 0;
  for (int y = 0; y < painting.height; ++y)
  {
    for (int x = 0; x < painting.width; ++x)
    {
      if (usable(x, y))
      {
        ++n;
        good += tfdtest::LineAngleDegrees(streaks[y * painting.width + x], theta(x, y)) <= 15.0;
      }
    }
  }
  return n ? static_cast<double>(good) / n : 0.0;
}

// The image with a flat grey background and a disk of small random-coloured squares.
tfd::Raster<float> ObjectImage(int w, int h)
{
  tfd::Raster<float> image(w, h, 3, 128.0f);
  const tfd::Raster<float> noise = tfdtest::NoiseImage(w / 4 + 1, h / 4 + 1, 11);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      if (std::hypot(x - 0.5 * w, y - 0.5 * h) < 0.3 * std::min(w, h))
      {
        for (int c = 0; c < 3; ++c)
        {
          image(x, y, c) = noise(x / 4, y / 4, c);
        }
      }
    }
  }
  return image;
}
} // namespace

TEST(Painterly, StrokesFollowStraightLinesAt30Degrees)
{
  const int w = 240, h = 160;
  const double theta = 30.0 * Pi / 180.0;
  const tfd::Painting p =
    tfd::Paint(tfdtest::NoiseImage(w, h), tfdtest::StraightField(w, h, theta));
  const double agree = Agreement(
    p.image, [&](int, int) { return theta; },
    [&](int x, int y) { return x >= 8 && y >= 8 && x < w - 8 && y < h - 8; });
  EXPECT_GE(agree, 0.8);
  // Against the perpendicular field the same measure must fail: it measures something.
  const double across = Agreement(
    p.image, [&](int, int) { return theta + 0.5 * Pi; },
    [&](int x, int y) { return x >= 8 && y >= 8 && x < w - 8 && y < h - 8; });
  EXPECT_LT(across, 0.2);
}

TEST(Painterly, StrokesFollowACenterBentAndTraced)
{
  const int w = 200, h = 200;
  const double cx = 99.5, cy = 99.5;
  const auto field = tfdtest::CenterField(w, h, cx, cy);
  const auto theta = [&](int x, int y) { return std::atan2(x - cx, -(y - cy)); };
  // Away from the degenerate point (beyond 15% of the size) and the border.
  const auto usable = [&](int x, int y) {
    return std::hypot(x - cx, y - cy) > 30.0 && x >= 8 && y >= 8 && x < w - 8 && y < h - 8;
  };
  tfd::PainterlyOptions options;
  for (auto shape : { tfd::PainterlyOptions::Shape::Bent, tfd::PainterlyOptions::Shape::Traced })
  {
    options.shape = shape;
    const tfd::Painting p = tfd::Paint(tfdtest::NoiseImage(w, h), field, options);
    EXPECT_GE(Agreement(p.image, theta, usable), 0.8)
      << (shape == tfd::PainterlyOptions::Shape::Bent ? "bent" : "traced");
  }
}

TEST(Painterly, BentStrokesAreArcsOfTheFieldsCurvature)
{
  // Around a center the integral curves are circles: curvature 1 / r.
  const int w = 101, h = 101;
  const tfd::detail::LineField lines(w, h, tfdtest::CenterField(w, h, 50.0, 50.0));
  for (double r : { 10.0, 20.0, 40.0 })
  {
    double e[2];
    ASSERT_TRUE(lines.Major(50.0 + r, 50.0, e));
    EXPECT_NEAR(std::abs(e[1]), 1.0, 1e-9);
    EXPECT_NEAR(std::abs(lines.Curvature(50.0 + r, 50.0, e)), 1.0 / r, 0.02 / r) << r;
  }
  double none[2];
  EXPECT_FALSE(lines.Major(50.0, 50.0, none));
  // A painting's strokes around a center stay at their start's distance from it.
  tfd::PainterlyOptions options;
  options.layers = 1;
  const tfd::Painting p =
    tfd::Paint(tfd::Raster<float>(w, h, 3, 90.0f), tfdtest::CenterField(w, h, 50.0, 50.0), options);
  int checked = 0;
  for (const tfd::BrushStroke& s : p.strokes)
  {
    const double r0 = std::hypot(s.points.front()[0] - 50.0, s.points.front()[1] - 50.0);
    if (r0 < 15.0 || s.points.size() < 3)
    {
      continue;
    }
    for (const auto& q : s.points)
    {
      EXPECT_NEAR(std::hypot(q[0] - 50.0, q[1] - 50.0), r0, 0.05 * r0 + 0.5);
    }
    ++checked;
  }
  EXPECT_GT(checked, 10);
}

TEST(Painterly, BlockColoursStayTheImages)
{
  const int w = 256, h = 192;
  // A photograph-like image: smooth colour ramps, a few disks, and fine noise.
  tfd::Raster<float> image(w, h, 3);
  const tfd::Raster<float> noise = tfdtest::NoiseImage(w, h, 3);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const bool disk = std::hypot(x - 80.0, y - 90.0) < 40.0 || std::hypot(x - 190.0, y - 60.0) < 25.0;
      image(x, y, 0) = static_cast<float>(disk ? 220.0 : 255.0 * x / w);
      image(x, y, 1) = static_cast<float>(disk ? 40.0 : 255.0 * y / h);
      image(x, y, 2) = static_cast<float>(0.7 * (disk ? 90.0 : 128.0) + 0.3 * noise(x, y, 2));
    }
  }
  for (const tfd::Raster<float>& input : { image, tfdtest::NoiseImage(w, h) })
  {
    const tfd::Painting p = tfd::Paint(input, tfdtest::CenterField(w, h, 128.0, 96.0));
    double worst = 0.0;
    for (int by = 0; by + 32 <= h; by += 32)
    {
      for (int bx = 0; bx + 32 <= w; bx += 32)
      {
        for (int c = 0; c < 3; ++c)
        {
          double painted = 0.0, original = 0.0;
          for (int y = by; y < by + 32; ++y)
          {
            for (int x = bx; x < bx + 32; ++x)
            {
              painted += p.image(x, y, c);
              original += input(x, y, c);
            }
          }
          worst = std::max(worst, std::abs(painted - original) / (32.0 * 32.0 * 255.0));
        }
      }
    }
    EXPECT_LE(worst, 0.08);
  }
}

TEST(Painterly, DetailGetsSmallerStrokesThanTheBackground)
{
  const int w = 240, h = 200;
  const tfd::Raster<float> image = ObjectImage(w, h);
  const auto inside = [&](const tfd::BrushStroke& s) {
    const auto& q = s.points[s.points.size() / 2];
    return std::hypot(q[0] - 0.5 * w, q[1] - 0.5 * h) < 0.3 * std::min(w, h) - s.radius;
  };
  const auto meanRadius = [&](const tfd::Painting& p, bool over) {
    double sum = 0.0;
    int n = 0;
    for (const auto& s : p.strokes)
    {
      if (inside(s) == over)
      {
        sum += s.radius;
        ++n;
      }
    }
    return n ? sum / n : 0.0;
  };
  const auto field = tfdtest::StraightField(w, h, 0.3);
  const tfd::Painting plain = tfd::Paint(image, field);
  EXPECT_LT(meanRadius(plain, true), 0.75 * meanRadius(plain, false));
  // With regions (the disk a region, the rest background) the background takes layer 0 only.
  tfd::Raster<int> regions(w, h, 1, 0);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      regions(x, y) = std::hypot(x - 0.5 * w, y - 0.5 * h) < 0.3 * std::min(w, h);
    }
  }
  tfd::PainterlyOptions options;
  options.finestLayer = tfd::FinestLayersOfRegions(regions, options.layers);
  const tfd::Painting layered = tfd::Paint(image, field, options);
  int fine = 0;
  for (const auto& s : layered.strokes)
  {
    // Finer strokes start and stay in the region (their centre lines; the brush reaches out).
    for (const auto& q : s.points)
    {
      const int x = static_cast<int>(std::lround(q[0])), y = static_cast<int>(std::lround(q[1]));
      ASSERT_TRUE(s.layer == 0 || regions(x, y) != 0) << x << " " << y << " layer " << s.layer;
    }
    fine += s.layer == 2;
  }
  EXPECT_GT(fine, 50);
}

TEST(Painterly, ASeedFixesTheBytesAndTheStrokesDrawThePaintingAgain)
{
  const int w = 160, h = 120;
  const auto image = tfdtest::NoiseImage(w, h);
  const auto field = tfdtest::CenterField(w, h, 60.0, 50.0);
  tfd::PainterlyOptions options;
  options.seed = 5;
  const tfd::Painting a = tfd::Paint(image, field, options);
  const tfd::Painting b = tfd::Paint(image, field, options);
  EXPECT_EQ(a.image.data, b.image.data);
  ASSERT_EQ(a.strokes.size(), b.strokes.size());
  options.seed = 6;
  const tfd::Painting c = tfd::Paint(image, field, options);
  std::size_t differ = 0;
  for (std::size_t k = 0; k < a.image.data.size(); ++k)
  {
    differ += a.image.data[k] != c.image.data[k];
  }
  EXPECT_GT(differ, a.image.data.size() / 10);
  // The stroke list alone gives the same bytes, and each stroke is what the docs say it is.
  EXPECT_EQ(tfd::RenderStrokes(a.strokes, w, h, options.render).data, a.image.data);
  for (const auto& s : a.strokes)
  {
    ASSERT_FALSE(s.points.empty());
    EXPECT_TRUE(s.layer >= 0 && s.layer < 3);
    for (double v : s.color)
    {
      EXPECT_EQ(v, std::floor(v));
    }
  }
}

TEST(Painterly, GreyImagesArePaintedInGrey)
{
  const int w = 90, h = 70;
  tfd::Raster<float> grey(w, h, 1);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      grey(x, y) = static_cast<float>((x * 7 + y * 3) % 256);
    }
  }
  const tfd::Painting p = tfd::Paint(grey, tfdtest::StraightField(w, h, 1.0));
  for (std::size_t k = 0; k < p.image.data.size(); k += 3)
  {
    ASSERT_EQ(p.image.data[k], p.image.data[k + 1]);
    ASSERT_EQ(p.image.data[k], p.image.data[k + 2]);
  }
  // A field without a direction anywhere (all degenerate) paints round dabs only.
  const tfd::Painting dabs =
    tfd::Paint(grey, std::vector<tfd::SymmetricTensor>(static_cast<std::size_t>(w) * h));
  ASSERT_FALSE(dabs.strokes.empty());
  for (const auto& s : dabs.strokes)
  {
    ASSERT_EQ(s.points.size(), 1u);
  }
  // A one-pixel image and a thin strip paint too.
  EXPECT_EQ(tfd::Paint(tfd::Raster<float>(1, 1, 3, 40.0f), tfdtest::StraightField(1, 1, 0.0))
              .image.data,
    std::vector<unsigned char>(3, 40));
  EXPECT_EQ(tfd::Paint(grey, tfdtest::StraightField(w, h, 0.0)).image.width, w);
}

TEST(Painterly, StrokeEdgesAreAntiAliasedAndTheEmbossLightsTheRelief)
{
  tfd::BrushStroke s;
  s.points = { { 10.0, 20.3 }, { 50.0, 20.3 } };
  s.radius = 4.0;
  s.color = { 200.0, 100.0, 50.0 };
  tfd::StrokeRenderOptions flat;
  flat.emboss = false;
  const auto image = tfd::RenderStrokes({ s }, 64, 40, flat);
  EXPECT_EQ(image(30, 20, 0), 200);
  EXPECT_EQ(image(30, 30, 0), 0);
  // The edge pixel at distance 3.7 + ... : rows 24 and 16 are 3.7 and 4.3 from the centre line.
  EXPECT_EQ(image(30, 24, 0), static_cast<int>(std::floor(200.0 * 0.8 + 0.5)));
  EXPECT_EQ(image(30, 16, 0), static_cast<int>(std::floor(200.0 * 0.2 + 0.5)));
  const auto lit = tfd::RenderStrokes({ s }, 64, 40);
  double sum = 0.0, lo = 255.0, hi = 0.0;
  for (int y = 18; y <= 22; ++y)
  {
    for (int x = 15; x <= 45; ++x)
    {
      sum += lit(x, y, 0);
      lo = std::min<double>(lo, lit(x, y, 0));
      hi = std::max<double>(hi, lit(x, y, 0));
    }
  }
  EXPECT_GT(hi - lo, 20.0); // ridges, lit and in shade
  EXPECT_NEAR(sum / (5 * 31), 200.0, 20.0);
}

TEST(Painterly, BadInputIsRefusedWithItsReason)
{
  const auto image = tfdtest::NoiseImage(20, 10);
  const auto expectError = [](const std::function<void()>& f, const std::string& part) {
    try
    {
      f();
      ADD_FAILURE() << "no error; expected one with: " << part;
    }
    catch (const tfd::Error& e)
    {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  };
  expectError([&] { tfd::Paint(image, tfdtest::StraightField(21, 10, 0.0)); }, "image's grid");
  auto nan = tfdtest::StraightField(20, 10, 0.0);
  nan[25].xy = std::nan("");
  expectError([&] { tfd::Paint(image, nan); }, "not finite at pixel (5, 1)");
  tfd::PainterlyOptions zero;
  zero.layers = 0;
  expectError([&] { tfd::Paint(image, tfdtest::StraightField(20, 10, 0.0), zero); },
    "layers must be from 1 to 8");
  expectError(
    [&] { tfd::Paint(tfd::Raster<float>(4, 4, 2), tfdtest::StraightField(4, 4, 0.0)); },
    "2 channels");
  expectError([&] { tfd::Paint(tfd::Raster<float>(), {}); }, "empty");
  tfd::BrushStroke empty;
  expectError([&] { tfd::RenderStrokes({ empty }, 4, 4); }, "stroke 0: its centre line");
}

// The drawing, front to back with the pixels under full cover skipped, against the definition
// drawn back to front pixel by pixel in double (StrokeRendering.h): coverage clamp(r + 1/2 - d,
// 0, 1) of the distance d to the centre line, each stroke blended over the ones before it.
TEST(Painterly, TheDrawingIsTheBackToFrontBlendOfItsStrokes)
{
  const int w = 150, h = 110;
  tfd::PainterlyOptions options;
  options.render.emboss = false;
  const tfd::Painting p =
    tfd::Paint(tfdtest::NoiseImage(w, h), tfdtest::CenterField(w, h, 70.0, 50.0), options);
  ASSERT_GT(p.strokes.size(), 500u);
  std::vector<double> color(static_cast<std::size_t>(w) * h * 3, 0.0);
  for (const tfd::BrushStroke& s : p.strokes)
  {
    double lo[2] = { 1e9, 1e9 }, hi[2] = { -1e9, -1e9 };
    for (const auto& q : s.points)
    {
      for (int k = 0; k < 2; ++k)
      {
        lo[k] = std::min(lo[k], q[k] - s.radius - 1.0);
        hi[k] = std::max(hi[k], q[k] + s.radius + 1.0);
      }
    }
    // Outside this box every pixel is further than r + 1/2 from the centre line.
    const int x0 = std::max(0, static_cast<int>(lo[0]));
    const int x1 = std::min(w - 1, static_cast<int>(hi[0]));
    const int y0 = std::max(0, static_cast<int>(lo[1]));
    const int y1 = std::min(h - 1, static_cast<int>(hi[1]));
    for (int y = y0; y <= y1; ++y)
    {
      for (int x = x0; x <= x1; ++x)
      {
        double d = std::numeric_limits<double>::infinity();
        for (std::size_t k = 0; k < s.points.size(); ++k)
        {
          const auto& a = s.points[k];
          const auto& b = s.points[std::min(k + 1, s.points.size() - 1)];
          const double abx = b[0] - a[0], aby = b[1] - a[1], l2 = abx * abx + aby * aby;
          const double t =
            l2 > 0.0 ? std::clamp(((x - a[0]) * abx + (y - a[1]) * aby) / l2, 0.0, 1.0) : 0.0;
          d = std::min(d, std::hypot(x - a[0] - t * abx, y - a[1] - t * aby));
        }
        const double alpha = std::clamp(s.radius + 0.5 - d, 0.0, 1.0);
        for (int c = 0; c < 3; ++c)
        {
          double& v = color[(static_cast<std::size_t>(y) * w + x) * 3 + c];
          v += alpha * (s.color[c] - v);
        }
      }
    }
  }
  std::size_t off = 0;
  for (std::size_t k = 0; k < color.size(); ++k)
  {
    const double diff = std::abs(p.image.data[k] - color[k]);
    ASSERT_LE(diff, 1.0) << "pixel " << k / 3;
    off += diff > 0.5 + 1e-3;
  }
  EXPECT_LE(off, color.size() / 1000); // rounding the other way, nothing more
}

// The x86-64-v3 builds of the drawing and of the blur give the baseline builds' bits (where
// TFD_SIMD is off both calls run the baseline, and the test still checks that they agree).
TEST(Painterly, BuildsGiveTheSameBits)
{
  const int w = 173, h = 91; // not a multiple of a band, a block or a vector
  const tfd::Raster<float> image = tfdtest::NoiseImage(w, h);
  const tfd::Painting p = tfd::Paint(image, tfdtest::CenterField(w, h, 80.0, 40.0));
  for (const bool emboss : { true, false })
  {
    tfd::StrokeRenderOptions options;
    options.emboss = emboss;
    tfd::StrokeCanvas wide(w, h), baseline(w, h);
    tfd::detail::CompositeStrokes(p.strokes, 0, p.strokes.size(), wide, options, false);
    tfd::detail::CompositeStrokes(p.strokes, 0, p.strokes.size(), baseline, options, true);
    EXPECT_EQ(wide.color.data, baseline.color.data) << emboss;
    EXPECT_EQ(wide.height.data, baseline.height.data) << emboss;
  }
  for (const double sigma : { 0.7, 2.0, 8.2 })
  {
    EXPECT_EQ(tfd::detail::GaussianSmoothing(image, sigma, false).data,
      tfd::detail::GaussianSmoothing(image, sigma, true).data)
      << sigma;
  }
}

// A painting made on one thread (a loop nested in a parallel loop's body runs on its caller's
// thread, Parallel.h) has the bytes and strokes of one made on all of them.
TEST(Painterly, ThreadsDoNotChangeThePainting)
{
  const int w = 130, h = 97;
  const tfd::Raster<float> image = tfdtest::NoiseImage(w, h);
  const auto field = tfdtest::StraightField(w, h, 0.7);
  const tfd::Painting all = tfd::Paint(image, field);
  std::vector<tfd::Painting> alone(2);
  tfd::ParallelForEach(0, 2, [&](std::int64_t k) { alone[k] = tfd::Paint(image, field); });
  for (const tfd::Painting& p : alone)
  {
    EXPECT_EQ(p.image.data, all.image.data);
    ASSERT_EQ(p.strokes.size(), all.strokes.size());
    for (std::size_t k = 0; k < p.strokes.size(); ++k)
    {
      ASSERT_EQ(p.strokes[k].points, all.strokes[k].points) << k;
    }
  }
}

// The layers' reference blur against OpenCV's Gaussian blur of the same kernel size and border
// (the edge pixel repeated).
TEST(Painterly, TheReferenceBlurIsOpenCVsGaussian)
{
  const int w = 97, h = 61;
  tfd::Raster<float> image = tfdtest::NoiseImage(w, h);
  for (const double sigma : { 0.6, 2.05, 8.2 })
  {
    const tfd::Raster<float> ours = tfd::detail::GaussianSmoothing(image, sigma);
    const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
    cv::Mat in(h, w, CV_32FC3, image.data.data()), theirs;
    cv::GaussianBlur(in, theirs, cv::Size(2 * radius + 1, 2 * radius + 1), sigma, sigma,
      cv::BORDER_REPLICATE);
    double worst = 0.0;
    for (std::size_t k = 0; k < ours.data.size(); ++k)
    {
      worst = std::max(worst, std::abs(static_cast<double>(ours.data[k]) - theirs.ptr<float>()[k]));
    }
    EXPECT_LT(worst, 0.02) << sigma; // levels 0..255, float sums in another order
  }
}
