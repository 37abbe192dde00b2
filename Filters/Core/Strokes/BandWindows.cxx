#include "detail/BandWindows.h"

#include <cstddef>

namespace tfd
{
namespace detail
{

void BandWindow(float qx, float qy, int xa, int xb, int ya, int yb, int index, int width,
  float* near2, int* nearest)
{
  for (int y = ya; y <= yb; ++y)
  {
    const float ey = static_cast<float>(y) - qy;
    const float ey2 = ey * ey;
    float* n2 = near2 + static_cast<std::ptrdiff_t>(y) * width;
    int* id = nearest + static_cast<std::ptrdiff_t>(y) * width;
    // Both stores unconditional, as selects: the loop then has no branch to vectorize around.
    for (int x = xa; x <= xb; ++x)
    {
      const float ex = static_cast<float>(x) - qx;
      const float d2 = ex * ex + ey2;
      const bool better = d2 < n2[x];
      n2[x] = better ? d2 : n2[x];
      id[x] = better ? index : id[x];
    }
  }
}

} // namespace detail
} // namespace tfd
