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
// target[i] += weight * (a[i] + b[i]): the two taps at +-k of both passes at once (the weights
// are symmetric), the one loop of the blur; also built for x86-64-v3 (simd/Dispatch.h).
TFD_SIMD_INLINE void AddPairBody(float* __restrict target, const float* __restrict a,
  const float* __restrict b, float weight, std::size_t n)
{
  for (std::size_t i = 0; i < n; ++i)
  {
    target[i] += weight * (a[i] + b[i]);
  }
}

void AddPairBaseline(
  float* target, const float* a, const float* b, float weight, std::size_t n)
{
  AddPairBody(target, a, b, weight, n);
}

#if TFD_SIMD_HAVE_V3
TFD_SIMD_V3 void AddPairV3(
  float* target, const float* a, const float* b, float weight, std::size_t n)
{
  AddPairBody(target, a, b, weight, n);
}
#endif

void AddPair(float* target, const float* a, const float* b, float weight, std::size_t n,
  bool baseline)
{
#if TFD_SIMD_HAVE_V3
  if (!baseline && simd::UseV3())
  {
    AddPairV3(target, a, b, weight, n);
    return;
  }
#endif
  AddPairBaseline(target, a, b, weight, n);
}

// The centre tap, then the pairs outwards: target = w0 source(0) + sum_k wk (source(-k) +
// source(k)), with source(k) the values k taps away.
template <typename Source>
void Taps(float* target, std::size_t n, const std::vector<float>& weights, int radius,
  Source source, bool baseline)
{
  const float* centre = source(0);
  const float w0 = weights[radius];
  for (std::size_t i = 0; i < n; ++i)
  {
    target[i] = w0 * centre[i];
  }
  for (int k = 1; k <= radius; ++k)
  {
    AddPair(target, source(-k), source(k), weights[radius + k], n, baseline);
  }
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
  // every pair of taps is one pass over contiguous values (which vectorizes).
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
      const auto tap = [&](int k) {
        return padded.data() + static_cast<std::size_t>(radius + k) * c;
      };
      Taps(&across.data[across.Index(0, y)], n, weights, radius, tap, baseline);
    }
  });
  // Along y: a whole output row at a time, one source row after the other (cache friendly).
  ParallelForEach(0, h, [&](std::int64_t row) {
    const int y = static_cast<int>(row);
    const std::size_t n = static_cast<std::size_t>(w) * c;
    const auto tap = [&](int k) {
      return &across.data[across.Index(0, std::min(h - 1, std::max(0, y + k)))];
    };
    Taps(&out.data[out.Index(0, y)], n, weights, radius, tap, baseline);
  });
  return out;
}

} // namespace detail
} // namespace tfd
