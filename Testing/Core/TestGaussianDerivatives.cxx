// The colour field's one-pass derivative filter (GaussianDerivatives.h) against OpenCV's
// separable filter on the whole image: bands at the edges and inside, one and three channels,
// radii the filter unrolls and one it does not, images narrower and shorter than the kernel.
#include "detail/GaussianDerivatives.h"
#include "detail/GaussianKernels.h"

#include <gtest/gtest.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{
// The largest difference between the band filter's dx, dy and OpenCV's, over every band of
// `rows` rows, relative to the largest OpenCV value.
double WorstRelativeDifference(const cv::Mat& image, double sigma, int rows)
{
  cv::Mat smooth, derivative;
  tfd::detail::GaussianKernels(sigma, smooth, derivative);
  cv::Mat dx, dy;
  cv::sepFilter2D(image, dx, CV_32F, derivative, smooth, cv::Point(-1, -1), 0.0,
    cv::BORDER_REPLICATE);
  cv::sepFilter2D(image, dy, CV_32F, smooth, derivative, cv::Point(-1, -1), 0.0,
    cv::BORDER_REPLICATE);
  const double scale = std::max({ cv::norm(dx, cv::NORM_INF), cv::norm(dy, cv::NORM_INF), 1e-30 });
  tfd::detail::DerivativeBuffers buffers;
  double worst = 0.0;
  for (int y0 = 0; y0 < image.rows; y0 += rows)
  {
    const int y1 = std::min(image.rows, y0 + rows);
    cv::Mat bx(y1 - y0, image.cols, image.type()), by(bx.size(), image.type());
    EXPECT_TRUE(tfd::detail::GaussianDerivativeBand(image.ptr<float>(), image.cols, image.rows,
      image.channels(), y0, y1, smooth.ptr<float>(), derivative.ptr<float>(), smooth.rows / 2,
      buffers, bx.ptr<float>(), by.ptr<float>()));
    worst = std::max(worst, cv::norm(bx, dx.rowRange(y0, y1), cv::NORM_INF) / scale);
    worst = std::max(worst, cv::norm(by, dy.rowRange(y0, y1), cv::NORM_INF) / scale);
  }
  return worst;
}
} // namespace

TEST(GaussianDerivatives, AgreeWithOpenCVsSeparableFilter)
{
  if (!tfd::detail::HasGaussianDerivativeBand())
  {
    GTEST_SKIP() << "this processor has no AVX2: the colour field filters with OpenCV";
  }
  cv::RNG rng(5);
  for (const int type : { CV_32FC1, CV_32FC3 })
  {
    for (const cv::Size size : { cv::Size(301, 97), cv::Size(17, 40), cv::Size(5, 3) })
    {
      cv::Mat image(size, type);
      rng.fill(image, cv::RNG::UNIFORM, -1.0, 1.0);
      // Radius 3 (sigma 1, the default), 1 and 5 unrolled, 9 by the general loop.
      for (const double sigma : { 1.0, 0.3, 1.5, 2.9 })
      {
        for (const int rows : { 32, 7 })
        {
          EXPECT_LT(WorstRelativeDifference(image, sigma, rows), 1e-6)
            << size << ", " << image.channels() << " channels, sigma " << sigma << ", bands of "
            << rows;
        }
      }
    }
  }
}

TEST(GaussianDerivatives, ARampHasAUnitSlope)
{
  // A ramp along x of slope 1 (and along y of slope 2 in a second channel) away from the edges.
  if (!tfd::detail::HasGaussianDerivativeBand())
  {
    GTEST_SKIP() << "this processor has no AVX2";
  }
  const int W = 40, H = 30;
  std::vector<float> image(static_cast<std::size_t>(W) * H * 3);
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      float* p = image.data() + (static_cast<std::size_t>(y) * W + x) * 3;
      p[0] = static_cast<float>(x);
      p[1] = 2.0f * y;
      p[2] = 7.0f;
    }
  }
  cv::Mat smooth, derivative;
  tfd::detail::GaussianKernels(1.0, smooth, derivative);
  std::vector<float> dx(image.size()), dy(image.size());
  tfd::detail::DerivativeBuffers buffers;
  ASSERT_TRUE(tfd::detail::GaussianDerivativeBand(image.data(), W, H, 3, 0, H,
    smooth.ptr<float>(), derivative.ptr<float>(), smooth.rows / 2, buffers, dx.data(), dy.data()));
  for (int y = 3; y < H - 3; ++y)
  {
    for (int x = 3; x < W - 3; ++x)
    {
      const std::size_t at = (static_cast<std::size_t>(y) * W + x) * 3;
      EXPECT_NEAR(dx[at], 1.0f, 1e-5);
      EXPECT_NEAR(dy[at], 0.0f, 1e-5);
      EXPECT_NEAR(dx[at + 1], 0.0f, 1e-5);
      EXPECT_NEAR(dy[at + 1], 2.0f, 1e-5);
      EXPECT_NEAR(dx[at + 2], 0.0f, 1e-6);
      EXPECT_NEAR(dy[at + 2], 0.0f, 1e-6);
    }
  }
}

TEST(GaussianDerivatives, StructureBandIsTheStructureTensorOfTheDerivatives)
{
  // xx, xy, yy summed over the channels and e_1 of the band filter's own derivatives, and the
  // band's largest e_1; bands at both edges and inside, one and three channels, widths that are
  // not a multiple of the filter's eight lanes or of its strips.
  if (!tfd::detail::HasGaussianDerivativeBand())
  {
    GTEST_SKIP() << "this processor has no AVX2";
  }
  cv::RNG rng(9);
  for (const int type : { CV_32FC1, CV_32FC3 })
  {
    for (const cv::Size size : { cv::Size(301, 70), cv::Size(13, 9) })
    {
      cv::Mat image(size, type);
      rng.fill(image, cv::RNG::UNIFORM, 0.0, 255.0);
      cv::Mat smooth, derivative;
      tfd::detail::GaussianKernels(1.0, smooth, derivative);
      const int C = image.channels(), W = image.cols;
      tfd::detail::DerivativeBuffers buffers;
      for (int y0 = 0; y0 < image.rows; y0 += 32)
      {
        const int y1 = std::min(image.rows, y0 + 32), n = (y1 - y0) * W;
        std::vector<float> dx(static_cast<std::size_t>(n * C)), dy(dx.size());
        std::vector<float> structure(4 * static_cast<std::size_t>(n));
        ASSERT_TRUE(tfd::detail::GaussianDerivativeBand(image.ptr<float>(), W, image.rows, C, y0,
          y1, smooth.ptr<float>(), derivative.ptr<float>(), 3, buffers, dx.data(), dy.data()));
        const double top = tfd::detail::GaussianStructureBand(image.ptr<float>(), W, image.rows,
          C, y0, y1, smooth.ptr<float>(), derivative.ptr<float>(), 3, buffers, structure.data());
        double largest = 0.0;
        for (int i = 0; i < n; ++i)
        {
          double xx = 0.0, xy = 0.0, yy = 0.0;
          for (int c = 0; c < C; ++c)
          {
            const double u = dx[static_cast<std::size_t>(i * C + c)];
            const double v = dy[static_cast<std::size_t>(i * C + c)];
            xx += u * u;
            xy += u * v;
            yy += v * v;
          }
          const double e1 = 0.5 * ((xx + yy) + std::sqrt((xx - yy) * (xx - yy) + 4.0 * xy * xy));
          const float* s = structure.data() + 4 * i;
          const double scale = 1e-6 * (1.0 + e1);
          EXPECT_NEAR(s[0], xx, scale);
          EXPECT_NEAR(s[1], xy, scale);
          EXPECT_NEAR(s[2], yy, scale);
          EXPECT_NEAR(s[3], e1, scale);
          largest = std::max(largest, static_cast<double>(s[3]));
        }
        EXPECT_EQ(top, largest) << size << ", " << C << " channels, band at " << y0;
      }
      EXPECT_EQ(tfd::detail::GaussianStructureBand(image.ptr<float>(), W, image.rows, 2, 0, 1,
                  smooth.ptr<float>(), derivative.ptr<float>(), 3, buffers, nullptr),
        -1.0); // two channels: not this filter's
    }
  }
}
