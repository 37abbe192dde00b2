// SurfaceField: a tangent tensor field on a SurfaceMesh, one value per vertex in the vertex's
// frame: the deviator w = u + i v (paper 1's alpha(T)) and the isotropic part mu (half the
// trace). What design, curvature and topology on surfaces pass between them.
#ifndef tfd_SurfaceField_h
#define tfd_SurfaceField_h

#include <vector>

namespace tfd
{

struct SurfaceField
{
  std::vector<double> u, v; ///< Re w and Im w per vertex, in the vertex's frame
  std::vector<double> mu; ///< half the trace per vertex (empty: zero)
};

} // namespace tfd

#endif
