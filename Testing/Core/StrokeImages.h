// Synthetic reference images for the stroke-segmentation tests and benchmarks: flat shapes on a
// flat background (grey levels 0..255), with their true masks.
#ifndef tfd_StrokeImages_h
#define tfd_StrokeImages_h

#include "LineSingularity.h"

#include <cstdint>
#include <functional>

namespace tfd
{
namespace testing
{

/// A grey image whose pixel (x, y) is value(x, y), plus deterministic noise of +-noise levels.
inline Raster<float> PaintImage(
  int width, int height, const std::function<float(int, int)>& value, float noise = 0.0f)
{
  Raster<float> image(width, height, 1);
  std::uint32_t state = 12345u;
  for (int y = 0; y < height; ++y)
  {
    for (int x = 0; x < width; ++x)
    {
      state = state * 1664525u + 1013904223u;
      const float r = static_cast<float>(state >> 8) / static_cast<float>(1u << 24) * 2.0f - 1.0f;
      image(x, y) = value(x, y) + noise * r;
    }
  }
  return image;
}

/// 1 inside a disk of the given centre and radius (pixel centres), else 0.
inline bool InDisk(int x, int y, double cx, double cy, double r)
{
  return (x - cx) * (x - cx) + (y - cy) * (y - cy) <= r * r;
}

/// Intersection over union of region `label` with the pixels where truth holds.
inline double RegionIoU(
  const Raster<int>& regions, int label, const std::function<bool(int, int)>& truth)
{
  long long both = 0, either = 0;
  for (int y = 0; y < regions.height; ++y)
  {
    for (int x = 0; x < regions.width; ++x)
    {
      const bool a = regions(x, y) == label, b = truth(x, y);
      both += a && b;
      either += a || b;
    }
  }
  return either ? static_cast<double>(both) / static_cast<double>(either) : 0.0;
}

/// A straight stroke from (x0, y0) to (x1, y1), one point per pixel.
inline Stroke StraightStroke(double x0, double y0, double x1, double y1)
{
  Stroke s;
  const int n = 1 + static_cast<int>(std::max(std::abs(x1 - x0), std::abs(y1 - y0)));
  for (int k = 0; k <= n; ++k)
  {
    const double t = static_cast<double>(k) / n;
    s.points.push_back({ x0 + t * (x1 - x0), y0 + t * (y1 - y0) });
  }
  return s;
}

} // namespace testing
} // namespace tfd

#endif
