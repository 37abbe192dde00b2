// LargeBuffer: big blocks are 2 MiB-aligned (so they can be huge pages), small ones are ordinary,
// and impossible sizes throw instead of wrapping around.
#include "LargeBuffer.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <numeric>

namespace
{

TEST(LargeBuffer, BigBlocksAreHugePageAligned)
{
  tfd::LargeVector<double> big(3u << 20); // 24 MiB
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(big.data()) % (std::uintptr_t(2) << 20), 0u);
  std::iota(big.begin(), big.end(), 0.0);
  EXPECT_EQ(big.back(), static_cast<double>(big.size() - 1));
  // Growing keeps the contents.
  big.resize(big.size() + 5, -1.0);
  EXPECT_EQ(big[12345], 12345.0);
  EXPECT_EQ(big.back(), -1.0);
}

TEST(LargeBuffer, SmallBlocksAndImpossibleSizes)
{
  tfd::LargeVector<int> small(10, 7);
  EXPECT_EQ(std::accumulate(small.begin(), small.end(), 0), 70);
  tfd::LargeAllocator<double> allocator;
  EXPECT_THROW(allocator.allocate(std::numeric_limits<std::size_t>::max() / 4),
    std::bad_array_new_length);
  EXPECT_EQ(tfd::AllocateLarge(std::numeric_limits<std::size_t>::max() - 16), nullptr);
}

} // namespace
