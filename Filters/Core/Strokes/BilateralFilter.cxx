#include "detail/BilateralFilter.h"

#include "Dispatch.h"
#include "Error.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace tfd
{
namespace detail
{

BilateralWeights MakeBilateralWeights(int diameter, double sigmaColor, double sigmaSpace)
{
  if (diameter < 1 || diameter > 31)
  {
    throw Error("the bilateral diameter must be 1 to 31 pixels, got " + std::to_string(diameter));
  }
  if (!(sigmaColor > 0.0 && sigmaSpace > 0.0 && std::isfinite(sigmaColor) &&
        std::isfinite(sigmaSpace)))
  {
    throw Error("the bilateral sigmas must be positive numbers");
  }
  BilateralWeights w;
  w.radius = std::max(diameter / 2, 1);
  const int r = w.radius;
  const double space = -0.5 / (sigmaSpace * sigmaSpace);
  const double color = -0.5 / (sigmaColor * sigmaColor);
  for (int dy = -r; dy <= r; ++dy)
  {
    for (int dx = -r; dx <= r; ++dx)
    {
      const int r2 = dx * dx + dy * dy;
      if (r2 <= r * r)
      {
        w.dx.push_back(dx);
        w.dy.push_back(dy);
        w.space.push_back(static_cast<float>(std::exp(space * r2)));
      }
    }
  }
  for (int c = 0; c < 256; ++c)
  {
    w.color[c] = static_cast<float>(std::exp(color * c * c));
  }
  return w;
}

void ClampedGreyLevels(const float* grey, int w, int h, int x0, int y0, int width, int height,
  int radius, std::vector<std::uint8_t>& levels)
{
  const int pw = width + 2 * radius, ph = height + 2 * radius;
  levels.resize(static_cast<std::size_t>(pw) * static_cast<std::size_t>(ph) + LevelSlack);
  const int left = x0 - radius;
  const bool inside = left >= 0 && left + pw <= w; // no column clamped
  for (int j = 0; j < ph; ++j)
  {
    const float* row = grey + static_cast<std::size_t>(std::clamp(y0 - radius + j, 0, h - 1)) *
        static_cast<std::size_t>(w);
    std::uint8_t* out = levels.data() + static_cast<std::size_t>(j) * pw;
    if (inside)
    {
      const float* in = row + left;
      for (int i = 0; i < pw; ++i)
      {
        out[i] = static_cast<std::uint8_t>(static_cast<std::int32_t>(in[i] + 0.5f));
      }
      continue;
    }
    for (int i = 0; i < pw; ++i)
    {
      out[i] = static_cast<std::uint8_t>(
        static_cast<std::int32_t>(row[std::clamp(left + i, 0, w - 1)] + 0.5f));
    }
  }
}

namespace
{
// One tap's weighted levels added to a run of n pixels. The pointers are restrict: levels are
// bytes, which the language lets alias anything, and the loop vectorizes only when they cannot.
TFD_SIMD_INLINE void AddTap(const std::uint8_t* __restrict centre,
  const std::uint8_t* __restrict tap, const float* __restrict color, float space,
  float* __restrict sum, float* __restrict wsum, int n)
{
  for (int x = 0; x < n; ++x)
  {
    const std::int32_t v = centre[x], t = tap[x];
    const float wk = space * color[std::abs(v - t)];
    sum[x] = sum[x] + static_cast<float>(t) * wk;
    wsum[x] = wsum[x] + wk;
  }
}

// The filter written as loops over a run of a row's pixels for each tap (the taps in
// order, so every pixel's sums are the same as a pixel-at-a-time loop's), which the compiler
// vectorizes; the colour weights are a table look-up, a gather where the target has one.
TFD_SIMD_INLINE void BlockBody(const BilateralWeights& weights, const std::uint8_t* levels,
  int width, int height, float* out, std::size_t outStride)
{
  constexpr int Run = 64;
  const int r = weights.radius;
  const std::ptrdiff_t pw = width + 2 * r;
  const std::size_t taps = weights.space.size();
  const float* color = weights.color;
  for (int y = 0; y < height; ++y)
  {
    const std::uint8_t* centre = levels + (y + r) * pw + r;
    float* row = out + static_cast<std::size_t>(y) * outStride;
    for (int x0 = 0; x0 < width; x0 += Run)
    {
      const int n = std::min(Run, width - x0);
      const std::uint8_t* c = centre + x0;
      float sum[Run], wsum[Run];
      std::fill(sum, sum + n, 0.0f);
      std::fill(wsum, wsum + n, 0.0f);
      for (std::size_t k = 0; k < taps; ++k)
      {
        AddTap(c, c + weights.dy[k] * pw + weights.dx[k], color, weights.space[k], sum, wsum, n);
      }
      for (int x = 0; x < n; ++x)
      {
        row[x0 + x] = static_cast<float>(std::lrint(sum[x] / wsum[x]));
      }
    }
  }
}

void BlockBaseline(const BilateralWeights& weights, const std::uint8_t* levels, int width,
  int height, float* out, std::size_t outStride)
{
  BlockBody(weights, levels, width, height, out, outStride);
}

#if TFD_SIMD_HAVE_V3
TFD_SIMD_V3 void BlockV3(const BilateralWeights& weights, const std::uint8_t* levels, int width,
  int height, float* out, std::size_t outStride)
{
  BlockBody(weights, levels, width, height, out, outStride);
}
#endif
} // namespace

void BilateralBlock(const BilateralWeights& weights, const std::uint8_t* levels, int width,
  int height, float* out, std::size_t outStride, bool baseline)
{
#if TFD_SIMD_HAVE_V3
  if (!baseline && simd::UseV3())
  {
    BlockV3(weights, levels, width, height, out, outStride);
    return;
  }
#endif
  (void)baseline;
  BlockBaseline(weights, levels, width, height, out, outStride);
}

} // namespace detail
} // namespace tfd
