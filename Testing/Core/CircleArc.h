// CircleArc: a cubic line-singularity spline on a circle, for tests and benchmarks of the
// stroke fields.
#ifndef tfd_Testing_CircleArc_h
#define tfd_Testing_CircleArc_h

#include "LineSingularity.h"

#include <cmath>

namespace tfdtest
{

/// The cubic piece of the circle (centre (cx, cy), radius r, pixel frame) from angle a to angle
/// b: the usual Bezier approximation written in the power form f(t) = a0 + a1 t + a2 t^2 + a3 t^3.
inline tfd::LineSingularitySpline CircleArc(
  double cx, double cy, double r, double a, double b, int region)
{
  const double k = 4.0 / 3.0 * std::tan((b - a) / 4.0);
  const double p0[2] = { cx + r * std::cos(a), cy + r * std::sin(a) };
  const double p3[2] = { cx + r * std::cos(b), cy + r * std::sin(b) };
  const double p1[2] = { p0[0] - k * r * std::sin(a), p0[1] + k * r * std::cos(a) };
  const double p2[2] = { p3[0] + k * r * std::sin(b), p3[1] - k * r * std::cos(b) };
  tfd::LineSingularitySpline s;
  s.region = region;
  for (int d = 0; d < 2; ++d)
  {
    s.coefficients[0][d] = p0[d];
    s.coefficients[1][d] = 3.0 * (p1[d] - p0[d]);
    s.coefficients[2][d] = 3.0 * (p0[d] - 2.0 * p1[d] + p2[d]);
    s.coefficients[3][d] = -p0[d] + 3.0 * p1[d] - 3.0 * p2[d] + p3[d];
  }
  return s;
}

} // namespace tfdtest

#endif
