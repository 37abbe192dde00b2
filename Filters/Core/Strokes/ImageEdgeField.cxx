#include "ImageEdgeField.h"

#include "Error.h"
#include "detail/GaussianKernels.h"
#include "RegionSmoothing.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace tfd
{

ImageEdgeField ComputeImageEdgeField(const Raster<float>& image, const ImageEdgeFieldOptions& options)
{
  const int W = image.width, H = image.height, C = image.channels;
  if (W < 2 || H < 2 || (C != 1 && C != 3 && C != 4) ||
    image.data.size() != static_cast<std::size_t>(W) * H * C)
  {
    throw Error("the edge field needs an image of at least 2 x 2 pixels with 1, 3 or 4 channels");
  }
  if (!(options.sigma > 0.0) || options.sigma > 100.0)
  {
    throw Error("the edge field's sigma must be in (0, 100]");
  }
  if (!(options.strongFraction > 0.0) || options.strongFraction > 1.0)
  {
    throw Error("the strong-gradient fraction must be in (0, 1]");
  }
  if (!(options.scale >= 0.0 && options.scale <= 1.0) ||
    !(options.confidence >= 0.0 && options.confidence <= 1.0) || !(options.contrast >= 0.0))
  {
    throw Error("the edge field's scale and confidence must be in [0, 1] and its contrast >= 0");
  }
  if (options.iterations < 0)
  {
    throw Error("the number of smoothing iterations must be >= 0");
  }
  // The grey image: the mean of the colour channels (alpha ignored).
  const int used = C == 1 ? 1 : 3;
  cv::Mat grey(H, W, CV_32F);
  for (int y = 0; y < H; ++y)
  {
    float* row = grey.ptr<float>(y);
    for (int x = 0; x < W; ++x)
    {
      float s = 0.0f;
      for (int c = 0; c < used; ++c)
      {
        s += image(x, y, c);
      }
      row[x] = s / static_cast<float>(used);
      if (!std::isfinite(row[x]))
      {
        throw Error("the image holds NaN or infinite values");
      }
    }
  }
  double lo = 0.0, hi = 0.0;
  cv::minMaxLoc(grey, &lo, &hi);
  cv::Mat gx, gy;
  detail::GaussianGradient(grey, options.sigma, gx, gy);
  double gmax = 0.0;
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      gmax = std::max(gmax, std::hypot(double(gx.at<float>(y, x)), double(gy.at<float>(y, x))));
    }
  }
  // Rounding leaves about 1e-7 of the values where the image is flat: that is no gradient.
  if (!(hi > lo) || !(gmax > 1e-5 * (hi - lo)))
  {
    throw Error("the image is flat: it has no gradient to take edge directions from");
  }

  const std::size_t n = static_cast<std::size_t>(W) * H;
  ImageEdgeField out;
  out.width = W;
  out.height = H;
  out.strong.assign(n, 0);
  const bool tensor = options.kind == EdgeFieldKind::Tensor;
  // The filled components: xx, xy, yy of t t^T (TIEF) or x, y of the turned gradient (VIEF).
  std::vector<std::vector<double>> fields(tensor ? 3 : 2, std::vector<double>(n, 0.0));
  std::vector<TriangleMesh::Id> weak;
  const double threshold = options.strongFraction * gmax;
  // With a scale: the structure tensor (gx^2, gx gy, gy^2), averaged, and the contrast floor.
  cv::Mat structure;
  double eps = 0.0;
  if (options.scale > 0.0)
  {
    std::vector<cv::Mat> parts = { gx.mul(gx), gx.mul(gy), gy.mul(gy) };
    cv::merge(parts, structure);
    eps = options.contrast * (cv::mean(parts[0])[0] + cv::mean(parts[2])[0]);
    detail::GaussianAverage(structure, structure, detail::IntegrationSigma(options.scale, W, H));
  }
  for (int y = 0; y < H; ++y)
  {
    for (int x = 0; x < W; ++x)
    {
      const std::size_t k = static_cast<std::size_t>(y) * W + x;
      const double dx = gx.at<float>(y, x), dy = gy.at<float>(y, x);
      const double g = std::hypot(dx, dy);
      // The gradient turned by pi/2 counterclockwise as the paper's figures show it (y up):
      // in this y-down frame that is (gy, -gx).
      double tx = g > 0.0 ? dy / g : 0.0, ty = g > 0.0 ? -dx / g : 0.0;
      bool strong = g >= threshold;
      if (options.scale > 0.0)
      {
        const cv::Vec3f j = structure.at<cv::Vec3f>(y, x);
        strong = detail::Coherence(j[0], j[1], j[2], eps) >= options.confidence && j[0] + j[2] > 0.0f;
        // The edge direction: the minor eigenvector, turned to the local turned gradient's side.
        const double gradient = 0.5 * std::atan2(2.0 * j[1], static_cast<double>(j[0]) - j[2]);
        const double ex = -std::sin(gradient), ey = std::cos(gradient);
        const double side = ex * tx + ey * ty < 0.0 ? -1.0 : 1.0;
        tx = side * ex;
        ty = side * ey;
      }
      if (!strong)
      {
        weak.push_back(static_cast<TriangleMesh::Id>(k));
        continue;
      }
      out.strong[k] = 1;
      if (tensor)
      {
        fields[0][k] = tx * tx;
        fields[1][k] = tx * ty;
        fields[2][k] = ty * ty;
      }
      else
      {
        fields[0][k] = tx;
        fields[1][k] = ty;
      }
    }
  }
  if (!weak.empty())
  {
    Grid grid;
    grid.size[0] = W;
    grid.size[1] = H;
    const TriangleMesh mesh = TriangleMesh::FromGrid(grid);
    std::vector<double*> pointers;
    for (std::vector<double>& f : fields)
    {
      pointers.push_back(f.data());
    }
    SmoothingOptions smoothing;
    smoothing.iterations = options.iterations;
    const std::string why = SmoothRegion(mesh, weak, pointers, smoothing);
    if (!why.empty())
    {
      throw Error("propagating the edge directions failed: " + why);
    }
  }
  out.tensors.resize(n);
  if (tensor)
  {
    for (std::size_t k = 0; k < n; ++k)
    {
      out.tensors[k] = { fields[0][k], fields[1][k], fields[2][k] };
    }
  }
  else
  {
    out.vectors.resize(2 * n);
    for (std::size_t k = 0; k < n; ++k)
    {
      const double vx = fields[0][k], vy = fields[1][k];
      out.vectors[2 * k] = vx;
      out.vectors[2 * k + 1] = vy;
      out.tensors[k] = { vx * vx, vx * vy, vy * vy };
    }
  }
  return out;
}

} // namespace tfd
