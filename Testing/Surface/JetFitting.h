// JetFitting: CGAL's Monge jet fitting (Cazals and Pouget) at every vertex of a SurfaceMesh, the
// peer the curvature tensor is checked and timed against. Tests and benchmarks only: the core
// never sees CGAL.
//
// As CGAL's Jet_fitting_3 mesh example does: the neighbourhood of a vertex is its k-ring (the
// vertex first, since the fit is centred on the first point), a jet of degree 2 is fitted and
// its Monge form of degree 2 read. Here the 2-ring (about 19 points on a regular mesh) rather
// than the example's fewest rings that reach 6 points, which is too noisy to compare with. The
// form is turned to the inward normal so that its curvatures carry tfd's sign (CurvatureTensor.h).
#ifndef tfd_Testing_JetFitting_h
#define tfd_Testing_JetFitting_h

#include "SurfaceField.h"
#include "SurfaceMesh.h"

#include <CGAL/Eigen_svd.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/Simple_cartesian.h>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace tfdtest
{

struct JetCurvatures
{
  std::vector<double> k1, k2;                  ///< k1 >= k2, tfd's sign
  std::vector<tfd::SurfaceMesh::Vector> major; ///< unit direction of k1
};

/// Each vertex's neighbours (once each), as offsets into one list.
struct VertexAdjacency
{
  std::vector<std::int64_t> offsets, neighbours;
};

inline VertexAdjacency Adjacency(const tfd::SurfaceMesh& mesh)
{
  const std::int64_t np = mesh.NumberOfPoints();
  // Every triangle gives each corner its two others; a vertex's neighbours then appear twice
  // inside a closed fan and are deduplicated per vertex.
  std::vector<std::int64_t> count(static_cast<std::size_t>(np) + 1, 0);
  const auto& tri = mesh.Connectivity();
  for (const std::int64_t id : tri)
  {
    count[id + 1] += 2;
  }
  for (std::int64_t p = 0; p < np; ++p)
  {
    count[p + 1] += count[p];
  }
  std::vector<std::int64_t> all(static_cast<std::size_t>(count[np])),
    fill(count.begin(), count.end() - 1);
  for (std::size_t c = 0; c < tri.size(); ++c)
  {
    const std::size_t base = c - c % 3;
    all[fill[tri[c]]++] = tri[base + (c % 3 + 1) % 3];
    all[fill[tri[c]]++] = tri[base + (c % 3 + 2) % 3];
  }
  VertexAdjacency adjacency;
  adjacency.offsets.push_back(0);
  for (std::int64_t p = 0; p < np; ++p)
  {
    auto first = all.begin() + count[p], last = all.begin() + count[p + 1];
    std::sort(first, last);
    adjacency.neighbours.insert(adjacency.neighbours.end(), first, std::unique(first, last));
    adjacency.offsets.push_back(static_cast<std::int64_t>(adjacency.neighbours.size()));
  }
  return adjacency;
}

/// Jet fitting at every vertex over its `rings`-ring, neighbourhoods gathered here (so a timing
/// of this function includes them).
inline JetCurvatures JetFittingCurvatures(const tfd::SurfaceMesh& mesh, int rings = 2)
{
  using Kernel = CGAL::Simple_cartesian<double>;
  using Fitting = CGAL::Monge_via_jet_fitting<Kernel, Kernel, CGAL::Eigen_svd>;
  const std::int64_t np = mesh.NumberOfPoints();
  const VertexAdjacency adjacency = Adjacency(mesh);
  JetCurvatures out;
  out.k1.resize(static_cast<std::size_t>(np));
  out.k2.resize(static_cast<std::size_t>(np));
  out.major.resize(static_cast<std::size_t>(np));
  std::vector<std::int64_t> seen(static_cast<std::size_t>(np), -1), ring;
  std::vector<Kernel::Point_3> points;
  for (std::int64_t p = 0; p < np; ++p)
  {
    ring.assign(1, p);
    seen[p] = p;
    for (std::size_t begin = 0, level = 0; level < static_cast<std::size_t>(rings); ++level)
    {
      const std::size_t end = ring.size();
      for (std::size_t i = begin; i < end; ++i)
      {
        for (std::int64_t j = adjacency.offsets[ring[i]]; j < adjacency.offsets[ring[i] + 1]; ++j)
        {
          const std::int64_t q = adjacency.neighbours[j];
          if (seen[q] != p)
          {
            seen[q] = p;
            ring.push_back(q);
          }
        }
      }
      begin = end;
    }
    points.clear();
    for (const std::int64_t q : ring)
    {
      const auto x = mesh.Point(q);
      points.emplace_back(x[0], x[1], x[2]);
    }
    Fitting fitting;
    auto monge = fitting(points.begin(), points.end(), 2, 2);
    const auto& n = mesh.VertexNormal(p);
    monge.comply_wrt_given_normal(Kernel::Vector_3(-n[0], -n[1], -n[2]));
    out.k1[p] = monge.principal_curvatures(0);
    out.k2[p] = monge.principal_curvatures(1);
    const auto d = monge.maximal_principal_direction();
    out.major[p] = { d.x(), d.y(), d.z() };
  }
  return out;
}

/// The jet's tensor k1 d1 d1^T + k2 d2 d2^T (d2 = normal x d1) in each vertex's frame, as the
/// curvature tensor gives its own.
inline tfd::SurfaceField JetField(const tfd::SurfaceMesh& mesh, const JetCurvatures& jet)
{
  tfd::SurfaceField field;
  for (std::int64_t p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const auto& d = jet.major[p];
    double T[9];
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        // k1 d d^T + k2 (I - n n^T - d d^T): the tangent part, whichever way d2 points.
        const double n = mesh.VertexNormal(p)[r] * mesh.VertexNormal(p)[c];
        T[3 * r + c] =
          jet.k1[p] * d[r] * d[c] + jet.k2[p] * ((r == c ? 1.0 : 0.0) - n - d[r] * d[c]);
      }
    }
    const auto w = mesh.ToFrame(p, T);
    field.u.push_back(w.real());
    field.v.push_back(w.imag());
    field.mu.push_back(0.5 * (jet.k1[p] + jet.k2[p]));
  }
  return field;
}

} // namespace tfdtest

#endif
