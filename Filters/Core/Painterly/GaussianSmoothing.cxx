#include "detail/GaussianSmoothing.h"

#include "Dispatch.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tfd
{
namespace detail
{

namespace
{
// target[i] += weight * source[i], the one loop of both passes: also built for x86-64-v3.
TFD_SIMD_INLINE void AddWeightedBody(
  float* __restrict target, const float* __restrict source, float weight, std::size_t n)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    target[i] += weight * source[i];
  }
}

void AddWeightedBaseline(float* target, const float* source, float weight, std::size_t n)
{
  AddWeightedBody(target, source, weight, n);
}

#if TFD_SIMD_HAVE_V3
TFD_SIMD_V3 void AddWeightedV3(float* target, const float* source, float weight, std::size_t n)
{
  AddWeightedBody(target, source, weight, n);
}
#endif

void AddWeighted(float* target, const float* source, float weight, std::size_t n, bool baseline)
{
#if TFD_SIMD_HAVE_V3
  if (!baseline && simd::UseV3())
  {
    AddWeightedV3(target, source, weight, n);
    return;
  }
#endif
  AddWeightedBaseline(target, source, weight, n);
}

std::vector<float> Weights(double sigma, int radius)
{
  std::vector<double> g(2 * static_cast<std::size_t>(radius) + 1);
  double total = 0.0;
  for (int k = -radius; k <= radius; ++k)
  {
    g[k + radius] = std::exp(-0.5 * (k / sigma) * (k / sigma));
    total += g[k + radius];
  }
  std::vector<float> weights(g.size());
  std::transform(g.begin(), g.end(), weights.begin(),
    [total](double v) { return static_cast<float>(v / total); });
  return weights;
}
} // namespace

Raster<float> GaussianSmoothing(const Raster<float>& in, double sigma, bool baseline)
{
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  const std::vector<float> weights = Weights(sigma, radius);
  const int w = in.width, h = in.height, c = in.channels;
  Raster<float> across(w, h, c), out(w, h, c);
  // Along x: each row reads its own row only, edge-padded so that the taps need no clamps and
  // every tap is one pass over contiguous values (which vectorizes).
  ParallelFor(0, h, [&](std::int64_t begin, std::int64_t end) {
    std::vector<float> padded(static_cast<std::size_t>(w + 2 * radius) * c);
    const std::size_t n = static_cast<std::size_t>(w) * c;
    for (std::int64_t row = begin; row < end; ++row)
    {
      const int y = static_cast<int>(row);
      for (int x = -radius; x < w + radius; ++x)
      {
        const int xs = std::min(w - 1, std::max(0, x));
        for (int ch = 0; ch < c; ++ch)
        {
          padded[static_cast<std::size_t>(x + radius) * c + ch] = in(xs, y, ch);
        }
      }
      float* target = &across.data[across.Index(0, y)];
      std::fill(target, target + n, 0.0f);
      for (int k = 0; k <= 2 * radius; ++k)
      {
        const float* source = padded.data() + static_cast<std::size_t>(k) * c;
        AddWeighted(target, source, weights[k], n, baseline);
      }
    }
  });
  // Along y: a whole output row at a time, one source row after the other (cache friendly).
  ParallelForEach(0, h, [&](std::int64_t row) {
    const int y = static_cast<int>(row);
    float* target = &out.data[out.Index(0, y)];
    const std::size_t n = static_cast<std::size_t>(w) * c;
    std::fill(target, target + n, 0.0f);
    for (int k = -radius; k <= radius; ++k)
    {
      const int ys = std::min(h - 1, std::max(0, y + k));
      AddWeighted(target, &across.data[across.Index(0, ys)], weights[k + radius], n, baseline);
    }
  });
  return out;
}

} // namespace detail
} // namespace tfd
