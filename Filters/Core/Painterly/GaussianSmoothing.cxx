#include "detail/GaussianSmoothing.h"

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

Raster<float> GaussianSmoothing(const Raster<float>& in, double sigma)
{
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  const std::vector<float> weights = Weights(sigma, radius);
  const int w = in.width, h = in.height, c = in.channels;
  Raster<float> across(w, h, c), out(w, h, c);
  // Along x: each row reads its own row only.
  ParallelForEach(0, h, [&](std::int64_t row) {
    const int y = static_cast<int>(row);
    for (int x = 0; x < w; ++x)
    {
      for (int ch = 0; ch < c; ++ch)
      {
        float sum = 0.0f;
        for (int k = -radius; k <= radius; ++k)
        {
          const int xs = std::min(w - 1, std::max(0, x + k));
          sum += weights[k + radius] * in(xs, y, ch);
        }
        across(x, y, ch) = sum;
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
      const float* source = &across.data[across.Index(0, ys)];
      const float weight = weights[k + radius];
      for (std::size_t i = 0; i < n; ++i)
      {
        target[i] += weight * source[i];
      }
    }
  });
  return out;
}

} // namespace detail
} // namespace tfd
