// tfd demo: the embedded default design -> design.json, field.vti and field.png.
#include "Commands.h"

#include "CommandLine.h"
#include "FieldIO.h"
#include "FieldJob.h"
#include "Picture.h"

#include "AtomicFile.h"
#include "DefaultDesign.h"
#include "DesignFile.h"
#include "Error.h"
#include "OffFile.h"
#include "SurfaceShapes.h"

#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkPolyData.h"

#include <filesystem>
#include <iostream>

namespace tfdcli
{

namespace
{
// tfd demo --surface: paper 1's Fig. 11 on an icosphere written beside the design.
int SurfaceDemo(const CommandLine& cl, const std::string& dir, PictureOptions picture)
{
  tfd::SaveOffFile(tfd::Icosphere(5), dir + "/sphere.off");
  const tfd::Design design = tfd::ParseDesign(tfd::DefaultSurfaceDesignJSON());
  const std::string designPath = dir + "/design.json";
  vtkSmartPointer<vtkDataSet> field = SampleDesign(design, DesignSurface(design, designPath), 0.0);
  const FieldTopology topology = ComputeTopology(field, true);
  tfd::SaveDesign(design, designPath);
  WriteField(field, dir + "/field.vtp", FieldFileOptionsOf(cl));
  WriteField(topology.points, dir + "/degenerate_points.vtp");
  WriteField(topology.separatrices, dir + "/separatrices.vtp");
  std::string wrote =
    dir + ": sphere.off, design.json, field.vtp, degenerate_points.vtp, separatrices.vtp";
  if (!cl.Has("--no-picture"))
  {
    picture.title = "tfd demo --surface: " + design.name;
    picture.degeneratePoints = topology.points;
    picture.separatrices = topology.separatrices;
    auto* surface = vtkPolyData::SafeDownCast(field);
    RenderSurfacePicture(surface, FieldLines(surface, false), dir + "/field.png", picture);
    wrote += ", field.png";
  }
  std::cout << "tfd demo --surface\n";
  PrintSummary(std::cout, design, field);
  PrintTopologySummary(std::cout, topology);
  std::cout << "  wrote       " << wrote << "\n";
  return 0;
}
} // namespace

int Demo(const std::vector<std::string>& args)
{
  CommandLine cl("demo",
    "tfd demo [-o DIR] [--surface] [--width W] [--no-picture] [--compress] [--double-derived]",
    "Samples the embedded default design (two centers, two trisectors and a regular element, after\n"
    "paper 1's Fig. 10) and writes DIR/design.json (the design, to edit and re-run with\n"
    "`tfd field`), DIR/field.vti (the tensor field, for ParaView), DIR/degenerate_points.vtp\n"
    "and DIR/separatrices.vtp (its topology) and DIR/field.png (a picture as `tfd render`\n"
    "draws it: the IBFV texture coloured by the anisotropy, element markers, degenerate points\n"
    "and separatrices). The picture is rendered offscreen through X: run under `xvfb-run -a`\n"
    "where there is no display.");
  cl.Option("-o", "--output", 1, "DIR", "output directory, created if missing (default: tfd-demo)");
  cl.Option("", "--width", 1, "W", "picture width in pixels, 64 to 8192 (default 900)");
  cl.Option("", "--no-picture", 0, "", "skip the PNG picture (no display needed)");
  cl.Option("", "--surface", 0, "",
    "the embedded surface design instead: six centers on a sphere (paper 1, Fig. 11), written\n"
    "      as DIR/sphere.off (an icosphere of 10,242 vertices), design.json, field.vtp, the\n"
    "      topology files and field.png");
  DeclareFieldFileOptions(cl);
  if (!cl.Parse(args))
  {
    return 0;
  }
  const std::string dir = cl.Value("--output", "tfd-demo");
  PictureOptions picture;
  if (cl.Has("--width"))
  {
    picture.width = cl.IntValue("--width", 0, 64, 8192);
  }
  if (!cl.Has("--no-picture"))
  {
    RequireDisplay();
  }
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec)
  {
    throw tfd::Error("cannot create directory " + dir + ": " + ec.message());
  }

  if (cl.Has("--surface"))
  {
    return SurfaceDemo(cl, dir, picture);
  }
  const tfd::Design design = tfd::ParseDesign(tfd::DefaultDesignJSON());
  vtkSmartPointer<vtkDataSet> field = SampleDesign(design, nullptr, 0.0);
  const FieldTopology topology = ComputeTopology(field, true);
  tfd::SaveDesign(design, dir + "/design.json");
  WriteField(field, dir + "/field.vti", FieldFileOptionsOf(cl));
  WriteField(topology.points, dir + "/degenerate_points.vtp");
  WriteField(topology.separatrices, dir + "/separatrices.vtp");
  std::string wrote = dir + ": design.json, field.vti, degenerate_points.vtp, separatrices.vtp";
  if (!cl.Has("--no-picture"))
  {
    picture.title = "tfd demo: " + design.name;
    picture.degeneratePoints = topology.points;
    picture.separatrices = topology.separatrices;
    RenderFieldPicture(field, &design, dir + "/field.png", picture); // the CPU texture
    wrote += ", field.png";
  }
  std::cout << "tfd demo\n";
  PrintSummary(std::cout, design, field);
  PrintTopologySummary(std::cout, topology);
  std::cout << "  wrote       " << wrote << "\n";
  return 0;
}

} // namespace tfdcli
