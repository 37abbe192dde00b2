// SampledField: a design sampled onto a triangulated grid, the input of the topology tests.
#ifndef tfd_Testing_SampledField_h
#define tfd_Testing_SampledField_h

#include "BasisField.h"
#include "TriangleMesh.h"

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

} // namespace tfdtest

#endif
