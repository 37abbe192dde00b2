#include "detail/LineGradient.h"
#include "Dispatch.h"

#include <immintrin.h>

#include <algorithm>
#include <cstdint>
#include <limits>

// The AVX-512 version is compiled for it by a target pragma and called only where the
// processor reports it; the file is compiled with contraction off, so both versions round alike.
#if defined(__GNUC__) && defined(__x86_64__)
#define TFD_HAVE_AVX512_LINE_ROWS 1
#else
#define TFD_HAVE_AVX512_LINE_ROWS 0
#endif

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

#if TFD_HAVE_AVX512_LINE_ROWS
namespace
{
TFD_TARGET_BEGIN("avx512f")

float LineRowAVX512(const LineRow& row)
{
  const int W = row.width;
  const float *up = row.up, *d = row.d, *down = row.down;
  const __m512i region = _mm512_set1_epi32(row.region);
  const __m512 two = _mm512_set1_ps(2.0f), eighth = _mm512_set1_ps(0.125f);
  const __m512 weak = _mm512_set1_ps(0.25f);
  const __m512 inf = _mm512_set1_ps(std::numeric_limits<float>::infinity());
  // vx0 vy0 vx1 vy1 ...: lanes 0-7 of vx and vy interleaved, then lanes 8-15.
  const __m512i low = _mm512_setr_epi32(0, 16, 1, 17, 2, 18, 3, 19, 4, 20, 5, 21, 6, 22, 7, 23);
  const __m512i high =
    _mm512_setr_epi32(8, 24, 9, 25, 10, 26, 11, 27, 12, 28, 13, 29, 14, 30, 15, 31);
  __m512 top = _mm512_setzero_ps();
  float m = 0.0f;
  int x = 0;
  if (W >= 18)
  {
    if (row.labels[0] == row.region)
    {
      Pixel(row, 0);
      m = std::max(m, d[0]);
    }
    // Sixteen pixels whose neighbours are all inside the row.
    for (x = 1; x + 16 <= W - 1; x += 16)
    {
      const __mmask16 mine = _mm512_cmpeq_epi32_mask(
        _mm512_loadu_si512(row.labels + x), region);
      if (!mine)
      {
        continue;
      }
      const __m512 c = _mm512_loadu_ps(d + x);
      const __m512 vx = _mm512_mul_ps(eighth,
        _mm512_add_ps(_mm512_add_ps(_mm512_sub_ps(_mm512_loadu_ps(up + x + 1),
                                      _mm512_loadu_ps(up + x - 1)),
                        _mm512_mul_ps(two,
                          _mm512_sub_ps(_mm512_loadu_ps(d + x + 1), _mm512_loadu_ps(d + x - 1)))),
          _mm512_sub_ps(_mm512_loadu_ps(down + x + 1), _mm512_loadu_ps(down + x - 1))));
      const __m512 vy = _mm512_mul_ps(eighth,
        _mm512_add_ps(_mm512_add_ps(_mm512_sub_ps(_mm512_loadu_ps(down + x - 1),
                                      _mm512_loadu_ps(up + x - 1)),
                        _mm512_mul_ps(two,
                          _mm512_sub_ps(_mm512_loadu_ps(down + x), _mm512_loadu_ps(up + x)))),
          _mm512_sub_ps(_mm512_loadu_ps(down + x + 1), _mm512_loadu_ps(up + x + 1))));
      _mm512_mask_storeu_ps(row.distance + x, mine, c);
      top = _mm512_mask_max_ps(top, mine, top, c);
      // The pairs' mask: each pixel's bit twice.
      std::uint32_t pairs = 0;
      for (int j = 0; j < 16; ++j)
      {
        pairs |= ((static_cast<std::uint32_t>(mine) >> j) & 1u) * (3u << (2 * j));
      }
      _mm512_mask_storeu_ps(row.direction + 2 * x, static_cast<__mmask16>(pairs),
        _mm512_permutex2var_ps(vx, low, vy));
      _mm512_mask_storeu_ps(row.direction + 2 * x + 16, static_cast<__mmask16>(pairs >> 16),
        _mm512_permutex2var_ps(vx, high, vy));
      // A weak gradient within the band: those pixels again, one at a time.
      const __mmask16 redo = _mm512_mask_cmp_ps_mask(mine,
        _mm512_add_ps(_mm512_mul_ps(vx, vx), _mm512_mul_ps(vy, vy)), weak, _CMP_LT_OQ) &
        _mm512_cmp_ps_mask(_mm512_loadu_ps(row.near2 + x), inf, _CMP_LT_OQ);
      for (int j = 0; redo && j < 16; ++j)
      {
        if ((redo >> j) & 1)
        {
          Pixel(row, x + j);
        }
      }
    }
  }
  for (; x < W; ++x)
  {
    if (row.labels[x] == row.region)
    {
      Pixel(row, x);
      m = std::max(m, d[x]);
    }
  }
  return std::max(m, _mm512_reduce_max_ps(top));
}

TFD_TARGET_END
} // namespace
#endif

LineRowFunction LineRow16()
{
#if TFD_HAVE_AVX512_LINE_ROWS
  return HasAvx512() ? &LineRowAVX512 : nullptr;
#else
  return nullptr;
#endif
}

LineRowFunction LineRowWidest()
{
  const LineRowFunction wide = LineRow16();
  return wide ? wide : &LineRowPixels;
}

} // namespace detail
} // namespace tfd
