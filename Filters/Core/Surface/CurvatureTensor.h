// CurvatureTensor: the curvature tensor of a triangle mesh per vertex, the input field paper 1
// draws lines of curvature and pen-and-ink hatches with (sections I and VIII).
//
// The estimate is Rusinkiewicz's ("Estimating curvatures and their derivatives on triangle
// meshes", 3DPVT 2004): in each triangle the second fundamental form II is the 2x2 symmetric
// matrix that best maps each edge e to the change of the vertex normals along it,
// II (e.t, e.b) = (dn.t, dn.b) in the triangle's frame (t, b), in the least-squares sense (six
// equations, three unknowns). Each triangle's II is then turned into the frame of each of its
// corners (the corner's frame rotated about normal x face normal into the triangle's plane) and
// averaged at the vertex with the corner's Voronoi area as weight (Meyer et al.'s mixed areas,
// so obtuse triangles weigh what they cover).
//
// Sign convention: the tensor is the shape operator S = dn of the mesh's own vertex normals
// (SurfaceMesh::VertexNormal, outward on a closed mesh whose triangles turn counterclockwise
// seen from outside). A sphere of radius r has k1 = k2 = +1/r; a convex part has positive
// curvatures, a saddle one of each sign. k1 >= k2, and the major eigenvector is the direction
// of k1, the direction the surface bends most towards its inside: on a cylinder of radius r
// with outward normals k1 = 1/r, k2 = 0, and the major eigenvector follows the circles, the
// minor one the axis. Turning the mesh inside out negates both curvatures and swaps the two
// directions. (CGAL's Monge jet fitting reports the opposite sign for the same normal: its
// k is positive where the surface bends towards the normal.)
#ifndef tfd_CurvatureTensor_h
#define tfd_CurvatureTensor_h

#include "SurfaceField.h"
#include "SurfaceMesh.h"

#include <vector>

namespace tfd
{

struct CurvatureTensorField
{
  /// Per vertex, in the vertex's frame: the deviator w = (k1 - k2) / 2 e^{2 i theta1} (theta1 the
  /// polar angle of the major direction, SurfaceMesh::Direction) and mu = (k1 + k2) / 2, the
  /// mean curvature. SurfaceMesh::FromFrame of (w, mu) gives the world-space tensor.
  SurfaceField tensor;
  /// Principal curvatures per vertex, k1 >= k2.
  std::vector<double> k1, k2;
  /// Unit world-space principal directions per vertex, tangent to the vertex normal: major (of
  /// k1) and minor = normal x major (of k2). Each is a line: its sign carries no meaning.
  std::vector<SurfaceMesh::Vector> major, minor;
};

/// The curvature tensor of every vertex of `mesh` (see above). Boundary vertices average the
/// triangles they have. Runs on the core's thread pool; the result does not depend on it.
CurvatureTensorField CurvatureTensor(const SurfaceMesh& mesh);

} // namespace tfd

#endif
