// StrokeDesign: the shared step of `tfd strokes` and `tfd paint --strokes`: a reference image
// and a strokes file through paper 2's pipeline (tfdStrokeSegmentation, then
// tfdCombinedTensorField), and the image file as the VTK image both start from.
#ifndef tfd_StrokeDesign_h
#define tfd_StrokeDesign_h

#include "FieldJob.h" // for StopRequest
#include "Raster.h"
#include "StrokeFields.h"
#include "StrokeSegmentation.h"
#include "StrokesFile.h"

#include "vtkSmartPointer.h"

#include <string>

class tfdCombinedTensorField;
class tfdStrokeSegmentation;
class vtkImageData;

namespace tfdcli
{

/// The image file's pixels as a VTK image (origin 0, spacing 1; VTK row j is pixel row
/// h - 1 - j) holding the file's channels as point scalars "Pixels".
vtkSmartPointer<vtkImageData> ImageOf(const tfd::Raster<float>& pixels);

/// The segmentation (regions, splines, boundaries, strokes) and the combined field of a design.
struct StrokeDesign
{
  vtkSmartPointer<tfdStrokeSegmentation> segmentation;
  vtkSmartPointer<tfdCombinedTensorField> field;
};

/// Runs section IV-A and IV-B on image with the strokes of strokesFile (the file goes through
/// the filter, as in a Python pipeline, so both build the same field). Throws tfd::Error with
/// the filters' reason.
StrokeDesign DesignFromStrokes(vtkImageData* image, const std::string& strokesFile,
  const tfd::SegmentationOptions& options, const tfd::StrokeFieldOptions& fieldOptions);

/// The same with the strokes and spline changes of a document in memory (tfd-designer's strokes
/// mode), stopped at the filters' progress events when stop says so; without withField only
/// the segmentation runs (field stays null).
StrokeDesign DesignFromStrokes(vtkImageData* image, const tfd::StrokesDocument& strokes,
  const tfd::SegmentationOptions& options, const tfd::StrokeFieldOptions& fieldOptions,
  const StopRequest& stop = {}, bool withField = true);

} // namespace tfdcli

#endif
