// Meshes: surfaces made for the tests (spheres, tori, ellipsoids, cylinders, flat sheets placed
// anywhere in 3D), and CGAL's data set, extracted by the build (TFD_TEST_MESHES).
#ifndef tfd_Testing_Meshes_h
#define tfd_Testing_Meshes_h

#include "OffFile.h"
#include "SurfaceShapes.h"
#include "SurfaceMesh.h"

#include <array>
#include <cmath>
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace tfdtest
{

constexpr double SurfacePi = 3.14159265358979323846;

/// An icosphere (SurfaceShapes.h).
inline tfd::TriangleSoup Icosphere(int levels, double radius = 1.0)
{
  return tfd::Icosphere(levels, radius);
}

/// A surface z = f(u, v) style parametric grid: nu x nv vertices of point(i / nu, j / nv)
/// (i, j wrapping where `wrapU` / `wrapV`), two triangles a cell, counterclockwise in (u, v).
inline tfd::TriangleSoup ParametricGrid(int nu, int nv, bool wrapU, bool wrapV,
  const std::function<std::array<double, 3>(double, double)>& point)
{
  tfd::TriangleSoup soup;
  const int pu = wrapU ? nu : nu + 1, pv = wrapV ? nv : nv + 1;
  for (int j = 0; j < pv; ++j)
  {
    for (int i = 0; i < pu; ++i)
    {
      const auto p = point(static_cast<double>(i) / nu, static_cast<double>(j) / nv);
      soup.xyz.insert(soup.xyz.end(), p.begin(), p.end());
    }
  }
  const auto id = [&](int i, int j) { return static_cast<std::int64_t>((j % pv) * pu + (i % pu)); };
  for (int j = 0; j < nv; ++j)
  {
    for (int i = 0; i < nu; ++i)
    {
      const auto a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      soup.triangles.insert(soup.triangles.end(), { a, b, c, a, c, d });
    }
  }
  return soup;
}

/// The torus of radii R (around the z axis) and r (of the tube), outward-facing.
inline tfd::TriangleSoup Torus(int nu, int nv, double R = 1.0, double r = 0.4)
{
  return ParametricGrid(nu, nv, true, true, [R, r](double u, double v) {
    const double a = 2.0 * SurfacePi * u, b = 2.0 * SurfacePi * v;
    return std::array<double, 3>{ (R + r * std::cos(b)) * std::cos(a),
      (R + r * std::cos(b)) * std::sin(a), r * std::sin(b) };
  });
}

/// The open cylinder of radius r around the z axis from z = 0 to z = height, outward-facing.
inline tfd::TriangleSoup Cylinder(int nu, int nv, double r = 1.0, double height = 2.0)
{
  return ParametricGrid(nu, nv, true, false, [r, height](double u, double v) {
    const double a = 2.0 * SurfacePi * u;
    return std::array<double, 3>{ r * std::cos(a), r * std::sin(a), height * v };
  });
}

/// The ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1: an icosphere scaled along the axes.
inline tfd::TriangleSoup Ellipsoid(int levels, double a, double b, double c)
{
  auto soup = Icosphere(levels);
  for (std::size_t i = 0; i < soup.xyz.size(); i += 3)
  {
    soup.xyz[i] *= a;
    soup.xyz[i + 1] *= b;
    soup.xyz[i + 2] *= c;
  }
  return soup;
}

/// A flat n x n grid over [-1, 1]^2 split like tfd::TriangleMesh::FromGrid splits a grid, moved
/// by the rotation R (row major) and the shift s.
inline tfd::TriangleSoup FlatSheet(int n, const std::array<double, 9>& R, const std::array<double, 3>& s)
{
  tfd::TriangleSoup soup;
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const double x = -1.0 + 2.0 * i / (n - 1), y = -1.0 + 2.0 * j / (n - 1);
      for (int c = 0; c < 3; ++c)
      {
        soup.xyz.push_back(R[3 * c] * x + R[3 * c + 1] * y + s[c]);
      }
    }
  }
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const std::int64_t a = j * n + i;
      soup.triangles.insert(soup.triangles.end(), { a, a + 1, a + n + 1, a, a + n + 1, a + n });
    }
  }
  return soup;
}

/// The rotation Rz(az) Ry(ay) Rx(ax), row major.
inline std::array<double, 9> Rotation(double ax, double ay, double az)
{
  const double cx = std::cos(ax), sx = std::sin(ax), cy = std::cos(ay), sy = std::sin(ay),
               cz = std::cos(az), sz = std::sin(az);
  return { cz * cy, cz * sy * sx - sz * cx, cz * sy * cx + sz * sx, sz * cy, sz * sy * sx + cz * cx,
    sz * sy * cx - cz * sx, -sy, cy * sx, cy * cx };
}

/// The soup moved: each point p to s (R p) + shift.
inline tfd::TriangleSoup Moved(tfd::TriangleSoup soup, const std::array<double, 9>& R,
  const std::array<double, 3>& shift, double s = 1.0)
{
  for (std::size_t i = 0; i < soup.xyz.size(); i += 3)
  {
    const double p[3] = { soup.xyz[i], soup.xyz[i + 1], soup.xyz[i + 2] };
    for (int r = 0; r < 3; ++r)
    {
      soup.xyz[i + r] =
        s * (R[3 * r] * p[0] + R[3 * r + 1] * p[1] + R[3 * r + 2] * p[2]) + shift[r];
    }
  }
  return soup;
}

/// The ellipsoid x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 from an icosphere turned by R first, so that
/// the mesh shares none of the ellipsoid's symmetries.
inline tfd::TriangleSoup TurnedEllipsoid(
  int levels, double a, double b, double c, const std::array<double, 9>& R)
{
  const std::array<double, 3> none = { 0.0, 0.0, 0.0 };
  return Moved(Moved(Icosphere(levels), R, none), { a, 0.0, 0.0, 0.0, b, 0.0, 0.0, 0.0, c }, none);
}

inline tfd::SurfaceMesh Build(const tfd::TriangleSoup& soup)
{
  return tfd::SurfaceMesh::FromTriangles(soup.xyz, soup.triangles);
}

/// A mesh of CGAL's data set (for example "bunny00", "eight", "knot1"), or an empty soup when
/// the build found no data set (the caller skips).
inline tfd::TriangleSoup CgalMesh(const std::string& name)
{
#ifdef TFD_TEST_MESHES
  return tfd::ReadOffFile(std::string(TFD_TEST_MESHES) + "/" + name + ".off");
#else
  (void)name;
  return {};
#endif
}

} // namespace tfdtest

#endif
