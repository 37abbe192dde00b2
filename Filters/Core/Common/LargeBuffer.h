// LargeBuffer: an allocator for big arrays that asks the kernel for huge pages.
//
// Touching fresh memory costs a page fault per 4 KiB page; on virtual machines each fault is
// expensive (about 28 us here, so 40 MB of fresh scratch costs some 290 ms before any work is
// done). Blocks of 2 MiB or more are therefore allocated 2 MiB-aligned and, on Linux, marked
// for transparent huge pages (madvise MADV_HUGEPAGE), which cuts the faults by 512 times where
// the kernel allows it. Smaller blocks, and other systems, get ordinary memory.
#ifndef tfd_LargeBuffer_h
#define tfd_LargeBuffer_h

#include <cstddef>
#include <new>
#include <type_traits>
#include <utility>
#include <vector>

namespace tfd
{

/// Allocates at least `bytes`; returns nullptr on failure.
void* AllocateLarge(std::size_t bytes);
/// Frees what AllocateLarge returned for the same `bytes`.
void FreeLarge(void* p, std::size_t bytes) noexcept;

template <typename T>
struct LargeAllocator
{
  using value_type = T;

  LargeAllocator() = default;
  template <typename U>
  LargeAllocator(const LargeAllocator<U>&) noexcept
  {
  }

  T* allocate(std::size_t n)
  {
    if (n > static_cast<std::size_t>(-1) / sizeof(T))
    {
      throw std::bad_array_new_length();
    }
    void* p = AllocateLarge(n * sizeof(T));
    if (!p)
    {
      throw std::bad_alloc();
    }
    return static_cast<T*>(p);
  }
  void deallocate(T* p, std::size_t n) noexcept { FreeLarge(p, n * sizeof(T)); }

  template <typename U>
  bool operator==(const LargeAllocator<U>&) const noexcept
  {
    return true;
  }
  template <typename U>
  bool operator!=(const LargeAllocator<U>&) const noexcept
  {
    return false;
  }
};

/// A std::vector whose big storage comes in huge pages.
template <typename T>
using LargeVector = std::vector<T, LargeAllocator<T>>;

/// LargeAllocator whose vectors leave new elements default-initialized: resize() does not zero
/// floats, so pages a caller never writes are never touched. For buffers whose every element is
/// written before it is read.
template <typename T>
struct LargeUninitializedAllocator : LargeAllocator<T>
{
  template <typename U>
  struct rebind
  {
    using other = LargeUninitializedAllocator<U>;
  };

  LargeUninitializedAllocator() = default;
  template <typename U>
  LargeUninitializedAllocator(const LargeUninitializedAllocator<U>&) noexcept
  {
  }

  template <typename U>
  void construct(U* p) noexcept(std::is_nothrow_default_constructible<U>::value)
  {
    ::new (static_cast<void*>(p)) U;
  }
  template <typename U, typename... Args>
  void construct(U* p, Args&&... args)
  {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

/// A LargeVector that resize() leaves unwritten.
template <typename T>
using LargeBufferVector = std::vector<T, LargeUninitializedAllocator<T>>;

} // namespace tfd

#endif
