// SurfaceMesh: a checked triangle mesh in 3D with the discrete connection that carries tensors
// from vertex to vertex (paper 1, section VII: design on surfaces).
//
// Each vertex has a tangent plane with polar angles: the edges around it, in counterclockwise
// order, sit at the cumulative corner angles, scaled by 2 pi / (the vertex's angle sum) at an
// interior vertex so that they go once around (a boundary vertex keeps its true angles). The
// vertex's first edge (for a boundary vertex, its boundary edge with the surface on its left)
// is at angle 0. A direction at polar angle theta at vertex i is the direction at
// theta + rho_ij at vertex j, where rho_ij = phi_ji - phi_ij + pi (phi_ij: the angle of edge ij
// at i); rho_ji = -rho_ij.
//
// A symmetric tangent tensor is stored per vertex as its deviator w = rho e^{2 i theta} in the
// vertex's frame (paper 1's alpha(T)), so transport along edge ij is w -> w e^{2 i rho_ij}.
// Inside a triangle the field is linear in its corners' values transported to one corner. The
// transports around triangle (a, b, c) turn by its curvature Omega = (sum of the scaled corner
// angles) - pi (mod 2 pi), and the Omegas of a closed mesh sum to 2 pi times its Euler
// characteristic: so the indices of w's zeros sum to twice the Euler characteristic and the
// tensor indices to the Euler characteristic, exactly (docs/internals/surfaces.md). On a flat
// mesh every Omega is 0 and everything is the planar model.
//
// The frame of vertex i in 3D: x = its first edge projected onto the plane normal to the vertex
// normal, y = normal cross x. A tangent direction at polar angle theta is taken to be
// cos theta x + sin theta y when tensors go in or out of world space.
#ifndef tfd_SurfaceMesh_h
#define tfd_SurfaceMesh_h

#include <array>
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

namespace tfd
{

class SurfaceMesh
{
public:
  using Id = std::int64_t;
  using Vector = std::array<double, 3>;

  /// A surface from points (x, y, z interleaved) and triangles (three point ids each), checked:
  /// at least one triangle, finite coordinates, ids in range, three distinct corners, no
  /// zero-area triangle, every vertex in a triangle, at most two triangles on an edge, triangles
  /// that agree in orientation across every edge, and one fan of triangles around every vertex.
  /// Throws tfd::Error naming the first bad vertex, edge or triangle. Several components, holes
  /// and boundaries are fine.
  static SurfaceMesh FromTriangles(std::vector<double> xyz, std::vector<Id> triangles);

  SurfaceMesh() = default;

  Id NumberOfPoints() const { return static_cast<Id>(this->XYZ.size() / 3); }
  Id NumberOfTriangles() const { return static_cast<Id>(this->Triangles.size() / 3); }
  Vector Point(Id p) const { return { this->XYZ[3 * p], this->XYZ[3 * p + 1], this->XYZ[3 * p + 2] }; }
  std::array<Id, 3> Triangle(Id t) const
  {
    return { this->Triangles[3 * t], this->Triangles[3 * t + 1], this->Triangles[3 * t + 2] };
  }
  const std::vector<double>& Coordinates() const { return this->XYZ; }
  const std::vector<Id>& Connectivity() const { return this->Triangles; }

  /// The triangle across edge k of triangle t (edge k joins corners k and k + 1), or -1 on the
  /// boundary; and which edge of that triangle it is.
  Id Neighbor(Id t, int k) const { return this->Neighbors[3 * t + k]; }
  int NeighborEdge(Id t, int k) const { return this->NeighborEdges[3 * t + k]; }

  /// One triangle of vertex p and p's corner in it: the first of p's fan (counterclockwise; for a
  /// boundary vertex the one whose edge from p is on the boundary).
  Id VertexTriangle(Id p) const { return this->FirstCorner[p] / 3; }
  int VertexCorner(Id p) const { return static_cast<int>(this->FirstCorner[p] % 3); }
  bool IsBoundaryVertex(Id p) const { return this->Boundary[p] != 0; }

  /// Unit normals: of a triangle (corners counterclockwise seen from it), and of a vertex
  /// (its triangles' normals weighted by their corner angles at it).
  Vector TriangleNormal(Id t) const;
  /// The vertex nearest p (the first of equals), by a scan of every vertex.
  Id NearestVertex(const Vector& p) const;
  /// Barycentric coordinates in triangle t of p projected onto the triangle's plane.
  std::array<double, 3> Barycentric(Id t, const Vector& p) const;
  double TriangleArea(Id t) const;
  const Vector& VertexNormal(Id p) const { return this->Normals[p]; }
  /// The vertex's frame in 3D (see above): x and y = normal cross x.
  const Vector& FrameX(Id p) const { return this->FramesX[p]; }
  Vector FrameY(Id p) const;

  /// The true angle of triangle t at corner k, and its polar (scaled) angle.
  double CornerAngle(Id t, int k) const { return this->Angles[3 * t + k]; }
  double PolarCornerAngle(Id t, int k) const { return this->Angles[3 * t + k] * this->Scale[this->Triangles[3 * t + k]]; }
  /// Polar angle, in the frame of corner k of triangle t, of the edge to corner k + 1.
  double EdgeAngle(Id t, int k) const { return this->OutAngles[3 * t + k]; }
  /// rho from corner k of triangle t to corner k + 1 (so the reverse is -rho).
  double Connection(Id t, int k) const;
  /// Omega of triangle t, in (-pi, pi]: how much transport around it turns.
  double Curvature(Id t) const;
  /// Multiplies deviator w by e^{2 i rho}: the tensor carried through the rotation rho.
  static std::complex<double> Transport(std::complex<double> w, double rho)
  {
    return w * std::polar(1.0, 2.0 * rho);
  }
  /// The deviator in the vertex's frame of the world-space 3x3 tensor (row major), restricted
  /// to the tangent plane; and the tangent tensor mu (I - n n^T) + the deviator w, world space.
  std::complex<double> ToFrame(Id p, const double tensor[9]) const;
  void FromFrame(Id p, std::complex<double> w, double mu, double tensor[9]) const;
  /// The world-space tangent direction at polar angle theta of vertex p.
  Vector Direction(Id p, double theta) const;
  /// The polar angle at vertex p of a world-space direction (projected to the tangent plane).
  double PolarAngle(Id p, const Vector& direction) const;

  /// V - E + F, the number of connected components and of boundary loops.
  int EulerCharacteristic() const { return this->Euler; }
  int NumberOfComponents() const { return this->Components; }
  int NumberOfBoundaryLoops() const { return this->BoundaryLoops; }
  /// Median edge length, and the diagonal of the bounding box.
  double TypicalEdgeLength() const { return this->EdgeLength; }
  double BoundingDiagonal() const { return this->Diagonal; }
  /// xmin, xmax, ymin, ymax, zmin, zmax.
  std::array<double, 6> Bounds() const;

private:
  std::vector<double> XYZ;
  std::vector<Id> Triangles;
  std::vector<Id> Neighbors;
  std::vector<signed char> NeighborEdges;
  std::vector<Id> FirstCorner; // per vertex: 3 t + k
  std::vector<signed char> Boundary;
  std::vector<double> Angles, OutAngles, Scale;
  std::vector<Vector> Normals, FramesX;
  int Euler = 0, Components = 0, BoundaryLoops = 0;
  double EdgeLength = 1.0, Diagonal = 1.0;

  void Check() const;
  void Connect();
  void BuildFans();
  void Measure();
};

/// The bounding diagonal of the points (x, y, z interleaved): the scale of "far from the
/// surface" and of relative tolerances.
double BoundingDiagonal(const std::vector<double>& xyz);

} // namespace tfd

#endif
