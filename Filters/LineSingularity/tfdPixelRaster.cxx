#include "tfdPixelRaster.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkPointData.h"

#include <cmath>

namespace tfd
{

std::string ImageToRaster(vtkImageData* image, vtkDataArray* scalars, Raster<float>& raster)
{
  if (!image)
  {
    return "no reference image";
  }
  int dims[3];
  image->GetDimensions(dims);
  if (dims[0] < 1 || dims[1] < 1 || dims[2] < 1 || image->GetNumberOfPoints() == 0)
  {
    return "the reference image is empty";
  }
  if (dims[2] != 1)
  {
    return "the reference image is 3D (" + std::to_string(dims[2]) +
      " slices); a 2D image is expected";
  }
  if (static_cast<long long>(dims[0]) * dims[1] > MaximumImagePixels)
  {
    return "the reference image has " + std::to_string(dims[0]) + " x " + std::to_string(dims[1]) +
      " pixels, more than the " + std::to_string(MaximumImagePixels) + " allowed";
  }
  if (!scalars)
  {
    scalars = image->GetPointData()->GetScalars();
  }
  if (!scalars)
  {
    return "the reference image has no point scalars";
  }
  const int channels = scalars->GetNumberOfComponents();
  if (channels != 1 && channels != 3 && channels != 4)
  {
    return "the reference image's scalars '" +
      std::string(scalars->GetName() ? scalars->GetName() : "") + "' have " +
      std::to_string(channels) + " components; 1 (grey), 3 (RGB) or 4 (RGBA) are expected";
  }
  if (scalars->GetNumberOfTuples() != image->GetNumberOfPoints())
  {
    return "the reference image's scalars have " + std::to_string(scalars->GetNumberOfTuples()) +
      " tuples for " + std::to_string(image->GetNumberOfPoints()) + " points";
  }
  raster = Raster<float>(dims[0], dims[1], channels);
  for (int j = 0; j < dims[1]; ++j)
  {
    const int y = dims[1] - 1 - j;
    for (int x = 0; x < dims[0]; ++x)
    {
      const vtkIdType id = static_cast<vtkIdType>(j) * dims[0] + x;
      for (int c = 0; c < channels; ++c)
      {
        const double v = scalars->GetComponent(id, c);
        if (!std::isfinite(v))
        {
          return "the reference image has a NaN or infinite value at pixel (" + std::to_string(x) +
            ", " + std::to_string(y) + ")";
        }
        raster(x, y, c) = static_cast<float>(v);
      }
    }
  }
  return "";
}

namespace
{
template <typename ArrayType, typename T>
vtkSmartPointer<ArrayType> ToPointArray(const Raster<T>& raster, const char* name)
{
  auto array = vtkSmartPointer<ArrayType>::New();
  array->SetName(name);
  array->SetNumberOfComponents(raster.channels);
  array->SetNumberOfTuples(static_cast<vtkIdType>(raster.width) * raster.height);
  auto* out = array->GetPointer(0);
  for (int y = 0; y < raster.height; ++y)
  {
    const T* row = raster.data.data() + raster.Index(0, y);
    const std::size_t j = static_cast<std::size_t>(raster.height - 1 - y);
    std::copy(row, row + static_cast<std::size_t>(raster.width) * raster.channels,
      out + j * static_cast<std::size_t>(raster.width) * raster.channels);
  }
  return array;
}
} // namespace

vtkSmartPointer<vtkIntArray> RasterToPointArray(const Raster<int>& raster, const char* name)
{
  return ToPointArray<vtkIntArray>(raster, name);
}

vtkSmartPointer<vtkDoubleArray> RasterToPointArray(const Raster<float>& raster, const char* name)
{
  return ToPointArray<vtkDoubleArray>(raster, name);
}

vtkSmartPointer<vtkDoubleArray> RasterToPointArray(const Raster<double>& raster, const char* name)
{
  return ToPointArray<vtkDoubleArray>(raster, name);
}

std::array<double, 3> PixelToWorld(vtkImageData* image, const PixelPoint& p)
{
  const int* extent = image->GetExtent();
  const int height = extent[3] - extent[2] + 1;
  std::array<double, 3> xyz{};
  image->TransformContinuousIndexToPhysicalPoint(
    extent[0] + p[0], extent[2] + (height - 1 - p[1]), extent[4], xyz.data());
  return xyz;
}

PixelPoint WorldToPixel(vtkImageData* image, const double xyz[3])
{
  const int* extent = image->GetExtent();
  const int height = extent[3] - extent[2] + 1;
  double ijk[3];
  image->TransformPhysicalPointToContinuousIndex(xyz, ijk);
  return { ijk[0] - extent[0], static_cast<double>(height - 1) - (ijk[1] - extent[2]) };
}

} // namespace tfd
