/**
 * tfdSurfaceFieldIO: surfaces and their tensor fields in and out of vtkPolyData, per the data
 * contract (docs/arrays.md): a surface is a vtkPolyData of triangles in 3D; its field is point
 * data, `Tensors` as world-space symmetric 3x3 tangent tensors (T n = 0), with `Normals`,
 * `MajorEigenvector` and `MinorEigenvector` (unit tangent vectors, zero at degenerate points)
 * and `Anisotropy` (major minus minor eigenvalue).
 */
#ifndef tfdSurfaceFieldIO_h
#define tfdSurfaceFieldIO_h

#include "tfdFiltersSurfaceModule.h" // for export macro

#include "SurfaceField.h"     // for tfd::SurfaceField
#include "SurfaceMesh.h"      // for tfd::SurfaceMesh
#include "SurfaceTransport.h" // for tfd::SurfaceTransport

#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <memory> // for std::unique_ptr
#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataArray;
class vtkDataSet;
class vtkObject;
class vtkPolyData;

namespace tfd
{
/// True for a vtkPolyData whose points do not all lie in one plane z = constant: what the
/// filters treat as a surface rather than a planar mesh.
TFDFILTERSSURFACE_EXPORT bool IsSurface(vtkDataSet* input);

/**
 * Reads input's points and triangles into mesh, with SurfaceMesh's checks. Returns "" or what
 * is wrong: no triangles, a cell that is not a triangle (naming it), or the mesh's own errors
 * (non-manifold, flipped, zero-area, non-finite).
 */
TFDFILTERSSURFACE_EXPORT std::string ReadSurfaceMesh(vtkPolyData* input, SurfaceMesh& mesh);

/**
 * Reads a 9- or 6-component world-space tensor array of mesh's points into field: each tensor
 * restricted to its vertex's tangent plane, in the vertex's frame. Returns "" or why not (wrong
 * component count or tuple count, non-finite values).
 */
TFDFILTERSSURFACE_EXPORT std::string ReadSurfaceField(
  vtkDataArray* tensors, const SurfaceMesh& mesh, SurfaceField& field);

/**
 * What the topology filters read from a surface input: the checked mesh, its transports and the
 * field in vertex frames. The mesh and transports are kept while the input's points and
 * triangles stay the same objects, unmodified, so a pipeline that only changes the tensors
 * does not rebuild them.
 */
struct TFDFILTERSSURFACE_EXPORT SurfaceFieldInput
{
  std::unique_ptr<SurfaceMesh> mesh;
  std::unique_ptr<SurfaceTransport> transport;
  SurfaceField field;
  // What the mesh was built from.
  const vtkObject* points = nullptr;
  const vtkObject* polys = nullptr;
  unsigned long long pointsTime = 0, polysTime = 0;
};

/// Fills input from a surface vtkPolyData and its tensor array; returns "" or why not.
TFDFILTERSSURFACE_EXPORT std::string ReadSurfaceFieldInput(
  vtkPolyData* surface, vtkDataArray* tensors, SurfaceFieldInput& input);

/// Points (x, y, z interleaved) and triangles (three ids each) as vtkPolyData, nothing else.
TFDFILTERSSURFACE_EXPORT vtkSmartPointer<vtkPolyData> TrianglePolyData(
  const std::vector<double>& xyz, const std::vector<SurfaceMesh::Id>& triangles);

/// The mesh as vtkPolyData: its points and triangles.
inline vtkSmartPointer<vtkPolyData> SurfacePolyData(const SurfaceMesh& mesh)
{
  return TrianglePolyData(mesh.Coordinates(), mesh.Connectivity());
}

/**
 * Adds the contract arrays of field to output's point data (output has mesh's points):
 * Tensors (active), Normals (active), MajorEigenvector (active vectors), MinorEigenvector,
 * Anisotropy. Returns false if a value is not finite (nothing is added then).
 */
TFDFILTERSSURFACE_EXPORT bool AddSurfaceFieldArrays(
  vtkPolyData* output, const SurfaceMesh& mesh, const SurfaceField& field);
}

#endif
