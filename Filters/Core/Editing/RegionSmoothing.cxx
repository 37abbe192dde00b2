#include "RegionSmoothing.h"

#include "GridHarmonicFill.h"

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

// Half the cotangent of the angle at corner o of the triangle (i, j, o): the share of edge (i, j)
// this triangle gives.
double HalfCotangent(const TriangleMesh& mesh, Id i, Id j, Id o)
{
  const auto a = mesh.Point(i), b = mesh.Point(j), c = mesh.Point(o);
  const double ux = a[0] - c[0], uy = a[1] - c[1], vx = b[0] - c[0], vy = b[1] - c[1];
  return 0.5 * (ux * vx + uy * vy) / std::abs(ux * vy - uy * vx);
}

// The same weights as BuildStencil, for a region of a grid, by neighbour offset. Every cell of a
// grid is split the same way, so each of its two triangles gives the same weights in every cell:
// they are worked out once, from the first cell, and then added up around each point.
void BuildGridStencil(const TriangleMesh& mesh, const std::vector<Id>& region,
  LaplacianWeights weights, GridRegionStencil& s)
{
  s.nx = mesh.SourceGrid().size[0];
  s.ny = mesh.SourceGrid().size[1];
  s.points.assign(region.begin(), region.end());
  s.weights.assign(region.size(), {});
  const Id nx = s.nx, ny = s.ny;
  // For the two triangles of cell (0, 0): each corner's offset in the cell, and for each corner
  // the weights of its two edges (to the next and the one after).
  struct Corner
  {
    int dx, dy;
    double toNext, toAfter;
  };
  Corner corners[2][3];
  for (int t = 0; t < 2; ++t)
  {
    const auto tri = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      const Id p = tri[k], a = tri[(k + 1) % 3], b = tri[(k + 2) % 3];
      corners[t][k] = { static_cast<int>(p % nx), static_cast<int>(p / nx),
        weights == LaplacianWeights::Uniform ? 1.0 : HalfCotangent(mesh, p, a, b),
        weights == LaplacianWeights::Uniform ? 1.0 : HalfCotangent(mesh, p, b, a) };
    }
  }
  for (std::size_t r = 0; r < region.size(); ++r)
  {
    const Id p = region[r], i = p % nx, j = p / nx;
    auto& w = s.weights[r];
    for (Id cj = std::max<Id>(j - 1, 0); cj <= std::min(j, ny - 2); ++cj)
    {
      for (Id ci = std::max<Id>(i - 1, 0); ci <= std::min(i, nx - 2); ++ci)
      {
        const int ox = static_cast<int>(i - ci), oy = static_cast<int>(j - cj);
        for (const auto& triangle : corners)
        {
          for (int k = 0; k < 3; ++k)
          {
            if (triangle[k].dx != ox || triangle[k].dy != oy)
            {
              continue;
            }
            const Corner& a = triangle[(k + 1) % 3];
            const Corner& b = triangle[(k + 2) % 3];
            double& toA = w[(a.dy - oy + 1) * 3 + (a.dx - ox + 1)];
            double& toB = w[(b.dy - oy + 1) * 3 + (b.dx - ox + 1)];
            // Uniform: each edge weighs 1, however many triangles share it.
            toA = weights == LaplacianWeights::Uniform ? 1.0 : toA + triangle[k].toNext;
            toB = weights == LaplacianWeights::Uniform ? 1.0 : toB + triangle[k].toAfter;
          }
        }
      }
    }
  }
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
      const double weight =
        weights == LaplacianWeights::Cotangent ? HalfCotangent(mesh, i, j, o) : 0.5;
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
  if (mesh.IsGrid() && options.iterations == 0)
  {
    // Kept per thread: repeated edits of similar regions then touch no fresh memory.
    static thread_local GridRegionStencil stencil;
    BuildGridStencil(mesh, region, options.weights, stencil);
    return FillGridHarmonic(stencil, fields);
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
