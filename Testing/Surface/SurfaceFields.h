// SurfaceFields: tensor fields for the surface topology tests: smooth random "ambient" tensor
// fields of 3D space restricted to a surface, rigid motions, and planar designs carried onto a
// flat sheet.
#ifndef tfd_Testing_SurfaceFields_h
#define tfd_Testing_SurfaceFields_h

#include "Meshes.h"
#include "SurfaceField.h"

#include <array>
#include <cmath>
#include <random>
#include <vector>

namespace tfdtest
{

using Matrix3 = std::array<double, 9>; // row major

/// A smooth symmetric tensor field of 3D space: a sum of outer products d d^T of random unit
/// directions, each weighted by a plane wave cos(k . x + phase) with |k| up to `waves` turns over
/// the size `scale`, plus a constant term. Restricted to a surface it has a few dozen degenerate
/// points, not none.
struct AmbientField
{
  struct Term
  {
    std::array<double, 3> d, k;
    double phase = 0.0, weight = 1.0;
  };
  std::vector<Term> terms;

  void Evaluate(const std::array<double, 3>& x, double tensor[9]) const
  {
    for (int c = 0; c < 9; ++c)
    {
      tensor[c] = 0.0;
    }
    for (const Term& t : terms)
    {
      const double a = t.weight * std::cos(t.k[0] * x[0] + t.k[1] * x[1] + t.k[2] * x[2] + t.phase);
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          tensor[3 * r + c] += a * t.d[r] * t.d[c];
        }
      }
    }
  }
};

inline std::array<double, 3> RandomDirection(std::mt19937& rng)
{
  std::normal_distribution<double> gauss;
  std::array<double, 3> d = { gauss(rng), gauss(rng), gauss(rng) };
  const double n = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  return { d[0] / n, d[1] / n, d[2] / n };
}

inline AmbientField RandomAmbientField(
  std::mt19937& rng, double scale, int terms = 6, double waves = 2.5)
{
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  AmbientField f;
  for (int j = 0; j < terms; ++j)
  {
    AmbientField::Term t;
    t.d = RandomDirection(rng);
    const std::array<double, 3> k = RandomDirection(rng);
    const double turns = j == 0 ? 0.0 : 2.0 * SurfacePi * waves * unit(rng) / scale;
    t.k = { turns * k[0], turns * k[1], turns * k[2] };
    t.phase = 2.0 * SurfacePi * unit(rng);
    t.weight = 0.5 + unit(rng);
    f.terms.push_back(t);
  }
  return f;
}

/// The ambient field at each vertex, restricted to its tangent plane (SurfaceMesh::ToFrame).
inline tfd::SurfaceField Restrict(const tfd::SurfaceMesh& mesh, const AmbientField& field)
{
  tfd::SurfaceField f;
  f.u.resize(static_cast<std::size_t>(mesh.NumberOfPoints()));
  f.v.resize(f.u.size());
  double tensor[9];
  for (tfd::SurfaceMesh::Id p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    field.Evaluate(mesh.Point(p), tensor);
    const std::complex<double> w = mesh.ToFrame(p, tensor);
    f.u[p] = w.real();
    f.v[p] = w.imag();
  }
  return f;
}

/// A random rotation (a random unit quaternion), row major.
inline Matrix3 RandomRotation(std::mt19937& rng)
{
  std::normal_distribution<double> gauss;
  double q[4] = { gauss(rng), gauss(rng), gauss(rng), gauss(rng) };
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double w = q[0] / n, x = q[1] / n, y = q[2] / n, z = q[3] / n;
  return { 1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w), 2 * (x * y + z * w),
    1 - 2 * (x * x + z * z), 2 * (y * z - x * w), 2 * (x * z - y * w), 2 * (y * z + x * w),
    1 - 2 * (x * x + y * y) };
}

inline std::array<double, 3> Apply(const Matrix3& R, const std::array<double, 3>& x,
  const std::array<double, 3>& shift = { 0.0, 0.0, 0.0 })
{
  std::array<double, 3> y;
  for (int r = 0; r < 3; ++r)
  {
    y[r] = R[3 * r] * x[0] + R[3 * r + 1] * x[1] + R[3 * r + 2] * x[2] + shift[r];
  }
  return y;
}

/// The ambient field seen through the motion: T'(R x + s) = R T(x) R^T (its terms turned).
inline AmbientField Moved(AmbientField field, const Matrix3& R, const std::array<double, 3>& shift)
{
  for (AmbientField::Term& t : field.terms)
  {
    t.d = Apply(R, t.d);
    t.k = Apply(R, t.k);
    t.phase -= t.k[0] * shift[0] + t.k[1] * shift[1] + t.k[2] * shift[2];
  }
  return field;
}

/// A planar deviator (u, v) at a vertex of a flat sheet moved by R: the planar tensor
/// [[u, v], [v, -u]] embedded as R T R^T, read in the vertex's frame.
inline std::complex<double> PlanarToFrame(const tfd::SurfaceMesh& mesh, tfd::SurfaceMesh::Id p,
  const Matrix3& R, double u, double v)
{
  const double planar[2][2] = { { u, v }, { v, -u } };
  double tensor[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      double s = 0.0;
      for (int i = 0; i < 2; ++i)
      {
        for (int j = 0; j < 2; ++j)
        {
          s += R[3 * r + i] * planar[i][j] * R[3 * c + j];
        }
      }
      tensor[3 * r + c] = s;
    }
  }
  return mesh.ToFrame(p, tensor);
}

} // namespace tfdtest

#endif
