// The one dispatch place (simd/Dispatch.h): TFD_SIMD=baseline in the environment, or a processor
// without AVX2 (the tests run under qemu-x86_64 -cpu Nehalem too), means the baseline builds run.
#include "Dispatch.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>

namespace
{
bool Said(const char* name, const char* value)
{
  const char* v = std::getenv(name);
  return v != nullptr && std::strcmp(v, value) == 0;
}
} // namespace

TEST(Dispatch, TheEnvironmentForcesTheBaseline)
{
  if (Said("TFD_SIMD", "baseline"))
  {
    EXPECT_FALSE(tfd::simd::UseKernels());
    EXPECT_FALSE(tfd::simd::UseV3());
  }
  // Set by the test that runs the suite on an emulated processor without AVX.
  if (Said("TFD_EXPECT_BASELINE", "1"))
  {
    EXPECT_FALSE(tfd::simd::UseV3());
  }
#if !TFD_SIMD_HAVE_V3
  EXPECT_FALSE(tfd::simd::UseV3()); // a TFD_SIMD=OFF build has nothing else to run
#endif
#if !TFD_SIMD_KERNELS
  EXPECT_FALSE(tfd::simd::UseKernels());
#endif
  EXPECT_TRUE(tfd::simd::UseKernels() || !tfd::simd::UseV3()); // v3 builds only with kernels
}
