// FieldIO: reading meshes and writing fields for the tfd command. Writes are atomic: the VTK
// writer writes a temporary file beside the target, which is renamed over it only on success.
#ifndef tfd_FieldIO_h
#define tfd_FieldIO_h

#include "vtkSmartPointer.h"

#include <string>

class vtkAlgorithm;
class vtkDataObject;
class vtkDataSet;
class vtkPolyData;

namespace tfdcli
{

/// Routes VTK's own error and warning text away from the terminal (kept for the messages tfd
/// prints in its own words); TFD_VERBOSE=1 in the environment shows it as well.
void QuietVTKOutput();

/// Reads a triangle mesh (.vtp, .vtk, .ply, .obj, .stl); throws tfd::Error.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path);

/// Reads a tensor field file (.vti image or .vtp mesh); throws tfd::Error.
vtkSmartPointer<vtkDataSet> ReadField(const std::string& path);

/// Writes an image as .vti or a mesh as .vtp (by the data's type); throws tfd::Error.
void WriteField(vtkDataObject* data, const std::string& path);

/// Runs algorithm->Update() and throws tfd::Error with the algorithm's own error message
/// (without VTK's file and line prefix) if it reported one.
void UpdateOrThrow(vtkAlgorithm* algorithm, const std::string& what);

} // namespace tfdcli

#endif
