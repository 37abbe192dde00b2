#include "Dispatch.h"

#include <cstdlib>
#include <cstring>

namespace tfd
{
namespace simd
{

namespace
{
bool BaselineForced()
{
  const char* v = std::getenv("TFD_SIMD");
  return v != nullptr && std::strcmp(v, "baseline") == 0;
}

bool ProcessorRunsV3()
{
#if TFD_SIMD_HAVE_V3
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
    __builtin_cpu_supports("bmi2");
#else
  return false;
#endif
}
} // namespace

bool UseKernels()
{
#if TFD_SIMD_KERNELS
  static const bool use = !BaselineForced();
  return use;
#else
  return false;
#endif
}

bool UseV3()
{
  static const bool use = UseKernels() && ProcessorRunsV3();
  return use;
}

} // namespace simd
} // namespace tfd
