// SurfaceShapes: surfaces made in place, for a demo that needs no file and for tests.
#ifndef tfd_SurfaceShapes_h
#define tfd_SurfaceShapes_h

#include "OffFile.h"

namespace tfd
{

/// An icosahedron whose triangles are each split into four `levels` times, projected onto the
/// sphere of the given radius about the origin, facing outwards: 10 4^levels + 2 vertices.
TriangleSoup Icosphere(int levels, double radius = 1.0);

} // namespace tfd

#endif
