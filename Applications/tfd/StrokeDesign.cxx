#include "StrokeDesign.h"

#include "FieldIO.h"
#include "FieldJob.h"

#include "tfdCombinedTensorField.h"
#include "tfdPixelRaster.h"
#include "tfdStrokeSegmentation.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"

namespace tfdcli
{

vtkSmartPointer<vtkImageData> ImageOf(const tfd::Raster<float>& pixels)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(pixels.width, pixels.height, 1);
  image->GetPointData()->SetScalars(tfd::RasterToPointArray(pixels, "Pixels"));
  return image;
}

namespace
{
// Section IV-A on image with the strokes set by strokesFrom, then (withField) section IV-B.
template <typename StrokesFrom>
StrokeDesign Design(vtkImageData* image, StrokesFrom strokesFrom,
  const tfd::SegmentationOptions& options, const tfd::StrokeFieldOptions& fieldOptions,
  const StopRequest& stop, bool withField)
{
  StrokeDesign design;
  // Section IV-A: regions, boundaries, splines (with the file's continuity changes).
  design.segmentation = vtkSmartPointer<tfdStrokeSegmentation>::New();
  design.segmentation->SetImageData(image);
  strokesFrom(design.segmentation.Get());
  design.segmentation->SetTau(options.tau);
  design.segmentation->SetGamma(options.gamma);
  UpdateUnlessStopped(design.segmentation, "segmentation", stop);
  if (!withField)
  {
    return design;
  }
  // Section IV-B: the fields of each region, combined.
  design.field = vtkSmartPointer<tfdCombinedTensorField>::New();
  design.field->SetInputData(image);
  design.field->SetRegionsConnection(design.segmentation->GetOutputPort(0));
  design.field->SetSplinesConnection(design.segmentation->GetOutputPort(1));
  design.field->SetStrokesConnection(design.segmentation->GetOutputPort(3));
  design.field->SetColorScale(fieldOptions.colorScale);
  design.field->SetColorContrast(fieldOptions.colorContrast);
  UpdateUnlessStopped(design.field, "field", stop);
  return design;
}
} // namespace

StrokeDesign DesignFromStrokes(vtkImageData* image, const std::string& strokesFile,
  const tfd::SegmentationOptions& options, const tfd::StrokeFieldOptions& fieldOptions)
{
  return Design(
    image,
    [&strokesFile](tfdStrokeSegmentation* s) { s->SetStrokesFileName(strokesFile.c_str()); },
    options, fieldOptions, {}, true);
}

StrokeDesign DesignFromStrokes(vtkImageData* image, const tfd::StrokesDocument& strokes,
  const tfd::SegmentationOptions& options, const tfd::StrokeFieldOptions& fieldOptions,
  const StopRequest& stop, bool withField)
{
  return Design(
    image,
    [&strokes](tfdStrokeSegmentation* s) {
      s->SetStrokes(strokes.strokes);
      s->SetSplineChanges(strokes.splines);
    },
    options, fieldOptions, stop, withField);
}

} // namespace tfdcli
