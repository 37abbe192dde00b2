#include "StrokeRendering.h"

#include "Error.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace tfd
{

namespace
{
constexpr int BandRows = 16;
constexpr double Pi = 3.14159265358979323846;

// The pixels a stroke can touch: its centre line's box grown by the radius and the half pixel
// of the anti-aliased edge, clipped to the image (empty when x1 < x0 or y1 < y0).
struct PixelBox
{
  int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
};

PixelBox BoxOf(const BrushStroke& stroke, int width, int height)
{
  double lo[2] = { stroke.points[0][0], stroke.points[0][1] };
  double hi[2] = { lo[0], lo[1] };
  for (const auto& p : stroke.points)
  {
    for (int d = 0; d < 2; ++d)
    {
      lo[d] = std::min(lo[d], p[d]);
      hi[d] = std::max(hi[d], p[d]);
    }
  }
  const double grow = stroke.radius + 0.5;
  PixelBox box;
  // Clamped in double first, so that points far outside do not overflow an int.
  const auto pixel = [](double v, int size) {
    return static_cast<int>(std::floor(std::min(std::max(v, -1.0), static_cast<double>(size))));
  };
  box.x0 = std::max(0, pixel(lo[0] - grow, width) + 1);
  box.x1 = std::min(width - 1, pixel(hi[0] + grow, width));
  box.y0 = std::max(0, pixel(lo[1] - grow, height) + 1);
  box.y1 = std::min(height - 1, pixel(hi[1] + grow, height));
  return box;
}

void CheckStroke(const BrushStroke& stroke, std::size_t k)
{
  const std::string which = "stroke " + std::to_string(k) + ": ";
  if (stroke.points.empty())
  {
    throw Error(which + "its centre line has no points");
  }
  if (!(stroke.radius > 0.0) || !std::isfinite(stroke.radius))
  {
    throw Error(which + "its radius must be a positive number");
  }
  for (const auto& p : stroke.points)
  {
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]))
    {
      throw Error(which + "a point of its centre line is not finite");
    }
  }
  for (double c : stroke.color)
  {
    if (!std::isfinite(c))
    {
      throw Error(which + "its colour is not finite");
    }
  }
}

// The bristles' phase of the stroke at place k of its list: a fixed hash (SplitMix64's mix) of k.
double BristlePhase(std::size_t k)
{
  std::uint64_t z = static_cast<std::uint64_t>(k) + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return 2.0 * Pi * static_cast<double>(z >> 11) / 9007199254740992.0;
}

// Per band: the stroke's coverage and height texture on its box's rows within the band.
struct Scratch
{
  std::vector<float> coverage, height;
};

void DrawStroke(const BrushStroke& stroke, std::size_t k, const PixelBox& box, int y0, int y1,
  StrokeCanvas& canvas, const StrokeRenderOptions& options, Scratch& scratch)
{
  const int bw = box.x1 - box.x0 + 1, bh = y1 - y0 + 1;
  scratch.coverage.assign(static_cast<std::size_t>(bw) * bh, 0.0f);
  scratch.height.assign(scratch.coverage.size(), 0.0f);
  const double r = stroke.radius, phase = BristlePhase(k);
  const double ridge = 2.0 * Pi / options.bristleSpacing;
  const std::size_t segments = std::max<std::size_t>(1, stroke.points.size() - 1);
  for (std::size_t s = 0; s < segments; ++s)
  {
    const auto& a = stroke.points[s];
    const auto& b = stroke.points[std::min(s + 1, stroke.points.size() - 1)];
    const double ab[2] = { b[0] - a[0], b[1] - a[1] };
    const double length2 = ab[0] * ab[0] + ab[1] * ab[1];
    const double grow = r + 0.5;
    const int sx0 = std::max(box.x0, static_cast<int>(std::ceil(std::min(a[0], b[0]) - grow)));
    const int sx1 = std::min(box.x1, static_cast<int>(std::floor(std::max(a[0], b[0]) + grow)));
    const int sy0 = std::max(y0, static_cast<int>(std::ceil(std::min(a[1], b[1]) - grow)));
    const int sy1 = std::min(y1, static_cast<int>(std::floor(std::max(a[1], b[1]) + grow)));
    for (int y = sy0; y <= sy1; ++y)
    {
      for (int x = sx0; x <= sx1; ++x)
      {
        const double ap[2] = { x - a[0], y - a[1] };
        double t = length2 > 0.0 ? (ap[0] * ab[0] + ap[1] * ab[1]) / length2 : 0.0;
        t = std::min(1.0, std::max(0.0, t));
        const double dx = ap[0] - t * ab[0], dy = ap[1] - t * ab[1];
        const double d = std::sqrt(dx * dx + dy * dy);
        const double cover = std::min(1.0, std::max(0.0, r + 0.5 - d));
        const std::size_t i = static_cast<std::size_t>(y - y0) * bw + (x - box.x0);
        if (cover > scratch.coverage[i])
        {
          // Signed distance across the stroke: the side of the centre line the pixel is on.
          const double side = ab[0] * ap[1] - ab[1] * ap[0] < 0.0 ? -1.0 : 1.0;
          const double across = side * d;
          const double v = std::min(1.0, d / r);
          const double bead = std::sqrt(std::max(0.0, 1.0 - v * v));
          const double bristles = 0.7 + 0.3 * std::sin(ridge * across + phase);
          scratch.coverage[i] = static_cast<float>(cover);
          scratch.height[i] = static_cast<float>(options.embossRelief * r * bead * bristles);
        }
      }
    }
  }
  const float opacity = static_cast<float>(options.opacity);
  const float c[3] = { static_cast<float>(stroke.color[0]), static_cast<float>(stroke.color[1]),
    static_cast<float>(stroke.color[2]) };
  for (int y = y0; y <= y1; ++y)
  {
    float* color = &canvas.color.data[canvas.color.Index(box.x0, y)];
    float* height = &canvas.height.data[canvas.height.Index(box.x0, y)];
    const std::size_t row = static_cast<std::size_t>(y - y0) * bw;
    for (int i = 0; i < bw; ++i)
    {
      const float alpha = opacity * scratch.coverage[row + i];
      if (alpha > 0.0f)
      {
        for (int ch = 0; ch < 3; ++ch)
        {
          color[3 * i + ch] += alpha * (c[ch] - color[3 * i + ch]);
        }
        height[i] += alpha * (scratch.height[row + i] - height[i]);
      }
    }
  }
}
} // namespace

StrokeCanvas::StrokeCanvas(int width, int height)
  : color(width, height, 3, 0.0f)
  , height(width, height, 1, 0.0f)
{
}

void CheckStrokeRenderOptions(const StrokeRenderOptions& options)
{
  if (!(options.opacity > 0.0 && options.opacity <= 1.0))
  {
    throw Error("stroke opacity must be in (0, 1]");
  }
  if (!(options.embossRelief >= 0.0 && options.embossRelief <= 10.0))
  {
    throw Error("emboss relief must be a number from 0 to 10");
  }
  if (!(options.bristleSpacing >= 2.0 && options.bristleSpacing <= 1000.0))
  {
    throw Error("bristle spacing must be from 2 to 1000 pixels");
  }
}

void CompositeStrokes(const std::vector<BrushStroke>& strokes, std::size_t first,
  std::size_t last, StrokeCanvas& canvas, const StrokeRenderOptions& options)
{
  CheckStrokeRenderOptions(options);
  last = std::min(last, strokes.size());
  const int w = canvas.color.width, h = canvas.color.height;
  std::vector<PixelBox> boxes(last > first ? last - first : 0);
  for (std::size_t k = first; k < last; ++k)
  {
    CheckStroke(strokes[k], k);
    boxes[k - first] = BoxOf(strokes[k], w, h);
  }
  const int bands = (h + BandRows - 1) / BandRows;
  ParallelForEach(0, bands, [&](std::int64_t band) {
    const int y0 = static_cast<int>(band) * BandRows;
    const int y1 = std::min(h - 1, y0 + BandRows - 1);
    Scratch scratch;
    for (std::size_t k = first; k < last; ++k)
    {
      const PixelBox& box = boxes[k - first];
      if (box.x1 >= box.x0 && box.y0 <= y1 && box.y1 >= y0)
      {
        DrawStroke(strokes[k], k, box, std::max(y0, box.y0), std::min(y1, box.y1), canvas,
          options, scratch);
      }
    }
  });
}

Raster<unsigned char> FinishPainting(
  const StrokeCanvas& canvas, const StrokeRenderOptions& options)
{
  const int w = canvas.color.width, h = canvas.color.height;
  Raster<unsigned char> out(w, h, 3);
  ParallelForEach(0, h, [&](std::int64_t row) {
    const int y = static_cast<int>(row);
    for (int x = 0; x < w; ++x)
    {
      double shade = 1.0;
      if (options.emboss)
      {
        // The height field's normal n = (-hx, -hy, 1) / |.| lit by a light from the top left,
        // L ~ (-1, -1, 1.5) (y down), relative to a flat surface's n . L.
        const auto at = [&](int i, int j) {
          return static_cast<double>(canvas.height(
            std::min(w - 1, std::max(0, i)), std::min(h - 1, std::max(0, j))));
        };
        const double hx = 0.5 * (at(x + 1, y) - at(x - 1, y));
        const double hy = 0.5 * (at(x, y + 1) - at(x, y - 1));
        shade = (hx + hy + 1.5) / (1.5 * std::sqrt(1.0 + hx * hx + hy * hy));
        shade = std::max(0.2, shade);
      }
      for (int ch = 0; ch < 3; ++ch)
      {
        const double v = std::min(255.0, std::max(0.0, shade * canvas.color(x, y, ch)));
        out(x, y, ch) = static_cast<unsigned char>(std::floor(v + 0.5));
      }
    }
  });
  return out;
}

Raster<unsigned char> RenderStrokes(const std::vector<BrushStroke>& strokes, int width,
  int height, const StrokeRenderOptions& options)
{
  if (width < 1 || height < 1)
  {
    throw Error("a painting needs at least 1 x 1 pixels");
  }
  StrokeCanvas canvas(width, height);
  CompositeStrokes(strokes, 0, strokes.size(), canvas, options);
  return FinishPainting(canvas, options);
}

} // namespace tfd
