// GaussianDerivatives: the x and y Gaussian derivatives of a band of image rows, the filter of
// paper 2's colour field (IV-B), computed in one pass: each source row is smoothed and
// differentiated along x once (both kernels from the same loads), and each output row takes
// the derivative (for y) or the smoothing (for x) of those rows down the columns. The edges are
// replicated, as cv::BORDER_REPLICATE does for the whole image.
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
  std::vector<float> padded, smooth, derivative;
};

/// Whether GaussianDerivativeBand runs on this processor.
bool HasGaussianDerivativeBand();

/// The derivatives of rows [y0, y1) of an image of width x height pixels of `channels`
/// interleaved floats (row-major, the whole image: rows outside the band are read where the
/// filter reaches them). smooth and derivative hold the 2 radius + 1 taps of a symmetric and an
/// antisymmetric kernel; dx = smooth down the columns of derivative along the rows, dy the other
/// way round. dx and dy receive (y1 - y0) rows of width * channels floats. Returns false, and
/// writes nothing, where the processor lacks AVX2 or the radius is not in [1, 300].
bool GaussianDerivativeBand(const float* image, int width, int height, int channels, int y0,
  int y1, const float* smooth, const float* derivative, int radius, DerivativeBuffers& buffers,
  float* dx, float* dy);

} // namespace detail
} // namespace tfd

#endif
