#include "StrokeSegmentation.h"

#include "detail/BilateralFilter.h"
#include "Error.h"
#include "detail/GeodesicSweep.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <string>

namespace tfd
{

void CheckSegmentationOptions(const SegmentationOptions& o)
{
  if (!std::isfinite(o.tau) || o.tau <= 0.0)
  {
    throw Error("tau must be a positive number, got " + std::to_string(o.tau));
  }
  if (!std::isfinite(o.gamma) || o.gamma < 0.0)
  {
    throw Error("gamma must be a non-negative number, got " + std::to_string(o.gamma));
  }
  if (o.bilateralDiameter < 0 || o.bilateralDiameter > 31)
  {
    throw Error("the bilateral diameter must be 0 (off) to 31 pixels, got " +
      std::to_string(o.bilateralDiameter));
  }
  if (o.bilateralDiameter > 0 &&
    !(o.bilateralSigmaColor > 0.0 && o.bilateralSigmaSpace > 0.0 &&
      std::isfinite(o.bilateralSigmaColor) && std::isfinite(o.bilateralSigmaSpace)))
  {
    throw Error("the bilateral sigmas must be positive numbers");
  }
  if (!(o.coverFraction >= 0.0 && o.coverFraction <= 1.0))
  {
    throw Error("the cover fraction must be in [0, 1], got " + std::to_string(o.coverFraction));
  }
  if (o.gapWidth < 0 || o.gapWidth > 16)
  {
    throw Error("the gap width must be 0 to 16 pixels, got " + std::to_string(o.gapWidth));
  }
}

namespace
{
// Gives r the shape, reusing its memory when the size is unchanged (fresh pages are costly).
template <typename T>
void Reshape(Raster<T>& r, int width, int height, int channels, T fill)
{
  r.width = width;
  r.height = height;
  r.channels = channels;
  r.data.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
      static_cast<std::size_t>(channels),
    fill);
}

// Whether a grey value is a level 0..255, which picks the whole-level bilateral filter (a NaN
// is not): the one test GreyImageLevels and AllGreyLevels make.
inline bool IsGreyLevel(float v)
{
  return (v >= 0.0f) & (v <= 255.0f); // no branch, so AllGreyLevels' loop vectorizes
}
} // namespace

Raster<float> GreyImage(const Raster<float>& image)
{
  Raster<float> grey;
  GreyImage(image, grey);
  return grey;
}

namespace
{
// The grey levels of n pixels of `stride` channels (Stride, where it is known at compile time),
// and whether all are in 0..255. The pointers are restrict and the test is an integer AND without
// a branch (IsGreyLevel): the loop then vectorizes.
template <std::size_t Stride>
bool GreyLevels(const float* __restrict in, std::size_t stride, float* __restrict out,
  std::size_t n)
{
  const std::size_t c = Stride > 0 ? Stride : stride;
  int inside = 1;
  for (std::size_t i = 0; i < n; ++i)
  {
    const float* p = in + i * c;
    const float v = c >= 3 ? 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2] : p[0];
    out[i] = v;
    inside &= IsGreyLevel(v);
  }
  return inside != 0;
}

// GreyImage, and whether every grey level lies in 0..255 (a NaN does not), in the same pass.
bool GreyImageLevels(const Raster<float>& image, Raster<float>& grey)
{
  // Every value is written below: no fill first.
  grey.width = image.width;
  grey.height = image.height;
  grey.channels = 1;
  grey.data.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height));
  const std::size_t n = grey.data.size();
  const std::size_t c = static_cast<std::size_t>(image.channels);
  const float* in = image.data.data();
  float* out = grey.data.data();
  const bool levels = c == 1 ? GreyLevels<1>(in, c, out, n)
    : c == 3                 ? GreyLevels<3>(in, c, out, n)
    : c == 4                 ? GreyLevels<4>(in, c, out, n)
                             : GreyLevels<0>(in, c, out, n);
  return n > 0 && levels;
}
} // namespace

void GreyImage(const Raster<float>& image, Raster<float>& grey)
{
  GreyImageLevels(image, grey);
}

namespace
{
cv::Mat View(const Raster<float>& r)
{
  return cv::Mat(r.height, r.width, CV_32FC(r.channels), const_cast<float*>(r.data.data()));
}

// Whether every value lies in 0..255 (a NaN does not), in blocks that the compiler vectorizes.
bool AllGreyLevels(const std::vector<float>& values)
{
  constexpr std::size_t Block = 4096;
  for (std::size_t first = 0; first < values.size(); first += Block)
  {
    const std::size_t last = std::min(first + Block, values.size());
    unsigned char inside = 1;
    for (std::size_t i = first; i < last; ++i)
    {
      inside &= static_cast<unsigned char>(IsGreyLevel(values[i]));
    }
    if (!inside)
    {
      return false;
    }
  }
  return !values.empty();
}
} // namespace

Raster<float> SmoothGrey(const Raster<float>& grey, const SegmentationOptions& options)
{
  Raster<float> out;
  SmoothGrey(grey, options, out);
  return out;
}

void SmoothGrey(const Raster<float>& grey, const SegmentationOptions& options, Raster<float>& out,
  std::vector<std::uint8_t>* scratch)
{
  if (options.bilateralDiameter <= 0)
  {
    out = grey;
    return;
  }
  Reshape(out, grey.width, grey.height, 1, 0.0f);
  cv::Mat dst = View(out);
  if (AllGreyLevels(grey.data))
  {
    // Grey levels 0..255, as images are read: rounded to whole levels, far below the filter's
    // sigma, and smoothed by the filter SegmentImage applies tile by tile.
    const detail::BilateralWeights weights = detail::MakeBilateralWeights(
      options.bilateralDiameter, options.bilateralSigmaColor, options.bilateralSigmaSpace);
    std::vector<std::uint8_t> local;
    std::vector<std::uint8_t>& levels = scratch ? *scratch : local;
    detail::ClampedGreyLevels(
      grey.data.data(), grey.width, grey.height, 0, 0, grey.width, grey.height, weights.radius,
      levels);
    detail::BilateralBlock(
      weights, levels.data(), grey.width, grey.height, out.data.data(), grey.width);
    return;
  }
  cv::bilateralFilter(View(grey), dst, options.bilateralDiameter, options.bilateralSigmaColor,
    options.bilateralSigmaSpace, cv::BORDER_REPLICATE);
}

Raster<float> SobelGradient(const Raster<float>& grey)
{
  Raster<float> g;
  SobelGradient(grey, g);
  return g;
}

namespace
{
// The 3x3 Sobel kernels (border pixels replicated) scaled by 1/8: they sum 8 central
// differences of one pixel each, so the result is in grey levels per pixel and an edge's
// integral across it is its contrast. Written out here to fill the interleaved (d/dx, d/dy)
// raster in one pass without temporaries; only the pixels x0..x1, y0..y1 are written (g has
// the grey image's size already).
void SobelRect(const Raster<float>& grey, Raster<float>& g, int x0, int x1, int y0, int y1)
{
  const int w = grey.width, h = grey.height;
  for (int y = y0; y <= y1; ++y)
  {
    const float* up = grey.data.data() + static_cast<std::size_t>(std::max(y - 1, 0)) * w;
    const float* mid = grey.data.data() + static_cast<std::size_t>(y) * w;
    const float* dn = grey.data.data() + static_cast<std::size_t>(std::min(y + 1, h - 1)) * w;
    float* out = g.data.data() + static_cast<std::size_t>(y) * w * 2;
    for (int x = x0; x <= x1; ++x)
    {
      const int l = std::max(x - 1, 0), r = std::min(x + 1, w - 1);
      out[2 * x] = 0.125f * ((up[r] - up[l]) + 2.0f * (mid[r] - mid[l]) + (dn[r] - dn[l]));
      out[2 * x + 1] = 0.125f * ((dn[l] - up[l]) + 2.0f * (dn[x] - up[x]) + (dn[r] - up[r]));
    }
  }
}
} // namespace

void SobelGradient(const Raster<float>& grey, Raster<float>& g)
{
  Reshape(g, grey.width, grey.height, 2, 0.0f);
  SobelRect(grey, g, 0, grey.width - 1, 0, grey.height - 1);
}

std::vector<std::size_t> StrokePixels(const Stroke& stroke, int width, int height, int strokeIndex)
{
  const std::string name = "stroke " + std::to_string(strokeIndex);
  if (stroke.points.empty())
  {
    throw Error(name + " has no points");
  }
  for (std::size_t k = 0; k < stroke.points.size(); ++k)
  {
    const PixelPoint& p = stroke.points[k];
    if (!(p[0] >= -0.5 && p[0] <= width - 0.5 && p[1] >= -0.5 && p[1] <= height - 0.5))
    {
      throw Error(name + ", point " + std::to_string(k) + " (" + std::to_string(p[0]) + ", " +
        std::to_string(p[1]) + ") lies outside the " + std::to_string(width) + " x " +
        std::to_string(height) + " image");
    }
  }
  std::vector<std::size_t> pixels;
  auto mark = [&](double x, double y)
  {
    const int px = std::clamp(static_cast<int>(std::lround(x)), 0, width - 1);
    const int py = std::clamp(static_cast<int>(std::lround(y)), 0, height - 1);
    pixels.push_back(static_cast<std::size_t>(py) * static_cast<std::size_t>(width) +
      static_cast<std::size_t>(px));
  };
  mark(stroke.points[0][0], stroke.points[0][1]);
  for (std::size_t k = 1; k < stroke.points.size(); ++k)
  {
    const PixelPoint& a = stroke.points[k - 1];
    const PixelPoint& b = stroke.points[k];
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    const int samples = static_cast<int>(std::min(std::ceil(2.0 * length), 1e7));
    for (int s = 1; s <= samples; ++s)
    {
      const double t = static_cast<double>(s) / samples;
      mark(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
    }
  }
  std::sort(pixels.begin(), pixels.end());
  pixels.erase(std::unique(pixels.begin(), pixels.end()), pixels.end());
  return pixels;
}

Raster<unsigned char> StrokeMask(const Stroke& stroke, int width, int height, int strokeIndex)
{
  const std::vector<std::size_t> pixels = StrokePixels(stroke, width, height, strokeIndex);
  Raster<unsigned char> mask(width, height, 1, 0);
  for (std::size_t i : pixels)
  {
    mask.data[i] = 1;
  }
  return mask;
}

GeodesicSteps MakeGeodesicSteps(
  const Raster<float>& grey, const Raster<float>& gradient, double gamma)
{
  if (grey.width != gradient.width || grey.height != gradient.height || gradient.channels != 2 ||
    grey.channels != 1 || grey.data.size() != static_cast<std::size_t>(grey.width) * grey.height)
  {
    throw Error("the grey image and its gradient differ in size");
  }
  GeodesicSteps s;
  s.width = grey.width;
  s.height = grey.height;
  s.grey = grey.data.data();
  s.gradient = gradient.data.data();
  s.gamma2 = static_cast<float>(gamma * gamma);
  return s;
}

int GeodesicDistance(const Raster<unsigned char>& mask, const GeodesicSteps& steps,
  Raster<float>& distance, float maximum, GeodesicQueue* queue)
{
  const int w = steps.width, h = steps.height;
  if (mask.width != w || mask.height != h)
  {
    throw Error("the stroke mask and the gradient image differ in size");
  }
  if (w > 65535 || h > 65535)
  {
    throw Error("the image is wider or taller than 65535 pixels");
  }
  GeodesicQueue local;
  GeodesicQueue& q = queue ? *queue : local;
  ResetGeodesicDistance(w, h, distance, q, false);
  std::vector<std::size_t> seeds;
  for (std::size_t i = 0; i < mask.data.size(); ++i)
  {
    if (mask.data[i])
    {
      seeds.push_back(i);
    }
  }
  return GeodesicSweep(w, h, seeds, steps.gamma2, maximum, distance, q,
    [&](StepTile& tile)
    {
      FillTileGrey(tile, steps.grey, w, h);
      FillTileGradient(tile, steps.gradient, w, h);
    });
}

namespace
{
// A pixel's position packed for the flood fill's stack, so that no division recovers it.
inline std::size_t Packed(int x, int y)
{
  return (static_cast<std::size_t>(y) << 32) | static_cast<std::size_t>(x);
}
inline std::size_t PackedIndex(std::size_t i, int w)
{
  return Packed(static_cast<int>(i % static_cast<std::size_t>(w)),
    static_cast<int>(i / static_cast<std::size_t>(w)));
}

// Flood fill from the seeds on the stack (Packed, already marked seen) over the pixels of the
// box {x0, x1, y0, y1} where inside(index) holds, 4- or 8-connected; visit(index) is called once
// per pixel reached, seeds included.
template <typename Inside, typename Visit>
void Flood(int w, const int box[4], std::vector<std::size_t>& stack,
  std::vector<unsigned char>& seen, bool eight, Inside inside, Visit visit)
{
  const std::size_t W = static_cast<std::size_t>(w);
  while (!stack.empty())
  {
    const std::size_t p = stack.back();
    stack.pop_back();
    const int x = static_cast<int>(p & 0xffffffffu), y = static_cast<int>(p >> 32);
    visit(static_cast<std::size_t>(y) * W + static_cast<std::size_t>(x));
    for (int dy = -1; dy <= 1; ++dy)
    {
      const int ny = y + dy;
      if (ny < box[2] || ny > box[3])
      {
        continue;
      }
      for (int dx = -1; dx <= 1; ++dx)
      {
        const int nx = x + dx;
        if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0) || nx < box[0] || nx > box[1])
        {
          continue;
        }
        const std::size_t j = static_cast<std::size_t>(ny) * W + static_cast<std::size_t>(nx);
        if (!seen[j] && inside(j))
        {
          seen[j] = 1;
          stack.push_back(Packed(nx, ny));
        }
      }
    }
  }
}

// Makes v w * h long (zeros when it grows) and zero inside the box {x0, x1, y0, y1}.
template <typename T>
void ClearBox(std::vector<T>& v, int w, int h, const int box[4])
{
  v.resize(static_cast<std::size_t>(w) * static_cast<std::size_t>(h), T());
  for (int y = box[2]; y <= box[3]; ++y)
  {
    std::fill(v.begin() + static_cast<std::ptrdiff_t>(y) * w + box[0],
      v.begin() + static_cast<std::ptrdiff_t>(y) * w + box[1] + 1, T());
  }
}

// Sets label on every pixel of `regions` that `member` rejects but that no 8-connected path of
// rejected pixels joins to the border of member's bounding box (one pixel wider), and that
// `fillable` accepts: the holes of a 4-connected set.
template <typename Member, typename Fillable>
void FillHoles(Raster<int>& regions, const int box[4], Member member, Fillable fillable, int label,
  std::vector<unsigned char>& seen, std::vector<std::size_t>& stack)
{
  const int w = regions.width, h = regions.height;
  const int grown[4] = { std::max(box[0] - 1, 0), std::min(box[1] + 1, w - 1),
    std::max(box[2] - 1, 0), std::min(box[3] + 1, h - 1) };
  ClearBox(seen, w, h, grown);
  auto outside = [&](std::size_t i) { return !member(i); };
  auto index = [&](int x, int y) { return static_cast<std::size_t>(y) * w + x; };
  for (int y = grown[2]; y <= grown[3]; ++y)
  {
    for (int x = grown[0]; x <= grown[1]; ++x)
    {
      if (x != grown[0] && y != grown[2] && x != grown[1] && y != grown[3])
      {
        continue;
      }
      const std::size_t i = index(x, y);
      if (!seen[i] && outside(i))
      {
        seen[i] = 1;
        stack.push_back(Packed(x, y));
        Flood(w, grown, stack, seen, true, outside, [](std::size_t) {});
      }
    }
  }
  for (int y = grown[2]; y <= grown[3]; ++y)
  {
    for (int x = grown[0]; x <= grown[1]; ++x)
    {
      const std::size_t i = index(x, y);
      if (!seen[i] && !member(i) && fillable(i))
      {
        regions.data[i] = label;
      }
    }
  }
}

void GrowBox(int box[4], int x, int y)
{
  box[0] = std::min(box[0], x);
  box[1] = std::max(box[1], x);
  box[2] = std::min(box[2], y);
  box[3] = std::max(box[3], y);
}

// Keeps each label's largest 4-connected part, clearing the others.
void KeepLargestParts(Raster<int>& regions, SegmentationWorkspace& ws)
{
  const int w = regions.width, h = regions.height;
  std::vector<unsigned char>& seen = ws.seen;
  seen.assign(regions.data.size(), 0);
  std::vector<int>& part = ws.part;
  part.assign(regions.data.size(), -1);
  std::vector<std::size_t> sizes;
  std::map<int, int> largest; // label -> part
  std::vector<std::size_t>& stack = ws.stack;
  const int whole[4] = { 0, w - 1, 0, h - 1 };
  for (std::size_t i = 0; i < regions.data.size(); ++i)
  {
    const int label = regions.data[i];
    if (label == 0 || seen[i])
    {
      continue;
    }
    const int id = static_cast<int>(sizes.size());
    sizes.push_back(0);
    seen[i] = 1;
    stack.push_back(PackedIndex(i, w));
    Flood(
      w, whole, stack, seen, false, [&](std::size_t j) { return regions.data[j] == label; },
      [&](std::size_t j)
      {
        part[j] = id;
        ++sizes[static_cast<std::size_t>(id)];
      });
    auto it = largest.find(label);
    if (it == largest.end() || sizes[static_cast<std::size_t>(it->second)] < sizes[id])
    {
      largest[label] = id;
    }
  }
  std::vector<int> keep(sizes.size(), 0);
  for (const auto& l : largest)
  {
    keep[static_cast<std::size_t>(l.second)] = 1;
  }
  for (std::size_t i = 0; i < regions.data.size(); ++i)
  {
    if (regions.data[i] != 0 && !keep[static_cast<std::size_t>(part[i])])
    {
      regions.data[i] = 0;
    }
  }
}

// Closes thin gaps between two regions: an unlabelled pixel with one region on one side and
// another region on the opposite side (along a row, a column or a diagonal), each within
// `width` pixels, joins the nearer one. Pixels beside a single region, or where a region meets
// the background, are left alone.
void CloseGaps(Raster<int>& regions, int width, Raster<int>& before)
{
  const int w = regions.width, h = regions.height;
  before = regions;
  static constexpr int dirs[4][2] = { { 1, 0 }, { 0, 1 }, { 1, 1 }, { 1, -1 } };
  auto at = [&](int x, int y) { return x >= 0 && y >= 0 && x < w && y < h ? before(x, y) : 0; };
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      if (before(x, y) != 0)
      {
        continue;
      }
      int best = 0, bestDistance = 2 * width + 1;
      for (const auto& d : dirs)
      {
        int a = 0, da = 0, b = 0, db = 0;
        for (int k = 1; k <= width && a == 0; ++k)
        {
          a = at(x - k * d[0], y - k * d[1]);
          da = k;
        }
        for (int k = 1; k <= width && b == 0; ++k)
        {
          b = at(x + k * d[0], y + k * d[1]);
          db = k;
        }
        if (a != 0 && b != 0 && a != b && da + db < bestDistance + 1)
        {
          best = da <= db ? a : b;
          bestDistance = da + db;
        }
      }
      if (best != 0)
      {
        regions(x, y) = best;
      }
    }
  }
}
} // namespace

namespace
{
void FinishRegions(const std::vector<std::vector<std::size_t>>& strokePixels,
  const SegmentationOptions& options, Raster<int>& regions, std::vector<int>& strokeRegions,
  SegmentationWorkspace& ws, const int all[4]);

// SegmentRegions with the geodesic distance left to distance(k): it fills ws.distance (+infinity
// beyond tau) and ws.queue.box (the pixels reached) for stroke k, whose pixels are given.
template <typename Distance>
bool SegmentRegionsWith(const std::vector<std::vector<std::size_t>>& strokePixels, int w, int h,
  const SegmentationOptions& options, Raster<int>& regions, std::vector<int>& strokeRegions,
  const std::function<bool(double)>& progress, SegmentationWorkspace& ws, Distance&& distance)
{
  const std::size_t strokeCount = strokePixels.size();
  Reshape(regions, w, h, 1, 0);
  const float tau = static_cast<float>(options.tau);
  // Pixels of each label, kept as pixels change hands.
  std::vector<std::size_t> sizes(strokeCount + 1, 0);
  int all[4] = { w, -1, h, -1 }; // every region's box
  for (std::size_t k = 0; k < strokeCount; ++k)
  {
    distance(k);
    const float* D = ws.distance.data.data();
    // Everything below happens in the box of the pixels reached (every pixel with D <= tau),
    // framed by one pixel so that OpenCV's flood fill can go round the region: -1 where
    // D <= tau, 0 elsewhere.
    const int* reached = ws.queue.box;
    const int x0 = reached[0], y0 = reached[2];
    const int bw = reached[1] - x0 + 3, bh = reached[3] - y0 + 3;
    // (Every value is written: the frame's zeros here, the rest below; no fill first.)
    ws.boxLabels.resize(static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh));
    cv::Mat labels(bh, bw, CV_32S, ws.boxLabels.data());
    std::fill(labels.ptr<int>(0), labels.ptr<int>(0) + bw, 0);
    std::fill(labels.ptr<int>(bh - 1), labels.ptr<int>(bh - 1) + bw, 0);
    for (int y = 1; y < bh - 1; ++y)
    {
      const float* row = D + static_cast<std::size_t>(y0 + y - 1) * w + x0;
      int* out = labels.ptr<int>(y) + 1;
      out[-1] = 0;
      out[bw - 2] = 0;
      for (int x = 0; x < bw - 2; ++x)
      {
        out[x] = -static_cast<int>(row[x] <= tau);
      }
    }
    auto at = [&](std::size_t i) -> int&
    {
      const int x = static_cast<int>(i % static_cast<std::size_t>(w)) - x0 + 1;
      const int y = static_cast<int>(i / static_cast<std::size_t>(w)) - y0 + 1;
      return labels.at<int>(y, x);
    };
    // The 4-connected parts of {D <= tau} the stroke touches, labelled 1, 2, ...; the region is
    // the one holding most of the stroke.
    std::vector<std::size_t> partStrokePixels;
    for (std::size_t i : strokePixels[k])
    {
      int& label = at(i);
      if (label < 0)
      {
        partStrokePixels.push_back(0);
        const int x = static_cast<int>(i % static_cast<std::size_t>(w)) - x0 + 1;
        const int y = static_cast<int>(i / static_cast<std::size_t>(w)) - y0 + 1;
        cv::floodFill(labels, cv::Point(x, y), static_cast<int>(partStrokePixels.size()),
          nullptr, 0, 0, 4);
      }
      ++partStrokePixels[static_cast<std::size_t>(label - 1)];
    }
    const int best = 1 +
      static_cast<int>(std::max_element(partStrokePixels.begin(), partStrokePixels.end()) -
        partStrokePixels.begin());
    // The region's holes, whatever earlier regions hold there (the overlap rule decides
    // below): what an 8-connected flood from the frame through other pixels cannot reach.
    for (int& v : ws.boxLabels)
    {
      v = v == best ? 1 : 0;
    }
    cv::floodFill(labels, cv::Point(0, 0), 2, nullptr, 0, 0, 8);
    // Overlap with each earlier region decides whether the new one covers it there.
    const int label = static_cast<int>(k) + 1;
    // (Unlabelled pixels, the most, are counted apart: a count in memory per pixel would chain
    // every increment to the one before.)
    std::vector<std::size_t> overlap(static_cast<std::size_t>(label), 0);
    for (int y = 1; k > 0 && y < bh - 1; ++y) // before the first region, every label is 0
    {
      const int* mine = labels.ptr<int>(y) + 1;
      const int* old = regions.data.data() + static_cast<std::size_t>(y0 + y - 1) * w + x0;
      for (int x = 0; x < bw - 2; ++x)
      {
        if (old[x] != 0)
        {
          overlap[static_cast<std::size_t>(old[x])] += mine[x] != 2;
        }
      }
    }
    std::vector<unsigned char> covers(static_cast<std::size_t>(label), 1);
    for (std::size_t o = 1; o < covers.size(); ++o)
    {
      covers[o] = static_cast<double>(overlap[o]) >= options.coverFraction * sizes[o];
    }
    std::vector<std::size_t> taken(static_cast<std::size_t>(label), 0);
    std::size_t unlabelled = 0;
    for (int y = 1; y < bh - 1; ++y)
    {
      const int* mine = labels.ptr<int>(y) + 1;
      int* old = regions.data.data() + static_cast<std::size_t>(y0 + y - 1) * w + x0;
      for (int x = 0; x < bw - 2; ++x)
      {
        const std::size_t o = static_cast<std::size_t>(old[x]);
        if (mine[x] != 2 && covers[o])
        {
          old[x] = label;
          if (o == 0)
          {
            ++unlabelled;
          }
          else
          {
            ++taken[o];
          }
        }
      }
    }
    taken[0] = unlabelled;
    for (std::size_t o = 0; o < taken.size(); ++o)
    {
      sizes[o] -= taken[o];
      sizes[static_cast<std::size_t>(label)] += taken[o];
    }
    GrowBox(all, reached[0], reached[2]);
    GrowBox(all, reached[1], reached[3]);
    if (progress && !progress(0.9 * static_cast<double>(k + 1) / strokeCount))
    {
      regions = Raster<int>();
      strokeRegions.clear();
      return false;
    }
  }
  FinishRegions(strokePixels, options, regions, strokeRegions, ws, all);
  if (progress)
  {
    progress(1.0);
  }
  return true;
}
} // namespace

bool SegmentRegions(const std::vector<Stroke>& strokes, const GeodesicSteps& steps,
  const SegmentationOptions& options, Raster<int>& regions, std::vector<int>& strokeRegions,
  const std::function<bool(double)>& progress, SegmentationWorkspace* workspace)
{
  CheckSegmentationOptions(options);
  if (strokes.empty())
  {
    throw Error("no strokes: at least one stroke is needed to segment the image");
  }
  const int w = steps.width, h = steps.height;
  if (w < 1 || h < 1)
  {
    throw Error("the image is empty");
  }
  SegmentationWorkspace local;
  SegmentationWorkspace& ws = workspace ? *workspace : local;
  // Every stroke is checked before any work is done.
  std::vector<std::vector<std::size_t>> strokePixels(strokes.size());
  for (std::size_t k = 0; k < strokes.size(); ++k)
  {
    strokePixels[k] = StrokePixels(strokes[k], w, h, static_cast<int>(k));
  }
  Raster<unsigned char>& mask = ws.mask;
  Reshape(mask, w, h, 1, static_cast<unsigned char>(0));
  const float tau = static_cast<float>(options.tau);
  return SegmentRegionsWith(strokePixels, w, h, options, regions, strokeRegions, progress, ws,
    [&](std::size_t k)
    {
      for (std::size_t i : strokePixels[k])
      {
        mask.data[i] = 1;
      }
      GeodesicDistance(mask, steps, ws.distance, tau, &ws.queue);
      for (std::size_t i : strokePixels[k])
      {
        mask.data[i] = 0;
      }
    });
}

namespace
{
// After every stroke: parts, gaps, holes, labels 1..K and each stroke's label. `all` bounds
// every labelled pixel.
void FinishRegions(const std::vector<std::vector<std::size_t>>& strokePixels,
  const SegmentationOptions& options, Raster<int>& regions, std::vector<int>& strokeRegions,
  SegmentationWorkspace& ws, const int all[4])
{
  const int w = regions.width, h = regions.height;
  const std::size_t strokeCount = strokePixels.size();
  std::vector<std::size_t>& stack = ws.stack;
  if (strokeCount > 1)
  {
    KeepLargestParts(regions, ws);
    CloseGaps(regions, options.gapWidth, ws.before);
    KeepLargestParts(regions, ws); // a gap pixel joined only diagonally is not 4-connected
  }
  if (strokeCount == 1)
  {
    strokeRegions.assign(1, 1); // one region, label 1, its holes filled already
    return;
  }
  std::vector<int> renumber(strokeCount + 1, 0);
  std::vector<std::array<int, 4>> boxes(strokeCount + 1, std::array<int, 4>{ w, -1, h, -1 });
  for (int y = all[2]; y <= all[3]; ++y)
  {
    for (int x = all[0]; x <= all[1]; ++x)
    {
      const int v = regions(x, y);
      if (v != 0)
      {
        renumber[static_cast<std::size_t>(v)] = 1;
        GrowBox(boxes[static_cast<std::size_t>(v)].data(), x, y);
      }
    }
  }
  // Unlabelled holes left inside a region (after covering and gap closing) become that region;
  // labels are renumbered 1..K in stroke order.
  int next = 0;
  for (std::size_t label = 1; label < renumber.size(); ++label)
  {
    if (!renumber[label])
    {
      continue;
    }
    renumber[label] = ++next;
    if (strokeCount > 1)
    {
      const int l = static_cast<int>(label);
      FillHoles(
        regions, boxes[label].data(), [&](std::size_t j) { return regions.data[j] == l; },
        [&](std::size_t j) { return regions.data[j] == 0; }, l, ws.holeSeen, stack);
    }
  }
  for (int y = all[2]; y <= all[3]; ++y)
  {
    for (int x = all[0]; x <= all[1]; ++x)
    {
      int& v = regions(x, y);
      v = renumber[static_cast<std::size_t>(v)];
    }
  }
  strokeRegions.assign(strokeCount, 0);
  for (std::size_t k = 0; k < strokeCount; ++k)
  {
    std::map<int, std::size_t> votes;
    for (std::size_t i : strokePixels[k])
    {
      if (regions.data[i] != 0)
      {
        ++votes[regions.data[i]];
      }
    }
    std::size_t most = 0;
    for (const auto& v : votes)
    {
      if (v.second > most)
      {
        most = v.second;
        strokeRegions[k] = v.first;
      }
    }
  }
}
} // namespace

namespace
{
// The smoothed grey levels around a tile, made the first time the geodesic sweep reaches the
// tile (grey levels 0..255; other ranges are smoothed whole at the start). A tile's step costs
// read the smoothed grey 2 pixels beyond it, which the bilateral filter makes from the grey
// image its radius further out: the filter is applied to that rectangle (cut to the image) from
// the levels around it, the image's border replicated as SmoothGrey replicates it, so every value
// is the one the whole-image pass gives.
class TileSmoothing
{
public:
  // levels: whether every grey level of ws.grey lies in 0..255 (see AllGreyLevels).
  TileSmoothing(const SegmentationOptions& options, SegmentationWorkspace& ws, bool levels)
    : Options(options)
    , Ws(ws)
    , W(ws.grey.width)
    , H(ws.grey.height)
  {
    // Grey levels 0..255 are filtered as whole levels, as SmoothGrey does.
    EightBit = levels;
    if (options.bilateralDiameter <= 0)
    {
      return;
    }
    if (EightBit)
    {
      Weights = detail::MakeBilateralWeights(
        options.bilateralDiameter, options.bilateralSigmaColor, options.bilateralSigmaSpace);
      return;
    }
    // OpenCV's float bilateral filter scales its range table to the values in its view, so a
    // tile would not give the whole image's values: other grey ranges are smoothed at once.
    Reshape(ws.smooth, W, H, 1, 0.0f);
    cv::Mat target = View(ws.smooth);
    cv::bilateralFilter(View(ws.grey), target, options.bilateralDiameter,
      options.bilateralSigmaColor, options.bilateralSigmaSpace, cv::BORDER_REPLICATE);
  }

  // Fills the tile's grey levels and gradient (StepTilePreparer), when the sweep first needs it.
  void operator()(StepTile& tile) const
  {
    const int d = Options.bilateralDiameter;
    if (d <= 0 || !EightBit)
    {
      FillTileGrey(tile, d <= 0 ? Ws.grey.data.data() : Ws.smooth.data.data(), W, H);
      TileSobel(tile);
      return;
    }
    // The tile grown by 2 (what the costs read) and cut to the image, at (ox, oy) in tile.Grey.
    constexpr int S = StepTile::GreyStride;
    const int x0 = std::max(tile.X - 2, 0), y0 = std::max(tile.Y - 2, 0);
    const int x1 = std::min(tile.X - 2 + S, W), y1 = std::min(tile.Y - 2 + S, H);
    const int ox = x0 - (tile.X - 2), oy = y0 - (tile.Y - 2);
    detail::ClampedGreyLevels(
      Ws.grey.data.data(), W, H, x0, y0, x1 - x0, y1 - y0, Weights.radius, tile.Levels);
    float* grey = tile.Grey.data();
    detail::BilateralBlock(Weights, tile.Levels.data(), x1 - x0, y1 - y0, grey + oy * S + ox, S);
    if (x1 - x0 < S || y1 - y0 < S)
    {
      // Positions beyond the image take the value of the nearest pixel inside it.
      for (int j = 0; j < S; ++j)
      {
        const int sj = std::clamp(j, oy, oy + (y1 - y0) - 1);
        for (int i = 0; i < S; ++i)
        {
          const int si = std::clamp(i, ox, ox + (x1 - x0) - 1);
          if (si != i || sj != j)
          {
            grey[j * S + i] = grey[sj * S + si];
          }
        }
      }
    }
    TileSobel(tile);
  }

private:
  const SegmentationOptions& Options;
  SegmentationWorkspace& Ws;
  int W, H;
  bool EightBit = true;
  detail::BilateralWeights Weights;
};
} // namespace

bool SegmentImage(const Raster<float>& image, const std::vector<Stroke>& strokes,
  const SegmentationOptions& options, Raster<int>& regions, std::vector<int>& strokeRegions,
  const std::function<bool(double)>& progress, SegmentationWorkspace* workspace)
{
  CheckSegmentationOptions(options);
  if (image.width < 1 || image.height < 1 || image.data.empty())
  {
    throw Error("the reference image is empty");
  }
  if (image.channels != 1 && image.channels != 3 && image.channels != 4)
  {
    throw Error("the reference image has " + std::to_string(image.channels) +
      " channels; 1, 3 or 4 are expected");
  }
  if (strokes.empty())
  {
    throw Error("no strokes: at least one stroke is needed to segment the image");
  }
  const int w = image.width, h = image.height;
  if (w > 65535 || h > 65535)
  {
    throw Error("the image is wider or taller than 65535 pixels");
  }
  std::vector<std::vector<std::size_t>> strokePixels(strokes.size());
  for (std::size_t k = 0; k < strokes.size(); ++k)
  {
    strokePixels[k] = StrokePixels(strokes[k], w, h, static_cast<int>(k));
  }
  SegmentationWorkspace local;
  SegmentationWorkspace& ws = workspace ? *workspace : local;
  const bool levels = GreyImageLevels(image, ws.grey);
  const TileSmoothing smoothing(options, ws, levels);
  const float gamma2 = static_cast<float>(options.gamma * options.gamma);
  if (progress && !progress(0.2))
  {
    regions = Raster<int>();
    strokeRegions.clear();
    return false;
  }
  const float tau = static_cast<float>(options.tau);
  return SegmentRegionsWith(strokePixels, w, h, options, regions, strokeRegions,
    [&](double f) { return !progress || progress(0.2 + 0.8 * f); }, ws,
    [&](std::size_t k)
    {
      ResetGeodesicDistance(w, h, ws.distance, ws.queue, true);
      GeodesicSweep(w, h, strokePixels[k], gamma2, tau, ws.distance, ws.queue, smoothing);
    });
}

Segmentation SegmentStrokes(const Raster<float>& image, const std::vector<Stroke>& strokes,
  const SegmentationOptions& options, const BoundarySplineOptions& splineOptions,
  const std::function<bool(double)>& progress, SegmentationWorkspace* workspace)
{
  // SegmentImage checks the image, the strokes and the options before any work.
  auto report = [&](double f) { return !progress || progress(f); };
  Segmentation result;
  const bool done = SegmentImage(image, strokes, options, result.regions, result.strokeRegions,
    [&](double f) { return report(0.8 * f); }, workspace);
  if (!done || !report(0.8))
  {
    return {};
  }
  result.boundaries = ExtractLineSingularities(result.regions, splineOptions);
  report(1.0);
  return result;
}

} // namespace tfd
