// VectorLanes: eight float lanes as a compiler vector type (GCC's and Clang's vector_size
// extension), for kernels written once over a `Lanes` type (see Strokes/NearestLanes.cxx): the
// same kernel instantiated with VectorLanes8 is the vector build, with a plain array type its
// scalar twin, and tests hold the two to the same bits.
//
// The extension lowers to whatever the target has: two SSE2 registers on baseline x86-64, one
// AVX register in an x86-64-v3 build (Dispatch.h), NEON on arm64. Every operation is an IEEE
// operation on each lane (no approximate reciprocals or square roots), in the order the kernel
// writes it. Only built where TFD_SIMD is on; header-only.
#ifndef tfd_VectorLanes_h
#define tfd_VectorLanes_h

#include "Dispatch.h"

#include <cmath>
#include <cstdint>
#include <cstring>

// Every function here is inlined into its caller, so no vector crosses a call and the ABI notes
// about passing 32-byte vectors without AVX do not apply.
#if defined(__GNUC__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace tfd
{
namespace simd
{

struct VectorLanes8
{
  static constexpr int Width = 8;
  typedef float V __attribute__((vector_size(32)));
  typedef std::int32_t M __attribute__((vector_size(32))); ///< all ones or zero per lane
  typedef std::int32_t I __attribute__((vector_size(32)));

  static TFD_SIMD_INLINE V Set(float x) { return V{ x, x, x, x, x, x, x, x }; }
  static TFD_SIMD_INLINE V Iota() { return V{ 0.0f, 1.0f, 2.0f, 3.0f, 4.0f, 5.0f, 6.0f, 7.0f }; }
  static TFD_SIMD_INLINE V Add(V a, V b) { return a + b; }
  static TFD_SIMD_INLINE V Sub(V a, V b) { return a - b; }
  static TFD_SIMD_INLINE V Mul(V a, V b) { return a * b; }
  static TFD_SIMD_INLINE V Div(V a, V b) { return a / b; }
  static TFD_SIMD_INLINE M Less(V a, V b) { return a < b; }
  static TFD_SIMD_INLINE V Select(M m, V a, V b)
  {
    return reinterpret_cast<V>((m & reinterpret_cast<I>(a)) | (~m & reinterpret_cast<I>(b)));
  }
  static TFD_SIMD_INLINE V Max(V a, V b) { return Select(b < a, a, b); }
  static TFD_SIMD_INLINE bool Any(M m)
  {
    std::int32_t any = 0;
    for (int k = 0; k < Width; ++k)
    {
      any |= m[k];
    }
    return any != 0;
  }
  static TFD_SIMD_INLINE V Sqrt(V a)
  {
    V r;
    for (int k = 0; k < Width; ++k)
    {
      r[k] = std::sqrt(a[k]);
    }
    return r;
  }
  // Round to nearest, ties to even, for |a| < 2^22: adding and taking away 1.5 * 2^23 leaves the
  // nearest integer in the default rounding mode.
  static TFD_SIMD_INLINE I Round(V a)
  {
    const V magic = Set(12582912.0f);
    return __builtin_convertvector((a + magic) - magic, I);
  }
  static TFD_SIMD_INLINE V ToFloat(I n) { return __builtin_convertvector(n, V); }
  // 2^n from the exponent bits (n in the normal range).
  static TFD_SIMD_INLINE V TwoTo(I n) { return reinterpret_cast<V>((n + 127) << 23); }
  static TFD_SIMD_INLINE I ToIndex(V a) { return __builtin_convertvector(a, I); }
  static TFD_SIMD_INLINE void Store(float* p, V a) { std::memcpy(p, &a, sizeof(a)); }
  static TFD_SIMD_INLINE void StoreIndex(int* p, I a) { std::memcpy(p, &a, sizeof(a)); }
  static TFD_SIMD_INLINE V Lookup(const float* table, int, I index)
  {
    V r;
    for (int k = 0; k < Width; ++k)
    {
      r[k] = table[index[k]];
    }
    return r;
  }
};

} // namespace simd
} // namespace tfd

#if defined(__GNUC__)
#pragma GCC diagnostic pop
#endif

#endif
