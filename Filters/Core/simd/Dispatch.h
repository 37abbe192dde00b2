// Dispatch: the one place that says which instruction sets the core's code may use at run time.
//
// The core is plain C++ for baseline x86-64 (SSE2) and any other processor. Where a benchmark in
// the repository shows that wider instructions pay on a whole workload, the same plain C++ body
// is also compiled for x86-64-v3 (AVX2, FMA) and picked here at run time:
//
//   TFD_SIMD_INLINE void Body(...) { ... }            // the plain C++, written once
//   void BodyBaseline(...) { Body(...); }
//   TFD_SIMD_V3 void BodyV3(...) { Body(...); }       // only #if TFD_SIMD_HAVE_V3
//   ... (simd::UseV3() ? BodyV3 : BodyBaseline)(...) ...
//
// docs/internals/simd.md states the policy. The CMake option TFD_SIMD=OFF builds no wider code and
// no kernel of this folder at all (TFD_SIMD_HAVE_V3 and TFD_SIMD_KERNELS are 0), and the
// environment variable TFD_SIMD=baseline makes a build with them run the baseline, plain C++
// code anyway. Hand-written vector code lives only in this folder.
#ifndef tfd_Dispatch_h
#define tfd_Dispatch_h

// Kernels in this folder (compiler vector types, VectorLanes.h) are built only with TFD_SIMD.
#if defined(TFD_SIMD_ENABLED) && defined(__GNUC__)
#define TFD_SIMD_KERNELS 1
#else
#define TFD_SIMD_KERNELS 0
#endif

#if defined(TFD_SIMD_ENABLED) && defined(__GNUC__) && defined(__x86_64__)
#define TFD_SIMD_HAVE_V3 1
#define TFD_SIMD_V3 __attribute__((target("arch=x86-64-v3")))
#else
#define TFD_SIMD_HAVE_V3 0
#define TFD_SIMD_V3
#endif

// A body that each build inlines into itself, so that it is compiled for that build's target.
#if defined(__GNUC__)
#define TFD_SIMD_INLINE inline __attribute__((always_inline))
#else
#define TFD_SIMD_INLINE inline
#endif

namespace tfd
{
namespace simd
{

/// Whether the kernels of this folder run (instead of their plain C++ twins): the library was
/// built with them and the environment does not say TFD_SIMD=baseline. Decided once.
bool UseKernels();

/// Whether the x86-64-v3 builds run here: UseKernels(), and the processor has AVX2 and FMA.
/// Decided once per process.
bool UseV3();

} // namespace simd
} // namespace tfd

#endif
