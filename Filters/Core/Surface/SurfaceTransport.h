// SurfaceTransport: the discrete connection of a SurfaceMesh laid out once for the passes that
// visit every triangle (degenerate points, tracing), and the index of a triangle
// (docs/internals/surfaces.md).
//
// Each edge's transport angle 2 rho is taken from one of its two triangles (the one with the
// lower id) and, negated exactly, from the other, so that everything computed from an edge (its
// Delta, the values carried across it) is the same number seen from both sides. A triangle's
// field is linear in its corners' values carried into the frame of its corner 0 through these
// angles.
//
// The index. With Delta_k = wrap(x_k), x_k = theta_{k+1} - theta_k - 2 rho_k (theta the argument
// of w in each vertex's frame) and Delta_k = x_k - 2 pi K_k, the sum of the x_k is -(sum of the
// 2 rho_k) because the thetas cancel around the triangle, so
//     index = (Delta_0 + Delta_1 + Delta_2 + 2 Omega) / 2 pi = Turns - K_0 - K_1 - K_2,
//     Turns = (2 Omega - 2 rho_0 - 2 rho_1 - 2 rho_2) / 2 pi,
// a whole number per triangle (the transports around it turn by its curvature, up to whole
// turns) that depends on the mesh only. K_k = round(x_k / 2 pi) is odd in x_k, so an edge's K
// from its two triangles cancel and the indices of a closed mesh sum to the sum of the Turns,
// 2 chi, exactly.
#ifndef tfd_SurfaceTransport_h
#define tfd_SurfaceTransport_h

#include "SurfaceMesh.h"

#include <complex>
#include <vector>

namespace tfd
{

class SurfaceTransport
{
public:
  using Id = SurfaceMesh::Id;

  /// Lays out the mesh's connection; the mesh must outlive this object.
  explicit SurfaceTransport(const SurfaceMesh& mesh);

  const SurfaceMesh& Mesh() const { return *this->Mesh_; }

  /// 2 rho from corner k of triangle t to corner k + 1: exactly the negative of the value the
  /// neighbour across that edge has for it.
  double TwiceConnection(Id t, int k) const;
  /// The same in units of pi / 4, rounded to a float: what the detector's first pass reads.
  const float* OctantConnections() const { return this->Octants.data(); }
  /// The whole turns by which triangle t's transports miss twice its curvature (above). Omega is
  /// (sum of the scaled corner angles) - pi, not wrapped: over a closed mesh these sum to 2 chi.
  int Turns(Id t) const { return this->Turns_[t]; }
  const signed char* AllTurns() const { return this->Turns_.data(); }

  /// Triangle t's corner values (u, v per vertex) carried into the frame of its corner 0.
  void CornerValues(const double* u, const double* v, Id t, std::complex<double> w[3]) const;

  /// The vector index of w around triangle t, from the arguments of its corner values. A zero
  /// value counts as pointing along -x of its frame (a symbolic perturbation), so zeros on
  /// edges and vertices count in one triangle.
  int TriangleIndex(const double* u, const double* v, Id t) const;

private:
  const SurfaceMesh* Mesh_;
  std::vector<float> Octants;      ///< per corner 3 t + k: 2 rho_k / (pi / 4)
  std::vector<signed char> Turns_; ///< per triangle
};

} // namespace tfd

#endif
