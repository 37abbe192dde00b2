#include "detail/BandWindows.h"
#include "Dispatch.h"

#include <immintrin.h>

#include <cstddef>

// The AVX-512 version is compiled for it by a target pragma and called only where the
// processor reports it. The file is compiled with contraction off (AVX-512 has its own fused
// multiply-add), so both versions round alike.
#if defined(__GNUC__) && defined(__x86_64__)
#define TFD_HAVE_AVX512_WINDOWS 1
#else
#define TFD_HAVE_AVX512_WINDOWS 0
#endif

namespace tfd
{
namespace detail
{

void BandWindow4(float qx, float qy, int xa, int xb, int ya, int yb, int index, int width,
  float* near2, int* nearest)
{
  const __m128i sample = _mm_set1_epi32(index);
  for (int y = ya; y <= yb; ++y)
  {
    const float ey = static_cast<float>(y) - qy;
    const float ey2 = ey * ey;
    float* n2 = near2 + static_cast<std::ptrdiff_t>(y) * width;
    int* id = nearest + static_cast<std::ptrdiff_t>(y) * width;
    // Four pixels at a time, then the rest.
    int x = xa;
    for (; x + 3 <= xb; x += 4)
    {
      const __m128 ex = _mm_sub_ps(
        _mm_setr_ps(static_cast<float>(x), static_cast<float>(x + 1), static_cast<float>(x + 2),
          static_cast<float>(x + 3)),
        _mm_set1_ps(qx));
      const __m128 d2 = _mm_add_ps(_mm_mul_ps(ex, ex), _mm_set1_ps(ey2));
      const __m128 old = _mm_loadu_ps(n2 + x);
      const __m128 better = _mm_cmplt_ps(d2, old);
      _mm_storeu_ps(n2 + x, _mm_or_ps(_mm_and_ps(better, d2), _mm_andnot_ps(better, old)));
      const __m128i keep = _mm_castps_si128(better);
      const __m128i was = _mm_loadu_si128(reinterpret_cast<const __m128i*>(id + x));
      _mm_storeu_si128(reinterpret_cast<__m128i*>(id + x),
        _mm_or_si128(_mm_and_si128(keep, sample), _mm_andnot_si128(keep, was)));
    }
    for (; x <= xb; ++x)
    {
      const float ex = static_cast<float>(x) - qx;
      const float d2 = ex * ex + ey2;
      if (d2 < n2[x])
      {
        n2[x] = d2;
        id[x] = index;
      }
    }
  }
}

#if TFD_HAVE_AVX512_WINDOWS
namespace
{
TFD_TARGET_BEGIN("avx512f")

// A whole row of the window in one vector, the columns past xb masked off.
void BandWindowAVX512(float qx, float qy, int xa, int xb, int ya, int yb, int index, int width,
  float* near2, int* nearest)
{
  const __mmask16 columns = static_cast<__mmask16>((1u << (xb - xa + 1)) - 1);
  const __m512 x = _mm512_add_ps(_mm512_set1_ps(static_cast<float>(xa)),
    _mm512_setr_ps(0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f, 8.0f, 9.0f, 10.0f, 11.0f, 12.0f,
      13.0f, 14.0f, 15.0f));
  const __m512 ex = _mm512_sub_ps(x, _mm512_set1_ps(qx));
  const __m512 ex2 = _mm512_mul_ps(ex, ex);
  const __m512i sample = _mm512_set1_epi32(index);
  for (int y = ya; y <= yb; ++y)
  {
    const float ey = static_cast<float>(y) - qy;
    float* n2 = near2 + static_cast<std::ptrdiff_t>(y) * width + xa;
    int* id = nearest + static_cast<std::ptrdiff_t>(y) * width + xa;
    const __m512 d2 = _mm512_add_ps(ex2, _mm512_set1_ps(ey * ey));
    const __mmask16 better =
      _mm512_mask_cmp_ps_mask(columns, d2, _mm512_maskz_loadu_ps(columns, n2), _CMP_LT_OQ);
    _mm512_mask_storeu_ps(n2, better, d2);
    _mm512_mask_storeu_epi32(id, better, sample);
  }
}

TFD_TARGET_END
} // namespace
#endif

BandWindowFunction BandWindow16()
{
#if TFD_HAVE_AVX512_WINDOWS
  return HasAvx512() ? &BandWindowAVX512 : nullptr;
#else
  return nullptr;
#endif
}

BandWindowFunction BandWindow()
{
  const BandWindowFunction wide = BandWindow16();
  return wide ? wide : &BandWindow4;
}

} // namespace detail
} // namespace tfd
