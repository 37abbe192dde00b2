// RegionBoundaries: a field designed by regions (paper 2) is discontinuous across its line
// singularities by design, and a triangle whose corners lie in different regions interpolates
// between two fields: its zero is the interpolation's, not a degenerate point of either field.
#ifndef tfd_RegionBoundaries_h
#define tfd_RegionBoundaries_h

#include "DegeneratePoints.h"

#include <vector>

namespace tfd
{

/// Whether triangle t's corners carry different labels (labels: one per mesh point).
bool AcrossRegions(const TriangleMesh& mesh, const int* labels, TriangleMesh::Id t);

/// Removes the first-order zeros and zero triangles that lie across regions; returns how many
/// zeros it removed.
std::size_t DropAcrossRegions(const TriangleMesh& mesh, const int* labels,
  std::vector<FirstOrderZero>& zeros, std::vector<TriangleMesh::Id>& zeroTriangles);

} // namespace tfd

#endif
