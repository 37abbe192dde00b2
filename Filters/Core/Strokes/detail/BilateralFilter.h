// BilateralFilter: the edge-preserving smoothing of the grey image before its gradient (paper 2,
// IV-A), for grey levels 0..255.
//
// Each pixel becomes the mean of the pixels within a disk around it, each weighted by a space
// weight that falls with its distance and a colour weight that falls with its grey-level
// difference from the pixel, rounded to the nearest level. The filter works on blocks of levels
// already grown by the disk's radius, so a tile of the image is smoothed exactly as the whole
// image is: the geodesic sweep smooths only the tiles it reaches, and SmoothGrey the whole image,
// with the same result at every pixel.
//
// Plain C++ that the compiler vectorizes, also built for x86-64-v3 (simd/Dispatch.h), where the
// colour weights' look-up becomes a gather; both builds do the same float operations in the same
// order, so they leave the same bits. Internal to tfdCoreStrokes.
#ifndef tfd_BilateralFilter_h
#define tfd_BilateralFilter_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace tfd
{
namespace detail
{

/// The taps of a filter of diameter d: the offsets (dx, dy) with dx^2 + dy^2 <= r^2,
/// r = max(d / 2, 1), row by row, each with its space weight exp(-(dx^2 + dy^2) / (2 sigmaSpace^2));
/// and the colour weight exp(-c^2 / (2 sigmaColor^2)) of each grey-level difference c = 0..255.
struct BilateralWeights
{
  int radius = 1;
  std::vector<int> dx, dy;
  std::vector<float> space;
  float color[256] = {};
};

/// Throws tfd::Error unless 1 <= diameter <= 31 and both sigmas are positive and finite.
BilateralWeights MakeBilateralWeights(int diameter, double sigmaColor, double sigmaSpace);

/// Grey levels int(g + 0.5) of the w x h float image `grey` (values 0..255) on the rectangle
/// x0 .. x0 + width - 1, y0 .. y0 + height - 1 grown by `radius` on every side, positions beyond
/// the image taking the nearest pixel's level: (width + 2 radius) x (height + 2 radius) values,
/// and LevelSlack more bytes that the filter may read (and not use) beyond the last.
void ClampedGreyLevels(const float* grey, int w, int h, int x0, int y0, int width, int height,
  int radius, std::vector<std::uint8_t>& levels);
constexpr std::size_t LevelSlack = 64;

/// Smooths a width x height block whose levels (grown by the weights' radius, as
/// ClampedGreyLevels makes them) are given: out[y * outStride + x] receives the grey level
/// nearest to sum_k w_k v_k / sum_k w_k over the taps in order, v_k the tap's level and
/// w_k = space_k * color[|v_k - v|] (v the pixel's own level). `baseline` runs the baseline
/// build even where the x86-64-v3 one would run (for the tests that hold the two together).
void BilateralBlock(const BilateralWeights& weights, const std::uint8_t* levels, int width,
  int height, float* out, std::size_t outStride, bool baseline = false);

} // namespace detail
} // namespace tfd

#endif
