/**
 * tfdStrokeFieldIO: reading the inputs of the stroke-field filters from VTK data and writing
 * pixel-frame tensor fields into VTK images (not wrapped). Frames as in tfdPixelRaster.h: rows
 * flip, and a tensor's xy component changes sign.
 */
#ifndef tfdStrokeFieldIO_h
#define tfdStrokeFieldIO_h

#include "tfdFiltersLineSingularityModule.h" // for export macro

#include "LineSingularity.h" // for tfd::Raster, tfd::Stroke, tfd::LineSingularitySpline
#include "StrokeFields.h"    // for tfd::StrokeFieldOptions
#include "SymmetricTensor.h" // for tfd::SymmetricTensor

#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <string> // for std::string
#include <vector> // for std::vector

class vtkDataArray;
class vtkImageData;
class vtkPolyData;

namespace tfd
{

/// Everything a stroke-field filter reads, in the pixel frame.
struct StrokeFieldInputs
{
  Raster<float> image;
  Raster<int> regions;
  std::vector<LineSingularitySpline> splines;
  std::vector<Stroke> strokes;
  std::vector<int> strokeRegions;
  StrokeFieldOptions options;
};

/// The int point array RegionId of `regions` (same dimensions as width x height) as a raster;
/// returns "" or what is wrong.
TFDFILTERSLINESINGULARITY_EXPORT std::string ReadRegionImage(
  vtkImageData* regions, int width, int height, Raster<int>& out);

/// Splines from polydata with the cell arrays RegionId, InwardContinuous, OutwardContinuous and
/// Coefficients (8 components); returns "" or what is wrong.
TFDFILTERSLINESINGULARITY_EXPORT std::string ReadSplinePolyData(
  vtkPolyData* splines, std::vector<LineSingularitySpline>& out);

/// Strokes from polylines in the world coordinates of `image`, each with its region (the cell
/// array RegionId if present, else the most common non-zero label under its points, else 0).
TFDFILTERSLINESINGULARITY_EXPORT std::string ReadStrokePolyData(vtkPolyData* strokes,
  vtkImageData* image, const Raster<int>& regions, std::vector<Stroke>& out,
  std::vector<int>& strokeRegions);

/// Pixel-frame strokes as polylines in the world coordinates of `image`, with the cell array
/// RegionId when strokeRegions is given (one per stroke): what ReadStrokePolyData reads back.
TFDFILTERSLINESINGULARITY_EXPORT vtkSmartPointer<vtkPolyData> StrokesToPolyData(
  vtkImageData* image, const std::vector<Stroke>& strokes, const std::vector<int>* strokeRegions);

/// Sets the tensor field contract arrays of `output` (width x height points) from pixel-frame
/// tensors, turned by 90 degrees first if `turn` (the paper's single fields, StrokeFields.h);
/// returns false if a value is not finite.
TFDFILTERSLINESINGULARITY_EXPORT bool WritePixelTensors(vtkImageData* output, int width,
  int height, const std::vector<SymmetricTensor>& tensors, bool turn = false);

/// Adds a one-component double point array from a per-pixel vector in pixel row order.
TFDFILTERSLINESINGULARITY_EXPORT void WritePixelValues(vtkImageData* output, int width,
  int height, const std::vector<double>& values, const char* name);

} // namespace tfd

#endif
