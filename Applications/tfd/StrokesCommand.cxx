// tfd strokes: a reference image and strokes drawn over it -> the line-singularity design field
// (paper 2, section IV): segmentation, boundary splines, line/user/colour fields, combination.
#include "Commands.h"

#include "CommandLine.h"
#include "FieldIO.h"
#include "Picture.h"

#include "tfdPixelRaster.h"
#include "tfdStrokeFieldIO.h"

#include "Error.h"
#include "ImageFile.h"
#include "StrokeFields.h"
#include "StrokeSegmentation.h"
#include "StrokesFile.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <cmath>
#include <iostream>

namespace tfdcli
{

namespace
{
// The reference image as a VTK image (origin 0, spacing 1; VTK row j is pixel row h - 1 - j)
// holding the file's channels as point scalars.
vtkSmartPointer<vtkImageData> ImageOf(const tfd::Raster<float>& pixels)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(pixels.width, pixels.height, 1);
  image->GetPointData()->SetScalars(tfd::RasterToPointArray(pixels, "Pixels"));
  return image;
}

// The splines as polylines (about a point per pixel of length) in world coordinates, with the
// cell arrays the stroke-field filters read (tfdStrokeFieldIO.h).
vtkSmartPointer<vtkPolyData> SplinePolyData(
  vtkImageData* image, const std::vector<tfd::LineSingularitySpline>& splines)
{
  auto out = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  vtkNew<vtkIntArray> region, inward, outward, type;
  vtkNew<vtkDoubleArray> coefficients;
  region->SetName("RegionId");
  inward->SetName("InwardContinuous");
  outward->SetName("OutwardContinuous");
  type->SetName("Type");
  coefficients->SetName("Coefficients");
  coefficients->SetNumberOfComponents(8);
  for (const tfd::LineSingularitySpline& s : splines)
  {
    double length = 0.0;
    tfd::PixelPoint previous = s.Evaluate(0.0);
    for (int k = 1; k <= 16; ++k)
    {
      const tfd::PixelPoint p = s.Evaluate(k / 16.0);
      length += std::hypot(p[0] - previous[0], p[1] - previous[1]);
      previous = p;
    }
    const int n = std::max(1, static_cast<int>(std::ceil(length)));
    lines->InsertNextCell(n + 1);
    for (int k = 0; k <= n; ++k)
    {
      const std::array<double, 3> xyz = tfd::PixelToWorld(image, s.Evaluate(double(k) / n));
      lines->InsertCellPoint(points->InsertNextPoint(xyz.data()));
    }
    region->InsertNextValue(s.region);
    inward->InsertNextValue(s.inwardContinuous ? 1 : 0);
    outward->InsertNextValue(s.outwardContinuous ? 1 : 0);
    type->InsertNextValue(static_cast<int>(s.Type()));
    double c[8];
    for (int k = 0; k < 8; ++k)
    {
      c[k] = s.coefficients[static_cast<std::size_t>(k / 2)][static_cast<std::size_t>(k % 2)];
    }
    coefficients->InsertNextTuple(c);
  }
  out->SetPoints(points);
  out->SetLines(lines);
  for (vtkDataArray* a : { static_cast<vtkDataArray*>(region), static_cast<vtkDataArray*>(inward),
         static_cast<vtkDataArray*>(outward), static_cast<vtkDataArray*>(type),
         static_cast<vtkDataArray*>(coefficients) })
  {
    out->GetCellData()->AddArray(a);
  }
  return out;
}
} // namespace

int Strokes(const std::vector<std::string>& args)
{
  CommandLine cl("strokes",
    "tfd strokes IMAGE STROKES.json -o FIELD.vti [--tau T] [--gamma G] [--splines S.vtp]\n"
    "                   [--regions R.vti] [--render OUT.png]",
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
  cl.Option("", "--splines", 1, "S.vtp", "also write the splines (polylines with their flags)");
  cl.Option("", "--regions", 1, "R.vti", "also write the region index image (RegionId)");
  cl.Option("", "--render", 1, "OUT.png", "also render a picture of the field (needs a display)");
  if (!cl.Parse(args))
  {
    return 0;
  }
  if (!cl.Has("--output"))
  {
    throw UsageError{ "missing -o FIELD.vti" };
  }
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
  if (cl.Has("--render"))
  {
    RequireDisplay();
  }
  const tfd::Raster<float> pixels = tfd::ReadImageFile(cl.PositionalValue(0));
  vtkSmartPointer<vtkImageData> image = ImageOf(pixels);
  const tfd::StrokesDocument strokes = tfd::ReadStrokesFile(cl.PositionalValue(1));

  tfd::Segmentation segmentation = tfd::SegmentStrokes(pixels, strokes.strokes, options);
  tfd::ApplySplineChanges(strokes.splines, segmentation);
  std::vector<tfd::LineSingularitySpline> splines;
  for (const tfd::RegionBoundary& b : segmentation.boundaries)
  {
    splines.insert(splines.end(), b.splines.begin(), b.splines.end());
  }
  const tfd::CombinedTensorField field = tfd::StrokeTensorField(pixels, segmentation.regions,
    splines, strokes.strokes, segmentation.strokeRegions);

  const int w = pixels.width, h = pixels.height;
  vtkNew<vtkImageData> out;
  out->CopyStructure(image);
  if (!tfd::WritePixelTensors(out, w, h, field.tensors))
  {
    throw tfd::Error("the designed field is not finite");
  }
  tfd::WritePixelValues(out, w, h, field.lineWeights, "LineWeight");
  tfd::WritePixelValues(out, w, h, field.userWeights, "UserWeight");
  tfd::WritePixelValues(out, w, h, field.colorWeights, "ColorWeight");
  out->GetPointData()->AddArray(tfd::RasterToPointArray(segmentation.regions, "RegionId"));
  WriteField(out, cl.Value("--output"));
  std::string wrote = cl.Value("--output");
  if (cl.Has("--regions"))
  {
    vtkNew<vtkImageData> regions;
    regions->CopyStructure(image);
    regions->GetPointData()->SetScalars(
      tfd::RasterToPointArray(segmentation.regions, "RegionId"));
    WriteField(regions, cl.Value("--regions"));
    wrote += ", " + cl.Value("--regions");
  }
  if (cl.Has("--splines"))
  {
    WriteField(SplinePolyData(image, splines), cl.Value("--splines"));
    wrote += ", " + cl.Value("--splines");
  }
  if (cl.Has("--render"))
  {
    PictureOptions picture;
    picture.title = "strokes: " + cl.PositionalValue(1);
    RenderFieldPicture(out, nullptr, cl.Value("--render"), picture);
    wrote += ", " + cl.Value("--render");
  }
  int types[3] = { 0, 0, 0 };
  for (const tfd::LineSingularitySpline& s : splines)
  {
    ++types[static_cast<int>(s.Type())];
  }
  std::cout << "tfd strokes " << cl.PositionalValue(0) << " " << cl.PositionalValue(1) << "\n"
            << "  image       " << w << " x " << h << " pixels, " << pixels.channels
            << " channel(s)\n"
            << "  strokes     " << strokes.strokes.size() << "\n"
            << "  regions     " << segmentation.boundaries.size() << "\n"
            << "  splines     " << splines.size() << ": " << types[0] << " dual, " << types[1]
            << " single, " << types[2] << " separatrix\n"
            << "  wrote       " << wrote << "\n";
  return 0;
}

} // namespace tfdcli
