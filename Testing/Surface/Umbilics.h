// Umbilics: where a tensor field on a SurfaceMesh is isotropic, found the simple way for the
// curvature tests and benchmark. It will give way to the surface topology code once that is in
// the core; until then it keeps those tests independent of it.
//
// The winding of each triangle as docs/internals/surfaces.md defines it: the angles Delta from
// each corner's deviator carried along an edge to the next corner's, plus twice the triangle's
// curvature Omega, sum to 2 pi times the triangle's (vector) index; the tensor index is half of
// it. Triangles that wind are merged when closer than `mergeDistance` (one wide degenerate point
// of a mesh can make several triangles wind, + and - about a zero), and the clusters whose
// indices do not cancel are reported.
#ifndef tfd_Testing_Umbilics_h
#define tfd_Testing_Umbilics_h

#include "SurfaceField.h"
#include "SurfaceMesh.h"

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdint>
#include <numeric>
#include <vector>

namespace tfdtest
{

struct Umbilic
{
  tfd::SurfaceMesh::Vector position; ///< the mean of its triangles' zeros
  double index = 0.0;                ///< tensor index: +-1/2, +-1, ...
};

inline double Distance(const tfd::SurfaceMesh::Vector& a, const tfd::SurfaceMesh::Vector& b)
{
  return std::sqrt(
    (a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

inline int TriangleWinding(
  const tfd::SurfaceMesh& mesh, const tfd::SurfaceField& field, std::int64_t t)
{
  const auto v = mesh.Triangle(t);
  double turn = 2.0 * mesh.Curvature(t);
  for (int k = 0; k < 3; ++k)
  {
    const std::complex<double> from(field.u[v[k]], field.v[v[k]]),
      to(field.u[v[(k + 1) % 3]], field.v[v[(k + 1) % 3]]);
    turn += std::arg(to / tfd::SurfaceMesh::Transport(from, mesh.Connection(t, k)));
  }
  return static_cast<int>(std::lround(turn / (2.0 * 3.14159265358979323846)));
}

/// Where the field, linear in the triangle's corner values carried to corner 0, is zero
/// (clamped to the triangle).
inline tfd::SurfaceMesh::Vector ZeroInTriangle(
  const tfd::SurfaceMesh& mesh, const tfd::SurfaceField& field, std::int64_t t)
{
  const auto v = mesh.Triangle(t);
  const auto at = [&](int k) {
    return std::complex<double>(field.u[v[k]], field.v[v[k]]);
  };
  // Edge 0 runs from corner 0 to 1 and edge 2 from corner 2 to 0.
  const std::complex<double> w0 = at(0),
                             d1 = tfd::SurfaceMesh::Transport(at(1), -mesh.Connection(t, 0)) - w0,
                             d2 = tfd::SurfaceMesh::Transport(at(2), mesh.Connection(t, 2)) - w0;
  // w0 + s d1 + r d2 = 0, by Cramer's rule on the real and imaginary parts.
  const double det = d1.real() * d2.imag() - d1.imag() * d2.real();
  double s = det != 0.0 ? (-w0.real() * d2.imag() + w0.imag() * d2.real()) / det : 1.0 / 3.0;
  double r = det != 0.0 ? (-d1.real() * w0.imag() + d1.imag() * w0.real()) / det : 1.0 / 3.0;
  s = std::clamp(s, 0.0, 1.0);
  r = std::clamp(r, 0.0, 1.0 - s);
  tfd::SurfaceMesh::Vector x;
  for (int c = 0; c < 3; ++c)
  {
    x[c] = mesh.Point(v[0])[c] + s * (mesh.Point(v[1])[c] - mesh.Point(v[0])[c]) +
      r * (mesh.Point(v[2])[c] - mesh.Point(v[0])[c]);
  }
  return x;
}

inline std::vector<Umbilic> FindUmbilics(
  const tfd::SurfaceMesh& mesh, const tfd::SurfaceField& field, double mergeDistance)
{
  struct Winding
  {
    tfd::SurfaceMesh::Vector zero;
    int index;
  };
  std::vector<Winding> winding;
  for (std::int64_t t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const int index = TriangleWinding(mesh, field, t);
    if (index != 0)
    {
      const auto c = ZeroInTriangle(mesh, field, t);
      winding.push_back({ c, index });
    }
  }
  // Single linkage by distance (few triangles wind, so all pairs will do).
  std::vector<std::size_t> cluster(winding.size());
  std::iota(cluster.begin(), cluster.end(), std::size_t(0));
  const auto root = [&cluster](std::size_t i) {
    while (cluster[i] != i)
    {
      i = cluster[i] = cluster[cluster[i]];
    }
    return i;
  };
  for (std::size_t i = 0; i < winding.size(); ++i)
  {
    for (std::size_t j = i + 1; j < winding.size(); ++j)
    {
      if (Distance(winding[i].zero, winding[j].zero) < mergeDistance)
      {
        cluster[root(i)] = root(j);
      }
    }
  }
  std::vector<Umbilic> found;
  for (std::size_t r = 0; r < winding.size(); ++r)
  {
    if (root(r) != r)
    {
      continue;
    }
    Umbilic u;
    u.position = { 0.0, 0.0, 0.0 };
    int index = 0, members = 0;
    for (std::size_t i = 0; i < winding.size(); ++i)
    {
      if (root(i) == r)
      {
        index += winding[i].index;
        ++members;
        for (int c = 0; c < 3; ++c)
        {
          u.position[c] += winding[i].zero[c];
        }
      }
    }
    if (index != 0)
    {
      for (double& c : u.position)
      {
        c /= members;
      }
      u.index = 0.5 * index;
      found.push_back(u);
    }
  }
  return found;
}

/// The four umbilics of x^2/a^2 + y^2/b^2 + z^2/c^2 = 1 with a > b > c: in the xz-plane at
/// x = +-a sqrt((a^2 - b^2) / (a^2 - c^2)), z = +-c sqrt((b^2 - c^2) / (a^2 - c^2)).
inline std::vector<tfd::SurfaceMesh::Vector> EllipsoidUmbilics(double a, double b, double c)
{
  const double x = a * std::sqrt((a * a - b * b) / (a * a - c * c)),
               z = c * std::sqrt((b * b - c * c) / (a * a - c * c));
  return { { x, 0.0, z }, { x, 0.0, -z }, { -x, 0.0, z }, { -x, 0.0, -z } };
}

/// For each analytic umbilic the distance to the nearest found one.
inline std::vector<double> UmbilicErrors(
  const std::vector<Umbilic>& found, const std::vector<tfd::SurfaceMesh::Vector>& exact)
{
  std::vector<double> errors;
  for (const auto& e : exact)
  {
    double best = INFINITY;
    for (const auto& u : found)
    {
      best = std::min(best, Distance(u.position, e));
    }
    errors.push_back(best);
  }
  return errors;
}

} // namespace tfdtest

#endif
