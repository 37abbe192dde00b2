// TextureOrientation: the local orientation of a streaky picture from its structure tensor, and
// how well it follows a line field. Used to test IBFV pictures, from the CPU path and from a
// frame buffer alike.
//
// The structure tensor J = G_rho * (grad I grad I^T) of the picture (gradient by central
// differences after a Gaussian of sigma 1 pixel, averaged with a Gaussian of rho pixels) has its
// major eigenvector across the streaks, so the streaks run along its minor eigenvector at
// angle 1/2 atan2(2 Jxy, Jxx - Jyy) + pi/2.
#ifndef tfd_Testing_TextureOrientation_h
#define tfd_Testing_TextureOrientation_h

#include "DegeneratePoints.h"
#include "GaussianBlur.h"
#include "IBFV.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

namespace tfdtest
{

/// Streak orientation (radians, mod pi) per pixel of a w x h picture, rows from the bottom.
inline std::vector<double> StreakAngles(const std::vector<double>& picture, int w, int h,
  double rho = 6.0)
{
  const std::vector<double> smooth = Blur(picture, w, h, 1.0);
  std::vector<double> jxx(smooth.size()), jxy(smooth.size()), jyy(smooth.size());
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double gx =
        0.5 * (smooth[j * w + std::min(i + 1, w - 1)] - smooth[j * w + std::max(i - 1, 0)]);
      const double gy =
        0.5 * (smooth[std::min(j + 1, h - 1) * w + i] - smooth[std::max(j - 1, 0) * w + i]);
      jxx[j * w + i] = gx * gx;
      jxy[j * w + i] = gx * gy;
      jyy[j * w + i] = gy * gy;
    }
  }
  jxx = Blur(jxx, w, h, rho);
  jxy = Blur(jxy, w, h, rho);
  jyy = Blur(jyy, w, h, rho);
  std::vector<double> angle(smooth.size());
  for (std::size_t p = 0; p < angle.size(); ++p)
  {
    angle[p] = 0.5 * std::atan2(2.0 * jxy[p], jxx[p] - jyy[p]) + 0.5 * 3.14159265358979323846;
  }
  return angle;
}

/// The angle between two line directions (mod pi), in degrees, in [0, 90].
inline double LineAngleDegrees(double a, double b)
{
  const double pi = 3.14159265358979323846;
  double d = std::fmod(std::abs(a - b), pi);
  d = std::min(d, pi - d);
  return d * 180.0 / pi;
}

/// Per pixel of a picture of bounds: the field's eigenvector angle (world coordinates; NaN where
/// not defined), and whether the pixel is farther than `cells` typical edge lengths from every
/// degenerate point of the piecewise-linear field and `border` pixels from the edge.
struct FieldAtPixels
{
  std::vector<double> theta;
  std::vector<char> usable;
};

inline FieldAtPixels SampleFieldAtPixels(const tfd::TriangleMesh& mesh, const double* u,
  const double* v, const std::array<double, 4>& bounds, int w, int h, bool minor, double cells,
  int border)
{
  FieldAtPixels f;
  f.theta.assign(static_cast<std::size_t>(w) * h, std::nan(""));
  f.usable.assign(f.theta.size(), 0);
  tfd::DegeneratePointOptions options;
  options.merge = false;
  const std::vector<tfd::DegeneratePoint> points = tfd::FindDegeneratePoints(mesh, u, v, options);
  const double radius = cells * mesh.TypicalEdgeLength();
  const double dx = (bounds[1] - bounds[0]) / w, dy = (bounds[3] - bounds[2]) / h;
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double x = bounds[0] + (i + 0.5) * dx, y = bounds[2] + (j + 0.5) * dy;
      tfd::TriangleMesh::Id hint = -1;
      double wu = 0.0, wv = 0.0;
      if (!tfd::DeviatorAt(mesh, u, v, x, y, hint, wu, wv))
      {
        continue;
      }
      const std::size_t p = static_cast<std::size_t>(j) * w + i;
      f.theta[p] = 0.5 * std::atan2(wv, wu) + (minor ? 0.5 * 3.14159265358979323846 : 0.0);
      bool far = i >= border && j >= border && i < w - border && j < h - border;
      for (const auto& d : points)
      {
        far = far && std::hypot(d.x - x, d.y - y) > radius;
      }
      f.usable[p] = far;
    }
  }
  return f;
}

/// The fraction of usable pixels (among those `select` accepts) where the streaks of picture
/// follow theta within `degrees`. Pixels must be square for world and picture angles to agree.
template <typename Select>
double AgreementFraction(const std::vector<double>& streaks, const FieldAtPixels& field,
  double degrees, Select select, long* counted = nullptr)
{
  long n = 0, good = 0;
  for (std::size_t p = 0; p < streaks.size(); ++p)
  {
    if (!field.usable[p] || !select(field.theta[p]))
    {
      continue;
    }
    ++n;
    good += LineAngleDegrees(streaks[p], field.theta[p]) <= degrees;
  }
  if (counted)
  {
    *counted = n;
  }
  return n ? static_cast<double>(good) / n : 0.0;
}

} // namespace tfdtest

#endif
