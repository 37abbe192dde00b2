// GridHarmonicFill: the discrete harmonic fill of a region of a grid, by conjugate gradients
// preconditioned with a geometric multigrid V-cycle.
//
// The problem is the one RegionSmoothing.h states: at every region point i,
//   sum_j w_ij (f_j - f_i) = 0,
// with the values outside the region fixed. On a grid every point's neighbours lie in its 3 x 3
// neighbourhood, so the system is kept as a 9-point stencil per unknown. The multigrid levels
// halve the grid: coarse point (X, Y) stands for fine point (2X, 2Y) and exists where that point
// is an unknown; fine corrections are bilinear in the coarse ones (P), and each coarse operator is
// P^T A P (Galerkin), so irregular region outlines and the domain's edge need no special rules.
// The V-cycle smooths with forward Gauss-Seidel on the way down and backward Gauss-Seidel on the
// way up, which keeps it symmetric, as conjugate gradients needs; the coarsest level is solved
// exactly. The cost is linear in the region's size, where a sparse direct factorization of the
// same system grows faster and holds far more memory.
#ifndef tfd_GridHarmonicFill_h
#define tfd_GridHarmonicFill_h

#include "LargeBuffer.h"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace tfd
{

/// A region of an nx x ny grid (point (i, j) has id j * nx + i) and its Laplacian stencil.
struct GridRegionStencil
{
  int nx = 0;
  int ny = 0;
  LargeVector<std::int64_t> points; ///< the grid point of each unknown, ascending
  /// Per unknown, the weight w_ij of the edge to the neighbour at offset (dx, dy), stored at
  /// slot (dy + 1) * 3 + (dx + 1); 0 where there is no edge. Slot 4 (the point itself) is unused.
  LargeVector<std::array<double, 9>> weights;
};

struct GridHarmonicOptions
{
  /// Stop when every region point's residual |sum_j w_ij (f_j - f_i)| is at most this times the
  /// largest |f| the stencil reads.
  double tolerance = 1e-13;
  int maxIterations = 200; ///< conjugate-gradient iterations before giving up
};

/// Replaces each of `fields` (arrays over the grid's points) at the stencil's points by the
/// harmonic fill of the values around them. Returns "" or why it could not (no fixed value holds
/// the region, no convergence); the fields are written only on success. The solver's arrays are
/// kept per thread for the next fill (about 400 bytes per unknown), so that repeated edits, as in
/// interactive use, do not pay for fresh memory each time.
std::string FillGridHarmonic(const GridRegionStencil& stencil, const std::vector<double*>& fields,
  const GridHarmonicOptions& options = {});

} // namespace tfd

#endif
