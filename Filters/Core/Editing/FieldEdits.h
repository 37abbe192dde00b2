// FieldEdits: replaying a design's `edits` list on the sampled field, in order (paper 1, VI-B):
// matrix actions, region smoothing, pair cancellation and movement. Points to cancel or move are
// named by positions (the nearest degenerate points, merged clusters), so a recipe keeps its
// meaning when the resolution changes.
#ifndef tfd_FieldEdits_h
#define tfd_FieldEdits_h

#include "Design.h"
#include "TriangleMesh.h"

#include <string>
#include <vector>

namespace tfd
{

/// Applies the edits to the field given as isotropic part mu and deviator (u, v), arrays over the
/// mesh's points. Returns "" or the first failure, as "edits[k]: why"; the field is then as the edits
/// before k left it.
std::string ApplyEdits(const std::vector<FieldEdit>& edits, const TriangleMesh& mesh,
  double* mu, double* u, double* v);

} // namespace tfd

#endif
