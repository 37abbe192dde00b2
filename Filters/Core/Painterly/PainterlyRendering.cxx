#include "PainterlyRendering.h"

#include "detail/GaussianSmoothing.h"
#include "detail/LineField.h"

#include "Error.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace tfd
{

namespace
{
constexpr double Pi = 3.14159265358979323846;
using Point = std::array<double, 2>;

// SplitMix64: a fixed generator, so that a seed gives the same shuffle on every platform (the
// standard library's distributions and std::shuffle are not specified bit for bit).
struct Random
{
  std::uint64_t state;
  std::uint64_t Next()
  {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }
  std::size_t Below(std::size_t n) { return static_cast<std::size_t>(Next() % n); }
};

// The image as 3 channels of 0..255: grey repeated, alpha left out, 16-bit values scaled.
Raster<float> PaintColors(const Raster<float>& image)
{
  if (image.width < 1 || image.height < 1 || image.data.empty())
  {
    throw Error("the image is empty");
  }
  if (image.channels != 1 && image.channels != 3 && image.channels != 4)
  {
    throw Error("the image has " + std::to_string(image.channels) +
      " channels; a painting takes 1 (grey), 3 (RGB) or 4 (RGBA)");
  }
  float largest = 0.0f;
  for (float v : image.data)
  {
    if (!std::isfinite(v) || v < 0.0f)
    {
      throw Error("the image has a value that is negative or not finite");
    }
    largest = std::max(largest, v);
  }
  const float scale = largest > 255.0f ? 255.0f / 65535.0f : 1.0f;
  Raster<float> rgb(image.width, image.height, 3);
  for (int y = 0; y < image.height; ++y)
  {
    for (int x = 0; x < image.width; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        rgb(x, y, c) = scale * image(x, y, image.channels == 1 ? 0 : c);
      }
    }
  }
  return rgb;
}

float ColorDistance(const float* a, const float* b)
{
  const float d0 = a[0] - b[0], d1 = a[1] - b[1], d2 = a[2] - b[2];
  return std::sqrt(d0 * d0 + d1 * d1 + d2 * d2);
}

// Drops the points of a centre line that lie within `tolerance` of the chord between the points
// kept around them (greedy, first to last): a straight stroke keeps its two ends, a bent one a
// point every few radii. Drawing then costs fewer segments and looks the same.
void Simplify(std::vector<Point>& points, double tolerance)
{
  if (points.size() < 3)
  {
    return;
  }
  std::vector<Point> kept{ points.front() };
  std::size_t anchor = 0;
  for (std::size_t candidate = 2; candidate < points.size(); ++candidate)
  {
    const Point& a = points[anchor];
    const Point& b = points[candidate];
    const double dx = b[0] - a[0], dy = b[1] - a[1], length = std::sqrt(dx * dx + dy * dy);
    bool straight = length > 0.0;
    for (std::size_t k = anchor + 1; straight && k < candidate; ++k)
    {
      const double across = std::abs(dx * (points[k][1] - a[1]) - dy * (points[k][0] - a[0]));
      const double along = dx * (points[k][0] - a[0]) + dy * (points[k][1] - a[1]);
      straight = across <= tolerance * length && along >= 0.0 && along <= length * length;
    }
    if (!straight)
    {
      anchor = candidate - 1;
      kept.push_back(points[anchor]);
    }
  }
  kept.push_back(points.back());
  points = std::move(kept);
}

// What one layer's strokes read: the reference, the painting before the layer, the field.
struct Layer
{
  const Raster<float>& reference;
  const Raster<float>& canvas;
  const detail::LineField& field;
  const PainterlyOptions& options;
  bool bare;
  double radius;
  int layer;

  // Whether the pixel nearest p takes strokes of this layer (PainterlyOptions::finestLayer).
  bool Allowed(const Point& p) const
  {
    if (options.finestLayer.empty())
    {
      return true;
    }
    const int w = reference.width, h = reference.height;
    const int x = std::min(w - 1, std::max(0, static_cast<int>(std::lround(p[0]))));
    const int y = std::min(h - 1, std::max(0, static_cast<int>(std::lround(p[1]))));
    return options.finestLayer[static_cast<std::size_t>(y) * w + x] >= layer;
  }

  const float* At(const Raster<float>& r, const Point& p) const
  {
    const int x = std::min(r.width - 1, std::max(0, static_cast<int>(std::lround(p[0]))));
    const int y = std::min(r.height - 1, std::max(0, static_cast<int>(std::lround(p[1]))));
    return &r.data[r.Index(x, y)];
  }

  // Whether a stroke of `color` that has run `length` pixels so far goes on to p.
  bool Continues(const Point& p, const float* color, double length) const
  {
    if (!(p[0] >= -0.5 && p[1] >= -0.5 && p[0] <= reference.width - 0.5 &&
          p[1] <= reference.height - 0.5))
    {
      return false;
    }
    if (!this->Allowed(p))
    {
      return false;
    }
    if (length < options.minLength * radius)
    {
      return true; // Hertzmann's shortest stroke: elongated, so that its direction shows
    }
    const float* target = this->At(reference, p);
    const float away = ColorDistance(target, color);
    if (away > options.colorChange)
    {
      return false;
    }
    return bare || ColorDistance(target, this->At(canvas, p)) >= away;
  }

  // The points of one half of a stroke from `start` (not included), heading along `sign` e.
  void Half(const Point& start, const double e[2], double kappa, double sign, const float* color,
    std::vector<Point>& out) const
  {
    const double step = std::max(1.0, 0.75 * radius);
    double reach = 0.5 * options.maxLength * radius;
    if (options.shape == PainterlyOptions::Shape::Bent && kappa != 0.0)
    {
      reach = std::min(reach, 0.5 * Pi / std::abs(kappa)); // at most a quarter turn each way
    }
    const int steps = static_cast<int>(reach / step);
    Point p = start;
    double heading[2] = { sign * e[0], sign * e[1] };
    const double t0 = std::atan2(e[1], e[0]);
    for (int k = 1; k <= steps; ++k)
    {
      Point next;
      if (options.shape == PainterlyOptions::Shape::Bent)
      {
        // The circle of curvature kappa tangent to e at start (a line where kappa is 0).
        const double s = sign * k * step;
        if (std::abs(kappa * s) < 1e-9)
        {
          next = { start[0] + s * e[0], start[1] + s * e[1] };
        }
        else
        {
          next = { start[0] + (std::sin(t0 + kappa * s) - std::sin(t0)) / kappa,
            start[1] + (std::cos(t0) - std::cos(t0 + kappa * s)) / kappa };
        }
      }
      else
      {
        // Midpoint steps along the line field, each direction signed like the previous one.
        double a[2], b[2];
        if (!field.Major(p[0], p[1], a))
        {
          return;
        }
        const double sa = a[0] * heading[0] + a[1] * heading[1] < 0.0 ? -1.0 : 1.0;
        const Point mid = { p[0] + 0.5 * step * sa * a[0], p[1] + 0.5 * step * sa * a[1] };
        if (!field.Major(mid[0], mid[1], b))
        {
          return;
        }
        const double sb = b[0] * a[0] * sa + b[1] * a[1] * sa < 0.0 ? -1.0 : 1.0;
        heading[0] = sb * b[0];
        heading[1] = sb * b[1];
        next = { p[0] + step * heading[0], p[1] + step * heading[1] };
      }
      if (!this->Continues(next, color, k * step))
      {
        return;
      }
      out.push_back(next);
      p = next;
    }
  }

  BrushStroke Stroke(int x, int y) const
  {
    BrushStroke stroke;
    stroke.radius = radius;
    stroke.layer = layer;
    const float* source = &reference.data[reference.Index(x, y)];
    float color[3];
    for (int c = 0; c < 3; ++c)
    {
      // Whole levels: the stroke list (and a file of it) holds the colour exactly.
      color[c] = std::floor(std::min(255.0f, std::max(0.0f, source[c])) + 0.5f);
      stroke.color[c] = color[c];
    }
    const Point start = { static_cast<double>(x), static_cast<double>(y) };
    double e[2];
    std::vector<Point> ahead, behind;
    if (field.Major(start[0], start[1], e))
    {
      const double kappa = options.shape == PainterlyOptions::Shape::Bent
        ? std::max(-1.0 / radius, std::min(1.0 / radius, field.Curvature(start[0], start[1], e)))
        : 0.0;
      this->Half(start, e, kappa, 1.0, color, ahead);
      this->Half(start, e, kappa, -1.0, color, behind);
    }
    stroke.points.assign(behind.rbegin(), behind.rend());
    stroke.points.push_back(start);
    stroke.points.insert(stroke.points.end(), ahead.begin(), ahead.end());
    Simplify(stroke.points, 0.25);
    return stroke;
  }
};
} // namespace

void CheckPainterlyOptions(const PainterlyOptions& options)
{
  if (options.radii.empty() && (options.layers < 1 || options.layers > 8))
  {
    throw Error("layers must be from 1 to 8 (got " + std::to_string(options.layers) + ")");
  }
  if (options.radii.size() > 8)
  {
    throw Error("at most 8 brush radii");
  }
  for (double r : options.radii)
  {
    if (!(r >= 0.5 && r <= 1000.0))
    {
      throw Error("brush radii must be from 0.5 to 1000 pixels");
    }
  }
  const auto within = [](double v, double lo, double hi, const char* what) {
    if (!(v >= lo && v <= hi))
    {
      throw Error(std::string(what) + " must be from " + std::to_string(lo) + " to " +
        std::to_string(hi));
    }
  };
  within(options.coarseRadius, 1e-4, 1.0, "the coarse brush radius (a fraction of the image)");
  within(options.blurFactor, 0.0, 10.0, "the blur factor");
  within(options.gridFactor, 0.05, 4.0, "the grid factor");
  within(options.threshold, 0.0, 1000.0, "the colour threshold");
  within(options.colorChange, 0.0, 1000.0, "the colour change that ends a stroke");
  within(options.maxLength, 0.0, 1000.0, "the longest stroke (brush radii)");
  within(options.minLength, 0.0, 1000.0, "the shortest stroke (brush radii)");
  CheckStrokeRenderOptions(options.render);
}

std::vector<double> BrushRadii(const PainterlyOptions& options, int width, int height)
{
  if (!options.radii.empty())
  {
    return options.radii;
  }
  std::vector<double> radii;
  double r = std::max(2.0, options.coarseRadius * std::max(width, height));
  for (int k = 0; k < options.layers; ++k)
  {
    radii.push_back(std::max(2.0, r));
    r *= 0.5;
  }
  return radii;
}

Painting Paint(const Raster<float>& image, const std::vector<SymmetricTensor>& field,
  const PainterlyOptions& options, const std::function<bool(double)>& progress)
{
  CheckPainterlyOptions(options);
  const Raster<float> rgb = PaintColors(image);
  const int w = rgb.width, h = rgb.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  if (field.size() != n)
  {
    throw Error("the tensor field has " + std::to_string(field.size()) + " values for an image of " +
      std::to_string(w) + " x " + std::to_string(h) + " pixels: it must be on the image's grid");
  }
  for (std::size_t k = 0; k < n; ++k)
  {
    if (!std::isfinite(field[k].xx) || !std::isfinite(field[k].xy) || !std::isfinite(field[k].yy))
    {
      throw Error("the tensor field is not finite at pixel (" + std::to_string(k % w) + ", " +
        std::to_string(k / w) + ")");
    }
  }
  if (!options.finestLayer.empty() && options.finestLayer.size() != n)
  {
    throw Error("the finest layers per pixel must have one entry per pixel");
  }
  const detail::LineField lines(w, h, field);
  const std::vector<double> radii = BrushRadii(options, w, h);
  Painting painting;
  StrokeCanvas canvas(w, h);
  for (std::size_t layer = 0; layer < radii.size(); ++layer)
  {
    if (progress && !progress(static_cast<double>(layer) / radii.size()))
    {
      return {};
    }
    const double radius = radii[layer];
    const Raster<float> reference =
      options.blurFactor > 0.0 ? detail::GaussianSmoothing(rgb, options.blurFactor * radius) : rgb;
    const Layer context{ reference, canvas.color, lines, options, layer == 0, radius,
      static_cast<int>(layer) };
    const int cell = std::max(1, static_cast<int>(std::lround(options.gridFactor * radius)));
    const int nx = (w + cell - 1) / cell, ny = (h + cell - 1) / cell;
    std::vector<BrushStroke> cells(static_cast<std::size_t>(nx) * ny);
    const auto allowed = [&](int x, int y) {
      return context.Allowed({ static_cast<double>(x), static_cast<double>(y) });
    };
    ParallelForEach(0, ny, [&](std::int64_t row) {
      const int cy = static_cast<int>(row);
      for (int cx = 0; cx < nx; ++cx)
      {
        const int x0 = cx * cell, y0 = cy * cell;
        const int x1 = std::min(w, x0 + cell), y1 = std::min(h, y0 + cell);
        int sx = (x0 + x1 - 1) / 2, sy = (y0 + y1 - 1) / 2;
        if (!context.bare)
        {
          // Hertzmann's area error: the mean distance over the cell, the stroke at its worst.
          double sum = 0.0;
          float worst = -1.0f;
          for (int y = y0; y < y1; ++y)
          {
            for (int x = x0; x < x1; ++x)
            {
              if (!allowed(x, y))
              {
                continue;
              }
              const float d = ColorDistance(
                &canvas.color.data[canvas.color.Index(x, y)], &reference.data[reference.Index(x, y)]);
              sum += d;
              if (d > worst)
              {
                worst = d;
                sx = x;
                sy = y;
              }
            }
          }
          if (!(worst >= 0.0f && sum / ((x1 - x0) * (y1 - y0)) > options.threshold))
          {
            continue;
          }
        }
        else if (!allowed(sx, sy))
        {
          continue;
        }
        cells[static_cast<std::size_t>(cy) * nx + cx] = context.Stroke(sx, sy);
      }
    });
    const std::size_t first = painting.strokes.size();
    for (BrushStroke& s : cells)
    {
      if (!s.points.empty())
      {
        painting.strokes.push_back(std::move(s));
      }
    }
    // Fisher-Yates with the seed's own stream for this layer.
    Random random{ options.seed * 0x2545F4914F6CDD1DULL + layer };
    for (std::size_t k = painting.strokes.size(); k > first + 1; --k)
    {
      std::swap(painting.strokes[k - 1], painting.strokes[first + random.Below(k - first)]);
    }
    CompositeStrokes(painting.strokes, first, painting.strokes.size(), canvas, options.render);
  }
  if (progress && !progress(1.0))
  {
    return {};
  }
  painting.image = FinishPainting(canvas, options.render);
  return painting;
}

std::vector<int> FinestLayersOfRegions(const Raster<int>& regions, int layers)
{
  std::vector<int> finest(regions.data.size());
  std::transform(regions.data.begin(), regions.data.end(), finest.begin(),
    [layers](int label) { return label == 0 ? 0 : layers - 1; });
  return finest;
}

} // namespace tfd
