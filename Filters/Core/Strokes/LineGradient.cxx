#include "detail/LineGradient.h"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace tfd
{
namespace detail
{

namespace
{
// Pixel x of the row (its Sobel neighbours replicated at the row's ends).
inline void Pixel(const LineRow& row, int x)
{
  const int l = x > 0 ? x - 1 : x, r = x < row.width - 1 ? x + 1 : x;
  const float *up = row.up, *d = row.d, *down = row.down;
  float vx = 0.125f * ((up[r] - up[l]) + 2.0f * (d[r] - d[l]) + (down[r] - down[l]));
  float vy = 0.125f * ((down[l] - up[l]) + 2.0f * (down[x] - up[x]) + (down[r] - up[r]));
  if (vx * vx + vy * vy < 0.25f && row.near2[x] < std::numeric_limits<float>::infinity())
  {
    const float* n = row.normals + static_cast<std::ptrdiff_t>(row.nearest[x]) * row.normalStride;
    vx = n[0];
    vy = n[1];
  }
  row.distance[x] = d[x];
  row.direction[2 * x] = vx;
  row.direction[2 * x + 1] = vy;
}
} // namespace

float LineRowPixels(const LineRow& row)
{
  float m = 0.0f;
  for (int x = 0; x < row.width; ++x)
  {
    if (row.labels[x] == row.region)
    {
      Pixel(row, x);
      m = std::max(m, row.d[x]);
    }
  }
  return m;
}

} // namespace detail
} // namespace tfd
