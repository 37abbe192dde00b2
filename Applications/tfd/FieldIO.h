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

class CommandLine;

/// How WriteField encodes a file's arrays (docs/arrays.md): appended raw binary, uncompressed by
/// default.
struct FieldFileOptions
{
  /// zlib-compressed: a smaller file, several times slower to write and to read (--compress).
  bool zlib = false;
  /// MajorEigenvector, MinorEigenvector and Anisotropy in double precision, as Tensors always
  /// are, instead of single (--double-derived).
  bool doubleDerived = false;
};

/// Declares --compress and --double-derived on a command that writes a field file.
void DeclareFieldFileOptions(CommandLine& cl);
/// The options given on a parsed command line.
FieldFileOptions FieldFileOptionsOf(const CommandLine& cl);

/// Routes VTK's own error and warning text away from the terminal (kept for the messages tfd
/// prints in its own words); TFD_VERBOSE=1 in the environment shows it as well.
void QuietVTKOutput();

/// Reads a triangle mesh (.vtp, .vtk, .ply, .obj, .stl); throws tfd::Error.
vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path);

/// Reads a tensor field file (.vti image or .vtp mesh); throws tfd::Error.
vtkSmartPointer<vtkDataSet> ReadField(const std::string& path);

/// Writes an image as .vti or a mesh as .vtp (by the data's type), encoded as options say (data
/// itself is left as it is); throws tfd::Error.
void WriteField(
  vtkDataObject* data, const std::string& path, const FieldFileOptions& options = {});

/// Runs algorithm->Update() and throws tfd::Error with the algorithm's own error message
/// (without VTK's file and line prefix) if it reported one.
void UpdateOrThrow(vtkAlgorithm* algorithm, const std::string& what);

} // namespace tfdcli

#endif
