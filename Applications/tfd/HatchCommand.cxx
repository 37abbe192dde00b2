// tfd hatch: a pen-and-ink sketch of a triangle surface: two families of evenly spaced
// hyperstreamlines of its curvature tensor (or of a field designed on it) drawn as ink lines
// whose weight follows the shading, hidden lines removed, silhouettes drawn.
#include "Commands.h"

#include "CommandLine.h"
#include "FieldIO.h"
#include "Picture.h"
#include "tfdHatching.h"
#include "tfdSurfaceFieldIO.h"

#include "AtomicFile.h"
#include "Error.h"
#include "Hatching.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkIdTypeArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkCellData.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <cmath>
#include <cstring>
#include <iostream>

namespace tfdcli
{

namespace
{
bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The filter's polylines back as traces (points, their triangles), by family.
tfd::HatchingLines LinesOf(vtkPolyData* lines)
{
  tfd::HatchingLines out;
  vtkIntArray* family = vtkIntArray::SafeDownCast(lines->GetCellData()->GetArray("Family"));
  vtkIdTypeArray* cells = vtkIdTypeArray::SafeDownCast(lines->GetPointData()->GetArray("CellId"));
  vtkCellArray* polylines = lines->GetLines();
  if (!family || !cells || !polylines)
  {
    return out;
  }
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  polylines->InitTraversal();
  for (vtkIdType c = 0; polylines->GetNextCell(n, ids); ++c)
  {
    tfd::SurfaceTrace t;
    for (vtkIdType k = 0; k < n; ++k)
    {
      double x[3];
      lines->GetPoint(ids[k], x);
      t.xyz.insert(t.xyz.end(), { x[0], x[1], x[2] });
      t.triangles.push_back(cells->GetValue(ids[k]));
    }
    (family->GetValue(c) == 0 ? out.major : out.minor).push_back(std::move(t));
  }
  return out;
}

// The drawing as a grey vtkImageData (rows bottom up, as VTK stores them).
vtkSmartPointer<vtkImageData> ImageOf(const tfd::Raster<unsigned char>& r)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(r.width, r.height, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  auto* to = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int y = 0; y < r.height; ++y)
  {
    std::memcpy(to + static_cast<std::size_t>(r.height - 1 - y) * r.width,
      &r.data[r.Index(0, y)], static_cast<std::size_t>(r.width));
  }
  return image;
}
} // namespace

int Hatch(const std::vector<std::string>& args)
{
  CommandLine cl("hatch",
    "tfd hatch MESH [--field F.vtp] -o LINES.vtp [--picture SKETCH.png|SKETCH.svg]\n"
    "          [--view AZ EL] [--spacing S] [--width W]",
    "Draws a pen-and-ink sketch of a triangle surface (paper 1, section VIII; Hertzmann and\n"
    "Zorin 2000): the major and minor families of evenly spaced hyperstreamlines of its\n"
    "curvature tensor, or of a field designed on the same mesh (--field), hatch the surface\n"
    "where its shading is dark and cross-hatch it where it is darker, each line heavier where\n"
    "the surface is darker; hidden lines are removed and silhouettes drawn. Writes the lines\n"
    "(polylines with Family and CellId, docs/arrays.md) and the picture (PNG, or SVG for print\n"
    "when the name ends in .svg; no display needed).");
  cl.Positional("MESH", "a triangle surface (.off, .ply, .obj, .stl, .vtp, .vtk)");
  cl.Option("", "--field", 1, "F.vtp", "a surface field on MESH to hatch (default: the curvature)");
  cl.Option("-o", "--output", 1, "LINES.vtp", "the hatching lines (required)");
  cl.Option("", "--picture", 1, "SKETCH.png", "the sketch, .png or .svg");
  cl.Option("", "--view", 2, "AZ EL",
    "view direction in degrees: azimuth about the y axis and elevation (default 0 0: down -z)");
  cl.Option("", "--spacing", 1, "S",
    "distance between lines as a fraction of the bounding box diagonal (default 0.01)");
  cl.Option("", "--width", 1, "W", "picture width in pixels (default 900)");
  if (!cl.Parse(args))
  {
    return 0;
  }
  cl.Require("--output");
  const std::string output = cl.Value("--output"), picture = cl.Value("--picture");
  if (!EndsWith(output, ".vtp"))
  {
    throw UsageError{ "--output: the lines are written as .vtp, got '" + output + "'" };
  }
  if (!picture.empty() && !EndsWith(picture, ".png") && !EndsWith(picture, ".svg"))
  {
    throw UsageError{ "--picture: expected a .png or .svg name, got '" + picture + "'" };
  }
  tfd::HatchingView view;
  if (cl.Has("--view"))
  {
    view.azimuth = cl.DoubleValue("--view", 0);
    view.elevation = cl.DoubleValue("--view", 1);
  }
  if (cl.Has("--width"))
  {
    view.width = cl.IntValue("--width", 0, 64, 8192);
  }
  const double spacing = cl.Has("--spacing") ? cl.DoubleValue("--spacing", 0) : 0.01;
  if (!(spacing > 0.0))
  {
    throw UsageError{ "--spacing: expected a positive fraction of the diagonal, got " +
      cl.Value("--spacing") };
  }

  const std::string path = cl.PositionalValue(0);
  vtkSmartPointer<vtkPolyData> mesh = ReadMesh(path);
  vtkNew<tfdHatching> hatching;
  hatching->SetSpacing(spacing);
  vtkNew<vtkPolyData> input;
  input->ShallowCopy(mesh);
  std::string fieldName = "curvature tensor";
  if (cl.Has("--field"))
  {
    fieldName = cl.Value("--field");
    const vtkSmartPointer<vtkDataSet> read = ReadField(fieldName);
    vtkPolyData* field = vtkPolyData::SafeDownCast(read);
    if (!field)
    {
      throw tfd::Error("field " + fieldName + ": not a surface field (.vtp) for mesh " + path);
    }
    // The field must be on MESH: the same points, in the same order.
    const vtkIdType n = mesh->GetNumberOfPoints();
    if (field->GetNumberOfPoints() != n)
    {
      throw tfd::Error("field " + fieldName + " is on another mesh: " +
        std::to_string(field->GetNumberOfPoints()) + " points, " + path + " has " +
        std::to_string(n));
    }
    double b[6];
    mesh->GetBounds(b);
    const double tol =
      1e-6 * std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
        (b[5] - b[4]) * (b[5] - b[4]));
    for (vtkIdType p = 0; p < n; ++p)
    {
      double x[3], y[3];
      mesh->GetPoint(p, x);
      field->GetPoint(p, y);
      if (std::abs(x[0] - y[0]) > tol || std::abs(x[1] - y[1]) > tol || std::abs(x[2] - y[2]) > tol)
      {
        throw tfd::Error("field " + fieldName + " is on another mesh: its point " +
          std::to_string(p) + " is not " + path + "'s");
      }
    }
    vtkDataArray* tensors = field->GetPointData()->GetTensors();
    if (!tensors)
    {
      throw tfd::Error("field " + fieldName + " has no tensors");
    }
    input->GetPointData()->SetTensors(tensors);
    hatching->UseCurvatureOff();
  }
  hatching->SetInputData(input);
  UpdateOrThrow(hatching, "cannot hatch " + path);
  vtkPolyData* lines = hatching->GetOutput();
  WriteField(lines, output);
  const tfd::HatchingLines traces = LinesOf(lines);

  std::cout << "tfd hatch " << path << "\n";
  std::cout << "  surface     " << mesh->GetNumberOfPoints() << " vertices, "
            << mesh->GetNumberOfPolys() << " triangles\n";
  std::cout << "  field       " << fieldName << "\n";
  std::cout << "  lines       " << traces.major.size() << " major, " << traces.minor.size()
            << " minor, " << lines->GetNumberOfPoints() << " points, spacing " << spacing
            << " of the diagonal\n";
  std::cout << "  wrote       " << output;
  if (!picture.empty())
  {
    tfd::SurfaceMesh surface;
    const std::string why = tfd::ReadSurfaceMesh(mesh, surface);
    if (!why.empty())
    {
      throw tfd::Error(why);
    }
    const tfd::HatchingDrawing drawing = tfd::DrawHatching(surface, traces, view);
    if (EndsWith(picture, ".svg"))
    {
      tfd::WriteFileAtomically(picture, tfd::DrawingSvg(drawing));
    }
    else
    {
      WritePNG(ImageOf(tfd::RasterizeDrawing(drawing)), picture);
    }
    std::cout << ", " << picture;
  }
  std::cout << "\n";
  return 0;
}

} // namespace tfdcli
