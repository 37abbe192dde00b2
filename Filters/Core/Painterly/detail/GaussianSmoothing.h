// GaussianSmoothing: the reference images of the painterly layers (Hertzmann 1998, section 2.1:
// each layer compares the canvas with the source image blurred in proportion to its brush).
// Private to the Painterly sources; not installed.
#ifndef tfd_GaussianSmoothing_h
#define tfd_GaussianSmoothing_h

#include "Raster.h"

namespace tfd
{
namespace detail
{

/// The separable Gaussian blur of standard deviation sigma (pixels, > 0) of every channel of
/// `in`, over a radius of ceil(3 sigma), borders clamped (the edge pixel repeats). Rows run in
/// parallel; each output value is summed in the same order on any number of threads. `baseline`
/// runs the baseline build of the taps even where the x86-64-v3 one could (the same bits).
Raster<float> GaussianSmoothing(const Raster<float>& in, double sigma, bool baseline = false);

} // namespace detail
} // namespace tfd

#endif
