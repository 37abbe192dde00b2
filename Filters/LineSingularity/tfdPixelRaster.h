/**
 * tfdPixelRaster: the one place where the line-singularity filters move between a VTK image
 * (y up: VTK row j is pixel row height - 1 - j) and the core's y-down pixel rasters
 * (LineSingularity.h), and between pixel coordinates and the image's world coordinates.
 * Tensors flip with the frame: a pixel-frame xy component becomes -xy in the VTK frame.
 */
#ifndef tfdPixelRaster_h
#define tfdPixelRaster_h

#include "tfdFiltersLineSingularityModule.h" // for export macro

#include "LineSingularity.h" // for tfd::Raster, tfd::PixelPoint
#include "vtkSmartPointer.h" // for vtkSmartPointer

#include <array>  // for std::array
#include <string> // for std::string

class vtkDataArray;
class vtkDoubleArray;
class vtkImageData;
class vtkIntArray;

namespace tfd
{

/// The largest image the line-singularity filters take, in pixels (8192 x 8192): the
/// segmentation and the fields keep several rasters of its size.
constexpr long long MaximumImagePixels = 8192LL * 8192LL;

/**
 * Reads a 2D image's point scalars (1, 3 or 4 components of any numeric type; pass nullptr for
 * the active scalars) into a y-down raster with the same number of channels, values as stored
 * (0..255 for unsigned char). Returns "" on success, otherwise what is wrong: no image, a 3D or
 * empty image, an image larger than MaximumImagePixels, missing scalars, another number of
 * components, NaN or infinite values.
 */
TFDFILTERSLINESINGULARITY_EXPORT std::string ImageToRaster(
  vtkImageData* image, vtkDataArray* scalars, Raster<float>& raster);

/// A point array (named, one tuple per pixel in VTK order) holding a y-down raster.
TFDFILTERSLINESINGULARITY_EXPORT vtkSmartPointer<vtkIntArray> RasterToPointArray(
  const Raster<int>& raster, const char* name);
TFDFILTERSLINESINGULARITY_EXPORT vtkSmartPointer<vtkDoubleArray> RasterToPointArray(
  const Raster<float>& raster, const char* name);
TFDFILTERSLINESINGULARITY_EXPORT vtkSmartPointer<vtkDoubleArray> RasterToPointArray(
  const Raster<double>& raster, const char* name);

/// World coordinates (z of the image's plane) of a pixel-frame point of image.
TFDFILTERSLINESINGULARITY_EXPORT std::array<double, 3> PixelToWorld(
  vtkImageData* image, const PixelPoint& p);

/// The pixel-frame point of a world point of image (its z is ignored).
TFDFILTERSLINESINGULARITY_EXPORT PixelPoint WorldToPixel(vtkImageData* image, const double xyz[3]);

} // namespace tfd

#endif
