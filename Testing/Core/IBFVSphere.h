// IBFVSphere: the unit sphere with its field of latitude circles (two centres at the poles) seen
// through an orthographic camera, and where each pixel's ray meets the sphere: an independent
// answer to "which way does the projected field run at this pixel" for the surface IBFV tests.
#ifndef tfd_Testing_IBFVSphere_h
#define tfd_Testing_IBFVSphere_h

#include "SurfaceIBFV.h"

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace tfdtest
{

/// A UV sphere (rings x sectors, the poles as single points) with per-point unit tangents along
/// the latitude circles, each with a random sign (a line field has none), zero at the poles.
inline tfd::IBFVSurface LatitudeSphere(int rings = 48, int sectors = 96, unsigned seed = 7)
{
  const double pi = 3.14159265358979323846;
  tfd::IBFVSurface s;
  std::mt19937 rng(seed);
  const auto add = [&](double x, double y, double z, double ex, double ey) {
    const double sign = (rng() & 1u) ? 1.0 : -1.0;
    s.xyz.insert(s.xyz.end(), { x, y, z });
    s.directions.insert(s.directions.end(), { sign * ex, sign * ey, 0.0 });
  };
  add(0.0, 0.0, 1.0, 0.0, 0.0);
  for (int r = 1; r < rings; ++r)
  {
    const double theta = pi * r / rings;
    for (int k = 0; k < sectors; ++k)
    {
      const double phi = 2.0 * pi * k / sectors;
      add(std::sin(theta) * std::cos(phi), std::sin(theta) * std::sin(phi), std::cos(theta),
        -std::sin(phi), std::cos(phi));
    }
  }
  add(0.0, 0.0, -1.0, 0.0, 0.0);
  const std::int64_t south = static_cast<std::int64_t>(s.xyz.size() / 3) - 1;
  const auto ring = [&](int r, int k) { return 1 + (r - 1) * sectors + (k % sectors); };
  for (int k = 0; k < sectors; ++k)
  {
    s.triangles.insert(s.triangles.end(), { 0, ring(1, k), ring(1, k + 1) });
    for (int r = 1; r + 1 < rings; ++r)
    {
      s.triangles.insert(s.triangles.end(), { ring(r, k), ring(r + 1, k), ring(r + 1, k + 1) });
      s.triangles.insert(s.triangles.end(), { ring(r, k), ring(r + 1, k + 1), ring(r, k + 1) });
    }
    s.triangles.insert(s.triangles.end(), { ring(rings - 1, k), south, ring(rings - 1, k + 1) });
  }
  return s;
}

/// An orthographic camera looking at the origin from azimuth az and elevation el (degrees,
/// elevation towards +z), half height `half` world units, into a size x size picture.
struct OrthoCamera
{
  std::array<double, 3> right{}, up{}, toViewer{};
  double half = 1.2;
  int size = 256;

  OrthoCamera(double az, double el, double halfHeight, int pixels)
    : half(halfHeight)
    , size(pixels)
  {
    const double d2r = 3.14159265358979323846 / 180.0;
    const double a = az * d2r, e = el * d2r;
    toViewer = { std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e) };
    right = { -std::sin(a), std::cos(a), 0.0 };
    up = { toViewer[1] * right[2] - toViewer[2] * right[1],
      toViewer[2] * right[0] - toViewer[0] * right[2],
      toViewer[0] * right[1] - toViewer[1] * right[0] };
  }

  /// World to clip: x_ndc = right . p / half, y_ndc = up . p / half, depth along -toViewer.
  tfd::IBFVView View() const
  {
    tfd::IBFVView v;
    v.width = v.height = size;
    for (int c = 0; c < 3; ++c)
    {
      v.worldToClip[c] = right[c] / half;
      v.worldToClip[4 + c] = up[c] / half;
      v.worldToClip[8 + c] = -toViewer[c] / 4.0;
    }
    v.worldToClip[15] = 1.0;
    return v;
  }

  /// Where the ray of pixel (i, j) meets the unit sphere on the viewer's side; false if it
  /// misses. normalZ: the normal's component towards the viewer.
  bool Hit(int i, int j, std::array<double, 3>& p, double& normalZ) const
  {
    const double x = ((i + 0.5) / size * 2.0 - 1.0) * half;
    const double y = ((j + 0.5) / size * 2.0 - 1.0) * half;
    const double r2 = x * x + y * y;
    if (r2 >= 1.0)
    {
      return false;
    }
    normalZ = std::sqrt(1.0 - r2);
    for (int c = 0; c < 3; ++c)
    {
      p[c] = x * right[c] + y * up[c] + normalZ * toViewer[c];
    }
    return true;
  }

  /// The screen angle (mod pi) of the latitude direction at p, or of the meridian direction.
  double ProjectedLatitudeAngle(const std::array<double, 3>& p, bool meridian = false) const
  {
    const double rho = std::hypot(p[0], p[1]);
    const double e[3] = { meridian ? p[2] * p[0] / rho : -p[1],
      meridian ? p[2] * p[1] / rho : p[0], meridian ? -rho : 0.0 };
    const double sx = e[0] * right[0] + e[1] * right[1] + e[2] * right[2];
    const double sy = e[0] * up[0] + e[1] * up[1] + e[2] * up[2];
    return std::atan2(sy, sx);
  }
};

} // namespace tfdtest

#endif
