// tfd strokes: a reference image and strokes drawn over it -> the line-singularity design field
// (paper 2, section IV): segmentation, boundary splines, line/user/colour fields, combination.
// tfd edge-field: an image -> paper 1's image edge field (section III), TIEF or VIEF.
#include "Commands.h"

#include "CommandLine.h"
#include "FieldIO.h"
#include "FieldJob.h"
#include "Picture.h"
#include "PictureOptions.h"
#include "StrokeDesign.h"

#include "tfdCombinedTensorField.h"
#include "tfdImageEdgeField.h"
#include "tfdPixelRaster.h"
#include "tfdStrokeSegmentation.h"

#include "Error.h"
#include "ImageFile.h"
#include "StrokeFields.h"
#include "StrokeSegmentation.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>

namespace tfdcli
{

namespace
{
// An option's number within [lo, hi], or its default.
double Bounded(const CommandLine& cl, const std::string& option, double fallback, double lo,
  double hi, const char* what)
{
  const double value = cl.Has(option) ? cl.DoubleValue(option, 0) : fallback;
  if (!(value >= lo && value <= hi))
  {
    throw UsageError{ option + " must be " + what };
  }
  return value;
}
} // namespace

int EdgeField(const std::vector<std::string>& args)
{
  CommandLine cl("edge-field",
    "tfd edge-field IMAGE -o FIELD.vti [--vector] [--sigma S] [--scale F] [--confidence C]"
    " [--contrast C]",
    "The image edge field of paper 1, section III (docs/strokes.md): where the image's\n"
    "structure is coherent its edge direction is held, elsewhere it is filled in harmonically.\n"
    "TIEF (default) fills the tensor t t^T of the edge direction t, VIEF (--vector) the turned\n"
    "gradient. The field's major eigenvector is the edge direction. Writes Tensors,\n"
    "MajorEigenvector, MinorEigenvector, Anisotropy and Strong (and EdgeVector for VIEF).");
  cl.Positional("IMAGE", "the image (PNG, JPEG, TIFF, BMP, PNM, ...; colour or grey)");
  cl.Option("-o", "--output", 1, "FIELD.vti", "output field (required)");
  cl.Option("", "--vector", 0, "", "VIEF instead of TIEF");
  cl.Option("", "--sigma", 1, "S", "standard deviation of the derivative filters, pixels (default 1)");
  cl.Option("", "--scale", 1, "F",
    "integration scale of the structure tensor, a fraction of the image's larger side\n"
    "      (default 0.02; 0: the paper's per-pixel gradient, strong from 0.2 of the largest)");
  cl.Option("", "--confidence", 1, "C",
    "the coherence, 0 to 1, from which a pixel's direction is held (default 0.5)");
  cl.Option("", "--contrast", 1, "C",
    "how far below the image's mean contrast a pixel still counts (default 0.1)");
  DeclareFieldFileOptions(cl);
  if (!cl.Parse(args))
  {
    return 0;
  }
  cl.Require("--output");
  vtkNew<tfdImageEdgeField> field;
  field->SetKind(cl.Has("--vector") ? tfdImageEdgeField::VECTOR : tfdImageEdgeField::TENSOR);
  // The filter's own defaults where an option is not given.
  field->SetSigma(Bounded(cl, "--sigma", field->GetSigma(), 0.01, 100.0, "a number from 0.01 to 100"));
  field->SetScale(Bounded(cl, "--scale", field->GetScale(), 0.0, 1.0, "a fraction from 0 to 1"));
  field->SetConfidence(
    Bounded(cl, "--confidence", field->GetConfidence(), 0.0, 1.0, "a number from 0 to 1"));
  field->SetContrast(
    Bounded(cl, "--contrast", field->GetContrast(), 0.0, 1000.0, "a number from 0 to 1000"));
  const tfd::Raster<float> pixels = tfd::ReadImageFile(cl.PositionalValue(0));
  field->SetInputData(ImageOf(pixels));
  UpdateOrThrow(field, "edge field");
  vtkImageData* out = field->GetOutput();
  WriteField(out, cl.Value("--output"), FieldFileOptionsOf(cl));
  vtkDataArray* strong = out->GetPointData()->GetArray("Strong");
  vtkIdType held = 0;
  for (vtkIdType k = 0; strong && k < strong->GetNumberOfTuples(); ++k)
  {
    held += strong->GetComponent(k, 0) != 0.0;
  }
  std::cout << "tfd edge-field " << cl.PositionalValue(0) << "\n"
            << "  image       " << pixels.width << " x " << pixels.height << " pixels, "
            << pixels.channels << " channel(s)\n"
            << "  held        " << held << " pixels ("
            << (100 * held + out->GetNumberOfPoints() / 2) / std::max<vtkIdType>(1, out->GetNumberOfPoints())
            << "%), the rest filled\n";
  PrintTopologySummary(std::cout, ComputeTopology(out, true, false));
  std::cout << "  wrote       " << cl.Value("--output") << "\n";
  return 0;
}

int Strokes(const std::vector<std::string>& args)
{
  CommandLine cl("strokes",
    "tfd strokes IMAGE STROKES.json -o FIELD.vti [--tau T] [--gamma G] [--splines S.vtp]\n"
    "                   [--regions R.vti] [--render OUT.png] [--compress] [--double-derived]",
    "Designs a tensor field from strokes drawn over a reference image (docs/strokes.md): each\n"
    "stroke selects a region by geodesic distance, the regions' boundaries become cubic line\n"
    "singularities, and the line, user and colour tensor fields are combined per region. The\n"
    "field's major eigenvector is the designed line direction: tangent to continuous splines,\n"
    "along the strokes, along colour edges. Writes Tensors, MajorEigenvector, MinorEigenvector,\n"
    "Anisotropy, LineWeight, UserWeight, ColorWeight and RegionId.");
  cl.Positional("IMAGE", "the reference image (PNG, JPEG, TIFF, BMP, PNM, ...; colour or grey)");
  cl.Positional("STROKES.json", "the strokes, in pixel coordinates, y down (docs/strokes.md)");
  cl.Option("-o", "--output", 1, "FIELD.vti", "output field (required)");
  cl.Option("", "--tau", 1, "T", "region threshold on the geodesic distance (default 60)");
  cl.Option("", "--gamma", 1, "G", "geodesic factor of the image gradient (default 1)");
  cl.Option("", "--color-scale", 1, "F",
    "the colour field's integration scale, a fraction of the image's larger side (default\n"
    "      0.02; 0: per pixel, as paper 2 prints it)");
  cl.Option("", "--color-contrast", 1, "C",
    "how far below the image's mean contrast a pixel's colour direction still counts (default\n"
    "      0.1; docs/strokes.md)");
  cl.Option("", "--splines", 1, "S.vtp", "also write the splines (polylines with their flags)");
  cl.Option("", "--regions", 1, "R.vti", "also write the region index image (RegionId)");
  cl.Option("", "--render", 1, "OUT.png",
    "also render a picture of the field over the image, with the strokes, the region\n"
    "      boundaries, the splines by type and the topology (needs a display)");
  cl.Option("", "--width", 1, "W", "picture width in pixels (default 900)");
  DeclarePictureOptions(cl, false);
  DeclareFieldFileOptions(cl);
  if (!cl.Parse(args))
  {
    return 0;
  }
  cl.Require("--output");
  tfd::SegmentationOptions options;
  if (cl.Has("--tau"))
  {
    options.tau = cl.DoubleValue("--tau", 0);
    if (!(options.tau > 0.0) || !std::isfinite(options.tau))
    {
      throw UsageError{ "--tau must be a number > 0" };
    }
  }
  if (cl.Has("--gamma"))
  {
    options.gamma = cl.DoubleValue("--gamma", 0);
    if (!(options.gamma >= 0.0) || !std::isfinite(options.gamma))
    {
      throw UsageError{ "--gamma must be a number >= 0" };
    }
  }
  const tfd::StrokeFieldOptions defaults;
  const double colorScale =
    Bounded(cl, "--color-scale", defaults.colorScale, 0.0, 1.0, "a fraction from 0 to 1");
  const double colorContrast =
    Bounded(cl, "--color-contrast", defaults.colorContrast, 0.0, 1000.0, "a number from 0 to 1000");
  PictureRequest request = ReadPictureOptions(cl);
  if (cl.Has("--width"))
  {
    request.options.width = cl.IntValue("--width", 0, 64, 8192);
  }
  if (cl.Has("--render"))
  {
    RequireDisplay();
  }
  const tfd::Raster<float> pixels = tfd::ReadImageFile(cl.PositionalValue(0));
  vtkSmartPointer<vtkImageData> image = ImageOf(pixels);

  tfd::StrokeFieldOptions fieldOptions;
  fieldOptions.colorScale = colorScale;
  fieldOptions.colorContrast = colorContrast;
  const StrokeDesign design =
    DesignFromStrokes(image, cl.PositionalValue(1), options, fieldOptions);
  tfdStrokeSegmentation* segmentation = design.segmentation;
  tfdCombinedTensorField* field = design.field;
  vtkImageData* out = field->GetOutput();
  WriteField(out, cl.Value("--output"), FieldFileOptionsOf(cl));
  std::string wrote = cl.Value("--output");
  if (cl.Has("--regions"))
  {
    WriteField(segmentation->GetRegionOutput(), cl.Value("--regions"), FieldFileOptionsOf(cl));
    wrote += ", " + cl.Value("--regions");
  }
  vtkPolyData* splines = segmentation->GetSplineOutput();
  if (cl.Has("--splines"))
  {
    WriteField(splines, cl.Value("--splines"));
    wrote += ", " + cl.Value("--splines");
  }
  // What the design made: its degenerate points (merged, as tfd topology reports them).
  const bool render = cl.Has("--render");
  const FieldTopology topology =
    ComputeTopology(out, true, render && request.options.showSeparatrices);
  std::ostringstream pictureSummary;
  if (render)
  {
    PictureOptions& picture = request.options;
    picture.title = "strokes: " + std::filesystem::path(cl.PositionalValue(1)).filename().string();
    picture.image = image;
    picture.strokes = segmentation->GetStrokeOutput();
    picture.boundaries = segmentation->GetBoundaryOutput();
    picture.splines = splines;
    picture.degeneratePoints = topology.points;
    picture.separatrices = topology.separatrices;
    DrawPicture(out, nullptr, cl.Value("--render"), request, pictureSummary);
    wrote += ", " + cl.Value("--render");
  }
  int types[3] = { 0, 0, 0 };
  vtkDataArray* type = splines->GetCellData()->GetArray("Type");
  for (vtkIdType c = 0; type && c < type->GetNumberOfTuples(); ++c)
  {
    const int t = static_cast<int>(type->GetComponent(c, 0));
    types[t >= 0 && t <= 2 ? t : 0] += 1;
  }
  std::cout << "tfd strokes " << cl.PositionalValue(0) << " " << cl.PositionalValue(1) << "\n"
            << "  image       " << pixels.width << " x " << pixels.height << " pixels, "
            << pixels.channels << " channel(s)\n"
            << "  strokes     " << segmentation->GetStrokeOutput()->GetNumberOfLines() << "\n"
            << "  regions     " << segmentation->GetSegmentation().boundaries.size() << "\n"
            << "  splines     " << splines->GetNumberOfCells() << ": " << types[0] << " dual, "
            << types[1] << " single, " << types[2] << " separatrix\n";
  FieldTopology points = topology;
  points.separatrices = nullptr; // the summary says what the design made: its points
  PrintTopologySummary(std::cout, points);
  std::cout << pictureSummary.str();
  std::cout << "  wrote       " << wrote << "\n";
  return 0;
}

} // namespace tfdcli
