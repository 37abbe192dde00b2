// GaussianKernels: the separable Gaussian smoothing and first-derivative kernels the image fields
// filter with (paper 2, IV-B, colour field; paper 1, III, edge fields). Private to the core's
// sources (it speaks OpenCV); not installed.
#ifndef tfd_GaussianKernels_h
#define tfd_GaussianKernels_h

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>

namespace tfd
{
namespace detail
{

/// Column kernels of standard deviation sigma over radius ceil(3 sigma): `smooth` sums to one,
/// `derivative` is scaled so that a unit ramp gives a unit response.
inline void GaussianKernels(double sigma, cv::Mat& smooth, cv::Mat& derivative)
{
  const int radius = std::max(1, static_cast<int>(std::ceil(3.0 * sigma)));
  smooth.create(2 * radius + 1, 1, CV_32F);
  derivative.create(2 * radius + 1, 1, CV_32F);
  double sum = 0.0, moment = 0.0;
  for (int i = -radius; i <= radius; ++i)
  {
    const double g = std::exp(-0.5 * i * i / (sigma * sigma));
    sum += g;
    moment += i * i * g;
  }
  for (int i = -radius; i <= radius; ++i)
  {
    const double g = std::exp(-0.5 * i * i / (sigma * sigma));
    smooth.at<float>(i + radius) = static_cast<float>(g / sum);
    derivative.at<float>(i + radius) = static_cast<float>(i * g / moment);
  }
}

/// The x and y Gaussian derivatives of one float channel (replicated borders).
inline void GaussianGradient(const cv::Mat& channel, double sigma, cv::Mat& dx, cv::Mat& dy)
{
  cv::Mat smooth, derivative;
  GaussianKernels(sigma, smooth, derivative);
  cv::sepFilter2D(
    channel, dx, CV_32F, derivative, smooth, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
  cv::sepFilter2D(
    channel, dy, CV_32F, smooth, derivative, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
}

/// The integration scale of a structure tensor, as a fraction of the image's larger side, in
/// pixels (at least half a pixel).
inline double IntegrationSigma(double scale, int width, int height)
{
  return std::max(0.5, scale * std::max(width, height));
}

/// A Gaussian average of standard deviation sigma (pixels) of a float image of any number of
/// channels, `out` the size of `in` (replicated borders). Above 6 pixels it is taken on the image
/// reduced by an integer factor of about sigma / 3 (area averages), then interpolated back: the
/// average is smooth at that scale, and the cost no longer grows with sigma squared. The box of
/// the reduction and the interpolation add their variance, which the reduced Gaussian leaves out.
inline void GaussianAverage(const cv::Mat& in, cv::Mat& out, double sigma)
{
  const int factor = std::max(1, static_cast<int>(sigma / 3.0));
  cv::Mat smooth, unused;
  if (factor < 2)
  {
    GaussianKernels(sigma, smooth, unused);
    cv::sepFilter2D(in, out, CV_32F, smooth, smooth, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
    return;
  }
  cv::Mat reduced;
  cv::resize(in, reduced, cv::Size((in.cols + factor - 1) / factor, (in.rows + factor - 1) / factor),
    0.0, 0.0, cv::INTER_AREA);
  // Box of `factor` pixels: variance factor^2 / 12; linear interpolation: about factor^2 / 6.
  const double f2 = static_cast<double>(factor) * factor;
  GaussianKernels(std::sqrt(std::max(0.25, sigma * sigma - f2 / 4.0)) / factor, smooth, unused);
  cv::sepFilter2D(reduced, reduced, CV_32F, smooth, smooth, cv::Point(-1, -1), 0.0,
    cv::BORDER_REPLICATE);
  cv::resize(reduced, out, in.size(), 0.0, 0.0, cv::INTER_LINEAR);
}

/// The confidence of a structure tensor's direction: its coherence (e_1 - e_2) / (e_1 + e_2 + eps),
/// eps the contrast floor (colorContrast times the image's mean trace); 0 for a zero tensor.
inline double Coherence(double xx, double xy, double yy, double eps)
{
  const double d = xx - yy;
  const double trace = xx + yy + eps;
  return trace > 0.0 ? std::sqrt(d * d + 4.0 * xy * xy) / trace : 0.0;
}

} // namespace detail
} // namespace tfd

#endif
