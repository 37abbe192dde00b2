// TriangleIndex: the index kernels of SurfaceTransport, inline for the detector's pass over
// every triangle. Internal to tfdCoreSurface.
//
// index = Turns - K_0 - K_1 - K_2 with K_k = round(x_k / 2 pi), x_k = theta_{k+1} - theta_k -
// 2 rho_k (SurfaceTransport.h). Most triangles are decided without an arctangent: each theta
// replaced by the middle of its octant is off by at most pi / 8, so x_k is known to within
// pi / 4; where that estimate is more than pi / 4 (with a margin) from the nearest odd multiple of
// pi, its K is the true one. Only edges whose values are more than about pi / 2 apart (after
// transport) need the arctangents.
#ifndef tfd_SurfaceTriangleIndex_h
#define tfd_SurfaceTriangleIndex_h

#include <algorithm>
#include <cmath>

namespace tfd
{
namespace detail
{

constexpr double SurfacePi = 3.14159265358979323846;

/// round(a), halves to even, for |a| < 2^51: odd (Round(-a) == -Round(a)) and free of branches
/// and library calls on the baseline x86-64 instruction set.
inline double Round(double a)
{
  constexpr double shift = 6755399441055744.0; // 1.5 * 2^52
  return (a + shift) - shift;
}

/// The argument of (u, v) in [-pi, pi]; a zero value points along -x (the symbolic
/// perturbation), and -0 counts as 0.
inline double Argument(double u, double v)
{
  return u == 0.0 && v == 0.0 ? SurfacePi : std::atan2(v + 0.0, u);
}

/// The octant code of (u, v): bits 0-2 the octant o, theta in [-pi + o pi / 4, -pi + (o + 1) pi / 4]
/// (o = 7 for a zero value, whose argument is pi), bit 3 set for a zero value.
inline unsigned char OctantCode(double u, double v)
{
  const int steep = std::abs(v) > std::abs(u);
  const int q = u >= 0.0 ? steep : 3 - steep;
  const int o = v >= 0.0 ? 4 + q : 3 - q;
  return static_cast<unsigned char>(u == 0.0 && v == 0.0 ? 15 : o);
}

/// round(a) for floats, |a| < 2^22, as Round.
inline float RoundFloat(float a)
{
  constexpr float shift = 12582912.0f; // 1.5 * 2^23
  return (a + shift) - shift;
}

/// For n triangles: x[k][i] = (o_{k+1} - o_k) - r_k in units of pi / 4, the estimates of x_k to
/// within 1 (the octants' error). Writes turns[i] = Turns - K_0 - K_1 - K_2 (the index, where
/// decided) and decided[i]: whether each |x_k - 8 K_k| <= 3, less a margin far above the float
/// rounding, so that K_k is the true one. Free of branches: the compiler vectorizes it.
inline void OctantIndices(int n, const float* const x[3], const signed char* turns,
  int* index, unsigned char* decided)
{
  for (int i = 0; i < n; ++i)
  {
    float off = 0.0f, sum = 0.0f;
    for (int k = 0; k < 3; ++k)
    {
      const float K = RoundFloat(x[k][i] * 0.125f);
      off = std::max(off, std::abs(x[k][i] - 8.0f * K));
      sum += K;
    }
    index[i] = turns[i] - static_cast<int>(sum);
    decided[i] = off <= 3.0f - 1e-3f;
  }
}

/// The sum of the K_k from the arguments theta_k and the connections 2 rho_k.
inline int ArgumentTurns(const double theta[3], const double twiceRho[3])
{
  int turns = 0;
  for (int k = 0; k < 3; ++k)
  {
    turns += static_cast<int>(Round(((theta[(k + 1) % 3] - theta[k]) - twiceRho[k]) * (0.5 / SurfacePi)));
  }
  return turns;
}

} // namespace detail
} // namespace tfd

#endif
