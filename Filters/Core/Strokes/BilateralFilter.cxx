#include "detail/BilateralFilter.h"

#include "Dispatch.h"
#include "Error.h"

#include <algorithm>
#include <cmath>
#include <string>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
// The AVX-512 version is compiled for it by a target pragma and called only where the processor
// reports it; the file is compiled with contraction off, so both versions round alike.
#define TFD_HAVE_AVX512_BILATERAL 1
#else
#define TFD_HAVE_AVX512_BILATERAL 0
#endif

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

void BilateralBlockPixels(const BilateralWeights& weights, const std::uint8_t* levels, int width,
  int height, float* out, std::size_t outStride)
{
  const int r = weights.radius;
  const std::ptrdiff_t pw = width + 2 * r;
  const std::size_t taps = weights.space.size();
  for (int y = 0; y < height; ++y)
  {
    const std::uint8_t* centre = levels + (y + r) * pw + r;
    float* row = out + static_cast<std::size_t>(y) * outStride;
    for (int x = 0; x < width; ++x)
    {
      const std::int32_t v = centre[x];
      float sum = 0.0f, wsum = 0.0f;
      for (std::size_t k = 0; k < taps; ++k)
      {
        const std::int32_t n = centre[x + weights.dy[k] * pw + weights.dx[k]];
        const float wk = weights.space[k] * weights.color[std::abs(n - v)];
        sum = sum + static_cast<float>(n) * wk;
        wsum = wsum + wk;
      }
      row[x] = static_cast<float>(std::lrint(sum / wsum));
    }
  }
}

#if TFD_HAVE_AVX512_BILATERAL
namespace
{
TFD_TARGET_BEGIN("avx512f")

// The colour weights of the lanes' differences c = 0..255 (two vectors of them) from the table
// held in 16 registers: a two-table permute picks among 32 entries by c's low five bits, and c's
// bits 5, 6 and 7 pick among the eight permutes. Differences below 32, the common case away
// from edges, need one permute, below 64 two.
inline void ColorWeights(const __m512 (&table)[16], __m512i c0, __m512i c1, __m512& w0, __m512& w1)
{
  const __m512i five = _mm512_set1_epi32(32), six = _mm512_set1_epi32(64);
  const __m512i seven = _mm512_set1_epi32(128);
  const __m512i high = _mm512_or_si512(c0, c1);
  if (_mm512_test_epi32_mask(high, _mm512_set1_epi32(~31)) == 0)
  {
    w0 = _mm512_permutex2var_ps(table[0], c0, table[1]);
    w1 = _mm512_permutex2var_ps(table[0], c1, table[1]);
    return;
  }
  const __m512i cs[2] = { c0, c1 };
  __m512 ws[2];
  const bool below64 = _mm512_test_epi32_mask(high, _mm512_set1_epi32(~63)) == 0;
  for (int v = 0; v < 2; ++v)
  {
    const __m512i c = cs[v];
    const __mmask16 b5 = _mm512_test_epi32_mask(c, five);
    if (below64)
    {
      ws[v] = _mm512_mask_blend_ps(b5, _mm512_permutex2var_ps(table[0], c, table[1]),
        _mm512_permutex2var_ps(table[2], c, table[3]));
      continue;
    }
    __m512 q[4];
    for (int k = 0; k < 4; ++k)
    {
      q[k] = _mm512_mask_blend_ps(b5, _mm512_permutex2var_ps(table[4 * k], c, table[4 * k + 1]),
        _mm512_permutex2var_ps(table[4 * k + 2], c, table[4 * k + 3]));
    }
    const __mmask16 b6 = _mm512_test_epi32_mask(c, six);
    const __mmask16 b7 = _mm512_test_epi32_mask(c, seven);
    ws[v] = _mm512_mask_blend_ps(b7, _mm512_mask_blend_ps(b6, q[0], q[1]),
      _mm512_mask_blend_ps(b6, q[2], q[3]));
  }
  w0 = ws[0];
  w1 = ws[1];
}

inline __m512i Load16(const std::uint8_t* p)
{
  return _mm512_cvtepu8_epi32(_mm_loadu_si128(reinterpret_cast<const __m128i*>(p)));
}

inline __mmask16 Lanes(int left)
{
  return left >= 16 ? __mmask16(0xffff) : left <= 0 ? __mmask16(0) : __mmask16((1u << left) - 1u);
}

// `count` consecutive outputs, out[t] from the levels at centre[t + dy pw + dx], two vectors of
// sixteen at a time, each summed in the taps' order: the two chains of sums run side by side.
// Sixteen levels a load: beyond the last output they are the following levels or the slack,
// used in lanes that are not stored.
void Run(const BilateralWeights& weights, const __m512 (&table)[16], const std::uint8_t* centre,
  int count, std::ptrdiff_t pw, float* out)
{
  const int taps = static_cast<int>(weights.space.size());
  for (int t = 0; t < count; t += 32)
  {
    const __mmask16 m0 = Lanes(count - t), m1 = Lanes(count - t - 16);
    const __m512i v0 = Load16(centre + t), v1 = Load16(centre + t + 16);
    __m512 sum0 = _mm512_setzero_ps(), wsum0 = _mm512_setzero_ps();
    __m512 sum1 = _mm512_setzero_ps(), wsum1 = _mm512_setzero_ps();
    for (int k = 0; k < taps; ++k)
    {
      const std::uint8_t* tap = centre + t + weights.dy[k] * pw + weights.dx[k];
      const __m512i n0 = Load16(tap), n1 = Load16(tap + 16);
      __m512 c0, c1;
      ColorWeights(table, _mm512_abs_epi32(_mm512_sub_epi32(n0, v0)),
        _mm512_abs_epi32(_mm512_sub_epi32(n1, v1)), c0, c1);
      const __m512 space = _mm512_set1_ps(weights.space[k]);
      const __m512 w0 = _mm512_mul_ps(space, c0), w1 = _mm512_mul_ps(space, c1);
      sum0 = _mm512_add_ps(sum0, _mm512_mul_ps(_mm512_cvtepi32_ps(n0), w0));
      sum1 = _mm512_add_ps(sum1, _mm512_mul_ps(_mm512_cvtepi32_ps(n1), w1));
      wsum0 = _mm512_add_ps(wsum0, w0);
      wsum1 = _mm512_add_ps(wsum1, w1);
    }
    // Rounded to the nearest level, ties to even, as lrint does in the default rounding mode.
    _mm512_mask_storeu_ps(out + t, m0,
      _mm512_cvtepi32_ps(_mm512_cvtps_epi32(_mm512_maskz_div_ps(m0, sum0, wsum0))));
    _mm512_mask_storeu_ps(out + t + 16, m1,
      _mm512_cvtepi32_ps(_mm512_cvtps_epi32(_mm512_maskz_div_ps(m1, sum1, wsum1))));
  }
}

// Wide blocks row by row; narrow ones (a tile's) in bands of rows taken as one run of the padded
// width, the 2r values between two rows' pixels computed and dropped, so that the lanes stay
// full rather than a row's last vector being mostly empty.
void BilateralBlockAVX512(const BilateralWeights& weights, const std::uint8_t* levels, int width,
  int height, float* out, std::size_t outStride)
{
  const int r = weights.radius;
  const std::ptrdiff_t pw = width + 2 * r;
  __m512 table[16];
  for (int k = 0; k < 16; ++k)
  {
    table[k] = _mm512_loadu_ps(weights.color + 16 * k);
  }
  const std::uint8_t* first = levels + r * pw + r; // pixel (0, 0)
  constexpr int Buffer = 4096;
  if (width >= 256 || 2 * pw > Buffer)
  {
    for (int y = 0; y < height; ++y)
    {
      Run(weights, table, first + y * pw, width, pw, out + static_cast<std::size_t>(y) * outStride);
    }
    return;
  }
  alignas(64) float band[Buffer];
  const int rows = static_cast<int>(Buffer / pw);
  for (int y0 = 0; y0 < height; y0 += rows)
  {
    const int n = std::min(rows, height - y0);
    Run(weights, table, first + y0 * pw, static_cast<int>((n - 1) * pw + width), pw, band);
    for (int y = 0; y < n; ++y)
    {
      std::copy(band + y * pw, band + y * pw + width,
        out + static_cast<std::size_t>(y0 + y) * outStride);
    }
  }
}

TFD_TARGET_END
} // namespace
#endif

BilateralBlockFunction BilateralBlock16()
{
#if TFD_HAVE_AVX512_BILATERAL
  return HasAvx512() ? &BilateralBlockAVX512 : nullptr;
#else
  return nullptr;
#endif
}

BilateralBlockFunction BilateralBlockWidest()
{
  const BilateralBlockFunction wide = BilateralBlock16();
  return wide ? wide : &BilateralBlockPixels;
}

} // namespace detail
} // namespace tfd
