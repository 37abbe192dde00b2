// PaintingImages: the inputs and measures of the painterly tests (TestPainterly.cxx): noise and
// object images, fields of known directions, and what a painting's pixels are measured by.
#ifndef tfd_Testing_PaintingImages_h
#define tfd_Testing_PaintingImages_h

#include "Raster.h"
#include "SymmetricTensor.h"

#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace tfdtest
{

/// Every pixel an independent random colour (uniform 0..255 per channel), fixed by the seed.
inline tfd::Raster<float> NoiseImage(int w, int h, std::uint32_t seed = 7)
{
  std::mt19937 random(seed);
  tfd::Raster<float> image(w, h, 3);
  for (float& v : image.data)
  {
    v = static_cast<float>(random() % 256);
  }
  return image;
}

/// The unit tensor e e^T of the direction at angle theta (pixel frame, y down) at every pixel.
inline std::vector<tfd::SymmetricTensor> StraightField(int w, int h, double theta)
{
  const double c = std::cos(theta), s = std::sin(theta);
  return std::vector<tfd::SymmetricTensor>(
    static_cast<std::size_t>(w) * h, tfd::SymmetricTensor{ c * c, c * s, s * s });
}

/// A center element at (cx, cy): the major eigenvector is tangent to the circles around it.
inline std::vector<tfd::SymmetricTensor> CenterField(int w, int h, double cx, double cy)
{
  std::vector<tfd::SymmetricTensor> field(static_cast<std::size_t>(w) * h);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      // e e^T times r^2 for e = (-(y - cy), x - cx) / r: linear in the position's square.
      const double ex = -(y - cy), ey = x - cx;
      field[static_cast<std::size_t>(y) * w + x] = { ex * ex, ex * ey, ey * ey };
    }
  }
  return field;
}

/// The mean of the three channels of an RGB painting, as doubles in row order.
inline std::vector<double> GreyOf(const tfd::Raster<unsigned char>& painting)
{
  std::vector<double> grey(static_cast<std::size_t>(painting.width) * painting.height);
  for (std::size_t p = 0; p < grey.size(); ++p)
  {
    grey[p] = (painting.data[3 * p] + painting.data[3 * p + 1] + painting.data[3 * p + 2]) / 3.0;
  }
  return grey;
}

} // namespace tfdtest

#endif
