#include "StrokeRendering.h"

#include "Error.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <string>

namespace tfd
{

namespace
{
constexpr int BandRows = 16;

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

// The bristles' phase (a fraction of their spacing) of the stroke at place k of its list: a fixed hash (SplitMix64's mix) of k.
double BristlePhase(std::size_t k)
{
  std::uint64_t z = static_cast<std::uint64_t>(k) + 0x9E3779B97F4A7C15ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) / 9007199254740992.0; // in [0, 1)
}

// Per band: the squared distance of each pixel of the stroke's box (on the band's rows) to the
// centre line, as the bits of the float (for non-negative floats their order as integers is the
// order of the values, and integer comparisons let the loop below vectorize), and the side of
// the line the pixel is on (+1 or -1).
struct Scratch
{
  std::vector<std::int32_t> distance2, side;
  std::vector<int> first, last; ///< per row, the pixels [first, last) any segment reached
  std::vector<float> alpha, paint; ///< one row's coverage and height texture
};

// The pixels of row y within `grow` of segment ab: the row's chord of the capsule around the
// segment, which is convex, so the union of the chords of its end disks and of its middle band
// (between the ends along the segment, within grow across it). Returns [lo, hi] (empty when
// lo > hi), the x of pixel centres.
void CapsuleChord(const std::array<double, 2>& a, const std::array<double, 2>& b, double grow,
  double y, double& lo, double& hi)
{
  lo = std::numeric_limits<double>::infinity();
  hi = -lo;
  for (const auto* p : { &a, &b })
  {
    const double dy = y - (*p)[1];
    if (dy * dy <= grow * grow)
    {
      const double half = std::sqrt(grow * grow - dy * dy);
      lo = std::min(lo, (*p)[0] - half);
      hi = std::max(hi, (*p)[0] + half);
    }
  }
  const double abx = b[0] - a[0], aby = b[1] - a[1], length2 = abx * abx + aby * aby;
  if (!(length2 > 0.0))
  {
    return;
  }
  const double dy = y - a[1], reach = grow * std::sqrt(length2);
  const double all = std::numeric_limits<double>::infinity();
  // Along: 0 <= (x - ax) abx + dy aby <= |ab|^2.
  double l0 = -all, h0 = all;
  if (abx != 0.0)
  {
    l0 = (-dy * aby) / abx;
    h0 = (length2 - dy * aby) / abx;
    if (l0 > h0)
    {
      std::swap(l0, h0);
    }
  }
  else if (dy * aby < 0.0 || dy * aby > length2)
  {
    return;
  }
  // Across: |abx dy - aby (x - ax)| <= grow |ab|.
  double l1 = -all, h1 = all;
  if (aby != 0.0)
  {
    l1 = (abx * dy - reach) / aby;
    h1 = (abx * dy + reach) / aby;
    if (l1 > h1)
    {
      std::swap(l1, h1);
    }
  }
  else if (std::abs(abx * dy) > reach)
  {
    return;
  }
  const double l = std::max(l0, l1), h = std::min(h0, h1);
  if (l <= h)
  {
    lo = std::min(lo, a[0] + l);
    hi = std::max(hi, a[0] + h);
  }
}

std::int32_t Bits(float v)
{
  std::int32_t bits;
  std::memcpy(&bits, &v, sizeof bits);
  return bits;
}

float FromBits(std::int32_t bits)
{
  float v;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

// The squared distances to segment ab of the pixels [i0, i1) of one row (x = box x0 + i),
// kept where nearer than before. Free of branches so that the compiler vectorizes it: the
// distance beyond either end along the segment is max(0, -u) + max(0, u - 1) of the position u
// along it, each max written as (|x| + x) / 2. Every lane rounds as the scalar loop would.
void NearerToSegment(std::int32_t* distance2, std::int32_t* side, int i0, int i1, float ax,
  float apy, float abx, float aby, float length2)
{
  const float inverse = 1.0f / length2;
  for (int i = i0; i < i1; ++i)
  {
    const float apx = static_cast<float>(i) - ax;
    const float along = (apx * abx + apy * aby) * inverse;
    const float cross = abx * apy - aby * apx;
    const float out =
      0.5f * (std::fabs(along) - along) + 0.5f * (std::fabs(along - 1.0f) + (along - 1.0f));
    const std::int32_t d2 = Bits(cross * cross * inverse + out * out * length2);
    const std::int32_t before = distance2[i], beside = side[i];
    const std::int32_t here = cross < 0.0f ? -1 : 1;
    distance2[i] = d2 < before ? d2 : before;
    side[i] = d2 < before ? here : beside;
  }
}

void DrawStroke(const BrushStroke& stroke, std::size_t k, const PixelBox& box, int y0, int y1,
  StrokeCanvas& canvas, const StrokeRenderOptions& options, Scratch& scratch)
{
  const int bw = box.x1 - box.x0 + 1, bh = y1 - y0 + 1;
  const double r = stroke.radius, grow = r + 0.5;
  const std::int32_t far = Bits(static_cast<float>(grow * grow));
  scratch.distance2.assign(static_cast<std::size_t>(bw) * bh, far);
  scratch.side.assign(scratch.distance2.size(), 1);
  scratch.first.assign(bh, bw);
  scratch.alpha.resize(bw);
  scratch.paint.resize(bw);
  scratch.last.assign(bh, 0);
  // The nearest segment per pixel first (squared distances only, on each segment's chords of
  // the rows); the coverage and the texture, which need a square root, once per pixel after.
  const std::size_t segments = std::max<std::size_t>(1, stroke.points.size() - 1);
  for (std::size_t s = 0; s < segments; ++s)
  {
    const auto& a = stroke.points[s];
    const auto& b = stroke.points[std::min(s + 1, stroke.points.size() - 1)];
    const float abx = static_cast<float>(b[0] - a[0]), aby = static_cast<float>(b[1] - a[1]);
    const float length2 = abx * abx + aby * aby;
    const int sy0 = std::max(y0, static_cast<int>(std::ceil(std::min(a[1], b[1]) - grow)));
    const int sy1 = std::min(y1, static_cast<int>(std::floor(std::max(a[1], b[1]) + grow)));
    const float ax = static_cast<float>(a[0] - box.x0);
    for (int y = sy0; y <= sy1; ++y)
    {
      double lo, hi;
      CapsuleChord(a, b, grow, y, lo, hi);
      // Clipped to the box in double first: an empty chord is (+inf, -inf), not an int.
      lo = std::max(lo - 1e-6, static_cast<double>(box.x0));
      hi = std::min(hi + 1e-6, static_cast<double>(box.x1));
      if (!(lo <= hi))
      {
        continue;
      }
      const int i0 = static_cast<int>(std::ceil(lo)) - box.x0;
      const int i1 = static_cast<int>(std::floor(hi)) - box.x0 + 1;
      if (i0 >= i1)
      {
        continue;
      }
      const std::size_t row = static_cast<std::size_t>(y - y0) * bw;
      scratch.first[y - y0] = std::min(scratch.first[y - y0], i0);
      scratch.last[y - y0] = std::max(scratch.last[y - y0], i1);
      const float apy = static_cast<float>(y - a[1]);
      if (length2 > 0.0f)
      {
        NearerToSegment(scratch.distance2.data() + row, scratch.side.data() + row, i0, i1, ax,
          apy, abx, aby, length2);
        continue;
      }
      for (int i = i0; i < i1; ++i) // a dab: the distance to its point
      {
        const float apx = static_cast<float>(i) - ax;
        scratch.distance2[row + i] =
          std::min(scratch.distance2[row + i], Bits(apx * apx + apy * apy));
      }
    }
  }
  const float phase = static_cast<float>(BristlePhase(k)) + 4096.0f; // f below stays positive
  const float ridge = static_cast<float>(1.0 / options.bristleSpacing);
  const float opacity = static_cast<float>(options.opacity), outer = static_cast<float>(grow);
  const float inverseRadius = static_cast<float>(1.0 / r);
  const float relief = static_cast<float>(options.embossRelief * r);
  const float c[3] = { static_cast<float>(stroke.color[0]), static_cast<float>(stroke.color[1]),
    static_cast<float>(stroke.color[2]) };
  for (int y = y0; y <= y1; ++y)
  {
    float* color = &canvas.color.data[canvas.color.Index(box.x0, y)];
    float* height = &canvas.height.data[canvas.height.Index(box.x0, y)];
    const std::int32_t* distance2 = scratch.distance2.data() + static_cast<std::size_t>(y - y0) * bw;
    const std::int32_t* side = scratch.side.data() + static_cast<std::size_t>(y - y0) * bw;
    const int first = scratch.first[y - y0], last = scratch.last[y - y0];
    float* alpha = scratch.alpha.data();
    float* paint = scratch.paint.data();
    // Branch-free, so that it vectorizes: clamps as (x + |x|) / 2, the fraction by truncation.
    for (int i = first; i < last; ++i)
    {
      const float d = std::sqrt(FromBits(distance2[i]));
      const float edge = outer - d; // in [0, 1] on the anti-aliased rim, 1 or more inside
      alpha[i] = opacity * 0.5f * (edge + 1.0f - std::fabs(edge - 1.0f));
      // The bead across the stroke, ridged by bristles that run along it: parabolic ridges
      // 4 f (1 - f) of the fraction f of a spacing across it, creases where f wraps.
      const float u = 1.0f - d * inverseRadius;
      const float v = 1.0f - 0.5f * (u + std::fabs(u)); // min(1, d / r)
      const float bead = std::sqrt(1.0f - v * v);
      float f = ridge * static_cast<float>(side[i]) * d + phase;
      f -= static_cast<float>(static_cast<std::int32_t>(f));
      paint[i] = relief * bead * (0.7f + 1.2f * f * (1.0f - f));
    }
    for (int i = first; i < last; ++i)
    {
      for (int ch = 0; ch < 3; ++ch)
      {
        color[3 * i + ch] += alpha[i] * (c[ch] - color[3 * i + ch]);
      }
      height[i] += alpha[i] * (paint[i] - height[i]);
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
