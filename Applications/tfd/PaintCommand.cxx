// tfd paint: a painting of an image with brush strokes along a tensor field (paper 1, VII;
// paper 2, V-B): the field from a file on the image's grid, a design file sampled onto it, a
// stroke design on the image, or the image's own edge field.
#include "Commands.h"

#include "CommandLine.h"
#include "FieldIO.h"
#include "FieldJob.h"
#include "Picture.h"
#include "StrokeDesign.h"

#include "tfdCombinedTensorField.h"
#include "tfdImageEdgeField.h"
#include "tfdPainterlyRendering.h"
#include "tfdStrokeSegmentation.h"

#include "Design.h"
#include "DesignFile.h"
#include "Error.h"
#include "ImageFile.h"
#include "PainterlyRendering.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <chrono>
#include <iomanip>
#include <iostream>

#include <unistd.h>

namespace tfdcli
{

namespace
{
bool EndsWith(const std::string& s, const std::string& tail)
{
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// Prints the painting's progress on stderr, a line per layer, for the seconds a photograph takes
// (on a terminal only, so that logs and pipes get the summary alone).
class LayerProgress : public vtkCommand
{
public:
  static LayerProgress* New() { return new LayerProgress; }
  void Execute(vtkObject*, unsigned long, void* data) override
  {
    const double f = *static_cast<double*>(data);
    const int step = static_cast<int>(f * this->Layers + 1e-9);
    if (step > this->Shown && step < this->Layers + 1)
    {
      this->Shown = step;
      if (step < this->Layers)
      {
        std::cerr << "tfd paint: layer " << step + 1 << " of " << this->Layers << "\n";
      }
    }
  }
  int Layers = 3;
  int Shown = -1;
};
} // namespace

int Paint(const std::vector<std::string>& args)
{
  CommandLine cl("paint",
    "tfd paint IMAGE (--field F.vti | --design D.json | --strokes S.json | --edge-field)\n"
    "                -o PAINTING.png [--layers N] [--seed S] [--no-emboss] [--traced]\n"
    "                [--strokes-out P.vtp]",
    "Paints an image with brush strokes that follow a tensor field's major eigenvector\n"
    "(docs/painterly.md): layers of strokes, coarse to fine, where the painting still differs\n"
    "from the image, coloured from it, bent by the field's curvature (or traced along it),\n"
    "ending where the colour changes, and lit as paint (the emboss). The field is one on the\n"
    "image's grid (as tfd strokes and tfd edge-field write it), a design file sampled onto the\n"
    "image (its bounds map to the image), a stroke design of the image (paper 2's pipeline,\n"
    "whose background then takes only the large strokes), or the image's own edge field.");
  cl.Positional("IMAGE", "the image (PNG, JPEG, TIFF, BMP, PNM, ...; colour or grey)");
  cl.Option("-o", "--output", 1, "PAINTING.png", "the painting (required)");
  cl.Option("", "--field", 1, "F.vti", "a tensor field on the image's grid");
  cl.Option("", "--design", 1, "D.json", "a design file, sampled onto the image's grid");
  cl.Option("", "--strokes", 1, "S.json", "strokes over the image (docs/strokes.md)");
  cl.Option("", "--edge-field", 0, "", "the image's edge field (TIEF, as tfd edge-field)");
  cl.Option("", "--layers", 1, "N", "number of stroke layers, 1 to 8 (default 3)");
  cl.Option("", "--seed", 1, "S", "the seed of the stroke order, 0 or more (default 1)");
  cl.Option("", "--no-emboss", 0, "", "flat paint: no lit relief");
  cl.Option("", "--traced", 0, "", "strokes traced along the field instead of bent arcs");
  cl.Option("", "--strokes-out", 1, "P.vtp",
    "also write the brush strokes (polylines with Width, Color, Layer)");
  if (!cl.Parse(args))
  {
    return 0;
  }
  cl.Require("--output");
  int sources = 0;
  for (const char* source : { "--field", "--design", "--strokes", "--edge-field" })
  {
    sources += cl.Has(source);
  }
  if (sources != 1)
  {
    throw UsageError{ "give exactly one of --field, --design, --strokes and --edge-field" };
  }
  const std::string png = cl.Value("--output");
  if (!EndsWith(png, ".png"))
  {
    throw UsageError{ "the painting is a PNG: name it *.png (got " + png + ")" };
  }
  if (cl.Has("--strokes-out") && !EndsWith(cl.Value("--strokes-out"), ".vtp"))
  {
    throw UsageError{ "--strokes-out: the strokes are polydata: name it *.vtp" };
  }
  vtkNew<tfdPainterlyRendering> paint;
  if (cl.Has("--layers"))
  {
    paint->SetLayers(cl.IntValue("--layers", 0, 1, 8));
  }
  if (cl.Has("--seed"))
  {
    paint->SetSeed(static_cast<unsigned int>(cl.IntValue("--seed", 0, 0, 2147483647)));
  }
  paint->SetEmboss(!cl.Has("--no-emboss"));
  paint->SetShape(cl.Has("--traced") ? tfdPainterlyRendering::TRACED : tfdPainterlyRendering::BENT);

  const auto start = std::chrono::steady_clock::now();
  const tfd::Raster<float> pixels = tfd::ReadImageFile(cl.PositionalValue(0));
  vtkSmartPointer<vtkImageData> image = ImageOf(pixels);
  paint->SetInputData(image);
  std::string source;
  StrokeDesign design;
  vtkNew<tfdImageEdgeField> edges;
  if (cl.Has("--field"))
  {
    vtkSmartPointer<vtkDataSet> field = ReadField(cl.Value("--field"));
    auto* grid = vtkImageData::SafeDownCast(field);
    if (!grid)
    {
      throw tfd::Error(cl.Value("--field") + " is not an image field (.vti); a painting needs a "
        "field on the image's grid");
    }
    paint->SetFieldData(grid);
    source = "field " + cl.Value("--field");
  }
  else if (cl.Has("--design"))
  {
    tfd::Design d = tfd::LoadDesign(cl.Value("--design"));
    if (tfd::IsSurfaceDesign(d))
    {
      throw tfd::Error(cl.Value("--design") + " designs a field on a surface; a painting needs "
        "a planar design");
    }
    d.domain.resolution = { pixels.width, pixels.height };
    vtkSmartPointer<vtkDataSet> field = SampleDesign(d, nullptr, 0.0);
    paint->SetFieldData(vtkImageData::SafeDownCast(field));
    source = "design " + cl.Value("--design") + ", sampled on the image's grid";
  }
  else if (cl.Has("--strokes"))
  {
    if (isatty(STDERR_FILENO))
    {
      std::cerr << "tfd paint: the stroke design (segmentation, fields)\n";
    }
    design = DesignFromStrokes(image, cl.Value("--strokes"), {}, {});
    paint->SetFieldConnection(design.field->GetOutputPort());
    paint->SetRegionsConnection(design.segmentation->GetOutputPort(0));
    source = "strokes " + cl.Value("--strokes") + " (" +
      std::to_string(design.segmentation->GetSegmentation().boundaries.size()) +
      " regions; the background takes layer 1 only)";
  }
  else
  {
    edges->SetInputData(image);
    paint->SetFieldConnection(edges->GetOutputPort());
    source = "the image's edge field (TIEF)";
  }
  vtkNew<LayerProgress> progress;
  progress->Layers = paint->GetLayers();
  if (isatty(STDERR_FILENO))
  {
    paint->AddObserver(vtkCommand::ProgressEvent, progress);
  }
  UpdateOrThrow(paint, "painting");
  WritePNG(paint->GetOutput(), png);
  std::string wrote = png;
  vtkPolyData* strokes = paint->GetStrokeOutput();
  if (cl.Has("--strokes-out"))
  {
    WriteField(strokes, cl.Value("--strokes-out"));
    wrote += ", " + cl.Value("--strokes-out");
  }
  std::vector<int> perLayer(paint->GetLayers(), 0);
  vtkDataArray* layer = strokes->GetCellData()->GetArray("Layer");
  for (vtkIdType c = 0; layer && c < layer->GetNumberOfTuples(); ++c)
  {
    const int l = static_cast<int>(layer->GetComponent(c, 0));
    perLayer[l >= 0 && l < static_cast<int>(perLayer.size()) ? l : 0] += 1;
  }
  tfd::PainterlyOptions options;
  options.layers = paint->GetLayers();
  options.coarseRadius = paint->GetCoarseRadius();
  const std::vector<double> radii = tfd::BrushRadii(options, pixels.width, pixels.height);
  const double seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << "tfd paint " << cl.PositionalValue(0) << "\n"
            << "  image       " << pixels.width << " x " << pixels.height << " pixels, "
            << pixels.channels << " channel(s)\n"
            << "  field       " << source << "\n"
            << "  strokes     " << strokes->GetNumberOfCells() << " ("
            << (paint->GetShape() == tfdPainterlyRendering::TRACED ? "traced" : "bent") << ", seed "
            << paint->GetSeed() << (paint->GetEmboss() ? ", embossed" : ", flat") << ")\n";
  for (std::size_t l = 0; l < perLayer.size(); ++l)
  {
    std::cout << "    layer " << l + 1 << "   " << perLayer[l] << " strokes of radius "
              << std::fixed << std::setprecision(1) << radii[l] << " pixels\n";
  }
  std::cout << "  time        " << std::setprecision(2) << seconds << " s\n"
            << "  wrote       " << wrote << "\n";
  return 0;
}

} // namespace tfdcli
