// Remeshing: a quad-dominant polygon mesh from a surface tensor field, after Alliez et al.'s
// anisotropic remeshing ("Anisotropic polygonal remeshing", SIGGRAPH 2003) as paper 1 uses it
// (section VII, Fig. 15): evenly spaced major and minor hyperstreamlines on the surface, their
// intersections as vertices, the line pieces between consecutive intersections as edges,
// dangling edges removed, and the faces of the graph embedded on the surface.
//
// The faces are walked on the graph's rotation system: at a vertex the pieces of the major line
// (forward, backward) and of the minor line (forward, backward) alternate around the normal, and
// which minor direction comes a quarter turn counterclockwise after the major forward one is
// the sign of (major x minor) . n there, so the order needs no angles. A face walk leaves each
// vertex by the edge next clockwise from the one it came in by, which keeps the face on the
// left: faces turn counterclockwise seen from the normal, and every edge is walked once each way.
//
// What is left out. A walk longer than the most sides asked for, or that meets a vertex twice, or
// that turns clockwise (the walk around a hole: on a surface with a boundary, the lines end at
// the boundary, their last pieces dangle and are removed, and the walk around the rest of the
// mesh turns the other way) is not a face. So a surface with a boundary is remeshed up to a band
// about one spacing wide along it, which stays open. Degenerate points end the lines that reach
// them; the faces around them are the irregular ones (IrregularFacesNear).
#ifndef tfd_Remeshing_h
#define tfd_Remeshing_h

#include "SurfaceTracing.h"

#include <string>
#include <vector>

namespace tfd
{

/// Polygons in 3D: face f is connectivity[offsets[f]] .. connectivity[offsets[f + 1] - 1],
/// counterclockwise seen from the surface's normal side.
struct PolygonMesh
{
  std::vector<double> xyz; ///< x, y, z interleaved
  std::vector<SurfaceMesh::Id> offsets = { 0 };
  std::vector<SurfaceMesh::Id> connectivity;

  SurfaceMesh::Id NumberOfPoints() const { return static_cast<SurfaceMesh::Id>(xyz.size() / 3); }
  SurfaceMesh::Id NumberOfFaces() const
  {
    return static_cast<SurfaceMesh::Id>(offsets.size()) - 1;
  }
  int Sides(SurfaceMesh::Id f) const { return static_cast<int>(offsets[f + 1] - offsets[f]); }
  /// The mean of face f's vertices.
  SurfaceMesh::Vector Centroid(SurfaceMesh::Id f) const;
};

struct RemeshingOptions
{
  /// The distance between neighbouring lines of one family (3D), so about the edge length of the
  /// quads; required.
  double spacing = 0.0;
  /// A line ends where it comes closer than test x spacing to another of its family (Jobard and
  /// Lefer's d_test / d_sep; default 0.5).
  double test = 0.5;
  /// Tracing step in typical edge lengths of the input (default 0.5: a step also ends where it
  /// leaves its triangle, so the lines follow the piecewise-linear field as closely).
  double stepSize = 0.5;
  /// Face walks with more sides are holes, not faces (default 12).
  int maximumSides = 12;
};

struct RemeshingStatistics
{
  std::size_t majorLines = 0, minorLines = 0;
  std::size_t intersections = 0;  ///< vertices of the line graph, before dangling edges go
  std::size_t danglingEdges = 0;  ///< removed
  std::size_t droppedWalks = 0;   ///< face walks that were not faces (see above)
};

/// "" when the options suit the mesh, else why not: the spacing must be finite, at least a
/// tracing step and small enough that the lines stay within memory (about 10^7 vertices);
/// 0 < test <= 1; stepSize finite and positive; maximumSides at least 4.
std::string CheckRemeshingOptions(const RemeshingOptions& options, const SurfaceMesh& mesh);

/// The line graph of the two families (major and minor lines on field's mesh) and its faces,
/// as described above; statistics (optional) says what went into it.
PolygonMesh LineGraphFaces(const SurfaceMesh& mesh, const std::vector<SurfaceTrace>& major,
  const std::vector<SurfaceTrace>& minor, int maximumSides,
  RemeshingStatistics* statistics = nullptr);

/// The line cut where it first comes back within `test` (3D) of a point of itself at least `lag`
/// of arc length behind: within `closing` (<= test) it is the closed loop from that point on
/// (end Closed), otherwise the line up to there (end Cycle). A line that never does (or that
/// is Closed already) is returned as it is.
SurfaceTrace CloseSelfApproach(const SurfaceTrace& line, double closing, double test, double lag);

/// Remeshes field's surface along its eigenvectors: the evenly spaced lines of both families
/// (EvenlySpacedSurfaceHyperstreamlines, ending at `points`, the field's degenerate points, within
/// one typical edge length), then LineGraphFaces. lines (optional) receives the major lines and
/// then the minor ones, and majorLines how many are major. Throws tfd::Error for options that
/// CheckRemeshingOptions refuses.
PolygonMesh AnisotropicRemeshing(const SurfaceEigenvectors& field,
  const std::vector<SurfaceDegeneratePoint>& points, const RemeshingOptions& options,
  RemeshingStatistics* statistics = nullptr, std::vector<SurfaceTrace>* lines = nullptr);

/// The fraction of faces with four sides (0 for no faces).
double QuadFraction(const PolygonMesh& mesh);

/// The faces other than quads whose centroid lies within `radius` (3D) of one of the points: the
/// irregular faces a field's degenerate points leave (Fig. 15 counts them in a region).
std::size_t IrregularFacesNear(
  const PolygonMesh& mesh, const std::vector<SurfaceMesh::Vector>& points, double radius);

} // namespace tfd

#endif
