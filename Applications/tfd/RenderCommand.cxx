// tfd render: a design file or a tensor field file -> an IBFV picture (paper 1, section V) with
// the topology and the design's elements drawn over it.
#include "Commands.h"

#include "CommandLine.h"
#include "FieldIO.h"
#include "FieldJob.h"
#include "tfdSurfaceFieldIO.h"
#include "Picture.h"

#include "Design.h"
#include "DesignFile.h"
#include "Error.h"

#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkPolyData.h"

#include <cmath>
#include <iostream>
#include <memory>

namespace tfdcli
{

namespace
{
bool IsDesignFile(const std::string& path)
{
  return path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0;
}
} // namespace

int Render(const std::vector<std::string>& args)
{
  CommandLine cl("render",
    "tfd render (DESIGN.json | FIELD.vti | FIELD.vtp) -o OUT.png [--size W H] [--cpu] "
    "[--frames N] [--view AZ EL]",
    "Pictures a tensor field with image-based flow visualization (docs/ibfv.md): noise advected\n"
    "along the major eigenvector field, coloured by the anisotropy, with the degenerate points\n"
    "(yellow wedges, blue trisectors, ...), the separatrices and, for a design file, its\n"
    "elements (arrows for regular elements, boxes for singular ones) drawn over it. A design\n"
    "file is sampled on its own grid first. The texture is computed on the GPU (tfdIBFVMapper)\n"
    "or, with --cpu, on the CPU (tfdIBFVImage); both give the same picture. Rendering is\n"
    "offscreen through X: run under `xvfb-run -a` where there is no display (--cpu with\n"
    "--no-overlays needs none).");
  cl.Positional("INPUT", "a design file (.json) or a field file (.vti image, .vtp planar mesh)");
  cl.Option("-o", "--output", 1, "OUT.png", "the picture to write (required)");
  cl.Option("", "--size", 2, "W H",
    "picture size in pixels, each 64 to 8192 (default 900 wide, the height by the field's "
    "aspect ratio)");
  cl.Option("", "--cpu", 0, "", "compute the texture on the CPU (tfdIBFVImage) instead of the GPU");
  cl.Option("", "--frames", 1, "N",
    "animation frames to run after the warm-up, 0 to 100000 (default 0)");
  cl.Option("", "--minor", 0, "", "follow the minor eigenvector instead of the major one");
  cl.Option("", "--seed", 1, "S", "noise seed, 0 to 2^31 - 1 (default 1)");
  cl.Option("", "--grey", 0, "", "leave out the anisotropy colours");
  cl.Option("", "--no-overlays", 0, "", "the texture alone: no topology or element markers");
  cl.Option("", "--view", 2, "AZ EL",
    "surfaces: turn the camera from the default view by azimuth AZ and elevation EL, degrees "
    "in [-360, 360] and [-89, 89] (default 0 0)");
  if (!cl.Parse(args))
  {
    return 0;
  }
  cl.Require("--output");
  PictureOptions picture;
  if (cl.Has("--size"))
  {
    picture.width = cl.IntValue("--size", 0, 64, 8192);
    picture.height = cl.IntValue("--size", 1, 64, 8192);
  }
  TextureOptions texture;
  if (cl.Has("--frames"))
  {
    texture.frames = cl.IntValue("--frames", 0, 0, 100000);
  }
  if (cl.Has("--seed"))
  {
    texture.seed = static_cast<unsigned int>(cl.IntValue("--seed", 0, 0, 2147483647));
  }
  texture.minorField = cl.Has("--minor");
  texture.color = !cl.Has("--grey");
  const bool overlays = !cl.Has("--no-overlays");
  const bool cpu = cl.Has("--cpu");
  if (overlays || !cpu)
  {
    RequireDisplay();
  }

  const std::string input = cl.PositionalValue(0);
  std::unique_ptr<tfd::Design> design;
  vtkSmartPointer<vtkDataSet> field;
  if (IsDesignFile(input))
  {
    design.reset(new tfd::Design(tfd::LoadDesign(input)));
    field = SampleDesign(
      *design, tfd::IsSurfaceDesign(*design) ? DesignSurface(*design, input) : nullptr, 0.0);
  }
  else
  {
    field = ReadField(input);
  }
  const std::string output = cl.Value("--output");
  std::cout << "tfd render " << input << "\n";
  if (tfd::IsSurface(field))
  {
    // A surface field: its IBFV texture in screen space (tfdIBFVMapper) over the shaded mesh,
    // with its topology.
    if (cpu)
    {
      throw tfd::Error("--cpu draws planar fields only; a surface's IBFV is drawn on the GPU");
    }
    auto* surface = vtkPolyData::SafeDownCast(field);
    if (cl.Has("--view"))
    {
      picture.viewAzimuth = cl.DoubleValue("--view", 0);
      picture.viewElevation = cl.DoubleValue("--view", 1);
      if (!(std::abs(picture.viewAzimuth) <= 360.0 && std::abs(picture.viewElevation) <= 89.0))
      {
        throw UsageError{ "--view: the azimuth must be in [-360, 360] and the elevation in "
                          "[-89, 89] degrees" };
      }
    }
    picture.gpuTexture = true;
    picture.gpu = texture;
    FieldTopology topology;
    if (overlays)
    {
      topology = PictureTopology(field);
      picture.degeneratePoints = topology.points;
      picture.separatrices = topology.separatrices;
    }
    picture.title = design ? design->name : std::string();
    RenderSurfacePicture(surface, nullptr, output, picture);
    if (overlays)
    {
      PrintTopologySummary(std::cout, topology);
    }
    std::cout << "  texture     GPU, screen space, frame " << texture.frames
              << (texture.minorField ? ", minor field" : ", major field") << "\n";
    std::cout << "  wrote       " << output << "\n";
    return 0;
  }
  int pw = 0, ph = 0;
  PictureSize(field, picture, pw, ph);
  vtkSmartPointer<vtkImageData> image;
  if (cpu)
  {
    image = MakeTexture(field, pw, ph, texture);
    picture.texture = image;
  }
  else
  {
    picture.gpuTexture = true;
    picture.gpu = texture;
  }
  if (overlays)
  {
    const FieldTopology topology = ComputeTopology(field, true);
    picture.degeneratePoints = topology.points;
    picture.separatrices = topology.separatrices;
    picture.title = design ? design->name : std::string();
    RenderFieldPicture(field, design.get(), output, picture);
    PrintTopologySummary(std::cout, topology);
  }
  else if (cpu)
  {
    WritePNG(image, output);
  }
  else
  {
    RenderFieldPicture(field, nullptr, output, picture);
  }
  std::cout << "  texture     " << (cpu ? "CPU" : "GPU") << ", frame " << texture.frames
            << (texture.minorField ? ", minor field" : ", major field") << "\n";
  std::cout << "  wrote       " << output << "\n";
  return 0;
}

} // namespace tfdcli
