#include "detail/FieldCombination.h"

#include <cstddef>
#include <limits>

namespace tfd
{
namespace detail
{

void CombinePixels(const CombineRun& r, int begin, int end)
{
  for (int i = begin; i < end; ++i)
  {
    SymmetricTensor a, b;
    double wl = 0.0, dl = std::numeric_limits<double>::infinity(), wu = 0.0;
    if (r.lineDistance)
    {
      dl = r.lineDistance[i];
      wl = Falling(r.lineDistance[i], r.lineMax, r.lineScale);
      a = DirectionTensor(r.lineDirection[2 * i], r.lineDirection[2 * i + 1]);
    }
    if (r.user)
    {
      const float* u = r.user + 4 * static_cast<std::ptrdiff_t>(i);
      b = { u[0], u[1], u[2] };
      wu = Falling(u[3], r.userMax, r.userScale);
    }
    const float* s = r.structure + 4 * static_cast<std::ptrdiff_t>(i);
    const double confidence = ColorConfidence(s[3], r.colorFloor, r.colorScale);
    EquationThree(a, wl, dl, b, wu, [s] { return UnitTrace({ s[0], s[1], s[2] }); }, confidence,
      r.band, r.tensors[i], r.lineWeights[i], r.userWeights[i], r.colorWeights[i]);
  }
}

} // namespace detail
} // namespace tfd
