// MatrixAction: matrix actions on tensor fields (paper 1, section VI-B1).
//
// A non-degenerate 2x2 matrix M acts on a tensor field by T -> M^T T M. Up to scale, the actions
// that map deviators to deviators are rotations and reflections:
//   rotate(theta):  the eigenvectors turn by theta counterclockwise; w -> w e^{2 i theta}
//                   (M = R_{-theta}). Indices are kept; a node turns into a focus, then a center.
//   reflect(theta): the eigenvectors are mirrored in the line at angle theta / 2;
//                   w -> e^{2 i theta} conj(w) (M = F_theta). Indices are negated.
// Neither moves a degenerate point: w = 0 stays w = 0. The isotropic part is unchanged.
#ifndef tfd_MatrixAction_h
#define tfd_MatrixAction_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tfd
{

enum class MatrixActionKind
{
  Rotate,
  Reflect
};

/// Applies the action to the deviators (u[k], v[k]) of the points k listed in `points`, or to
/// every one of the n points when `points` is empty.
void ApplyMatrixAction(MatrixActionKind kind, double theta, double* u, double* v, std::size_t n,
  const std::vector<std::int64_t>& points = {});

} // namespace tfd

#endif
