// FieldCombination: paper 2's eq. 3, the weighted combination of the line, user and colour
// tensor fields, and the per-pixel pieces it is made of (eq. 4 of a direction, unit trace, the
// falling weights 1 - d / d^max).
//
// CombinePixels evaluates it pixel by pixel from the fields as StrokeFields.cxx keeps them (in
// single precision, the sums in double precision). Internal to tfdCoreStrokes.
#ifndef tfd_FieldCombination_h
#define tfd_FieldCombination_h

#include "SymmetricTensor.h"

#include <algorithm>

namespace tfd
{
namespace detail
{

/// Eq. 4 of a direction, scaled to unit trace; zero for a zero direction.
inline SymmetricTensor DirectionTensor(double vx, double vy)
{
  const double n = vx * vx + vy * vy;
  if (!(n > 0.0))
  {
    return {};
  }
  const double r = 1.0 / n;
  return { vx * vx * r, vx * vy * r, vy * vy * r };
}

/// t scaled to unit trace; zero where the trace is not positive.
inline SymmetricTensor UnitTrace(const SymmetricTensor& t)
{
  const double tr = t.xx + t.yy;
  if (!(tr > 0.0))
  {
    return {};
  }
  const double r = 1.0 / tr;
  return { t.xx * r, t.xy * r, t.yy * r };
}

/// 1 - d / dmax as (dmax - d) * scale, scale = 1 / dmax (a multiplication where the pixel loops
/// would otherwise divide): exactly 0 at dmax, at most 1; 1 when dmax is 0.
inline double Falling(float d, float dmax, double scale)
{
  return dmax > 0.0f ? std::min(1.0, (static_cast<double>(dmax) - d) * scale) : 1.0;
}

/// 1 / dmax for Falling.
inline double FallingScale(float dmax)
{
  return dmax > 0.0f ? 1.0 / dmax : 0.0;
}

/// The colour confidence e_1 / e_1^max as min(1, e_1 scale), scale = 1 / e_1^max; zero where
/// e_1 is at most `floor` (no gradient there).
inline double ColorConfidence(double e1, double floor, double scale)
{
  return e1 > floor ? std::min(1.0, e1 * scale) : 0.0;
}

/// Eq. 3 at one pixel: T_L with its weight and d_L, T_U with its weight, T_C (colorTensor(),
/// asked only where w_C > 0) with the colour confidence; w_U and w_C faded in within `band` of
/// a line (0: no fade); turned by 90 degrees, (xx, xy, yy) -> (yy, -xy, xx). Zero where no
/// weight is positive.
template <typename ColorTensorOf>
inline void EquationThree(const SymmetricTensor& a, double wl, double dl, const SymmetricTensor& b,
  double wu, const ColorTensorOf& colorTensor, double confidence, double band,
  SymmetricTensor& tensor, double& lineWeight, double& userWeight, double& colorWeight)
{
  double f = 1.0;
  if (band > 0.0 && dl < band)
  {
    f = dl / band;
    f *= f;
  }
  wu *= f;
  const double wc = f * std::max(confidence - wl, 0.0);
  lineWeight = wl;
  userWeight = wu;
  colorWeight = wc;
  const double sum = wl + wu + wc;
  if (!(sum > 0.0))
  {
    tensor = {};
    return;
  }
  const double r = 1.0 / sum;
  const SymmetricTensor c = wc > 0.0 ? colorTensor() : SymmetricTensor{};
  tensor = { (wl * a.yy + wu * b.yy + wc * c.yy) * r, -((wl * a.xy + wu * b.xy + wc * c.xy) * r),
    (wl * a.xx + wu * b.xx + wc * c.xx) * r };
}

/// One run of neighbouring pixels of the same label; every pointer is at the run's first pixel.
struct CombineRun
{
  /// d_L and T_L's direction (two floats per pixel); null where the label has no line field
  /// (then T_L = 0, w_L = 0 and d_L is infinite).
  const float* lineDistance = nullptr;
  const float* lineDirection = nullptr;
  float lineMax = 0.0f;   ///< d_L^max
  double lineScale = 0.0; ///< FallingScale(d_L^max)
  /// T_U's three components and d_U, four floats per pixel; null where the label has no user
  /// field (T_U = 0, w_U = 0).
  const float* user = nullptr;
  float userMax = 0.0f;
  double userScale = 0.0;
  /// The colour structure tensor and its e_1, four floats per pixel; the confidence is
  /// min(1, e_1 colorScale) where e_1 > colorFloor, 0 elsewhere.
  const float* structure = nullptr;
  double colorFloor = 0.0, colorScale = 0.0;
  double band = 0.0; ///< the continuity band (0: no fade)
  /// Output: the combined tensors and the three weights.
  SymmetricTensor* tensors = nullptr;
  double* lineWeights = nullptr;
  double* userWeights = nullptr;
  double* colorWeights = nullptr;
};

/// Pixels [begin, end) of the run, one at a time.
void CombinePixels(const CombineRun& run, int begin, int end);

} // namespace detail
} // namespace tfd

#endif
