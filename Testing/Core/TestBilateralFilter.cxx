// The bilateral filter of the segmentation's grey image: its taps and weights, its agreement with
// OpenCV's 8-bit bilateral filter, the same bits from its baseline and x86-64-v3 builds as from a
// pixel-at-a-time loop of its definition, and the same values from a block of the image as from
// the whole image.
#include "detail/BilateralFilter.h"
#include "Error.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

namespace
{
using tfd::detail::BilateralWeights;

// A grey image of a disk and a ramp with noise, levels 0..255 as floats.
std::vector<float> TestImage(int w, int h, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> noise(-9.0f, 9.0f);
  std::vector<float> grey(static_cast<std::size_t>(w) * static_cast<std::size_t>(h));
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const bool disk = std::hypot(x - 0.4 * w, y - 0.5 * h) < 0.3 * h;
      const float v = (disk ? 200.0f : 40.0f + 0.3f * x) + noise(rng);
      grey[static_cast<std::size_t>(y) * w + x] = std::min(255.0f, std::max(0.0f, v));
    }
  }
  return grey;
}

std::vector<float> Smooth(const BilateralWeights& weights, const std::vector<float>& grey, int w,
  int h, bool baseline = false)
{
  std::vector<std::uint8_t> levels;
  tfd::detail::ClampedGreyLevels(grey.data(), w, h, 0, 0, w, h, weights.radius, levels);
  std::vector<float> out(grey.size(), -1.0f);
  tfd::detail::BilateralBlock(
    weights, levels.data(), w, h, out.data(), static_cast<std::size_t>(w), baseline);
  return out;
}

// The filter's definition a pixel at a time, the taps in order: the scalar twin.
std::vector<float> SmoothPixels(
  const BilateralWeights& weights, const std::vector<float>& grey, int w, int h)
{
  std::vector<std::uint8_t> levels;
  tfd::detail::ClampedGreyLevels(grey.data(), w, h, 0, 0, w, h, weights.radius, levels);
  const int r = weights.radius;
  const std::ptrdiff_t pw = w + 2 * r;
  std::vector<float> out(grey.size(), -1.0f);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      const std::uint8_t* centre = levels.data() + (y + r) * pw + r + x;
      const int v = centre[0];
      float sum = 0.0f, wsum = 0.0f;
      for (std::size_t k = 0; k < weights.space.size(); ++k)
      {
        const int n = centre[weights.dy[k] * pw + weights.dx[k]];
        const float wk = weights.space[k] * weights.color[std::abs(n - v)];
        sum = sum + static_cast<float>(n) * wk;
        wsum = wsum + wk;
      }
      out[static_cast<std::size_t>(y) * w + x] = static_cast<float>(std::lrint(sum / wsum));
    }
  }
  return out;
}
} // namespace

TEST(BilateralFilter, TapsAndWeightsFollowTheDefinition)
{
  const BilateralWeights w = tfd::detail::MakeBilateralWeights(5, 20.0, 3.0);
  EXPECT_EQ(w.radius, 2);
  ASSERT_EQ(w.space.size(), 13u); // the disk of radius 2
  EXPECT_EQ(w.dx.front(), 0);
  EXPECT_EQ(w.dy.front(), -2);
  EXPECT_FLOAT_EQ(w.space[6], 1.0f); // the centre, (0, 0)
  EXPECT_EQ(w.dx[6], 0);
  EXPECT_EQ(w.dy[6], 0);
  EXPECT_FLOAT_EQ(w.space.front(), static_cast<float>(std::exp(-4.0 / 18.0)));
  EXPECT_FLOAT_EQ(w.color[0], 1.0f);
  EXPECT_FLOAT_EQ(w.color[20], static_cast<float>(std::exp(-0.5)));
  EXPECT_GT(w.color[255], 0.0f);
  EXPECT_EQ(tfd::detail::MakeBilateralWeights(1, 20.0, 3.0).space.size(), 5u); // radius 1
  EXPECT_THROW(tfd::detail::MakeBilateralWeights(0, 20.0, 3.0), tfd::Error);
  EXPECT_THROW(tfd::detail::MakeBilateralWeights(32, 20.0, 3.0), tfd::Error);
  EXPECT_THROW(tfd::detail::MakeBilateralWeights(5, 0.0, 3.0), tfd::Error);
  EXPECT_THROW(tfd::detail::MakeBilateralWeights(5, 20.0, NAN), tfd::Error);
}

// OpenCV's 8-bit filter has the same definition (disk, weights, replicated border, rounding)
// and sums in its own order: the two agree to one grey level everywhere and exactly almost
// everywhere, and the filter keeps the disk's edge while it smooths the noise.
TEST(BilateralFilter, AgreesWithOpenCVsEightBitFilter)
{
  const int w = 181, h = 97;
  const std::vector<float> grey = TestImage(w, h, 3);
  for (const int d : { 5, 9 })
  {
    const BilateralWeights weights = tfd::detail::MakeBilateralWeights(d, 20.0, 3.0);
    const std::vector<float> ours = Smooth(weights, grey, w, h);
    cv::Mat in(h, w, CV_8U), theirs;
    for (std::size_t i = 0; i < grey.size(); ++i)
    {
      in.data[i] = static_cast<unsigned char>(grey[i] + 0.5f);
    }
    cv::bilateralFilter(in, theirs, d, 20.0, 3.0, cv::BORDER_REPLICATE);
    std::size_t same = 0;
    float worst = 0.0f;
    double roughIn = 0.0, roughOut = 0.0;
    for (std::size_t i = 0; i < grey.size(); ++i)
    {
      const float diff = std::abs(ours[i] - static_cast<float>(theirs.data[i]));
      worst = std::max(worst, diff);
      same += diff == 0.0f;
    }
    for (int y = 0; y < h; ++y)
    {
      for (int x = 1; x < w; ++x)
      {
        const std::size_t i = static_cast<std::size_t>(y) * w + x;
        const bool disk = std::hypot(x - 0.4 * w, y - 0.5 * h) < 0.3 * h - 3;
        if (disk)
        {
          roughIn += std::abs(grey[i] - grey[i - 1]);
          roughOut += std::abs(ours[i] - ours[i - 1]);
        }
      }
    }
    EXPECT_LE(worst, 1.0f) << "diameter " << d;
    EXPECT_GE(static_cast<double>(same), 0.99 * static_cast<double>(grey.size())) << d;
    EXPECT_LT(roughOut, 0.5 * roughIn) << d; // the noise inside the disk is smoothed
    EXPECT_GT(ours[static_cast<std::size_t>(h / 2) * w + static_cast<std::size_t>(0.4 * w)], 190.0f);
    EXPECT_LT(ours[static_cast<std::size_t>(h / 2) * w + 2], 60.0f); // the edge is kept
  }
}

TEST(BilateralFilter, BuildsGiveThePixelLoopsBits)
{
  for (const int w : { 1, 7, 16, 17, 31, 33, 50, 64, 65, 300 }) // runs of 64 pixels a row
  {
    const int h = 23;
    const std::vector<float> grey = TestImage(w, h, static_cast<unsigned>(w));
    for (const int d : { 3, 5, 11 })
    {
      const BilateralWeights weights = tfd::detail::MakeBilateralWeights(d, 12.0, 2.5);
      const std::vector<float> a = SmoothPixels(weights, grey, w, h);
      const std::vector<float> baseline = Smooth(weights, grey, w, h, true);
      const std::vector<float> widest = Smooth(weights, grey, w, h);
      EXPECT_EQ(std::memcmp(a.data(), baseline.data(), a.size() * sizeof(float)), 0)
        << "width " << w << ", diameter " << d;
      EXPECT_EQ(std::memcmp(a.data(), widest.data(), a.size() * sizeof(float)), 0)
        << "width " << w << ", diameter " << d;
    }
  }
}

// A block smoothed from its own levels (the image's border replicated) holds the values of the
// same pixels smoothed with the whole image, at the image's corners and inside it; and the
// levels beyond the image are those of its nearest pixel.
TEST(BilateralFilter, ABlockHasTheWholeImagesValues)
{
  const int w = 70, h = 45;
  const std::vector<float> grey = TestImage(w, h, 9);
  const BilateralWeights weights = tfd::detail::MakeBilateralWeights(7, 20.0, 3.0);
  const std::vector<float> whole = Smooth(weights, grey, w, h);
  struct Block
  {
    int x0, y0, bw, bh;
  };
  for (const Block b : { Block{ 0, 0, 20, 11 }, Block{ 30, 10, 19, 30 }, Block{ 52, 30, 18, 15 } })
  {
    std::vector<std::uint8_t> levels;
    tfd::detail::ClampedGreyLevels(grey.data(), w, h, b.x0, b.y0, b.bw, b.bh, 3, levels);
    const int pw = b.bw + 6;
    ASSERT_EQ(levels.size(), static_cast<std::size_t>(pw * (b.bh + 6)) + tfd::detail::LevelSlack);
    const int cx = std::min(std::max(b.x0 - 3, 0), w - 1), cy = std::min(std::max(b.y0 - 3, 0), h - 1);
    EXPECT_EQ(levels[0], static_cast<std::uint8_t>(grey[static_cast<std::size_t>(cy) * w + cx] + 0.5f));
    std::vector<float> part(static_cast<std::size_t>(b.bw) * b.bh);
    tfd::detail::BilateralBlock(
      weights, levels.data(), b.bw, b.bh, part.data(), static_cast<std::size_t>(b.bw));
    std::size_t differ = 0;
    for (int y = 0; y < b.bh; ++y)
    {
      for (int x = 0; x < b.bw; ++x)
      {
        differ += part[static_cast<std::size_t>(y) * b.bw + x] !=
          whole[static_cast<std::size_t>(b.y0 + y) * w + b.x0 + x];
      }
    }
    EXPECT_EQ(differ, 0u) << "block at " << b.x0 << ", " << b.y0;
  }
}
