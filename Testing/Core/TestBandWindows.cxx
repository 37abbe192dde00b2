// The line field's band windows (BandWindows.h) against the nearest sample found pixel by pixel.
#include "detail/BandWindows.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <random>
#include <vector>

namespace
{
struct Window
{
  float qx, qy;
  int xa, xb, ya, yb;
};

// Windows of 1 to 13 columns (clipped at the raster's edges, as the band's are) around samples
// anywhere in a 40 x 30 raster, some of them on the same spot (ties: the first one stays).
std::vector<Window> RandomWindows(std::mt19937& rng, int count)
{
  std::uniform_real_distribution<float> x(-3.0f, 43.0f), y(-3.0f, 33.0f);
  std::vector<Window> w;
  for (int i = 0; i < count; ++i)
  {
    const float qx = i % 7 == 3 && !w.empty() ? w.back().qx : x(rng);
    const float qy = i % 7 == 3 && !w.empty() ? w.back().qy : y(rng);
    const int cx = static_cast<int>(qx + 0.5f), cy = static_cast<int>(qy + 0.5f);
    const int half = 6 - i % 7;
    w.push_back({ qx, qy, std::max(0, cx - half), std::min(39, cx + half), std::max(0, cy - 6),
      std::min(29, cy + 6) });
  }
  return w;
}

void Apply(const std::vector<Window>& windows,
  std::vector<float>& near2, std::vector<int>& nearest)
{
  near2.assign(40 * 30, std::numeric_limits<float>::infinity());
  nearest.assign(near2.size(), -1);
  for (std::size_t i = 0; i < windows.size(); ++i)
  {
    const Window& w = windows[i];
    if (w.xa <= w.xb && w.ya <= w.yb)
    {
      tfd::detail::BandWindow(w.qx, w.qy, w.xa, w.xb, w.ya, w.yb, static_cast<int>(i), 40, near2.data(), nearest.data());
    }
  }
}
} // namespace

TEST(BandWindows, KeepEachPixelsNearestSample)
{
  std::mt19937 rng(4);
  const std::vector<Window> windows = RandomWindows(rng, 300);
  std::vector<float> near2;
  std::vector<int> nearest;
  Apply(windows, near2, nearest);
  int reached = 0;
  for (int y = 0; y < 30; ++y)
  {
    for (int x = 0; x < 40; ++x)
    {
      // The first of the windows holding the pixel with the smallest squared distance.
      float best = std::numeric_limits<float>::infinity();
      int which = -1;
      for (std::size_t i = 0; i < windows.size(); ++i)
      {
        const Window& w = windows[i];
        if (x < w.xa || x > w.xb || y < w.ya || y > w.yb)
        {
          continue;
        }
        const float ex = static_cast<float>(x) - w.qx, ey = static_cast<float>(y) - w.qy;
        const float d2 = ex * ex + ey * ey;
        if (d2 < best)
        {
          best = d2;
          which = static_cast<int>(i);
        }
      }
      const std::size_t at = static_cast<std::size_t>(y) * 40 + x;
      EXPECT_EQ(near2[at], best) << x << " " << y;
      EXPECT_EQ(nearest[at], which) << x << " " << y;
      reached += which >= 0;
    }
  }
  EXPECT_GT(reached, 1000);
}
