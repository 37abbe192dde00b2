// CpuFeatures: whether the processor running the library has the vector instructions that the
// SIMD kernels (NearestLanes, BandWindows, LineGradient, GaussianDerivatives, FieldCombination)
// are also built for. The library itself targets plain x86-64; each kernel asks here once and
// falls back to its baseline version. Internal to tfdCore.
#ifndef tfd_CpuFeatures_h
#define tfd_CpuFeatures_h

// TFD_TARGET_BEGIN("avx2") ... TFD_TARGET_END: the functions between are built for that
// instruction set. GCC takes its target pragma; clang ignores that pragma (and then refuses the
// intrinsics), so there every function in the span gets the target attribute instead.
#define TFD_PRAGMA(text) _Pragma(#text)
#if defined(__clang__)
#define TFD_TARGET_BEGIN(isa)                                                                      \
  TFD_PRAGMA(clang attribute push(__attribute__((target(isa))), apply_to = function))
#define TFD_TARGET_END TFD_PRAGMA(clang attribute pop)
#else
#define TFD_TARGET_BEGIN(isa) TFD_PRAGMA(GCC push_options) TFD_PRAGMA(GCC target(isa))
#define TFD_TARGET_END TFD_PRAGMA(GCC pop_options)
#endif

namespace tfd
{
namespace detail
{

/// AVX2 (eight float lanes).
inline bool HasAvx2()
{
#if defined(__GNUC__) && defined(__x86_64__)
  static const bool yes = __builtin_cpu_supports("avx2");
  return yes;
#else
  return false;
#endif
}

/// AVX-512 Foundation (sixteen float lanes and mask registers).
inline bool HasAvx512()
{
#if defined(__GNUC__) && defined(__x86_64__)
  static const bool yes = __builtin_cpu_supports("avx512f");
  return yes;
#else
  return false;
#endif
}

} // namespace detail
} // namespace tfd

#endif
