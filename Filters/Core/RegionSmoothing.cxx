#include "RegionSmoothing.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace tfd
{

namespace
{
using Id = TriangleMesh::Id;

// Edge weights around the region's points: for each point of the region, its neighbours and the
// weight of the edge to each.
struct Stencil
{
  std::vector<std::vector<std::pair<Id, double>>> neighbors; ///< per region point
};

// The triangles touching the region's points: given, computed from a grid's cells, or (for
// general meshes) all of them, to be filtered.
std::vector<Id> TrianglesAround(const TriangleMesh& mesh, const std::vector<Id>& region)
{
  std::vector<Id> triangles;
  if (!mesh.IsGrid())
  {
    triangles.resize(mesh.NumberOfTriangles());
    for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      triangles[t] = t;
    }
    return triangles;
  }
  const Id nx = mesh.SourceGrid().size[0], ny = mesh.SourceGrid().size[1];
  triangles.reserve(8 * region.size());
  for (Id p : region)
  {
    const Id i = p % nx, j = p / nx;
    for (Id cj = j - 1; cj <= j; ++cj)
    {
      for (Id ci = i - 1; ci <= i; ++ci)
      {
        if (ci >= 0 && cj >= 0 && ci < nx - 1 && cj < ny - 1)
        {
          const Id c = cj * (nx - 1) + ci;
          triangles.push_back(2 * c);
          triangles.push_back(2 * c + 1);
        }
      }
    }
  }
  std::sort(triangles.begin(), triangles.end());
  triangles.erase(std::unique(triangles.begin(), triangles.end()), triangles.end());
  return triangles;
}

Stencil BuildStencil(const TriangleMesh& mesh, const std::vector<Id>& region,
  const std::unordered_map<Id, std::size_t>& local, LaplacianWeights weights,
  const std::vector<Id>* around)
{
  const std::vector<Id> found = around ? std::vector<Id>() : TrianglesAround(mesh, region);
  const std::vector<Id>& triangles = around ? *around : found;
  std::vector<std::unordered_map<Id, double>> w(region.size());
  for (Id t : triangles)
  {
    const auto p = mesh.Triangle(t);
    bool touches = false;
    for (int k = 0; k < 3; ++k)
    {
      touches = touches || local.count(p[k]);
    }
    if (!touches)
    {
      continue;
    }
    for (int k = 0; k < 3; ++k)
    {
      // The edge (i, j) opposite corner o, weighted by half the cotangent of the angle at o.
      const Id i = p[(k + 1) % 3], j = p[(k + 2) % 3], o = p[k];
      double weight = 0.5;
      if (weights == LaplacianWeights::Cotangent)
      {
        const auto a = mesh.Point(i), b = mesh.Point(j), c = mesh.Point(o);
        const double ux = a[0] - c[0], uy = a[1] - c[1], vx = b[0] - c[0], vy = b[1] - c[1];
        weight = 0.5 * (ux * vx + uy * vy) / std::abs(ux * vy - uy * vx);
      }
      for (const auto& e : { std::make_pair(i, j), std::make_pair(j, i) })
      {
        auto it = local.find(e.first);
        if (it != local.end())
        {
          double& slot = w[it->second][e.second];
          // Uniform: each edge weighs 1, however many triangles share it.
          slot = weights == LaplacianWeights::Uniform ? 1.0 : slot + weight;
        }
      }
    }
  }
  Stencil s;
  s.neighbors.resize(region.size());
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    s.neighbors[r].assign(w[r].begin(), w[r].end());
    std::sort(s.neighbors[r].begin(), s.neighbors[r].end());
  }
  return s;
}
} // namespace

std::string SmoothRegion(const TriangleMesh& mesh, const std::vector<Id>& region,
  const std::vector<double*>& fields, const SmoothingOptions& options,
  const std::vector<Id>* around)
{
  if (region.empty())
  {
    return "the region holds no points of the field";
  }
  std::unordered_map<Id, std::size_t> local;
  local.reserve(region.size());
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    local[region[r]] = r;
  }
  const Stencil stencil = BuildStencil(mesh, region, local, options.weights, around);
  bool anchored = false;
  for (const auto& row : stencil.neighbors)
  {
    for (const auto& [j, weight] : row)
    {
      anchored = anchored || !local.count(j);
    }
  }
  if (!anchored)
  {
    return "the region covers the whole field, so nothing outside it holds its values";
  }

  if (options.iterations > 0)
  {
    for (double* f : fields)
    {
      for (int it = 0; it < options.iterations; ++it)
      {
        for (std::size_t r = 0; r < region.size(); ++r)
        {
          double sum = 0.0, total = 0.0;
          for (const auto& [j, weight] : stencil.neighbors[r])
          {
            sum += weight * f[j];
            total += weight;
          }
          if (total > 0.0)
          {
            f[region[r]] = sum / total;
          }
        }
      }
    }
    return {};
  }

  // Exact: A x = b with A_ii = sum of weights, A_ij = -w_ij for region neighbours, and the fixed
  // neighbours on the right-hand side.
  const Eigen::Index n = static_cast<Eigen::Index>(region.size());
  std::vector<Eigen::Triplet<double>> entries;
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    double total = 0.0;
    for (const auto& [j, weight] : stencil.neighbors[r])
    {
      total += weight;
      auto it = local.find(j);
      if (it != local.end())
      {
        entries.emplace_back(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(it->second),
          -weight);
      }
    }
    entries.emplace_back(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(r), total);
  }
  Eigen::SparseMatrix<double> a(n, n);
  a.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(a);
  if (solver.info() != Eigen::Success)
  {
    return "the smoothing system could not be factored (a mesh with badly shaped triangles? "
           "try uniform weights)";
  }
  for (double* f : fields)
  {
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    for (std::size_t r = 0; r < region.size(); ++r)
    {
      for (const auto& [j, weight] : stencil.neighbors[r])
      {
        if (!local.count(j))
        {
          b[static_cast<Eigen::Index>(r)] += weight * f[j];
        }
      }
    }
    const Eigen::VectorXd x = solver.solve(b);
    if (solver.info() != Eigen::Success || !x.allFinite())
    {
      return "the smoothing solve failed";
    }
    for (std::size_t r = 0; r < region.size(); ++r)
    {
      f[region[r]] = x[static_cast<Eigen::Index>(r)];
    }
  }
  return {};
}

double HarmonicResidual(const TriangleMesh& mesh, const std::vector<Id>& region,
  const double* field, LaplacianWeights weights)
{
  std::unordered_map<Id, std::size_t> local;
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    local[region[r]] = r;
  }
  const Stencil stencil = BuildStencil(mesh, region, local, weights, nullptr);
  double worst = 0.0, scale = 0.0;
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    double lf = 0.0;
    for (const auto& [j, weight] : stencil.neighbors[r])
    {
      lf += weight * (field[j] - field[region[r]]);
      scale = std::max(scale, std::abs(field[j]));
    }
    worst = std::max(worst, std::abs(lf));
  }
  return scale > 0.0 ? worst / scale : worst;
}

} // namespace tfd
