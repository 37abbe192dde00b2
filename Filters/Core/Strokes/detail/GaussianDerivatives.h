// GaussianDerivatives: the x and y Gaussian derivatives of a band of image rows, the filter of
// paper 2's colour field (IV-B), computed in one pass: each source row is smoothed and
// differentiated along x once (both kernels from the same loads), and each output row takes
// the derivative (for y) or the smoothing (for x) of those rows down the columns. The edges are
// replicated, as cv::BORDER_REPLICATE does for the whole image. The colour field takes the
// structure tensors straight from each strip of derivatives while it is in cache.
//
// Eight float lanes where the processor has AVX2 (picked at run time; the build itself targets
// plain x86-64); elsewhere the caller filters with OpenCV. The kernels are applied as OpenCV
// correlates (out(x) = sum_i k[i + r] in(x + i)), each symmetric pair summed before it is
// weighted, so the values agree with cv::sepFilter2D's to float rounding, not bit for bit.
// Internal to tfdCore.
#ifndef tfd_GaussianDerivatives_h
#define tfd_GaussianDerivatives_h

#include <vector>

namespace tfd
{
namespace detail
{

/// Rows of the filter kept between bands and builds.
struct DerivativeBuffers
{
  std::vector<float> padded, smooth, derivative, stripDx, stripDy;
};

/// Whether GaussianDerivativeBand runs on this processor.
bool HasGaussianDerivativeBand();

/// The derivatives of rows [y0, y1) of an image of width x height pixels of `channels`
/// interleaved floats (row-major, the whole image: rows outside the band are read where the
/// filter reaches them). smooth and derivative hold the 2 radius + 1 taps of a symmetric and an
/// antisymmetric kernel; dx = smooth down the columns of derivative along the rows, dy the other
/// way round. dx and dy receive (y1 - y0) rows of width * channels floats. Returns false, and
/// writes nothing, where the processor lacks AVX2 or the radius is not in [1, 300]. (The colour
/// field takes GaussianStructureBand below; this is the filter's own output, which the tests
/// compare with OpenCV's.)
bool GaussianDerivativeBand(const float* image, int width, int height, int channels, int y0,
  int y1, const float* smooth, const float* derivative, int radius, DerivativeBuffers& buffers,
  float* dx, float* dy);

/// The same filter, straight on to the structure tensor of each pixel of rows [y0, y1), four
/// floats per pixel into `structure` ((y1 - y0) * width pixels): xx, xy, yy summed over the
/// channels (from the first, in channel order) and e_1 = ((xx + yy) + sqrt((xx - yy)^2 +
/// 4 xy^2)) / 2. Returns the largest e_1 (0 if none is larger), or -1, writing nothing, where
/// GaussianDerivativeBand would return false or channels is not 1 or 3.
double GaussianStructureBand(const float* image, int width, int height, int channels, int y0,
  int y1, const float* smooth, const float* derivative, int radius, DerivativeBuffers& buffers,
  float* structure);

} // namespace detail
} // namespace tfd

#endif
