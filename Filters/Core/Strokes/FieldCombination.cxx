#include "detail/FieldCombination.h"
#include "Dispatch.h"

#include <immintrin.h>

#include <cstddef>
#include <limits>

// The kernel is compiled for AVX2 by a function attribute and called only where the processor
// reports it. Without FMA in the target the compiler cannot fuse a product and a sum, so the
// lanes round as the pixel-by-pixel loop does.
#if defined(__GNUC__) && defined(__x86_64__)
#define TFD_HAVE_AVX2_COMBINE 1
#define TFD_AVX2 __attribute__((target("avx2")))
#else
#define TFD_HAVE_AVX2_COMBINE 0
#endif

namespace tfd
{
namespace detail
{

void CombinePixels(const CombineRun& r, int begin, int end)
{
  for (int i = begin; i < end; ++i)
  {
    SymmetricTensor a, b;
    double wl = 0.0, dl = std::numeric_limits<double>::infinity(), wu = 0.0;
    if (r.lineDistance)
    {
      dl = r.lineDistance[i];
      wl = Falling(r.lineDistance[i], r.lineMax, r.lineScale);
      a = DirectionTensor(r.lineDirection[2 * i], r.lineDirection[2 * i + 1]);
    }
    if (r.user)
    {
      const float* u = r.user + 4 * static_cast<std::ptrdiff_t>(i);
      b = { u[0], u[1], u[2] };
      wu = Falling(u[3], r.userMax, r.userScale);
    }
    const float* s = r.structure + 4 * static_cast<std::ptrdiff_t>(i);
    const double confidence = ColorConfidence(s[3], r.colorFloor, r.colorScale);
    EquationThree(a, wl, dl, b, wu, [s] { return UnitTrace({ s[0], s[1], s[2] }); }, confidence,
      r.band, r.tensors[i], r.lineWeights[i], r.userWeights[i], r.colorWeights[i]);
  }
}

#if TFD_HAVE_AVX2_COMBINE
namespace
{
static_assert(sizeof(SymmetricTensor) == 3 * sizeof(double), "tensors are three packed doubles");

// 1 - d / dmax as min(1, (dmax - d) scale), or 1 where dmax is 0 (StrokeFields.cxx's Falling).
TFD_AVX2 inline __m256d Falling(__m256d d, bool falls, __m256d dmax, __m256d scale)
{
  const __m256d one = _mm256_set1_pd(1.0);
  // min_pd(a, b) is a < b ? a : b, as std::min(1.0, a) is.
  return falls ? _mm256_min_pd(_mm256_mul_pd(_mm256_sub_pd(dmax, d), scale), one) : one;
}

// x where mask, +0 elsewhere.
TFD_AVX2 inline __m256d Where(__m256d mask, __m256d x)
{
  return _mm256_and_pd(mask, x);
}

TFD_AVX2 inline __m256d Positive(__m256d x)
{
  return _mm256_cmp_pd(x, _mm256_setzero_pd(), _CMP_GT_OQ);
}

// (wl a + wu b + wc c) inv, summed left to right.
TFD_AVX2 inline __m256d Mix(
  __m256d wl, __m256d a, __m256d wu, __m256d b, __m256d wc, __m256d c, __m256d inv)
{
  return _mm256_mul_pd(
    _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(wl, a), _mm256_mul_pd(wu, b)), _mm256_mul_pd(wc, c)),
    inv);
}

// Four pixels' (xx, xy, yy) into 12 consecutive doubles.
TFD_AVX2 inline void StoreTensors(double* out, __m256d a, __m256d b, __m256d c)
{
  const __m128d a0 = _mm256_castpd256_pd128(a), a1 = _mm256_extractf128_pd(a, 1);
  const __m128d b0 = _mm256_castpd256_pd128(b), b1 = _mm256_extractf128_pd(b, 1);
  const __m128d c0 = _mm256_castpd256_pd128(c), c1 = _mm256_extractf128_pd(c, 1);
  _mm_storeu_pd(out, _mm_unpacklo_pd(a0, b0));
  _mm_storeu_pd(out + 2, _mm_shuffle_pd(c0, a0, 2));
  _mm_storeu_pd(out + 4, _mm_unpackhi_pd(b0, c0));
  _mm_storeu_pd(out + 6, _mm_unpacklo_pd(a1, b1));
  _mm_storeu_pd(out + 8, _mm_shuffle_pd(c1, a1, 2));
  _mm_storeu_pd(out + 10, _mm_unpackhi_pd(b1, c1));
}

template <bool Line, bool User>
TFD_AVX2 int CombineRunAVX2(const CombineRun& r, int count)
{
  const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
  const __m256d sign = _mm256_set1_pd(-0.0);
  const bool lineFalls = r.lineMax > 0.0f, userFalls = r.userMax > 0.0f, fade = r.band > 0.0;
  const __m256d lineMax = _mm256_set1_pd(r.lineMax), lineScale = _mm256_set1_pd(r.lineScale);
  const __m256d userMax = _mm256_set1_pd(r.userMax), userScale = _mm256_set1_pd(r.userScale);
  const __m256d colorFloor = _mm256_set1_pd(r.colorFloor);
  const __m256d colorScale = _mm256_set1_pd(r.colorScale), band = _mm256_set1_pd(r.band);
  const __m256i pairs = _mm256_setr_epi32(0, 2, 4, 6, 1, 3, 5, 7);
  const int n = count & ~3;
  for (int i = 0; i < n; i += 4)
  {
    // T_L (eq. 4 of the direction, unit trace), w_L and d_L.
    __m256d wl = zero, dl = _mm256_set1_pd(std::numeric_limits<double>::infinity());
    __m256d axx = zero, axy = zero, ayy = zero;
    if constexpr (Line)
    {
      dl = _mm256_cvtps_pd(_mm_loadu_ps(r.lineDistance + i));
      wl = Falling(dl, lineFalls, lineMax, lineScale);
      // vx0 vy0 vx1 vy1 vx2 vy2 vx3 vy3 -> vx0..vx3 vy0..vy3
      const __m256 v =
        _mm256_permutevar8x32_ps(_mm256_loadu_ps(r.lineDirection + 2 * i), pairs);
      const __m256d vx = _mm256_cvtps_pd(_mm256_castps256_ps128(v));
      const __m256d vy = _mm256_cvtps_pd(_mm256_extractf128_ps(v, 1));
      const __m256d xx = _mm256_mul_pd(vx, vx), yy = _mm256_mul_pd(vy, vy);
      const __m256d norm = _mm256_add_pd(xx, yy);
      const __m256d ok = Positive(norm), inv = _mm256_div_pd(one, norm);
      axx = Where(ok, _mm256_mul_pd(xx, inv));
      axy = Where(ok, _mm256_mul_pd(_mm256_mul_pd(vx, vy), inv));
      ayy = Where(ok, _mm256_mul_pd(yy, inv));
    }
    // T_U and w_U.
    __m256d wu = zero, bxx = zero, bxy = zero, byy = zero;
    if constexpr (User)
    {
      __m128 u0 = _mm_loadu_ps(r.user + 4 * i), u1 = _mm_loadu_ps(r.user + 4 * i + 4);
      __m128 u2 = _mm_loadu_ps(r.user + 4 * i + 8), u3 = _mm_loadu_ps(r.user + 4 * i + 12);
      _MM_TRANSPOSE4_PS(u0, u1, u2, u3);
      wu = Falling(_mm256_cvtps_pd(u3), userFalls, userMax, userScale);
      bxx = _mm256_cvtps_pd(u0);
      bxy = _mm256_cvtps_pd(u1);
      byy = _mm256_cvtps_pd(u2);
    }
    // The structure tensor and e_1, four pixels of four floats turned into four of each.
    __m128 s0 = _mm_loadu_ps(r.structure + 4 * i), s1 = _mm_loadu_ps(r.structure + 4 * i + 4);
    __m128 s2 = _mm_loadu_ps(r.structure + 4 * i + 8), s3 = _mm_loadu_ps(r.structure + 4 * i + 12);
    _MM_TRANSPOSE4_PS(s0, s1, s2, s3);
    const __m256d e1 = _mm256_cvtps_pd(s3);
    const __m256d confidence = Where(_mm256_cmp_pd(e1, colorFloor, _CMP_GT_OQ),
      _mm256_min_pd(_mm256_mul_pd(e1, colorScale), one));
    // The fade near counting lines and the weights.
    __m256d f = one;
    if (fade)
    {
      __m256d g = _mm256_div_pd(dl, band);
      g = _mm256_mul_pd(g, g);
      f = _mm256_blendv_pd(one, g, _mm256_cmp_pd(dl, band, _CMP_LT_OQ));
    }
    wu = _mm256_mul_pd(wu, f);
    // max_pd(0, a) is 0 > a ? 0 : a, as std::max(a, 0.0) is.
    const __m256d wc = _mm256_mul_pd(f, _mm256_max_pd(zero, _mm256_sub_pd(confidence, wl)));
    _mm256_storeu_pd(r.lineWeights + i, wl);
    _mm256_storeu_pd(r.userWeights + i, wu);
    _mm256_storeu_pd(r.colorWeights + i, wc);
    // T_C (unit trace) where w_C > 0.
    const __m256d cxx0 = _mm256_cvtps_pd(s0), cyy0 = _mm256_cvtps_pd(s2);
    const __m256d trace = _mm256_add_pd(cxx0, cyy0);
    const __m256d useColor = _mm256_and_pd(Positive(wc), Positive(trace));
    const __m256d invTrace = _mm256_div_pd(one, trace);
    const __m256d cxx = Where(useColor, _mm256_mul_pd(cxx0, invTrace));
    const __m256d cxy = Where(useColor, _mm256_mul_pd(_mm256_cvtps_pd(s1), invTrace));
    const __m256d cyy = Where(useColor, _mm256_mul_pd(cyy0, invTrace));
    // Eq. 3, zero where no weight is positive, turned by 90 degrees: (xx, xy, yy) -> (yy, -xy, xx).
    const __m256d sum = _mm256_add_pd(_mm256_add_pd(wl, wu), wc);
    const __m256d any = Positive(sum), inv = _mm256_div_pd(one, sum);
    StoreTensors(&r.tensors[i].xx, Where(any, Mix(wl, ayy, wu, byy, wc, cyy, inv)),
      Where(any, _mm256_xor_pd(sign, Mix(wl, axy, wu, bxy, wc, cxy, inv))),
      Where(any, Mix(wl, axx, wu, bxx, wc, cxx, inv)));
  }
  return n;
}

TFD_AVX2 int CombineAVX2(const CombineRun& run, int count)
{
  if (run.lineDistance)
  {
    return run.user ? CombineRunAVX2<true, true>(run, count)
                      : CombineRunAVX2<true, false>(run, count);
  }
  return run.user ? CombineRunAVX2<false, true>(run, count)
                    : CombineRunAVX2<false, false>(run, count);
}

} // namespace
#endif

CombineLanesFunction CombineLanes()
{
#if TFD_HAVE_AVX2_COMBINE
  return HasAvx2() ? &CombineAVX2 : nullptr;
#else
  return nullptr;
#endif
}

} // namespace detail
} // namespace tfd
