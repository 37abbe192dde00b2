// SpatialHash: the integer cells of the topology code's spatial hashes (clustering degenerate
// points, keeping hyperstreamline seeds apart). Internal to tfdCoreTopology.
#ifndef tfd_SpatialHash_h
#define tfd_SpatialHash_h

#include <cmath>

namespace tfd
{
namespace detail
{

/// floor(c / size) as an integer, clamped to +-2^52 (NaN: 0). A coordinate far beyond size * 2^63
/// would otherwise convert with undefined behaviour (a design domain at 1e20 with cells of 1e-2,
/// say). Clamping moves far cells together but never apart, so two points less than one cell
/// apart still land in the same or neighbouring cells, which is all the neighbour searches use:
/// far points only share a cell, and the exact distance test after it keeps them apart.
inline long long CellOf(double c, double size)
{
  constexpr double limit = 4503599627370496.0; // 2^52, far from overflowing when offset by +-1
  const double cell = std::floor(c / size);
  if (cell >= -limit && cell <= limit)
  {
    return static_cast<long long>(cell);
  }
  if (cell > limit)
  {
    return static_cast<long long>(limit);
  }
  return cell < -limit ? -static_cast<long long>(limit) : 0;
}

/// The hash key of cell (x, y), in unsigned arithmetic: it wraps where a signed product of
/// clamped cells would overflow.
inline unsigned long long CellKey(long long x, long long y)
{
  return static_cast<unsigned long long>(x) * 73856093ULL ^
    static_cast<unsigned long long>(y) * 19349663ULL;
}

} // namespace detail
} // namespace tfd

#endif
