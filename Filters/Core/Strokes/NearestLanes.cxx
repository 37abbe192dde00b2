#include "detail/NearestLanes.h"
#include "Dispatch.h"

#include <immintrin.h>

#include <initializer_list>
#include <limits>

// One kernel (NearestLanesKernel.inc) for three lane widths: SSE2's four lanes, which every
// x86-64 processor runs, and AVX2's eight and AVX-512's sixteen, each compiled for its
// instruction set by a target pragma and called only where the processor reports it, so the
// rest of the library stays plain x86-64. The file is compiled with contraction off (AVX-512
// has its own FMA instructions), so no product and sum are fused, and every width rounds the
// same way.
#if defined(__GNUC__) && defined(__x86_64__)
#define TFD_HAVE_WIDE_KERNELS 1
#else
#define TFD_HAVE_WIDE_KERNELS 0
#endif

namespace tfd
{

namespace
{
constexpr float ExpLow = -87.0f, Log2E = 1.44269504f, Ln2High = 0.693359375f,
                Ln2Low = -2.12194440e-4f;
constexpr float ExpP[6] = { 1.9875691500e-4f, 1.3981999507e-3f, 8.3334519073e-3f,
  4.1665795894e-2f, 1.6666665459e-1f, 5.0000001201e-1f };

namespace sse
{
struct Lanes
{
  using V = __m128;
  using M = __m128;
  using I = __m128i;
  static V Set(float x) { return _mm_set1_ps(x); }
  static V Iota() { return _mm_setr_ps(0.0f, 1.0f, 2.0f, 3.0f); }
  static V Add(V a, V b) { return _mm_add_ps(a, b); }
  static V Sub(V a, V b) { return _mm_sub_ps(a, b); }
  static V Mul(V a, V b) { return _mm_mul_ps(a, b); }
  static V Max(V a, V b) { return _mm_max_ps(a, b); }
  static V Sqrt(V a) { return _mm_sqrt_ps(a); }
  static M Less(V a, V b) { return _mm_cmplt_ps(a, b); }
  static bool Any(M m) { return _mm_movemask_ps(m) != 0; }
  static V Select(M m, V a, V b) { return _mm_or_ps(_mm_and_ps(m, a), _mm_andnot_ps(m, b)); }
  static I Round(V a) { return _mm_cvtps_epi32(a); }
  static V ToFloat(I n) { return _mm_cvtepi32_ps(n); }
  static V TwoTo(I n)
  {
    return _mm_castsi128_ps(_mm_slli_epi32(_mm_add_epi32(n, _mm_set1_epi32(127)), 23));
  }
  static void Store(float* p, V a) { _mm_storeu_ps(p, a); }
  static V Div(V a, V b) { return _mm_div_ps(a, b); }
  static I ToIndex(V a) { return _mm_cvttps_epi32(a); }
  static void StoreIndex(int* p, I a) { _mm_storeu_si128(reinterpret_cast<__m128i*>(p), a); }
  static V Lookup(const float* table, int, I index)
  {
    alignas(16) int i[4];
    _mm_store_si128(reinterpret_cast<__m128i*>(i), index);
    return _mm_setr_ps(table[i[0]], table[i[1]], table[i[2]], table[i[3]]);
  }
};
#include "detail/NearestLanesKernel.inc"
} // namespace sse

#if TFD_HAVE_WIDE_KERNELS
TFD_TARGET_BEGIN("avx2")
namespace avx2
{
struct Lanes
{
  using V = __m256;
  using M = __m256;
  using I = __m256i;
  static V Set(float x) { return _mm256_set1_ps(x); }
  static V Iota() { return _mm256_setr_ps(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f); }
  static V Add(V a, V b) { return _mm256_add_ps(a, b); }
  static V Sub(V a, V b) { return _mm256_sub_ps(a, b); }
  static V Mul(V a, V b) { return _mm256_mul_ps(a, b); }
  static V Max(V a, V b) { return _mm256_max_ps(a, b); }
  static V Sqrt(V a) { return _mm256_sqrt_ps(a); }
  static M Less(V a, V b) { return _mm256_cmp_ps(a, b, _CMP_LT_OQ); }
  static bool Any(M m) { return _mm256_movemask_ps(m) != 0; }
  static V Select(M m, V a, V b) { return _mm256_blendv_ps(b, a, m); }
  static I Round(V a) { return _mm256_cvtps_epi32(a); }
  static V ToFloat(I n) { return _mm256_cvtepi32_ps(n); }
  static V TwoTo(I n)
  {
    return _mm256_castsi256_ps(
      _mm256_slli_epi32(_mm256_add_epi32(n, _mm256_set1_epi32(127)), 23));
  }
  static void Store(float* p, V a) { _mm256_storeu_ps(p, a); }
  static V Div(V a, V b) { return _mm256_div_ps(a, b); }
  static I ToIndex(V a) { return _mm256_cvttps_epi32(a); }
  static void StoreIndex(int* p, I a) { _mm256_storeu_si256(reinterpret_cast<__m256i*>(p), a); }
  static V Lookup(const float* table, int, I index) { return _mm256_i32gather_ps(table, index, 4); }
};
#include "detail/NearestLanesKernel.inc"
} // namespace avx2
TFD_TARGET_END

TFD_TARGET_BEGIN("avx512f")
namespace avx512
{
struct Lanes
{
  using V = __m512;
  using M = __mmask16;
  using I = __m512i;
  static V Set(float x) { return _mm512_set1_ps(x); }
  static V Iota()
  {
    return _mm512_setr_ps(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f, 8.0f, 9.0f, 10.0f,
      11.0f, 12.0f, 13.0f, 14.0f, 15.0f);
  }
  static V Add(V a, V b) { return _mm512_add_ps(a, b); }
  static V Sub(V a, V b) { return _mm512_sub_ps(a, b); }
  static V Mul(V a, V b) { return _mm512_mul_ps(a, b); }
  static V Max(V a, V b) { return _mm512_max_ps(a, b); }
  static V Sqrt(V a) { return _mm512_sqrt_ps(a); }
  static M Less(V a, V b) { return _mm512_cmp_ps_mask(a, b, _CMP_LT_OQ); }
  static bool Any(M m) { return m != 0; }
  static V Select(M m, V a, V b) { return _mm512_mask_blend_ps(m, b, a); }
  static I Round(V a) { return _mm512_cvtps_epi32(a); }
  static V ToFloat(I n) { return _mm512_cvtepi32_ps(n); }
  static V TwoTo(I n)
  {
    return _mm512_castsi512_ps(
      _mm512_slli_epi32(_mm512_add_epi32(n, _mm512_set1_epi32(127)), 23));
  }
  static void Store(float* p, V a) { _mm512_storeu_ps(p, a); }
  static V Div(V a, V b) { return _mm512_div_ps(a, b); }
  static I ToIndex(V a) { return _mm512_cvttps_epi32(a); }
  static void StoreIndex(int* p, I a) { _mm512_storeu_si512(p, a); }
  // table[index] from 32 entries at a time by two-table permutes (no gather).
  static V Lookup(const float* table, int stride, I index)
  {
    V out = _mm512_setzero_ps();
    const __m512i block = _mm512_srli_epi32(index, 5);
    for (int c = 0; c < stride; c += 32)
    {
      const V v =
        _mm512_permutex2var_ps(_mm512_loadu_ps(table + c), index, _mm512_loadu_ps(table + c + 16));
      out = _mm512_mask_mov_ps(out, _mm512_cmpeq_epi32_mask(block, _mm512_set1_epi32(c / 32)), v);
    }
    return out;
  }
};
#include "detail/NearestLanesKernel.inc"
} // namespace avx512
TFD_TARGET_END
#endif
} // namespace

void FiveNearestBasis4(const float* ex, const float* ey2, int nc, float first, float invLength,
  const float* tensors, int stride, int* rank, float* nearest, float* basis, float* mean)
{
  sse::Kernel(ex, ey2, nc, first, invLength, tensors, stride, rank, nearest, basis, mean);
}

FiveNearestBasisFunction FiveNearestBasisOfWidth(int lanes)
{
#if TFD_HAVE_WIDE_KERNELS
  if (lanes == 16)
  {
    return detail::HasAvx512() ? &avx512::Kernel : nullptr;
  }
  if (lanes == 8)
  {
    return detail::HasAvx2() ? &avx2::Kernel : nullptr;
  }
#endif
  return lanes == 4 ? &FiveNearestBasis4 : nullptr;
}

FiveNearestBasisFunction FiveNearestBasis(int& lanes)
{
  for (const int width : { 16, 8 })
  {
    if (FiveNearestBasisFunction f = FiveNearestBasisOfWidth(width))
    {
      lanes = width;
      return f;
    }
  }
  lanes = 4;
  return &FiveNearestBasis4;
}

void ExpLanes4(const float x[4], float out[4])
{
  _mm_storeu_ps(out, sse::Exp(_mm_loadu_ps(x)));
}

} // namespace tfd
