// The exact Euclidean distance transform (DistanceTransform.h) against OpenCV's precise L2
// transform and against a brute-force search.
#include "DistanceTransform.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

namespace
{
// OpenCV's transform measures to the zero pixels: sources become 0, the rest 255.
std::vector<float> OpenCVDistances(const std::vector<unsigned char>& sources, int w, int h)
{
  cv::Mat mask(h, w, CV_8U);
  for (int i = 0; i < w * h; ++i)
  {
    mask.data[i] = sources[static_cast<std::size_t>(i)] != 0 ? 0 : 255;
  }
  cv::Mat d;
  cv::distanceTransform(mask, d, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  return std::vector<float>(d.ptr<float>(), d.ptr<float>() + w * h);
}

std::vector<float> Ours(const std::vector<unsigned char>& sources, int w, int h)
{
  std::vector<float> d(static_cast<std::size_t>(w) * h, -1.0f);
  tfd::EuclideanDistanceTransform(sources.data(), w, h, d.data());
  return d;
}
} // namespace

TEST(DistanceTransform, AgreesWithOpenCVOnRandomMasks)
{
  std::mt19937 random(7);
  struct Size
  {
    int w, h;
    double density;
  };
  // Sparse and dense masks, odd shapes, single rows and columns.
  for (const Size s : { Size{ 97, 61, 0.002 }, Size{ 200, 150, 0.0005 }, Size{ 64, 64, 0.3 },
         Size{ 1, 50, 0.05 }, Size{ 50, 1, 0.05 }, Size{ 333, 17, 0.01 }, Size{ 130, 257, 0.00005 } })
  {
    std::bernoulli_distribution source(s.density);
    std::vector<unsigned char> mask(static_cast<std::size_t>(s.w) * s.h, 0);
    for (unsigned char& m : mask)
    {
      m = source(random) ? 1 : 0;
    }
    mask[static_cast<std::size_t>(random() % mask.size())] = 1; // at least one
    const std::vector<float> ours = Ours(mask, s.w, s.h), theirs = OpenCVDistances(mask, s.w, s.h);
    float worst = 0.0f;
    for (std::size_t i = 0; i < ours.size(); ++i)
    {
      worst = std::max(worst, std::abs(ours[i] - theirs[i]));
    }
    EXPECT_LT(worst, 1e-3f) << s.w << " x " << s.h << " at density " << s.density;
  }
}

TEST(DistanceTransform, IsTheExactDistanceToTheNearestSource)
{
  // Brute force on a small raster with sources in a few clusters: every value is the square root
  // of an integer, so the comparison is to float rounding.
  const int w = 45, h = 38;
  std::vector<unsigned char> mask(static_cast<std::size_t>(w) * h, 0);
  std::mt19937 random(11);
  std::vector<std::pair<int, int>> points;
  for (int i = 0; i < 12; ++i)
  {
    const int x = static_cast<int>(random() % w), y = static_cast<int>(random() % h);
    mask[static_cast<std::size_t>(y) * w + x] = 1;
    points.push_back({ x, y });
  }
  const std::vector<float> d = Ours(mask, w, h);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      int best = std::numeric_limits<int>::max();
      for (const auto& p : points)
      {
        best = std::min(best, (x - p.first) * (x - p.first) + (y - p.second) * (y - p.second));
      }
      ASSERT_FLOAT_EQ(d[static_cast<std::size_t>(y) * w + x], std::sqrt(static_cast<float>(best)))
        << x << " " << y;
    }
  }
}

TEST(DistanceTransform, EmptyAndFullMasks)
{
  const int w = 31, h = 23;
  const std::vector<unsigned char> none(static_cast<std::size_t>(w) * h, 0);
  for (float v : Ours(none, w, h))
  {
    ASSERT_TRUE(std::isinf(v) && v > 0.0f);
  }
  const std::vector<unsigned char> all(static_cast<std::size_t>(w) * h, 1);
  const std::vector<float> theirs = OpenCVDistances(all, w, h);
  const std::vector<float> ours = Ours(all, w, h);
  for (std::size_t i = 0; i < ours.size(); ++i)
  {
    ASSERT_EQ(ours[i], 0.0f);
    ASSERT_EQ(theirs[i], 0.0f);
  }
  // One source in a corner: the far corner is the diagonal away.
  std::vector<unsigned char> corner(static_cast<std::size_t>(w) * h, 0);
  corner[0] = 1;
  const std::vector<float> d = Ours(corner, w, h);
  EXPECT_FLOAT_EQ(d.back(), std::sqrt(static_cast<float>((w - 1) * (w - 1) + (h - 1) * (h - 1))));
}
