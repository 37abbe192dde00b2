#include "detail/NearestLanes.h"
#include "Dispatch.h"
#if TFD_SIMD_KERNELS
#include "VectorLanes.h"
// The kernel's vectors never cross a call (every lane operation is inlined), so the notes on
// passing 32-byte vectors without AVX do not apply.
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

// One kernel written over a `Lanes` type: with ArrayLanes (plain arrays, a loop per operation) it
// is the portable scalar twin; with simd::VectorLanes8 (simd/VectorLanes.h) the vector build,
// also compiled for x86-64-v3. The file is compiled with contraction off, so no product and sum
// are fused, and every build rounds the same way.
namespace tfd
{

namespace
{
constexpr float ExpLow = -87.0f, Log2E = 1.44269504f, Ln2High = 0.693359375f,
                Ln2Low = -2.12194440e-4f;
constexpr float ExpP[6] = { 1.9875691500e-4f, 1.3981999507e-3f, 8.3334519073e-3f,
  4.1665795894e-2f, 1.6666665459e-1f, 5.0000001201e-1f };

// N lanes of floats, their masks and their integers, each operation a loop over the lanes: the
// scalar twin of simd::VectorLanes8.
template <int N>
struct ArrayLanes
{
  static constexpr int Width = N;
  struct V
  {
    float v[N];
  };
  struct M
  {
    std::int32_t m[N]; ///< all ones or zero, as a vector compare gives
  };
  struct I
  {
    std::int32_t i[N];
  };
  template <typename F>
  static TFD_SIMD_INLINE V Map(F f)
  {
    V r;
    for (int k = 0; k < N; ++k)
    {
      r.v[k] = f(k);
    }
    return r;
  }
  static TFD_SIMD_INLINE V Set(float x)
  {
    return Map([x](int) { return x; });
  }
  static TFD_SIMD_INLINE V Iota()
  {
    return Map([](int k) { return static_cast<float>(k); });
  }
  static TFD_SIMD_INLINE V Add(V a, V b)
  {
    return Map([&](int k) { return a.v[k] + b.v[k]; });
  }
  static TFD_SIMD_INLINE V Sub(V a, V b)
  {
    return Map([&](int k) { return a.v[k] - b.v[k]; });
  }
  static TFD_SIMD_INLINE V Mul(V a, V b)
  {
    return Map([&](int k) { return a.v[k] * b.v[k]; });
  }
  static TFD_SIMD_INLINE V Div(V a, V b)
  {
    return Map([&](int k) { return a.v[k] / b.v[k]; });
  }
  static TFD_SIMD_INLINE V Max(V a, V b)
  {
    return Map([&](int k) { return a.v[k] > b.v[k] ? a.v[k] : b.v[k]; });
  }
  static TFD_SIMD_INLINE V Sqrt(V a)
  {
    return Map([&](int k) { return std::sqrt(a.v[k]); });
  }
  static TFD_SIMD_INLINE M Less(V a, V b)
  {
    M r;
    for (int k = 0; k < N; ++k)
    {
      r.m[k] = a.v[k] < b.v[k] ? -1 : 0;
    }
    return r;
  }
  static TFD_SIMD_INLINE bool Any(M m)
  {
    std::int32_t any = 0;
    for (int k = 0; k < N; ++k)
    {
      any |= m.m[k];
    }
    return any != 0;
  }
  static TFD_SIMD_INLINE V Select(M m, V a, V b)
  {
    return Map([&](int k) { return m.m[k] ? a.v[k] : b.v[k]; });
  }
  // Round to nearest, ties to even, as a vector conversion does.
  static TFD_SIMD_INLINE I Round(V a)
  {
    I r;
    for (int k = 0; k < N; ++k)
    {
      r.i[k] = static_cast<std::int32_t>(std::nearbyint(a.v[k]));
    }
    return r;
  }
  static TFD_SIMD_INLINE V ToFloat(I n)
  {
    return Map([&](int k) { return static_cast<float>(n.i[k]); });
  }
  // 2^n from the exponent bits (n in the normal range).
  static TFD_SIMD_INLINE V TwoTo(I n)
  {
    V r;
    for (int k = 0; k < N; ++k)
    {
      const std::uint32_t bits = static_cast<std::uint32_t>(n.i[k] + 127) << 23;
      std::memcpy(&r.v[k], &bits, sizeof(float));
    }
    return r;
  }
  static TFD_SIMD_INLINE I ToIndex(V a)
  {
    I r;
    for (int k = 0; k < N; ++k)
    {
      r.i[k] = static_cast<std::int32_t>(a.v[k]);
    }
    return r;
  }
  static TFD_SIMD_INLINE void Store(float* p, V a) { std::memcpy(p, a.v, sizeof(a.v)); }
  static TFD_SIMD_INLINE void StoreIndex(int* p, I a) { std::memcpy(p, a.i, sizeof(a.i)); }
  static TFD_SIMD_INLINE V Lookup(const float* table, int, I index)
  {
    return Map([&](int k) { return table[index.i[k]]; });
  }
};

// e^x for x <= 0: x = n ln 2 + r with |r| <= ln 2 / 2, e^r by a degree-7 polynomial of minimal
// relative error, 2^n from the exponent bits; x is clamped at -87 so 2^n stays normal.
template <typename L>
TFD_SIMD_INLINE typename L::V Exp(typename L::V x)
{
  x = L::Max(x, L::Set(ExpLow));
  const typename L::I n = L::Round(L::Mul(x, L::Set(Log2E)));
  const typename L::V nf = L::ToFloat(n);
  const typename L::V r =
    L::Sub(L::Sub(x, L::Mul(nf, L::Set(Ln2High))), L::Mul(nf, L::Set(Ln2Low)));
  typename L::V p = L::Set(ExpP[0]);
  for (int i = 1; i < 6; ++i)
  {
    p = L::Add(L::Mul(p, r), L::Set(ExpP[i]));
  }
  p = L::Add(L::Add(L::Mul(L::Mul(p, r), r), r), L::Set(1.0f));
  return L::Mul(p, L::TwoTo(n));
}

// FiveNearestBasis (NearestLanes.h) for NearestLanes pixels.
template <typename L>
TFD_SIMD_INLINE void Kernel(const float* ex, const float* ey2, int nc, float first, float invLength,
  const float* tensors, int stride, int* rank, float* nearest, float* basis, float* mean)
{
  static_assert(L::Width == NearestLanes, "the kernel fills NearestLanes pixels");
  const typename L::V lane = L::Add(L::Set(first), L::Iota());
  const typename L::V inf = L::Set(std::numeric_limits<float>::infinity());
  typename L::V t[5] = { inf, inf, inf, inf, inf };
  typename L::V k[5] = { L::Set(0.0f), L::Set(0.0f), L::Set(0.0f), L::Set(0.0f), L::Set(0.0f) };
  for (int i = 0; i < nc; ++i)
  {
    const typename L::V dx = L::Sub(L::Set(ex[i]), lane);
    typename L::V d = L::Add(L::Mul(dx, dx), L::Set(ey2[i]));
    if (!L::Any(L::Less(d, t[4])))
    {
      continue; // beyond every lane's fifth (the ranks are sorted): no stage would change
    }
    typename L::V c = L::Set(static_cast<float>(i));
    for (int s = 0; s < 5; ++s)
    {
      // Where d beats rank s it takes that place, and the old one moves on down.
      const typename L::M m = L::Less(d, t[s]);
      const typename L::V nt = L::Select(m, d, t[s]), nk = L::Select(m, c, k[s]);
      d = L::Select(m, t[s], d);
      c = L::Select(m, k[s], c);
      t[s] = nt;
      k[s] = nk;
    }
  }
  typename L::I index[5];
  for (int s = 0; s < 5; ++s)
  {
    index[s] = L::ToIndex(k[s]);
    L::StoreIndex(rank + s * NearestLanes, index[s]);
  }
  const typename L::V d0 = L::Sqrt(t[0]), scale = L::Set(-invLength);
  L::Store(nearest, d0);
  typename L::V b[5];
  typename L::V w = L::Set(1.0f); // the sum of b, rank 0's being exp(0)
  for (int s = 1; s < 5; ++s)
  {
    b[s] = Exp<L>(L::Mul(L::Sub(L::Sqrt(t[s]), d0), scale));
    L::Store(basis + (s - 1) * NearestLanes, b[s]);
    w = L::Add(w, b[s]);
  }
  // Eq. 5: the b-weighted mean of the five candidates' tensors, component by component.
  const typename L::V inverse = L::Div(L::Set(1.0f), w);
  for (int c = 0; c < 3; ++c)
  {
    const float* row = tensors + static_cast<std::ptrdiff_t>(c) * stride;
    typename L::V sum = L::Lookup(row, stride, index[0]);
    for (int s = 1; s < 5; ++s)
    {
      sum = L::Add(sum, L::Mul(b[s], L::Lookup(row, stride, index[s])));
    }
    L::Store(mean + c * NearestLanes, L::Mul(sum, inverse));
  }
}

void KernelPortable(const float* ex, const float* ey2, int nc, float first, float invLength,
  const float* tensors, int stride, int* rank, float* nearest, float* basis, float* mean)
{
  Kernel<ArrayLanes<NearestLanes>>(
    ex, ey2, nc, first, invLength, tensors, stride, rank, nearest, basis, mean);
}

#if TFD_SIMD_KERNELS
void KernelVector(const float* ex, const float* ey2, int nc, float first, float invLength,
  const float* tensors, int stride, int* rank, float* nearest, float* basis, float* mean)
{
  Kernel<simd::VectorLanes8>(
    ex, ey2, nc, first, invLength, tensors, stride, rank, nearest, basis, mean);
}
#endif

#if TFD_SIMD_HAVE_V3
TFD_SIMD_V3 void KernelVectorV3(const float* ex, const float* ey2, int nc, float first,
  float invLength, const float* tensors, int stride, int* rank, float* nearest, float* basis,
  float* mean)
{
  Kernel<simd::VectorLanes8>(
    ex, ey2, nc, first, invLength, tensors, stride, rank, nearest, basis, mean);
}
#endif
} // namespace

void FiveNearestBasis(const float* ex, const float* ey2, int nc, float first, float invLength,
  const float* tensors, int stride, int* rank, float* nearest, float* basis, float* mean,
  bool portable)
{
#if TFD_SIMD_KERNELS
  if (!portable && simd::UseKernels())
  {
#if TFD_SIMD_HAVE_V3
    if (simd::UseV3())
    {
      KernelVectorV3(ex, ey2, nc, first, invLength, tensors, stride, rank, nearest, basis, mean);
      return;
    }
#endif
    KernelVector(ex, ey2, nc, first, invLength, tensors, stride, rank, nearest, basis, mean);
    return;
  }
#endif
  (void)portable;
  KernelPortable(ex, ey2, nc, first, invLength, tensors, stride, rank, nearest, basis, mean);
}

void ExpLanes4(const float x[4], float out[4])
{
  using Four = ArrayLanes<4>;
  Four::V v;
  std::memcpy(v.v, x, sizeof(v.v));
  Four::Store(out, Exp<Four>(v));
}

} // namespace tfd
