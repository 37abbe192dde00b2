// BandWindows: the inner step of the line field's sub-pixel band (paper 2, IV-B; see
// StrokeFields.cxx): a spline sample's window of pixels takes the sample's squared distance and
// index wherever they beat what the pixels hold, so that each pixel near a line ends with its
// nearest sample.
//
// Four SSE2 lanes, which every x86-64 processor runs, or one masked AVX-512 vector per row of
// the window (picked once, at run time). Both do the same float operations, so they leave the
// same bits. Internal to tfdCore.
#ifndef tfd_BandWindows_h
#define tfd_BandWindows_h

namespace tfd
{
namespace detail
{

/// Rows ya..yb and columns xa..xb (at most 16 of them) of two rasters of row length `width`:
/// where d2 = (x - qx)^2 + (y - qy)^2, taken in float as (float(x) - qx)^2 + (float(y) - qy)^2,
/// is below near2 at a pixel, near2 there becomes d2 and nearest becomes `index`.
using BandWindowFunction = void (*)(float qx, float qy, int xa, int xb, int ya, int yb,
  int index, int width, float* near2, int* nearest);

/// The four-lane version.
void BandWindow4(float qx, float qy, int xa, int xb, int ya, int yb, int index, int width,
  float* near2, int* nearest);

/// The AVX-512 version, or nullptr where the processor lacks it.
BandWindowFunction BandWindow16();

/// The widest this processor runs.
BandWindowFunction BandWindow();

} // namespace detail
} // namespace tfd

#endif
