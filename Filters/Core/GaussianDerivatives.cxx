#include "GaussianDerivatives.h"

#include <immintrin.h>

#include <algorithm>
#include <cstddef>
#include <cstring>

// The filter is compiled for AVX2 by a target pragma and called only where the processor
// reports it. The file is compiled with contraction off, so the lanes and the scalar tail of a
// row round alike.
#if defined(__GNUC__) && defined(__x86_64__)
#define TFD_HAVE_AVX2_DERIVATIVES 1
#else
#define TFD_HAVE_AVX2_DERIVATIVES 0
#endif

namespace tfd
{
namespace detail
{

#if TFD_HAVE_AVX2_DERIVATIVES
namespace
{
#pragma GCC push_options
#pragma GCC target("avx2")

// The largest kernel radius the filter takes (a sigma of 100 pixels has radius 300).
constexpr int MaxRadius = 300;

// For j in [0, n): sym[j] = s[r] S_0[j] + sum_{i=1..r} s[r + i] (S_i[j] + S_-i[j]) and
// anti[j] = sum_{i=1..r} d[r + i] (A_i[j] - A_-i[j]), where S_i = ts[r + i] and A_i = ta[r + i]
// are the inputs shifted by i (along the row, or down the columns). With s symmetric and d
// antisymmetric these are the correlations sum_i s[r + i] S_i and sum_i d[r + i] A_i. R > 0 is
// the radius r fixed at compile time (the loops over the taps unrolled, their pointers and
// weights kept in registers); R = 0 takes it from r <= MaxRadius. Lanes and tail do the same
// operations.
template <int R>
void PairSums(const float* const* ts, const float* const* ta, int r, const float* s,
  const float* d, int n, float* sym, float* anti)
{
  constexpr int Slots = R > 0 ? R : MaxRadius;
  const int q = R > 0 ? R : r;
  // The pointers and weights in locals: the stores below could otherwise alias them.
  const float* S[2 * Slots + 1];
  const float* A[2 * Slots + 1];
  __m256 ws[Slots + 1], wd[Slots + 1];
  for (int i = 0; i <= 2 * q; ++i)
  {
    S[i] = ts[i];
    A[i] = ta[i];
  }
  for (int i = 0; i <= q; ++i)
  {
    ws[i] = _mm256_set1_ps(s[q + i]);
    wd[i] = _mm256_set1_ps(d[q + i]);
  }
  int j = 0;
  for (; j + 8 <= n; j += 8)
  {
    __m256 a = _mm256_mul_ps(ws[0], _mm256_loadu_ps(S[q] + j));
    __m256 b = _mm256_setzero_ps();
    for (int i = 1; i <= q; ++i)
    {
      const __m256 pair =
        _mm256_add_ps(_mm256_loadu_ps(S[q + i] + j), _mm256_loadu_ps(S[q - i] + j));
      const __m256 step =
        _mm256_sub_ps(_mm256_loadu_ps(A[q + i] + j), _mm256_loadu_ps(A[q - i] + j));
      a = _mm256_add_ps(a, _mm256_mul_ps(ws[i], pair));
      b = _mm256_add_ps(b, _mm256_mul_ps(wd[i], step));
    }
    _mm256_storeu_ps(sym + j, a);
    _mm256_storeu_ps(anti + j, b);
  }
  for (; j < n; ++j)
  {
    float a = s[q] * S[q][j], b = 0.0f;
    for (int i = 1; i <= q; ++i)
    {
      a += s[q + i] * (S[q + i][j] + S[q - i][j]);
      b += d[q + i] * (A[q + i][j] - A[q - i][j]);
    }
    sym[j] = a;
    anti[j] = b;
  }
}

using PairSumsFunction = void (*)(const float* const*, const float* const*, int, const float*,
  const float*, int, float*, float*);

PairSumsFunction PairSumsOfRadius(int r)
{
  switch (r)
  {
    case 1: return &PairSums<1>;
    case 2: return &PairSums<2>;
    case 3: return &PairSums<3>;
    case 4: return &PairSums<4>;
    case 5: return &PairSums<5>;
    case 6: return &PairSums<6>;
    default: return &PairSums<0>;
  }
}

// Pixels per strip of columns: a strip's ring of filtered rows stays in the first-level cache.
constexpr int StripPixels = 128;

void Band(const float* image, int width, int height, int channels, int y0, int y1,
  const float* smooth, const float* derivative, int r, DerivativeBuffers& buffers, float* dx,
  float* dy)
{
  const PairSumsFunction pairSums = PairSumsOfRadius(r);
  const std::size_t C = static_cast<std::size_t>(channels);
  const std::size_t n = static_cast<std::size_t>(width) * C;
  const std::size_t margin = static_cast<std::size_t>(r) * C;
  const std::size_t strip = static_cast<std::size_t>(std::min(width, StripPixels)) * C;
  const int k = 2 * r + 1; // rows of the ring: every source row an output row reaches
  buffers.padded.resize(strip + 2 * margin);
  buffers.smooth.resize(static_cast<std::size_t>(k) * strip);
  buffers.derivative.resize(buffers.smooth.size());
  float* padded = buffers.padded.data();
  std::vector<const float*> ts(static_cast<std::size_t>(k)), ta(ts.size());
  const auto slot = [&](int q) { return static_cast<std::size_t>((q - (y0 - r)) % k) * strip; };
  // Strips of columns, each down the whole band.
  for (int x0 = 0; x0 < width; x0 += StripPixels)
  {
    const int x1 = std::min(width, x0 + StripPixels);
    const std::size_t m = static_cast<std::size_t>(x1 - x0) * C;
    for (int q = y0 - r; q < y1 + r; ++q)
    {
      // Source row q (the nearest image row beyond the edges), pixels x0 - r to x1 + r (the
      // nearest image pixel beyond the edges), smoothed and differentiated along the row into
      // the ring.
      const float* row =
        image + static_cast<std::size_t>(std::min(std::max(q, 0), height - 1)) * n;
      const int a = std::max(0, x0 - r), b = std::min(width, x1 + r);
      const float* centre = row + static_cast<std::size_t>(x0) * C; // pixel x0 of the row
      if (a != x0 - r || b != x1 + r)
      {
        // The strip reaches past an edge of the image: a padded copy of its pixels.
        const std::size_t inside = static_cast<std::size_t>(b - a) * C;
        std::memcpy(padded + static_cast<std::size_t>(a - (x0 - r)) * C,
          row + static_cast<std::size_t>(a) * C, inside * sizeof(float));
        for (int x = x0 - r; x < a; ++x)
        {
          std::memcpy(padded + static_cast<std::size_t>(x - (x0 - r)) * C, row, C * sizeof(float));
        }
        for (int x = b; x < x1 + r; ++x)
        {
          std::memcpy(padded + static_cast<std::size_t>(x - (x0 - r)) * C, row + n - C,
            C * sizeof(float));
        }
        centre = padded + margin;
      }
      for (int i = -r; i <= r; ++i)
      {
        ts[static_cast<std::size_t>(i + r)] = centre + static_cast<std::ptrdiff_t>(i) * channels;
      }
      pairSums(ts.data(), ts.data(), r, smooth, derivative, static_cast<int>(m),
        buffers.smooth.data() + slot(q), buffers.derivative.data() + slot(q));
      // Output row y = q - r has all its source rows now: down the columns, dx smooths the
      // x derivatives and dy differentiates the smoothed rows.
      const int y = q - r;
      if (y < y0)
      {
        continue;
      }
      for (int i = -r; i <= r; ++i)
      {
        ts[static_cast<std::size_t>(i + r)] = buffers.derivative.data() + slot(y + i);
        ta[static_cast<std::size_t>(i + r)] = buffers.smooth.data() + slot(y + i);
      }
      const std::size_t out =
        static_cast<std::size_t>(y - y0) * n + static_cast<std::size_t>(x0) * C;
      pairSums(
        ts.data(), ta.data(), r, smooth, derivative, static_cast<int>(m), dx + out, dy + out);
    }
  }
}

#pragma GCC pop_options
} // namespace
#endif

bool HasGaussianDerivativeBand()
{
#if TFD_HAVE_AVX2_DERIVATIVES
  static const bool supported = __builtin_cpu_supports("avx2");
  return supported;
#else
  return false;
#endif
}

bool GaussianDerivativeBand(const float* image, int width, int height, int channels, int y0,
  int y1, const float* smooth, const float* derivative, int radius, DerivativeBuffers& buffers,
  float* dx, float* dy)
{
#if TFD_HAVE_AVX2_DERIVATIVES
  if (!HasGaussianDerivativeBand() || radius < 1 || radius > MaxRadius)
  {
    return false;
  }
  Band(image, width, height, channels, y0, y1, smooth, derivative, radius, buffers, dx, dy);
  return true;
#else
  (void)image, (void)width, (void)height, (void)channels, (void)y0, (void)y1, (void)smooth;
  (void)derivative, (void)radius, (void)buffers, (void)dx, (void)dy;
  return false;
#endif
}

} // namespace detail
} // namespace tfd
