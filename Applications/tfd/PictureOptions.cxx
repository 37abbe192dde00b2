#include "PictureOptions.h"

#include "CommandLine.h"
#include "StrokeDesign.h"

#include "ImageFile.h"

#include <cmath>
#include <ostream>
#include <sstream>

namespace tfdcli
{

void DeclarePictureOptions(CommandLine& cl, bool withImage)
{
  cl.Option("", "--cpu", 0, "", "compute the texture on the CPU (tfdIBFVImage) instead of the GPU");
  cl.Option("", "--frames", 1, "N",
    "animation frames to run after the warm-up, 0 to 100000 (default 0; 32 with --animation)");
  cl.Option("", "--animation", 1, "DIR",
    "also write the frames 0 to N as DIR/frame-0000.png ... (the picture is the last)");
  cl.Option("", "--minor", 0, "", "follow the minor eigenvector instead of the major one");
  cl.Option("", "--seed", 1, "S", "noise seed, 0 to 2^31 - 1 (default 1)");
  cl.Option("", "--grey", 0, "", "leave out the anisotropy colours");
  cl.Option("", "--streak-length", 1, "L",
    "streak length in pixels, 1 to 2000 (default: 19 at 512 pixels, growing with the picture)");
  cl.Option("", "--contrast", 1, "C",
    "the texture's contrast stretch, 0.1 to 100 (default: 2 at the default streak length)");
  cl.Option("", "--no-points", 0, "", "leave out the degenerate points' markers");
  cl.Option("", "--no-separatrices", 0, "", "leave out the separatrices");
  if (withImage)
  {
    cl.Option("", "--image", 1, "IMAGE",
      "draw this image beneath the texture (a field on its grid: tfd strokes, tfd edge-field)");
  }
}

namespace
{
double Within(const CommandLine& cl, const std::string& option, double lo, double hi)
{
  const double value = cl.DoubleValue(option, 0);
  if (!(value >= lo && value <= hi))
  {
    std::ostringstream range;
    range << option << " must be a number from " << lo << " to " << hi;
    throw UsageError{ range.str() };
  }
  return value;
}
} // namespace

PictureRequest ReadPictureOptions(const CommandLine& cl)
{
  PictureRequest r;
  TextureOptions& t = r.options.gpu;
  const bool animate = cl.Has("--animation");
  t.frames = cl.Has("--frames") ? cl.IntValue("--frames", 0, 0, 100000) : (animate ? 32 : 0);
  if (animate)
  {
    r.options.animation = cl.Value("--animation");
  }
  if (cl.Has("--seed"))
  {
    t.seed = static_cast<unsigned int>(cl.IntValue("--seed", 0, 0, 2147483647));
  }
  t.minorField = cl.Has("--minor");
  t.color = !cl.Has("--grey");
  if (cl.Has("--streak-length"))
  {
    t.streakLength = Within(cl, "--streak-length", 1.0, 2000.0);
  }
  if (cl.Has("--contrast"))
  {
    t.contrast = Within(cl, "--contrast", 0.1, 100.0);
  }
  r.options.showPoints = !cl.Has("--no-points");
  r.options.showSeparatrices = !cl.Has("--no-separatrices");
  r.cpu = cl.Has("--cpu");
  r.options.gpuTexture = !r.cpu;
  if (cl.Has("--image"))
  {
    r.image = ImageOf(tfd::ReadImageFile(cl.Value("--image")));
    r.options.image = r.image;
  }
  return r;
}

void DrawPicture(vtkDataSet* field, const tfd::Design* design, const std::string& png,
  PictureRequest& request, std::ostream& os)
{
  os << PictureSummary(RenderFieldPicture(field, design, png, request.options));
}

} // namespace tfdcli
