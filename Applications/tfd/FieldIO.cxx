#include "FieldIO.h"

#include "CommandLine.h"

#include "tfdOFFReader.h"
#include "tfdTensorArrays.h"
#include "tfdXMLFieldCheck.h"

#include "AtomicFile.h"
#include "Error.h"

#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCleanPolyData.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkLogger.h"
#include "vtkOBJReader.h"
#include "vtkObjectFactory.h"
#include "vtkOutputWindow.h"
#include "vtkPointData.h"
#include "vtkPLYReader.h"
#include "vtkPolyData.h"
#include "vtkPolyDataReader.h"
#include "vtkSTLReader.h"
#include "vtkXMLImageDataReader.h"
#include "vtkXMLImageDataWriter.h"
#include "vtkXMLPolyDataReader.h"
#include "vtkXMLPolyDataWriter.h"
#include "vtkXMLWriter.h"

#include <algorithm>
#include <cctype>
#include <cstring>
#include <set>
#include <cstdlib>
#include <fstream>
#include <iostream>

namespace tfdcli
{

namespace
{
bool EndsWith(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() &&
    std::equal(suffix.rbegin(), suffix.rend(), s.rbegin(), [](char a, char b) {
      return std::tolower(static_cast<unsigned char>(a)) == b;
    });
}

// Keeps the text of the last VTK error reported by an object, without VTK's "ERROR: In file,
// line N\nClass (0x...): " prefix, so the command prints only the reason.
struct ErrorCatcher
{
  std::string message;
  vtkNew<vtkCallbackCommand> callback;

  ErrorCatcher()
  {
    this->callback->SetClientData(this);
    this->callback->SetCallback([](vtkObject*, unsigned long, void* self, void* data) {
      std::string text = data ? static_cast<const char*>(data) : "";
      const auto mark = text.find("): ");
      if (mark != std::string::npos)
      {
        text = text.substr(mark + 3);
      }
      while (!text.empty() && (text.back() == '\n' || text.back() == ' '))
      {
        text.pop_back();
      }
      auto* catcher = static_cast<ErrorCatcher*>(self);
      if (catcher->message.empty())
      {
        catcher->message = text;
      }
    });
  }

  void Watch(vtkObject* object) { object->AddObserver(vtkCommand::ErrorEvent, this->callback); }
};
} // namespace

namespace
{
class QuietOutputWindow : public vtkOutputWindow
{
public:
  static QuietOutputWindow* New();
  vtkTypeMacro(QuietOutputWindow, vtkOutputWindow);
  void DisplayText(const char* text) override
  {
    if (this->Verbose && text)
    {
      std::cerr << text << "\n";
    }
  }
  bool Verbose = false;
};
vtkStandardNewMacro(QuietOutputWindow);
} // namespace

void QuietVTKOutput()
{
  vtkNew<QuietOutputWindow> window;
  const char* verbose = std::getenv("TFD_VERBOSE");
  window->Verbose = verbose && *verbose && std::string(verbose) != "0";
  vtkOutputWindow::SetInstance(window);
  if (!window->Verbose)
  {
    vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
  }
}

// Every mesh reader has SetFileName, but no common base class declares it.
template <typename Reader>
vtkSmartPointer<Reader> SetFileName(vtkSmartPointer<Reader> reader, const std::string& path)
{
  reader->SetFileName(path.c_str());
  return reader;
}

void UpdateOrThrow(vtkAlgorithm* algorithm, const std::string& what)
{
  ErrorCatcher catcher;
  catcher.Watch(algorithm);
  catcher.Watch(algorithm->GetExecutive());
  const int ok = algorithm->GetExecutive()->Update();
  algorithm->RemoveObserver(catcher.callback);
  algorithm->GetExecutive()->RemoveObserver(catcher.callback);
  if (!catcher.message.empty() || !ok)
  {
    throw tfd::Error(what + ": " + (catcher.message.empty() ? "failed" : catcher.message));
  }
}

vtkSmartPointer<vtkPolyData> ReadMesh(const std::string& path)
{
  if (!std::ifstream(path))
  {
    throw tfd::Error("cannot open mesh " + path);
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (EndsWith(path, ".vtp"))
  {
    reader = SetFileName(vtkSmartPointer<vtkXMLPolyDataReader>::New(), path);
  }
  else if (EndsWith(path, ".vtk"))
  {
    reader = SetFileName(vtkSmartPointer<vtkPolyDataReader>::New(), path);
  }
  else if (EndsWith(path, ".ply"))
  {
    reader = SetFileName(vtkSmartPointer<vtkPLYReader>::New(), path);
  }
  else if (EndsWith(path, ".obj"))
  {
    reader = SetFileName(vtkSmartPointer<vtkOBJReader>::New(), path);
  }
  else if (EndsWith(path, ".stl"))
  {
    reader = SetFileName(vtkSmartPointer<vtkSTLReader>::New(), path);
  }
  else if (EndsWith(path, ".off"))
  {
    reader = SetFileName(vtkSmartPointer<tfdOFFReader>::New(), path);
  }
  else
  {
    throw tfd::Error(
      "mesh " + path + ": unknown format (expected .vtp, .vtk, .ply, .obj, .stl or .off)");
  }
  UpdateOrThrow(reader, "cannot read mesh " + path);
  if (EndsWith(path, ".stl") || EndsWith(path, ".obj"))
  {
    // STL repeats every corner per triangle, OBJ where texture coordinates differ: merge points
    // at the same place so the triangles share their edges.
    vtkNew<vtkCleanPolyData> merge;
    merge->SetInputData(reader->GetOutputDataObject(0));
    merge->ToleranceIsAbsoluteOn();
    merge->SetAbsoluteTolerance(0.0);
    merge->ConvertLinesToPointsOff();
    merge->ConvertPolysToLinesOff();
    merge->ConvertStripsToPolysOff();
    UpdateOrThrow(merge, "cannot read mesh " + path);
    reader = merge;
  }
  vtkSmartPointer<vtkPolyData> mesh = vtkPolyData::SafeDownCast(reader->GetOutputDataObject(0));
  if (!mesh || mesh->GetNumberOfPoints() == 0)
  {
    throw tfd::Error("mesh " + path + " has no points (empty or not a mesh file)");
  }
  return mesh;
}

vtkSmartPointer<vtkDataSet> ReadField(const std::string& path)
{
  if (!std::ifstream(path))
  {
    throw tfd::Error("cannot open field " + path);
  }
  vtkSmartPointer<vtkAlgorithm> reader;
  if (EndsWith(path, ".vti"))
  {
    reader = SetFileName(vtkSmartPointer<vtkXMLImageDataReader>::New(), path);
  }
  else if (EndsWith(path, ".vtp"))
  {
    reader = SetFileName(vtkSmartPointer<vtkXMLPolyDataReader>::New(), path);
  }
  else
  {
    throw tfd::Error("field " + path + ": unknown format (expected .vti or .vtp)");
  }
  std::ifstream xml(path, std::ios::binary);
  const std::string problem = tfd::XMLFieldProblem(xml); // what VTK's readers would crash on
  if (!problem.empty())
  {
    throw tfd::Error("cannot read field " + path + ": " + problem);
  }
  UpdateOrThrow(reader, "cannot read field " + path);
  vtkSmartPointer<vtkDataSet> data = vtkDataSet::SafeDownCast(reader->GetOutputDataObject(0));
  if (!data || data->GetNumberOfPoints() == 0)
  {
    throw tfd::Error("field " + path + " has no points (empty or not a VTK XML file)");
  }
  return data;
}

void DeclareFieldFileOptions(CommandLine& cl)
{
  cl.Option("", "--compress", 0, "",
    "zlib-compress the file: 2.6 times smaller, several times slower to write and read\n"
    "      (default: uncompressed raw binary)");
  cl.Option("", "--double-derived", 0, "",
    "write the eigenvectors and anisotropy in double precision (default single; Tensors are\n"
    "      always double)");
}

FieldFileOptions FieldFileOptionsOf(const CommandLine& cl)
{
  FieldFileOptions options;
  options.zlib = cl.Has("--compress");
  options.doubleDerived = cl.Has("--double-derived");
  return options;
}

void WriteField(vtkDataObject* data, const std::string& path, const FieldFileOptions& options)
{
  vtkSmartPointer<vtkXMLWriter> writer;
  if (vtkImageData::SafeDownCast(data))
  {
    if (!EndsWith(path, ".vti"))
    {
      throw tfd::Error(path + ": an image field is written as VTK XML image data; name it *.vti");
    }
    writer = vtkSmartPointer<vtkXMLImageDataWriter>::New();
  }
  else if (vtkPolyData::SafeDownCast(data))
  {
    if (!EndsWith(path, ".vtp"))
    {
      throw tfd::Error(path + ": a mesh field is written as VTK XML poly data; name it *.vtp");
    }
    writer = vtkSmartPointer<vtkXMLPolyDataWriter>::New();
  }
  else
  {
    throw tfd::Error("cannot write a " + std::string(data->GetClassName()) + " field");
  }
  vtkSmartPointer<vtkDataObject> written = data;
  auto* dataset = vtkDataSet::SafeDownCast(data);
  if (!options.doubleDerived && dataset)
  {
    // A copy sharing every array but the converted ones, so the caller's data is unchanged.
    vtkSmartPointer<vtkDataSet> copy = vtkSmartPointer<vtkDataSet>::Take(dataset->NewInstance());
    copy->ShallowCopy(dataset);
    tfd::UseSinglePrecisionDerivedArrays(copy->GetPointData());
    written = copy;
  }
  const std::string temporary = tfd::TemporaryPathFor(path);
  writer->SetInputData(written);
  writer->SetFileName(temporary.c_str());
  writer->SetDataModeToAppended();
  writer->EncodeAppendedDataOff(); // raw bytes, not base64
  writer->SetHeaderTypeToUInt64(); // arrays over 4 GiB (8192^2 tensors)
  // Raw bytes by default: at 2048^2 they write as fast as LZ4's (which shrinks these doubles to
  // only two thirds), read 2.5 times faster, and both many times faster than zlib's
  // (docs/benchmarks.md).
  if (options.zlib)
  {
    writer->SetCompressorTypeToZLib();
  }
  else
  {
    writer->SetCompressorTypeToNone();
  }
  ErrorCatcher catcher;
  catcher.Watch(writer);
  if (!writer->Write() || writer->GetErrorCode() != 0 || !catcher.message.empty())
  {
    tfd::DiscardTemporaryFile(temporary);
    throw tfd::Error("cannot write " + path +
      (catcher.message.empty() ? std::string() : ": " + catcher.message));
  }
  tfd::CommitTemporaryFile(temporary, path);
}

} // namespace tfdcli
