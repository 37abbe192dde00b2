#include "LargeBuffer.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace tfd
{

namespace
{
constexpr std::size_t HugePage = std::size_t(2) << 20;

bool IsLarge(std::size_t bytes)
{
  return bytes >= HugePage;
}
} // namespace

void* AllocateLarge(std::size_t bytes)
{
  if (!IsLarge(bytes))
  {
    return std::malloc(bytes > 0 ? bytes : 1);
  }
  const std::size_t rounded = (bytes + HugePage - 1) / HugePage * HugePage;
  if (rounded < bytes)
  {
    return nullptr;
  }
  void* p = std::aligned_alloc(HugePage, rounded);
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  if (p)
  {
    // Only advice: where the kernel does not give huge pages the memory works as usual.
    madvise(p, rounded, MADV_HUGEPAGE);
  }
#endif
  return p;
}

void FreeLarge(void* p, std::size_t) noexcept
{
  std::free(p);
}

} // namespace tfd
