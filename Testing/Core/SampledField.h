// SampledField: a design sampled onto a triangulated grid, the input of the topology tests.
#ifndef tfd_Testing_SampledField_h
#define tfd_Testing_SampledField_h

#include "BasisField.h"
#include "GaussianBlur.h"
#include "TriangleMesh.h"

#include <random>
#include <vector>

namespace tfdtest
{

struct SampledField
{
  tfd::TriangleMesh mesh;
  std::vector<double> u, v;
};

/// A design of one element of the given type (decay 1).
inline tfd::Design OneElement(tfd::ElementType type, double x, double y, double rotation)
{
  tfd::Design d;
  d.decay = 1.0;
  tfd::DesignElement e;
  e.type = type;
  e.center = { x, y };
  e.rotation = rotation;
  d.elements.push_back(e);
  return d;
}

/// The design on an n x n grid over [-1, 1]^2 (spacing 2 / (n - 1)).
inline SampledField Sample(const tfd::Design& design, int n = 101)
{
  tfd::Domain domain;
  domain.bounds = { -1.0, 1.0, -1.0, 1.0 };
  domain.resolution = { n, n };
  const tfd::Grid grid = tfd::DomainGrid(domain);
  SampledField f{ tfd::TriangleMesh::FromGrid(grid), {}, {} };
  f.u.resize(static_cast<std::size_t>(n) * n);
  f.v.resize(f.u.size());
  tfd::BasisField(design).EvaluateGrid(grid, f.u.data(), f.v.data());
  return f;
}

/// Lightly smoothed random tensors on an nx x ny grid over [0, nx - 1] x [0, ny - 1] (spacing
/// 1): u and v uniform in [-1, 1] at every point, then blurred with a Gaussian of standard
/// deviation `sigma` grid steps (separable, truncated at 3 sigma, borders clamped). A field with
/// thousands of degenerate points, reproducible from the seed.
inline SampledField SmoothedNoise(int nx, int ny, double sigma, unsigned seed)
{
  tfd::Grid grid;
  grid.size[0] = nx;
  grid.size[1] = ny;
  SampledField f{ tfd::TriangleMesh::FromGrid(grid), {}, {} };
  const std::size_t n = static_cast<std::size_t>(nx) * ny;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  f.u.resize(n);
  f.v.resize(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    f.u[k] = unit(rng);
    f.v[k] = unit(rng);
  }
  f.u = Blur(f.u, nx, ny, sigma);
  f.v = Blur(f.v, nx, ny, sigma);
  return f;
}

} // namespace tfdtest

#endif
