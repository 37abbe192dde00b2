#include "detail/GaussianDerivatives.h"
#include "Dispatch.h"

#include <immintrin.h>

#include <algorithm>
#include <cstddef>
#include <cmath>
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
TFD_TARGET_BEGIN("avx2")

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

// Band's output when the caller wants the derivatives: straight into its rows.
struct DerivativeOutput
{
  float* dx;
  float* dy;
  std::size_t n, channels;
  int y0;
  float* X(int y, int x0) { return dx + At(y, x0); }
  float* Y(int y, int x0) { return dy + At(y, x0); }
  void Row(int, int, int, const float*, const float*) {}
  std::size_t At(int y, int x0) const
  {
    return static_cast<std::size_t>(y - y0) * n + static_cast<std::size_t>(x0) * channels;
  }
};

// e_1 of the structure tensor, the same operations for lanes and single values.
inline __m256 MajorEigenvalue8(__m256 xx, __m256 xy, __m256 yy)
{
  const __m256 d = _mm256_sub_ps(xx, yy);
  const __m256 root = _mm256_sqrt_ps(_mm256_add_ps(
    _mm256_mul_ps(d, d), _mm256_mul_ps(_mm256_mul_ps(_mm256_set1_ps(4.0f), xy), xy)));
  return _mm256_mul_ps(_mm256_set1_ps(0.5f), _mm256_add_ps(_mm256_add_ps(xx, yy), root));
}

inline float MajorEigenvalue1(float xx, float xy, float yy)
{
  const float d = xx - yy;
  return 0.5f * ((xx + yy) + std::sqrt(d * d + 4.0f * xy * xy));
}

// Band's output when the caller wants the structure tensor: each strip row's derivatives stay
// in two small buffers, and their structure tensors go out four floats per pixel.
struct StructureOutput
{
  float* structure;
  std::size_t width;
  int channels, y0;
  std::vector<float>& dx;
  std::vector<float>& dy;
  __m256 top = _mm256_setzero_ps();
  float topOne = 0.0f;
  float* X(int, int) { return dx.data(); }
  float* Y(int, int) { return dy.data(); }
  void Row(int y, int x0, int pixels, const float* gx, const float* gy)
  {
    float* out = structure +
      4 * (static_cast<std::size_t>(y - y0) * width + static_cast<std::size_t>(x0));
    int x = 0;
    for (; x + 8 <= pixels; x += 8)
    {
      __m256 xx, xy, yy;
      if (channels == 3)
      {
        __m256 u[3], v[3];
        Deinterleave3(gx + 3 * x, u);
        Deinterleave3(gy + 3 * x, v);
        xx = _mm256_mul_ps(u[0], u[0]);
        xy = _mm256_mul_ps(u[0], v[0]);
        yy = _mm256_mul_ps(v[0], v[0]);
        for (int c = 1; c < 3; ++c)
        {
          xx = _mm256_add_ps(xx, _mm256_mul_ps(u[c], u[c]));
          xy = _mm256_add_ps(xy, _mm256_mul_ps(u[c], v[c]));
          yy = _mm256_add_ps(yy, _mm256_mul_ps(v[c], v[c]));
        }
      }
      else
      {
        const __m256 u = _mm256_loadu_ps(gx + x), v = _mm256_loadu_ps(gy + x);
        xx = _mm256_mul_ps(u, u);
        xy = _mm256_mul_ps(u, v);
        yy = _mm256_mul_ps(v, v);
      }
      const __m256 e1 = MajorEigenvalue8(xx, xy, yy);
      top = _mm256_max_ps(top, e1);
      // (xx, xy, yy, e1) of eight pixels into 32 floats.
      const __m256 t0 = _mm256_unpacklo_ps(xx, xy), t1 = _mm256_unpackhi_ps(xx, xy);
      const __m256 t2 = _mm256_unpacklo_ps(yy, e1), t3 = _mm256_unpackhi_ps(yy, e1);
      const __m256 p0 = _mm256_shuffle_ps(t0, t2, 0x44), p1 = _mm256_shuffle_ps(t0, t2, 0xEE);
      const __m256 p2 = _mm256_shuffle_ps(t1, t3, 0x44), p3 = _mm256_shuffle_ps(t1, t3, 0xEE);
      float* o = out + 4 * static_cast<std::ptrdiff_t>(x);
      _mm256_storeu_ps(o, _mm256_permute2f128_ps(p0, p1, 0x20));
      _mm256_storeu_ps(o + 8, _mm256_permute2f128_ps(p2, p3, 0x20));
      _mm256_storeu_ps(o + 16, _mm256_permute2f128_ps(p0, p1, 0x31));
      _mm256_storeu_ps(o + 24, _mm256_permute2f128_ps(p2, p3, 0x31));
    }
    for (; x < pixels; ++x)
    {
      const float* u = gx + static_cast<std::ptrdiff_t>(x) * channels;
      const float* v = gy + static_cast<std::ptrdiff_t>(x) * channels;
      float xx = u[0] * u[0], xy = u[0] * v[0], yy = v[0] * v[0];
      for (int c = 1; c < channels; ++c)
      {
        xx += u[c] * u[c];
        xy += u[c] * v[c];
        yy += v[c] * v[c];
      }
      float* o = out + 4 * static_cast<std::ptrdiff_t>(x);
      o[0] = xx;
      o[1] = xy;
      o[2] = yy;
      o[3] = MajorEigenvalue1(xx, xy, yy);
      topOne = std::max(topOne, o[3]);
    }
  }
  // Eight pixels of three interleaved channels into one vector per channel.
  static void Deinterleave3(const float* p, __m256 out[3])
  {
    const __m256 a = _mm256_loadu_ps(p), b = _mm256_loadu_ps(p + 8), c = _mm256_loadu_ps(p + 16);
    const __m256 c0 = _mm256_blend_ps(_mm256_blend_ps(a, b, 0x92), c, 0x24);
    const __m256 c1 = _mm256_blend_ps(_mm256_blend_ps(a, b, 0x24), c, 0x49);
    const __m256 c2 = _mm256_blend_ps(_mm256_blend_ps(a, b, 0x49), c, 0x92);
    out[0] = _mm256_permutevar8x32_ps(c0, _mm256_setr_epi32(0, 3, 6, 1, 4, 7, 2, 5));
    out[1] = _mm256_permutevar8x32_ps(c1, _mm256_setr_epi32(1, 4, 7, 2, 5, 0, 3, 6));
    out[2] = _mm256_permutevar8x32_ps(c2, _mm256_setr_epi32(2, 5, 0, 3, 6, 1, 4, 7));
  }
  float Top() const
  {
    alignas(32) float lanes[8];
    _mm256_store_ps(lanes, top);
    return std::max(topOne, *std::max_element(lanes, lanes + 8));
  }
};

template <typename Output>
void Band(const float* image, int width, int height, int channels, int y0, int y1,
  const float* smooth, const float* derivative, int r, DerivativeBuffers& buffers, Output& output)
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
      float* dx = output.X(y, x0);
      float* dy = output.Y(y, x0);
      pairSums(ts.data(), ta.data(), r, smooth, derivative, static_cast<int>(m), dx, dy);
      output.Row(y, x0, x1 - x0, dx, dy);
    }
  }
}

float StructureBand(const float* image, int width, int height, int channels, int y0, int y1,
  const float* smooth, const float* derivative, int radius, DerivativeBuffers& buffers,
  float* structure)
{
  const std::size_t strip = static_cast<std::size_t>(std::min(width, StripPixels)) * channels;
  buffers.stripDx.resize(strip);
  buffers.stripDy.resize(strip);
  StructureOutput rows{ structure, static_cast<std::size_t>(width), channels, y0, buffers.stripDx,
    buffers.stripDy };
  Band(image, width, height, channels, y0, y1, smooth, derivative, radius, buffers, rows);
  return rows.Top();
}

TFD_TARGET_END
} // namespace
#endif

bool HasGaussianDerivativeBand()
{
#if TFD_HAVE_AVX2_DERIVATIVES
  return HasAvx2();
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
  DerivativeOutput rows{ dx, dy, static_cast<std::size_t>(width) * static_cast<std::size_t>(channels),
    static_cast<std::size_t>(channels), y0 };
  Band(image, width, height, channels, y0, y1, smooth, derivative, radius, buffers, rows);
  return true;
#else
  (void)image, (void)width, (void)height, (void)channels, (void)y0, (void)y1, (void)smooth;
  (void)derivative, (void)radius, (void)buffers, (void)dx, (void)dy;
  return false;
#endif
}

double GaussianStructureBand(const float* image, int width, int height, int channels, int y0,
  int y1, const float* smooth, const float* derivative, int radius, DerivativeBuffers& buffers,
  float* structure)
{
#if TFD_HAVE_AVX2_DERIVATIVES
  if (!HasGaussianDerivativeBand() || radius < 1 || radius > MaxRadius ||
    (channels != 1 && channels != 3))
  {
    return -1.0;
  }
  return StructureBand(image, width, height, channels, y0, y1, smooth, derivative, radius,
    buffers, structure);
#else
  (void)image, (void)width, (void)height, (void)channels, (void)y0, (void)y1, (void)smooth;
  (void)derivative, (void)radius, (void)buffers, (void)structure;
  return -1.0;
#endif
}

} // namespace detail
} // namespace tfd
