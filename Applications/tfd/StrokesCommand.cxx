// tfd strokes: a reference image and strokes drawn over it -> the line-singularity design field
// (paper 2, section IV): segmentation, boundary splines, line/user/colour fields, combination.
#include "Commands.h"

#include "CommandLine.h"
#include "FieldIO.h"
#include "Picture.h"

#include "tfdCombinedTensorField.h"
#include "tfdPixelRaster.h"
#include "tfdStrokeSegmentation.h"

#include "Error.h"
#include "ImageFile.h"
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

} // namespace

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
  cl.Option("", "--splines", 1, "S.vtp", "also write the splines (polylines with their flags)");
  cl.Option("", "--regions", 1, "R.vti", "also write the region index image (RegionId)");
  cl.Option("", "--render", 1, "OUT.png", "also render a picture of the field (needs a display)");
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
  if (cl.Has("--render"))
  {
    RequireDisplay();
  }
  const tfd::Raster<float> pixels = tfd::ReadImageFile(cl.PositionalValue(0));
  vtkSmartPointer<vtkImageData> image = ImageOf(pixels);

  // Section IV-A: regions, boundaries, splines (with the file's continuity changes). The file
  // goes through the filter, as in a Python pipeline, so both build the same field.
  vtkNew<tfdStrokeSegmentation> segmentation;
  segmentation->SetImageData(image);
  segmentation->SetStrokesFileName(cl.PositionalValue(1).c_str());
  segmentation->SetTau(options.tau);
  segmentation->SetGamma(options.gamma);
  UpdateOrThrow(segmentation, "segmentation");
  // Section IV-B: the fields of each region, combined.
  vtkNew<tfdCombinedTensorField> field;
  field->SetInputData(image);
  field->SetRegionsConnection(segmentation->GetOutputPort(0));
  field->SetSplinesConnection(segmentation->GetOutputPort(1));
  field->SetStrokesConnection(segmentation->GetOutputPort(3));
  UpdateOrThrow(field, "field");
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
  if (cl.Has("--render"))
  {
    PictureOptions picture;
    picture.title = "strokes: " + cl.PositionalValue(1);
    RenderFieldPicture(out, nullptr, cl.Value("--render"), picture);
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
            << types[1] << " single, " << types[2] << " separatrix\n"
            << "  wrote       " << wrote << "\n";
  return 0;
}

} // namespace tfdcli
