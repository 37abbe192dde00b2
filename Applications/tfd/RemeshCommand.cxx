// tfd remesh: a triangle surface (and a field on it, or its curvature tensor) -> a quad-dominant
// polygon mesh along the field's major and minor lines (paper 1, section VII, Fig. 15).
#include "Commands.h"

#include "AtomicFile.h"
#include "CommandLine.h"
#include "Error.h"
#include "FieldIO.h"
#include "FieldJob.h"
#include "Picture.h"
#include "tfdAnisotropicRemeshing.h"
#include "tfdCurvatureTensor.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkOBJWriter.h"
#include "vtkPLYWriter.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkTriangleFilter.h"

#include <iomanip>
#include <iostream>

namespace tfdcli
{

namespace
{
bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Writes the polygons as .vtp, .ply or .obj, atomically.
void WritePolygons(vtkPolyData* polygons, const std::string& path)
{
  if (EndsWith(path, ".vtp"))
  {
    WriteField(polygons, path);
    return;
  }
  const std::string temporary = tfd::TemporaryPathFor(path);
  vtkSmartPointer<vtkWriter> writer;
  if (EndsWith(path, ".ply"))
  {
    auto ply = vtkSmartPointer<vtkPLYWriter>::New();
    ply->SetFileTypeToBinary();
    ply->SetFileName(temporary.c_str());
    writer = ply;
  }
  else
  {
    auto obj = vtkSmartPointer<vtkOBJWriter>::New();
    obj->SetFileName(temporary.c_str());
    writer = obj;
  }
  writer->SetInputData(polygons);
  if (!writer->Write() || writer->GetErrorCode() != 0)
  {
    tfd::DiscardTemporaryFile(temporary);
    throw tfd::Error("cannot write " + path);
  }
  tfd::CommitTemporaryFile(temporary, path);
}

// The outlines of the faces (or of those that are not quads), as closed lines with Family 0 (so
// that the picture draws the irregular ones red, where separatrices would be).
vtkSmartPointer<vtkPolyData> Outlines(vtkPolyData* polygons, bool irregularOnly)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  out->SetPoints(polygons->GetPoints());
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> family;
  family->SetName("Family");
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < polygons->GetNumberOfCells(); ++c)
  {
    polygons->GetCellPoints(c, ids);
    if (irregularOnly && ids->GetNumberOfIds() == 4)
    {
      continue;
    }
    lines->InsertNextCell(ids->GetNumberOfIds() + 1);
    for (vtkIdType k = 0; k <= ids->GetNumberOfIds(); ++k)
    {
      lines->InsertCellPoint(ids->GetId(k % ids->GetNumberOfIds()));
    }
    family->InsertNextValue(0);
  }
  out->SetLines(lines);
  out->GetCellData()->AddArray(family);
  return out;
}
} // namespace

int Remesh(const std::vector<std::string>& args)
{
  CommandLine cl("remesh",
    "tfd remesh MESH [--field F.vtp] --spacing S -o QUADS.(ply|vtp|obj) [--lines LINES.vtp]\n"
    "          [--region X Y Z R] [--test T] [--max-sides N] [--picture OUT.png] [--width W]",
    "Remeshes a triangle surface into a quad-dominant polygon mesh along a tensor field (paper\n"
    "1, section VII, after Alliez et al. 2003): evenly spaced major and minor lines S apart, their\n"
    "crossings as vertices, dangling edges removed, the faces of that graph on the surface. The\n"
    "field is F.vtp's tensors (a field on the same mesh), MESH's own, or else its curvature\n"
    "tensor. MESH may also be a planar .vti field: its grid is the (flat) surface. Prints the\n"
    "quad fraction, the distance of the vertices and face centres to MESH (over its bounding box\n"
    "diagonal) and the faces other than quads near the field's degenerate points (within S).");
  cl.Positional("MESH", "a triangle surface (.off, .ply, .obj, .stl, .vtp, .vtk) or a .vti field");
  cl.Option("", "--field", 1, "F.vtp", "the tensor field on MESH (default: its curvature tensor)");
  cl.Option("", "--spacing", 1, "S", "the distance between neighbouring lines (required)");
  cl.Option("-o", "--output", 1, "QUADS", "the polygon mesh, .ply, .vtp or .obj (required)");
  cl.Option("", "--lines", 1, "LINES.vtp", "also write the major and minor lines");
  cl.Option("", "--region", 4, "X Y Z R",
    "also count the faces and the irregular faces within R of (X, Y, Z)");
  cl.Option("", "--test", 1, "T",
    "a line ends closer than T x S to another of its family (default 0.5)");
  cl.Option("", "--max-sides", 1, "N", "longer face walks are holes (default 12)");
  cl.Option("", "--picture", 1, "OUT.png",
    "also render the polygons, irregular ones outlined in red (needs a display)");
  cl.Option("", "--width", 1, "W", "picture width in pixels (default 900)");
  if (!cl.Parse(args))
  {
    return 0;
  }
  cl.Require("--spacing");
  cl.Require("--output");
  const std::string output = cl.Value("--output");
  if (!EndsWith(output, ".ply") && !EndsWith(output, ".vtp") && !EndsWith(output, ".obj"))
  {
    throw UsageError{ "-o " + output + ": the mesh is written as .ply, .vtp or .obj" };
  }
  if (cl.Has("--picture"))
  {
    RequireDisplay();
  }
  PictureOptions picture;
  if (cl.Has("--width"))
  {
    picture.width = cl.IntValue("--width", 0, 64, 8192);
  }
  const double spacing = cl.DoubleValue("--spacing", 0);

  const std::string path = cl.PositionalValue(0);
  vtkSmartPointer<vtkPolyData> mesh;
  if (EndsWith(path, ".vti"))
  {
    vtkSmartPointer<vtkDataSet> image = ReadField(path);
    vtkNew<vtkDataSetSurfaceFilter> outside;
    outside->SetInputData(image);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(outside->GetOutputPort());
    UpdateOrThrow(triangles, "cannot triangulate " + path);
    mesh = triangles->GetOutput();
  }
  else
  {
    mesh = ReadMesh(path);
  }
  vtkNew<tfdAnisotropicRemeshing> remesh;
  remesh->SetInputData(mesh);
  remesh->SetSpacing(spacing);
  if (cl.Has("--test"))
  {
    remesh->SetTest(cl.DoubleValue("--test", 0));
  }
  if (cl.Has("--max-sides"))
  {
    remesh->SetMaximumSides(cl.IntValue("--max-sides", 0, 4, 1000));
  }
  if (cl.Has("--region"))
  {
    remesh->SetRegionCenter(
      cl.DoubleValue("--region", 0), cl.DoubleValue("--region", 1), cl.DoubleValue("--region", 2));
    remesh->SetRegionRadius(cl.DoubleValue("--region", 3));
  }
  // The field: F.vtp, MESH's tensors, or the curvature tensor (computed here, to be drawn too).
  vtkSmartPointer<vtkPolyData> field = mesh;
  if (cl.Has("--field"))
  {
    field = vtkPolyData::SafeDownCast(ReadField(cl.Value("--field")));
    if (!field)
    {
      throw tfd::Error(cl.Value("--field") + ": a surface field is a .vtp mesh with tensors");
    }
  }
  else if (!mesh->GetPointData()->GetTensors())
  {
    vtkNew<tfdCurvatureTensor> curvature;
    curvature->SetInputData(mesh);
    UpdateOrThrow(curvature, "cannot estimate the curvature of " + path);
    field = curvature->GetOutput();
  }
  remesh->SetFieldData(field);
  UpdateOrThrow(remesh, "cannot remesh " + path);
  vtkPolyData* polygons = remesh->GetOutput();
  if (polygons->GetNumberOfCells() == 0)
  {
    throw tfd::Error("cannot remesh " + path + ": no faces at spacing " + cl.Value("--spacing") +
      " (too wide for this surface?)");
  }

  std::cout << "tfd remesh " << path << "\n";
  std::cout << "  field       "
            << (cl.Has("--field") ? cl.Value("--field")
                                  : (field == mesh ? std::string("the mesh's tensors")
                                                   : std::string("the curvature tensor")))
            << ", " << remesh->GetNumberOfDegeneratePoints() << " degenerate points\n";
  std::cout << "  lines       " << remesh->GetNumberOfMajorLines() << " major, "
            << remesh->GetNumberOfMinorLines() << " minor (dangling edges removed: "
            << remesh->GetNumberOfDanglingEdges() << ")\n";
  std::cout << "  mesh        " << polygons->GetNumberOfPoints() << " vertices, "
            << polygons->GetNumberOfCells() << " faces, " << std::fixed << std::setprecision(1)
            << 100.0 * remesh->GetQuadFraction() << "% quads\n";
  std::cout << std::scientific << std::setprecision(2);
  std::cout << "  distance    vertices max " << remesh->GetMaximumVertexDistance() << " mean "
            << remesh->GetMeanVertexDistance() << ", face centres max "
            << remesh->GetMaximumCentroidDistance() << " mean "
            << remesh->GetMeanCentroidDistance() << " (of the diagonal)\n";
  std::cout << std::defaultfloat;
  std::cout << "  irregular   " << remesh->GetIrregularFacesNearDegeneratePoints()
            << " faces other than quads within " << spacing << " of a degenerate point\n";
  if (cl.Has("--region"))
  {
    std::cout << "  region      " << remesh->GetFacesInRegion() << " faces, "
              << remesh->GetIrregularFacesInRegion() << " of them irregular\n";
  }
  WritePolygons(polygons, output);
  std::cout << "  wrote       " << output;
  if (cl.Has("--lines"))
  {
    WriteField(remesh->GetOutput(1), cl.Value("--lines"));
    std::cout << ", " << cl.Value("--lines");
  }
  if (cl.Has("--picture"))
  {
    const FieldTopology topology = ComputeTopology(field, true, false);
    picture.degeneratePoints = topology.points;
    vtkSmartPointer<vtkPolyData> irregular = Outlines(polygons, true);
    picture.separatrices = irregular;
    RenderSurfacePicture(polygons, Outlines(polygons, false), cl.Value("--picture"), picture);
    std::cout << ", " << cl.Value("--picture");
  }
  std::cout << "\n";
  return 0;
}

} // namespace tfdcli
