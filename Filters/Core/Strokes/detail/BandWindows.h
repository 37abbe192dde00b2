// BandWindows: the inner step of the line field's sub-pixel band (paper 2, IV-B; see
// StrokeFields.cxx): a spline sample's window of pixels takes the sample's squared distance and
// index wherever they beat what the pixels hold, so that each pixel near a line ends with its
// nearest sample. Plain C++ whose row loop the compiler vectorizes. Internal to tfdCoreStrokes.
#ifndef tfd_BandWindows_h
#define tfd_BandWindows_h

namespace tfd
{
namespace detail
{

/// Rows ya..yb and columns xa..xb of two rasters of row length `width`: where
/// d2 = (x - qx)^2 + (y - qy)^2, taken in float as (float(x) - qx)^2 + (float(y) - qy)^2, is
/// below near2 at a pixel, near2 there becomes d2 and nearest becomes `index`.
void BandWindow(float qx, float qy, int xa, int xb, int ya, int yb, int index, int width,
  float* near2, int* nearest);

} // namespace detail
} // namespace tfd

#endif
