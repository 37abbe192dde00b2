// RegionSmoothing: Laplacian smoothing of a tensor field inside a region, with the values on and
// outside the region's boundary held fixed (paper 1, section VI-B2).
//
// The region's points are the unknowns; every other point is a fixed (Dirichlet) value. Each
// component is smoothed on its own: with `iterations` 0 (the default) the region gets the
// discrete harmonic fill, the solution of L f = 0 at the region's points (on a grid by multigrid
// conjugate gradients to a residual of 1e-13 of the field's size, GridHarmonicFill.h; on other
// meshes by Eigen's sparse LDL^T), otherwise that many Gauss-Seidel sweeps towards it. L uses cotangent weights (on a grid
// split as TriangleMesh.h splits it, the 5-point Laplacian) or uniform weights over mesh edges.
#ifndef tfd_RegionSmoothing_h
#define tfd_RegionSmoothing_h

#include "TriangleMesh.h"

#include <string>
#include <vector>

namespace tfd
{

enum class LaplacianWeights
{
  Cotangent,
  Uniform
};

struct SmoothingOptions
{
  LaplacianWeights weights = LaplacianWeights::Cotangent;
  int iterations = 0; ///< 0: exact harmonic fill; n > 0: n Gauss-Seidel sweeps
};

/// Smooths each of `fields` (arrays over the mesh's points) at the points in `region` (sorted,
/// unique ids). Returns "" or why it could not: an empty region, a region with no fixed
/// neighbour to hold it (it covers a whole connected part of the mesh), or a solver failure.
/// Values outside the region are not touched.
/// `around`, if given, lists (at least) every triangle that touches a region point, which spares
/// the search for them.
std::string SmoothRegion(const TriangleMesh& mesh, const std::vector<TriangleMesh::Id>& region,
  const std::vector<double*>& fields, const SmoothingOptions& options = {},
  const std::vector<TriangleMesh::Id>* around = nullptr);

/// The largest |(L f)_i| over the region's points, relative to the largest |f| there: how far
/// the fields are from harmonic (0 for an exact fill, up to rounding).
double HarmonicResidual(const TriangleMesh& mesh, const std::vector<TriangleMesh::Id>& region,
  const double* field, LaplacianWeights weights);

} // namespace tfd

#endif
