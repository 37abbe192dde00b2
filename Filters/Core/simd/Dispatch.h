// CpuFeatures: whether the processor running the library has the vector instructions that the
// SIMD kernels (NearestLanes, BandWindows, LineGradient, GaussianDerivatives, FieldCombination)
// are also built for. The library itself targets plain x86-64; each kernel asks here once and
// falls back to its baseline version. Internal to tfdCore.
#ifndef tfd_CpuFeatures_h
#define tfd_CpuFeatures_h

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
