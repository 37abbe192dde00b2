// SurfaceMode: what tfd-designer's document needs to design on a surface (docs/designer.md,
// "Surfaces"). A surface design in the session names its mesh by an absolute path, so that undo,
// replay and the worker thread read the same file wherever the design came from; saving writes
// the path relative to the saved file's folder, as `tfd field` reads it. The meshes are read and
// checked once (a mesh that is not a manifold triangle mesh is refused with the reason) and kept.
#ifndef tfd_designer_SurfaceMode_h
#define tfd_designer_SurfaceMode_h

#include "Design.h"

#include "vtkSmartPointer.h"

#include <string>

class vtkPolyData;

namespace tfddesigner
{

/// Whether path names a mesh file by its suffix (.off, .ply, .obj, .stl, .vtp, .vtk).
bool IsMeshFile(const std::string& path);

/// The new surface design on the mesh at path (from the working directory): no elements, the
/// default decay, summed (surface designs sum their elements). Throws tfd::Error, starting with
/// the path, for a file that cannot be read or is not a surface TFD can use.
tfd::Design NewSurfaceDesign(const std::string& meshPath);

/// A design as read from the file at designPath: a surface design's mesh, named relative to that
/// file's folder, becomes an absolute path, and is checked as NewSurfaceDesign checks it.
tfd::Design WithAbsoluteSurface(const tfd::Design& design, const std::string& designPath);

/// The design to write to savePath: a surface design names its mesh relative to savePath's folder.
tfd::Design ForSaving(const tfd::Design& design, const std::string& savePath);

/// The mesh (with its curvature tensor where the design adds its elements to it) a surface design
/// is sampled on, as `tfd field` reads it (tfdcli::DesignSurface), read once per file and kept.
/// Safe to call from any thread; the mesh returned is shared and must not be changed. Throws
/// tfd::Error.
vtkSmartPointer<vtkPolyData> SurfaceOf(const tfd::Design& design);

} // namespace tfddesigner

#endif
