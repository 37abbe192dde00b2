// LineGradient: one row of the line field's last pass (paper 2, IV-B; see StrokeFields.cxx):
// at the region's own pixels, d_L and the direction whose eq. 4 is T_L, the 3x3 Sobel gradient
// of d_L scaled so that a unit slope gives a unit gradient, or, where that gradient nearly
// vanishes (on a line, or on a ridge between two lines) and a spline sample is within the band,
// that sample's normal.
// Internal to tfdCoreStrokes.
#ifndef tfd_LineGradient_h
#define tfd_LineGradient_h

namespace tfd
{
namespace detail
{

/// One row of a region's box.
struct LineRow
{
  const int* labels = nullptr; ///< the row's labels; only pixels of `region` are written
  int region = 0;
  const float* up = nullptr;   ///< d_L on the row above (the row itself at the box's top)
  const float* d = nullptr;    ///< d_L on the row
  const float* down = nullptr; ///< d_L on the row below (the row itself at the box's bottom)
  const float* near2 = nullptr; ///< squared distance to the nearest sample, +inf beyond the band
  const int* nearest = nullptr; ///< that sample, where near2 is finite
  const float* normals = nullptr; ///< sample i's normal (nx, ny) from normals[i * normalStride]
  int normalStride = 2;
  int width = 0;
  float* distance = nullptr;  ///< out: d_L
  float* direction = nullptr; ///< out: two floats per pixel
};

/// Writes the row's region pixels; returns their largest d_L (0 if none).
float LineRowPixels(const LineRow& row);

} // namespace detail
} // namespace tfd

#endif
