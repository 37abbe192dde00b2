#include "StrokeDesign.h"

#include "FieldIO.h"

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

StrokeDesign DesignFromStrokes(vtkImageData* image, const std::string& strokesFile,
  const tfd::SegmentationOptions& options, const tfd::StrokeFieldOptions& fieldOptions)
{
  StrokeDesign design;
  // Section IV-A: regions, boundaries, splines (with the file's continuity changes).
  design.segmentation = vtkSmartPointer<tfdStrokeSegmentation>::New();
  design.segmentation->SetImageData(image);
  design.segmentation->SetStrokesFileName(strokesFile.c_str());
  design.segmentation->SetTau(options.tau);
  design.segmentation->SetGamma(options.gamma);
  UpdateOrThrow(design.segmentation, "segmentation");
  // Section IV-B: the fields of each region, combined.
  design.field = vtkSmartPointer<tfdCombinedTensorField>::New();
  design.field->SetInputData(image);
  design.field->SetRegionsConnection(design.segmentation->GetOutputPort(0));
  design.field->SetSplinesConnection(design.segmentation->GetOutputPort(1));
  design.field->SetStrokesConnection(design.segmentation->GetOutputPort(3));
  design.field->SetColorScale(fieldOptions.colorScale);
  design.field->SetColorContrast(fieldOptions.colorContrast);
  UpdateOrThrow(design.field, "field");
  return design;
}

} // namespace tfdcli
