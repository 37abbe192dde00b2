// tfd render: a design file or a tensor field file -> an IBFV picture (paper 1, section V) with
// the topology and the design's elements drawn over it.
#include "Commands.h"

#include "CommandLine.h"
#include "FieldIO.h"
#include "FieldJob.h"
#include "tfdSurfaceFieldIO.h"
#include "Picture.h"
#include "PictureOptions.h"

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
    "[--frames N]\n"
    "           [--animation DIR] [--streak-length L] [--contrast C] [--image IMAGE]\n"
    "           [--no-points] [--no-separatrices] [--no-overlays] [--view AZ EL]",
    "Pictures a tensor field with image-based flow visualization (docs/ibfv.md): noise advected\n"
    "along the major eigenvector field, coloured by the anisotropy, with the degenerate points\n"
    "(yellow wedges, blue trisectors, ...), the separatrices and, for a design file, its\n"
    "elements (arrows for regular elements, boxes for singular ones) drawn over it. A design\n"
    "file is sampled on its own grid first. The texture is computed on the GPU (tfdIBFVMapper)\n"
    "or, with --cpu, on the CPU (tfdIBFVImage; on a surface tfd::IBFVSurfaceSimulation); both\n"
    "give the same picture, to a grey level (docs/ibfv.md). Rendering is offscreen through X:\n"
    "run under `xvfb-run -a` where there is no display (--cpu with --no-overlays needs none on\n"
    "the plane; a surface is always shaded with OpenGL).");
  cl.Positional("INPUT", "a design file (.json) or a field file (.vti image, .vtp planar mesh)");
  cl.Option("-o", "--output", 1, "OUT.png", "the picture to write (required)");
  cl.Option("", "--size", 2, "W H",
    "picture size in pixels, each 64 to 8192 (default 900 wide, the height by the field's\n"
    "      aspect ratio; another aspect ratio shows the field's middle, without margins)");
  DeclarePictureOptions(cl, true);
  cl.Option("", "--no-overlays", 0, "", "the texture alone: no topology or element markers");
  cl.Option("", "--view", 2, "AZ EL",
    "surfaces: turn the camera from the default view by azimuth AZ and elevation EL, degrees "
    "in [-360, 360] and [-89, 89] (default 0 0)");
  if (!cl.Parse(args))
  {
    return 0;
  }
  cl.Require("--output");
  PictureRequest request = ReadPictureOptions(cl);
  PictureOptions& picture = request.options;
  if (cl.Has("--size"))
  {
    picture.width = cl.IntValue("--size", 0, 64, 8192);
    picture.height = cl.IntValue("--size", 1, 64, 8192);
  }
  const TextureOptions& texture = picture.gpu;
  const bool overlays = !cl.Has("--no-overlays");
  const bool cpu = request.cpu;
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
    // A surface field: its IBFV texture in screen space (tfdIBFVMapper; with --cpu computed by
    // the CPU path and only drawn with OpenGL) over the shaded mesh, with its topology.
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
    picture.surfaceTextureOnCpu = cpu;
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
    std::cout << "  texture     " << (cpu ? "CPU" : "GPU") << ", screen space, frame " << texture.frames
              << (texture.minorField ? ", minor field" : ", major field") << "\n";
    std::cout << "  wrote       " << output << "\n";
    return 0;
  }
  if (overlays)
  {
    const FieldTopology topology = ComputeTopology(field, true, picture.showSeparatrices);
    picture.degeneratePoints = topology.points;
    picture.separatrices = topology.separatrices;
    picture.title = design ? design->name : std::string();
    PrintTopologySummary(std::cout, topology);
    DrawPicture(field, design.get(), output, request, std::cout);
  }
  else if (cpu && picture.animation.empty())
  {
    WriteTexturePicture(field, picture, output);
  }
  else
  {
    DrawPicture(field, nullptr, output, request, std::cout);
  }
  std::cout << "  texture     " << (cpu ? "CPU" : "GPU") << ", frame " << texture.frames
            << (texture.minorField ? ", minor field" : ", major field") << "\n";
  std::cout << "  wrote       " << output << "\n";
  return 0;
}

} // namespace tfdcli
