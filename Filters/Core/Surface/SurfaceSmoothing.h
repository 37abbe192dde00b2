// SurfaceSmoothing: region smoothing on a surface with the connection Laplacian (paper 1,
// section VI-B2 on the surfaces of section VII).
//
// In the plane each component of the deviator is smoothed on its own. On a surface the vertices'
// values live in different frames, so "the same value" at two ends of an edge means the one
// carried along the edge by the connection (SurfaceMesh.h: w_j seen from i is w_j e^{-2 i rho_ij}).
// The smoothed field is harmonic under that transport: at every region vertex i
//     sum_j c_ij (w_j e^{-2 i rho_ij} - w_i) = 0,
// with c_ij the cotangent weights of the 3D triangles (or 1 per edge) and every vertex outside the
// region a fixed (Dirichlet) value. The matrix is Hermitian (rho_ji = -rho_ij exactly, as
// SurfaceTransport lays the connection out) and positive definite once a fixed value holds the
// region, and is solved by Eigen's sparse LDL^T. The isotropic part mu does not turn and gets the
// ordinary harmonic fill with the same weights. On a flat mesh the transport is the plane's, and
// the result is the planar component-wise smoothing (RegionSmoothing.h) of the same triangles.
#ifndef tfd_SurfaceSmoothing_h
#define tfd_SurfaceSmoothing_h

#include "RegionSmoothing.h"
#include "SurfaceField.h"
#include "SurfaceTransport.h"

#include <string>
#include <vector>

namespace tfd
{

/// Smooths the field (u, v and, if not empty, mu) at the vertices in `region` (sorted, unique
/// ids). Returns "" or why not: an empty region, a vertex not on the mesh, a field with another
/// number of values than the mesh has vertices, a region with nothing outside it to hold it,
/// a solver failure. Values outside the region are not touched. `iterations` > 0 does that many
/// Gauss-Seidel sweeps towards the fill instead.
std::string SmoothSurfaceRegion(const SurfaceTransport& transport,
  const std::vector<SurfaceMesh::Id>& region, SurfaceField& field,
  const SmoothingOptions& options = {});

/// The largest |sum_j c_ij (w_j e^{-2 i rho_ij} - w_i)| over the region's vertices (and the same
/// for mu, if not empty), relative to the largest |w| or |mu| its equations read: how far the
/// field is from harmonic under the connection.
double SurfaceHarmonicResidual(const SurfaceTransport& transport,
  const std::vector<SurfaceMesh::Id>& region, const SurfaceField& field,
  LaplacianWeights weights = LaplacianWeights::Cotangent);

/// "" when the field has one value per vertex of the mesh (mu: that many or none), all finite;
/// else why not ("the field has ... values for a mesh of ... vertices": a field on another mesh).
std::string CheckSurfaceField(const SurfaceMesh& mesh, const SurfaceField& field);

} // namespace tfd

#endif
