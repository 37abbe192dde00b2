// GaussianBlur: the test fields' and pictures' smoothing.
#ifndef tfd_Testing_GaussianBlur_h
#define tfd_Testing_GaussianBlur_h

#include <algorithm>
#include <cmath>
#include <vector>

namespace tfdtest
{

/// Gaussian blur of a w x h image, separable, edges clamped.
inline std::vector<double> Blur(const std::vector<double>& image, int w, int h, double sigma)
{
  const int r = static_cast<int>(std::ceil(3.0 * sigma));
  std::vector<double> kernel(2 * r + 1);
  double sum = 0.0;
  for (int k = -r; k <= r; ++k)
  {
    kernel[k + r] = std::exp(-0.5 * k * k / (sigma * sigma));
    sum += kernel[k + r];
  }
  for (double& k : kernel)
  {
    k /= sum;
  }
  std::vector<double> tmp(image.size()), out(image.size());
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      double s = 0.0;
      for (int k = -r; k <= r; ++k)
      {
        s += kernel[k + r] * image[j * w + std::clamp(i + k, 0, w - 1)];
      }
      tmp[j * w + i] = s;
    }
  }
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      double s = 0.0;
      for (int k = -r; k <= r; ++k)
      {
        s += kernel[k + r] * tmp[std::clamp(j + k, 0, h - 1) * w + i];
      }
      out[j * w + i] = s;
    }
  }
  return out;
}

} // namespace tfdtest

#endif
