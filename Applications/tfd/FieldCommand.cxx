// tfd field: a design file -> a tensor field file (.vti on the design's grid, .vtp on a mesh).
#include "Commands.h"

#include "CommandLine.h"
#include "FieldIO.h"
#include "FieldJob.h"
#include "Picture.h"
#include "PictureOptions.h"

#include "DesignFile.h"

#include "vtkDataSet.h"
#include "vtkPolyData.h"

#include <iostream>
#include <sstream>

namespace tfdcli
{

int Field(const std::vector<std::string>& args)
{
  CommandLine cl("field",
    "tfd field DESIGN.json -o FIELD.vti [--resolution NX NY] [--mesh M.vtp -o FIELD.vtp]\n"
    "          [--surface MESH -o FIELD.vtp] [--compress] [--double-derived]",
    "Samples a design file's elements onto the design's grid (its domain bounds and resolution)\n"
    "or onto the points of a planar triangle mesh, and writes the tensor field with the arrays\n"
    "Tensors, MajorEigenvector, MinorEigenvector and Anisotropy (docs/arrays.md). A surface\n"
    "design (\"domain\": {\"surface\": MESH}) is carried onto its surface by geodesic polar\n"
    "maps and written as a .vtp surface field (docs/surfaces.md).");
  cl.Positional("DESIGN.json", "the design file (docs/design-files.md)");
  cl.Option("-o", "--output", 1, "FIELD", "output file: .vti for a grid, .vtp for a mesh (required)");
  cl.Option("", "--resolution", 2, "NX NY",
    "grid points along x and y, overriding the design's (each 2 to 8192)");
  cl.Option("", "--mesh", 1, "M.vtp",
    "sample onto this planar triangle mesh instead (.vtp, .vtk, .ply, .obj, .stl)");
  cl.Option("", "--surface", 1, "MESH",
    "the surface of a surface design, instead of the one its domain names (.off, .ply, .obj,\n"
    "      .stl, .vtp, .vtk)");
  cl.Option("", "--cutoff", 1, "TOL",
    "skip basis terms below TOL; each tensor's deviator then is within (elements x TOL) of the\n"
    "      full sum (default 0: exact)");
  cl.Option("", "--picture", 1, "OUT.png", "also render a picture of the field (needs a display)");
  cl.Option("", "--width", 1, "W", "picture width in pixels (default 900)");
  DeclarePictureOptions(cl, true);
  DeclareFieldFileOptions(cl);
  if (!cl.Parse(args))
  {
    return 0;
  }
  cl.Require("--output");
  if (cl.Has("--mesh") && cl.Has("--resolution"))
  {
    throw UsageError{ "--resolution applies to the design's grid, not to --mesh" };
  }
  if (cl.Has("--picture"))
  {
    RequireDisplay();
  }
  tfd::Design design = tfd::LoadDesign(cl.PositionalValue(0));
  if (cl.Has("--resolution"))
  {
    design.domain.resolution = { cl.IntValue("--resolution", 0, 2, 8192),
      cl.IntValue("--resolution", 1, 2, 8192) };
  }
  double cutoff = 0.0;
  if (cl.Has("--cutoff"))
  {
    cutoff = cl.DoubleValue("--cutoff", 0);
    if (cutoff < 0.0)
    {
      throw UsageError{ "--cutoff must be >= 0" };
    }
  }
  PictureRequest request = ReadPictureOptions(cl);
  PictureOptions& picture = request.options;
  if (cl.Has("--width"))
  {
    picture.width = cl.IntValue("--width", 0, 64, 8192);
  }
  vtkSmartPointer<vtkPolyData> mesh;
  if (cl.Has("--mesh"))
  {
    mesh = ReadMesh(cl.Value("--mesh"));
  }
  const bool surface = tfd::IsSurfaceDesign(design) || cl.Has("--surface");
  if (surface)
  {
    if (cl.Has("--mesh") || cl.Has("--resolution"))
    {
      throw UsageError{ "--mesh and --resolution apply to planar designs, not to surfaces" };
    }
    mesh = DesignSurface(design, cl.PositionalValue(0), cl.Has("--surface") ? cl.Value("--surface") : "");
  }
  vtkSmartPointer<vtkDataSet> field = SampleDesign(design, mesh, cutoff);
  WriteField(field, cl.Value("--output"), FieldFileOptionsOf(cl));
  std::string wrote = cl.Value("--output");
  std::string pictureSummary;
  if (cl.Has("--picture"))
  {
    picture.title = design.name;
    const FieldTopology topology =
      surface ? PictureTopology(field) : ComputeTopology(field, true, picture.showSeparatrices);
    picture.degeneratePoints = topology.points;
    picture.separatrices = topology.separatrices;
    if (surface)
    {
      auto* polys = vtkPolyData::SafeDownCast(field);
      RenderSurfacePicture(polys, FieldLines(polys, false), cl.Value("--picture"), picture);
    }
    else
    {
      std::ostringstream summary;
      DrawPicture(field, &design, cl.Value("--picture"), request, summary);
      pictureSummary = summary.str();
    }
    wrote += ", " + cl.Value("--picture");
  }
  std::cout << "tfd field " << cl.PositionalValue(0) << "\n";
  PrintSummary(std::cout, design, field);
  std::cout << pictureSummary;
  std::cout << "  wrote       " << wrote << "\n";
  return 0;
}

} // namespace tfdcli
