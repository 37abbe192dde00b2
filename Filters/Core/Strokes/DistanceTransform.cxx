#include "DistanceTransform.h"
#include "Parallel.h"

#include <opencv2/core.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstddef>
#include <limits>
#include <vector>

namespace tfd
{

namespace
{
// A column distance no source gives (larger than any real one, and still exact plus one).
constexpr float NoSource = 1e30f;

// Stripes of [begin, end) in parallel (ParallelFor makes a few per thread, so that uneven
// stripes still balance); f(first, last) gets a half-open range.
template <typename F>
void ForStripes(int begin, int end, F f)
{
  ParallelFor(begin, end, [&f](std::int64_t first, std::int64_t last) {
    f(static_cast<int>(first), static_cast<int>(last));
  });
}

// One row: the column distances g (NoSource where a column has none) in, the distances out.
// The envelope's parabola k has its apex at column v[k] and F[k] = g(v[k])^2 + v[k]^2; it is
// the lowest from breakpoint num[k] / den[k] (den > 0) on, parabola 0 from minus infinity. The
// envelope holds all that the distances need, so they overwrite g in place.
using detail::RowBuffers;

void RowPass(float* row, int n, RowBuffers& b)
{
  const std::size_t size = static_cast<std::size_t>(n);
  if (b.v.size() < size)
  {
    b.v.resize(size);
    b.F.resize(size);
    b.num.resize(size + 1);
    b.den.resize(size + 1);
  }
  int k = -1;
  for (int q = 0; q < n; ++q)
  {
    if (!(row[q] < NoSource))
    {
      continue;
    }
    const long long gq = static_cast<long long>(row[q]);
    const long long Fq = gq * gq + static_cast<long long>(q) * q;
    long long num = 0, den = 1;
    while (k >= 0)
    {
      // Where parabola q overtakes the envelope's last one: s = (Fq - Fp) / (2 (q - p)).
      const std::size_t kk = static_cast<std::size_t>(k);
      num = Fq - b.F[kk];
      den = 2LL * (q - b.v[kk]);
      if (k > 0 && num * b.den[kk] <= b.num[kk] * den)
      {
        --k; // parabola k is nowhere the lowest
        continue;
      }
      break;
    }
    ++k;
    const std::size_t kk = static_cast<std::size_t>(k);
    b.v[kk] = q;
    b.F[kk] = Fq;
    b.num[kk] = num;
    b.den[kk] = den;
  }
  if (k < 0)
  {
    std::fill(row, row + n, std::numeric_limits<float>::infinity());
    return;
  }
  const int last = k;
  k = 0;
  for (int x = 0; x < n; ++x)
  {
    // Move on while the next parabola's breakpoint lies before x: num / den < x.
    while (k < last &&
      b.num[static_cast<std::size_t>(k) + 1] < static_cast<long long>(x) * b.den[static_cast<std::size_t>(k) + 1])
    {
      ++k;
    }
    const long long p = b.v[static_cast<std::size_t>(k)];
    const long long gp2 = b.F[static_cast<std::size_t>(k)] - p * p;
    const long long d2 = (x - p) * (x - p) + gp2;
    row[x] = std::sqrt(static_cast<float>(d2));
  }
}
} // namespace

void EuclideanDistanceTransform(
  const unsigned char* sources, int width, int height, float* distances)
{
  detail::ColumnDistances(sources, width, height, distances);
  ForStripes(0, height, [&](int first, int last) {
    RowBuffers buffers;
    detail::RowDistances(distances, width, first, last, buffers);
  });
}

namespace detail
{

} // namespace detail

namespace
{
// Columns x0 to x1 walked row by row (the inner loop runs along a row, so it vectorizes): down,
// then up.
void ColumnStrip(const unsigned char* sources, std::size_t W, int height, std::size_t x0,
  std::size_t x1, float* distances)
{
  for (std::size_t x = x0; x < x1; ++x)
  {
    distances[x] = sources[x] != 0 ? 0.0f : NoSource;
  }
  for (int y = 1; y < height; ++y)
  {
    const unsigned char* s = sources + static_cast<std::size_t>(y) * W;
    float* d = distances + static_cast<std::size_t>(y) * W;
    const float* above = d - W;
    for (std::size_t x = x0; x < x1; ++x)
    {
      d[x] = s[x] != 0 ? 0.0f : std::min(above[x] + 1.0f, NoSource);
    }
  }
  for (int y = height - 2; y >= 0; --y)
  {
    float* d = distances + static_cast<std::size_t>(y) * W;
    const float* below = d + W;
    for (std::size_t x = x0; x < x1; ++x)
    {
      d[x] = std::min(d[x], below[x] + 1.0f);
    }
  }
}
} // namespace

namespace detail
{

void ColumnDistances(const unsigned char* sources, int width, int height, float* distances)
{
  const std::size_t W = static_cast<std::size_t>(width);
  // Strips of neighbouring columns.
  constexpr int Strip = 64;
  ForStripes(0, (width + Strip - 1) / Strip, [&](int first, int last) {
    const std::size_t x0 = static_cast<std::size_t>(first) * Strip;
    const std::size_t x1 = std::min(W, static_cast<std::size_t>(last) * Strip);
    ColumnStrip(sources, W, height, x0, x1, distances);
  });
}

void RowDistances(float* distances, int width, int y0, int y1, RowBuffers& buffers)
{
  for (int y = y0; y < y1; ++y)
  {
    RowPass(distances + static_cast<std::size_t>(y) * static_cast<std::size_t>(width), width,
      buffers);
  }
}

} // namespace detail

} // namespace tfd
