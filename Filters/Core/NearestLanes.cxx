#include "NearestLanes.h"

#include <immintrin.h>

#include <limits>

// The eight-lane kernel is compiled for AVX2 by a function attribute and called only where the
// processor reports it, so the rest of the library stays plain x86-64. Without FMA in the target
// the compiler cannot fuse a product and a sum, so both widths round the same way.
#if defined(__GNUC__) && defined(__x86_64__)
#define TFD_HAVE_AVX2_KERNEL 1
#define TFD_AVX2 __attribute__((target("avx2")))
#else
#define TFD_HAVE_AVX2_KERNEL 0
#endif

namespace tfd
{

namespace
{
// e^x for x <= 0: x = n ln 2 + r with |r| <= ln 2 / 2, e^r by a degree-7 polynomial of minimal
// relative error, 2^n from the exponent bits; x is clamped at -87 so 2^n stays normal.
constexpr float ExpLow = -87.0f, Log2E = 1.44269504f, Ln2High = 0.693359375f,
                Ln2Low = -2.12194440e-4f;
constexpr float ExpP[6] = { 1.9875691500e-4f, 1.3981999507e-3f, 8.3334519073e-3f,
  4.1665795894e-2f, 1.6666665459e-1f, 5.0000001201e-1f };

inline __m128 Exp4(__m128 x)
{
  x = _mm_max_ps(x, _mm_set1_ps(ExpLow));
  const __m128i n = _mm_cvtps_epi32(_mm_mul_ps(x, _mm_set1_ps(Log2E)));
  const __m128 nf = _mm_cvtepi32_ps(n);
  const __m128 r = _mm_sub_ps(
    _mm_sub_ps(x, _mm_mul_ps(nf, _mm_set1_ps(Ln2High))), _mm_mul_ps(nf, _mm_set1_ps(Ln2Low)));
  __m128 p = _mm_set1_ps(ExpP[0]);
  for (int i = 1; i < 6; ++i)
  {
    p = _mm_add_ps(_mm_mul_ps(p, r), _mm_set1_ps(ExpP[i]));
  }
  p = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_mul_ps(p, r), r), r), _mm_set1_ps(1.0f));
  const __m128i bits = _mm_slli_epi32(_mm_add_epi32(n, _mm_set1_epi32(127)), 23);
  return _mm_mul_ps(p, _mm_castsi128_ps(bits));
}

inline __m128 Select4(__m128 m, __m128 a, __m128 b)
{
  return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b));
}

#if TFD_HAVE_AVX2_KERNEL
TFD_AVX2 inline __m256 Exp8(__m256 x)
{
  x = _mm256_max_ps(x, _mm256_set1_ps(ExpLow));
  const __m256i n = _mm256_cvtps_epi32(_mm256_mul_ps(x, _mm256_set1_ps(Log2E)));
  const __m256 nf = _mm256_cvtepi32_ps(n);
  const __m256 r = _mm256_sub_ps(_mm256_sub_ps(x, _mm256_mul_ps(nf, _mm256_set1_ps(Ln2High))),
    _mm256_mul_ps(nf, _mm256_set1_ps(Ln2Low)));
  __m256 p = _mm256_set1_ps(ExpP[0]);
  for (int i = 1; i < 6; ++i)
  {
    p = _mm256_add_ps(_mm256_mul_ps(p, r), _mm256_set1_ps(ExpP[i]));
  }
  p = _mm256_add_ps(
    _mm256_add_ps(_mm256_mul_ps(_mm256_mul_ps(p, r), r), r), _mm256_set1_ps(1.0f));
  const __m256i bits = _mm256_slli_epi32(_mm256_add_epi32(n, _mm256_set1_epi32(127)), 23);
  return _mm256_mul_ps(p, _mm256_castsi256_ps(bits));
}

TFD_AVX2 void FiveNearestBasisAVX2(const float* ex, const float* ey2, int nc, float first,
  float invLength, int* rank, float* nearest, float* basis)
{
  const __m256 lane = _mm256_add_ps(
    _mm256_set1_ps(first), _mm256_setr_ps(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f));
  const __m256 inf = _mm256_set1_ps(std::numeric_limits<float>::infinity());
  __m256 t[5] = { inf, inf, inf, inf, inf };
  __m256 k[5] = { _mm256_setzero_ps(), _mm256_setzero_ps(), _mm256_setzero_ps(),
    _mm256_setzero_ps(), _mm256_setzero_ps() };
  for (int i = 0; i < nc; ++i)
  {
    const __m256 dx = _mm256_sub_ps(_mm256_set1_ps(ex[i]), lane);
    __m256 d = _mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_set1_ps(ey2[i]));
    if (!_mm256_movemask_ps(_mm256_cmp_ps(d, t[4], _CMP_LT_OQ)))
    {
      continue; // beyond every lane's fifth (the ranks are sorted): no stage would change
    }
    __m256 c = _mm256_set1_ps(static_cast<float>(i));
    for (int s = 0; s < 5; ++s)
    {
      const __m256 m = _mm256_cmp_ps(d, t[s], _CMP_LT_OQ);
      const __m256 nt = _mm256_blendv_ps(t[s], d, m), nk = _mm256_blendv_ps(k[s], c, m);
      d = _mm256_blendv_ps(d, t[s], m);
      c = _mm256_blendv_ps(c, k[s], m);
      t[s] = nt;
      k[s] = nk;
    }
  }
  for (int s = 0; s < 5; ++s)
  {
    _mm256_storeu_si256(
      reinterpret_cast<__m256i*>(rank + s * MaxNearestLanes), _mm256_cvttps_epi32(k[s]));
  }
  const __m256 d0 = _mm256_sqrt_ps(t[0]), scale = _mm256_set1_ps(-invLength);
  _mm256_storeu_ps(nearest, d0);
  for (int s = 1; s < 5; ++s)
  {
    _mm256_storeu_ps(basis + (s - 1) * MaxNearestLanes,
      Exp8(_mm256_mul_ps(_mm256_sub_ps(_mm256_sqrt_ps(t[s]), d0), scale)));
  }
}
#endif
} // namespace

void FiveNearestBasis4(const float* ex, const float* ey2, int nc, float first, float invLength,
  int* rank, float* nearest, float* basis)
{
  const __m128 lane = _mm_add_ps(_mm_set1_ps(first), _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f));
  const __m128 inf = _mm_set1_ps(std::numeric_limits<float>::infinity());
  __m128 t[5] = { inf, inf, inf, inf, inf };
  __m128 k[5] = { _mm_setzero_ps(), _mm_setzero_ps(), _mm_setzero_ps(), _mm_setzero_ps(),
    _mm_setzero_ps() };
  for (int i = 0; i < nc; ++i)
  {
    const __m128 dx = _mm_sub_ps(_mm_set1_ps(ex[i]), lane);
    __m128 d = _mm_add_ps(_mm_mul_ps(dx, dx), _mm_set1_ps(ey2[i]));
    if (!_mm_movemask_ps(_mm_cmplt_ps(d, t[4])))
    {
      continue;
    }
    __m128 c = _mm_set1_ps(static_cast<float>(i));
    for (int s = 0; s < 5; ++s)
    {
      const __m128 m = _mm_cmplt_ps(d, t[s]);
      const __m128 nt = Select4(m, d, t[s]), nk = Select4(m, c, k[s]);
      d = Select4(m, t[s], d);
      c = Select4(m, k[s], c);
      t[s] = nt;
      k[s] = nk;
    }
  }
  for (int s = 0; s < 5; ++s)
  {
    _mm_storeu_si128(
      reinterpret_cast<__m128i*>(rank + s * MaxNearestLanes), _mm_cvttps_epi32(k[s]));
  }
  const __m128 d0 = _mm_sqrt_ps(t[0]), scale = _mm_set1_ps(-invLength);
  _mm_storeu_ps(nearest, d0);
  for (int s = 1; s < 5; ++s)
  {
    _mm_storeu_ps(basis + (s - 1) * MaxNearestLanes,
      Exp4(_mm_mul_ps(_mm_sub_ps(_mm_sqrt_ps(t[s]), d0), scale)));
  }
}

FiveNearestBasisFunction FiveNearestBasis8()
{
#if TFD_HAVE_AVX2_KERNEL
  static const bool supported = __builtin_cpu_supports("avx2");
  return supported ? &FiveNearestBasisAVX2 : nullptr;
#else
  return nullptr;
#endif
}

FiveNearestBasisFunction FiveNearestBasis(int& lanes)
{
  if (FiveNearestBasisFunction eight = FiveNearestBasis8())
  {
    lanes = 8;
    return eight;
  }
  lanes = 4;
  return &FiveNearestBasis4;
}

void ExpLanes4(const float x[4], float out[4])
{
  _mm_storeu_ps(out, Exp4(_mm_loadu_ps(x)));
}

} // namespace tfd
