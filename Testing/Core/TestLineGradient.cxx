// One row of the line field's last pass (LineGradient.h): the pixel loop on a ramp and on a
// ridge.
#include "detail/LineGradient.h"

#include <gtest/gtest.h>

#include <cstring>
#include <limits>
#include <random>
#include <vector>

namespace
{
// Three rows of d_L and one row of everything else, of the given width.
struct Rows
{
  std::vector<float> up, d, down, near2, normals, distance, direction;
  std::vector<int> labels, nearest;
  explicit Rows(int w)
    : up(static_cast<std::size_t>(w))
    , d(up.size())
    , down(up.size())
    , near2(up.size(), std::numeric_limits<float>::infinity())
    , distance(up.size(), -7.0f)
    , direction(2 * up.size(), -7.0f)
    , labels(up.size(), 1)
    , nearest(up.size(), 0)
  {
  }
  tfd::detail::LineRow Row(int region)
  {
    tfd::detail::LineRow r;
    r.labels = labels.data();
    r.region = region;
    r.up = up.data();
    r.d = d.data();
    r.down = down.data();
    r.near2 = near2.data();
    r.nearest = nearest.data();
    r.normals = normals.data();
    r.normalStride = 3;
    r.width = static_cast<int>(d.size());
    r.distance = distance.data();
    r.direction = direction.data();
    return r;
  }
};

bool SameBits(const std::vector<float>& a, const std::vector<float>& b)
{
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(float)) == 0;
}
} // namespace

TEST(LineGradient, RampGivesItsSlopeAndRidgeTheNearestNormal)
{
  // d_L = 0.5 x + 2 y: the scaled Sobel gradient is (0.5, 2) away from the ends. Then a flat
  // row within the band takes the nearest sample's normal, and one beyond it keeps (0, 0).
  Rows rows(40);
  for (int x = 0; x < 40; ++x)
  {
    rows.up[static_cast<std::size_t>(x)] = 0.5f * x + 8.0f;
    rows.d[static_cast<std::size_t>(x)] = 0.5f * x + 10.0f;
    rows.down[static_cast<std::size_t>(x)] = 0.5f * x + 12.0f;
  }
  rows.labels[5] = 2; // another region's pixel: left as it was
  EXPECT_FLOAT_EQ(tfd::detail::LineRowPixels(rows.Row(1)), 0.5f * 39 + 10.0f);
  for (int x = 1; x < 39; ++x)
  {
    if (x == 5)
    {
      EXPECT_EQ(rows.distance[5], -7.0f);
      continue;
    }
    EXPECT_FLOAT_EQ(rows.direction[2 * static_cast<std::size_t>(x)], 0.5f) << x;
    EXPECT_FLOAT_EQ(rows.direction[2 * static_cast<std::size_t>(x) + 1], 2.0f) << x;
    EXPECT_EQ(rows.distance[static_cast<std::size_t>(x)], rows.d[static_cast<std::size_t>(x)]);
  }
  Rows flat(20);
  flat.normals = { 0.6f, 0.8f, 0.0f, -1.0f, 0.0f, 0.0f };
  for (int x = 0; x < 10; ++x)
  {
    flat.near2[static_cast<std::size_t>(x)] = 4.0f;
    flat.nearest[static_cast<std::size_t>(x)] = 1;
  }
  tfd::detail::LineRowPixels(flat.Row(1));
  EXPECT_EQ(flat.direction[6], -1.0f); // x = 3: sample 1's normal
  EXPECT_EQ(flat.direction[7], 0.0f);
  EXPECT_EQ(flat.direction[30], 0.0f); // x = 15: beyond the band, the vanishing gradient
  EXPECT_EQ(flat.direction[31], 0.0f);
}
