#include "StrokeSegmentation.h"

#include "Error.h"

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
} // namespace

Raster<float> GreyImage(const Raster<float>& image)
{
  Raster<float> grey;
  GreyImage(image, grey);
  return grey;
}

void GreyImage(const Raster<float>& image, Raster<float>& grey)
{
  Reshape(grey, image.width, image.height, 1, 0.0f);
  const std::size_t n = grey.data.size();
  const std::size_t c = static_cast<std::size_t>(image.channels);
  for (std::size_t i = 0; i < n; ++i)
  {
    const float* p = image.data.data() + i * c;
    grey.data[i] = c >= 3 ? 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2] : p[0];
  }
}

namespace
{
cv::Mat View(const Raster<float>& r)
{
  return cv::Mat(r.height, r.width, CV_32FC(r.channels), const_cast<float*>(r.data.data()));
}
} // namespace

Raster<float> SmoothGrey(const Raster<float>& grey, const SegmentationOptions& options)
{
  Raster<float> out;
  SmoothGrey(grey, options, out);
  return out;
}

void SmoothGrey(const Raster<float>& grey, const SegmentationOptions& options, Raster<float>& out,
  std::vector<unsigned char>* scratch)
{
  if (options.bilateralDiameter <= 0)
  {
    out = grey;
    return;
  }
  Reshape(out, grey.width, grey.height, 1, 0.0f);
  cv::Mat dst = View(out);
  const auto range = std::minmax_element(grey.data.begin(), grey.data.end());
  if (range.first != grey.data.end() && *range.first >= 0.0f && *range.second <= 255.0f)
  {
    // Grey levels 0..255, as images are read: OpenCV's 8-bit bilateral filter is about twice
    // as fast as its float one, and rounding to whole grey levels is far below its sigma.
    std::vector<unsigned char> local;
    std::vector<unsigned char>& bytes = scratch ? *scratch : local;
    const std::size_t n = grey.data.size();
    bytes.resize(2 * n);
    for (std::size_t i = 0; i < n; ++i)
    {
      bytes[i] = static_cast<unsigned char>(grey.data[i] + 0.5f);
    }
    cv::Mat in8(grey.height, grey.width, CV_8U, bytes.data());
    cv::Mat out8(grey.height, grey.width, CV_8U, bytes.data() + n);
    cv::bilateralFilter(in8, out8, options.bilateralDiameter, options.bilateralSigmaColor,
      options.bilateralSigmaSpace, cv::BORDER_REPLICATE);
    for (std::size_t i = 0; i < n; ++i)
    {
      out.data[i] = bytes[n + i];
    }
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

void SobelGradient(const Raster<float>& grey, Raster<float>& g)
{
  // The 3x3 Sobel kernels (border pixels replicated) scaled by 1/8: they sum 8 central
  // differences of one pixel each, so the result is in grey levels per pixel and an edge's
  // integral across it is its contrast. Written out here to fill the interleaved (d/dx, d/dy)
  // raster in one pass without temporaries.
  const int w = grey.width, h = grey.height;
  Reshape(g, w, h, 2, 0.0f);
  for (int y = 0; y < h; ++y)
  {
    const float* up = grey.data.data() + static_cast<std::size_t>(std::max(y - 1, 0)) * w;
    const float* mid = grey.data.data() + static_cast<std::size_t>(y) * w;
    const float* dn = grey.data.data() + static_cast<std::size_t>(std::min(y + 1, h - 1)) * w;
    float* out = g.data.data() + static_cast<std::size_t>(y) * w * 2;
    for (int x = 0; x < w; ++x)
    {
      const int l = std::max(x - 1, 0), r = std::min(x + 1, w - 1);
      out[2 * x] = 0.125f * ((up[r] - up[l]) + 2.0f * (mid[r] - mid[l]) + (dn[r] - dn[l]));
      out[2 * x + 1] = 0.125f * ((dn[l] - up[l]) + 2.0f * (dn[x] - up[x]) + (dn[r] - up[r]));
    }
  }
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

namespace
{
// Step cost of eq. 2 for the straight step d from pixel a to pixel b: the mean Sobel gradient of
// the two pixels along d, but never less than the grey difference across the step, so that no
// path slips diagonally between two pixels of different grey where both gradients happen to lie
// across the step (where three regions meet).
inline float StepCost(const GeodesicSteps& s, std::size_t a, std::size_t b, float dx, float dy)
{
  const float* g = s.gradient;
  const float gx = 0.5f * (g[2 * a] + g[2 * b]);
  const float gy = 0.5f * (g[2 * a + 1] + g[2 * b + 1]);
  const float along = std::max(std::abs(gx * dx + gy * dy), std::abs(s.grey[b] - s.grey[a]));
  return std::sqrt(dx * dx + dy * dy + s.gamma2 * along * along);
}
} // namespace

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
  const float inf = std::numeric_limits<float>::infinity();
  if (distance.width != w || distance.height != h || distance.channels != 1)
  {
    distance = Raster<float>(w, h, 1, inf);
  }
  else
  {
    std::fill(distance.data.begin(), distance.data.end(), inf);
  }
  GeodesicQueue local;
  GeodesicQueue& q = queue ? *queue : local;
  for (auto& bucket : q.buckets)
  {
    bucket.clear();
  }
  q.settled.assign(distance.data.size(), 0);
  if (q.buckets.empty())
  {
    q.buckets.resize(64);
  }
  float* D = distance.data.data();
  const std::size_t W = static_cast<std::size_t>(w);
  // Queued pixels are packed as y << 16 | x: no division to find a pixel's neighbours.
  auto pack = [](int x, int y)
  { return static_cast<std::uint32_t>(y) << 16 | static_cast<std::uint32_t>(x); };
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      if (mask(x, y))
      {
        D[static_cast<std::size_t>(y) * W + x] = 0.0f;
        q.buckets[0].push_back(pack(x, y));
      }
    }
  }
  // Dijkstra over the 8-neighbour graph with a bucket queue of width 1 (Dial's algorithm): every
  // step costs at least 1, so a pixel taken from bucket floor(D) can no longer be improved by
  // anything still queued, and one sweep through the buckets gives the exact graph distance.
  int settled = 0;
  auto relax = [&](std::size_t i, int x, int y, int dx, int dy)
  {
    const std::size_t j = static_cast<std::size_t>(y + dy) * W + static_cast<std::size_t>(x + dx);
    // A step costs at least its length: when that cannot improve D[j], or D[j] is final, the
    // square root is not needed.
    const float lower = D[i] + ((dx != 0 && dy != 0) ? 1.41421356f : 1.0f);
    if (q.settled[j] || lower >= D[j] || lower > maximum)
    {
      return;
    }
    const float v = D[i] + StepCost(steps, i, j, static_cast<float>(dx), static_cast<float>(dy));
    if (v < D[j] && v <= maximum)
    {
      D[j] = v;
      const std::size_t b = static_cast<std::size_t>(v);
      if (b >= q.buckets.size())
      {
        q.buckets.resize(std::max(b + 1, 2 * q.buckets.size()));
      }
      q.buckets[b].push_back(pack(x + dx, y + dy));
    }
  };
  for (std::size_t b = 0; b < q.buckets.size(); ++b)
  {
    for (std::size_t k = 0; k < q.buckets[b].size(); ++k)
    {
      const std::uint32_t p = q.buckets[b][k];
      const int x = static_cast<int>(p & 0xffffu), y = static_cast<int>(p >> 16);
      const std::size_t i = static_cast<std::size_t>(y) * W + static_cast<std::size_t>(x);
      if (q.settled[i])
      {
        continue; // queued more than once; settled at its smallest distance already
      }
      q.settled[i] = 1;
      ++settled;
      for (int dy = -1; dy <= 1; ++dy)
      {
        if (y + dy < 0 || y + dy >= h)
        {
          continue;
        }
        for (int dx = -1; dx <= 1; ++dx)
        {
          if ((dx != 0 || dy != 0) && x + dx >= 0 && x + dx < w)
          {
            relax(i, x, y, dx, dy);
          }
        }
      }
    }
    q.buckets[b].clear();
  }
  return settled;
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
  seen.assign(regions.data.size(), 0);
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
  Reshape(regions, w, h, 1, 0);
  const std::size_t n = regions.data.size();
  const float tau = static_cast<float>(options.tau);
  std::vector<unsigned char>& seen = ws.seen;
  std::vector<std::size_t>& stack = ws.stack;
  std::vector<int>& part = ws.part;
  Raster<unsigned char>& mask = ws.mask;
  Raster<int>& own = ws.own;
  Reshape(mask, w, h, 1, static_cast<unsigned char>(0));
  const int whole[4] = { 0, w - 1, 0, h - 1 };
  for (std::size_t k = 0; k < strokes.size(); ++k)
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
    const std::vector<float>& D = ws.distance.data;
    auto within = [&](std::size_t j) { return D[j] <= tau; };
    // The 4-connected part of {D <= tau} holding most of the stroke.
    seen.assign(n, 0);
    part.resize(n);
    std::vector<std::size_t> partStrokePixels;
    for (std::size_t i : strokePixels[k])
    {
      if (seen[i])
      {
        ++partStrokePixels[static_cast<std::size_t>(part[i])];
        continue;
      }
      const int id = static_cast<int>(partStrokePixels.size());
      partStrokePixels.push_back(1);
      seen[i] = 1;
      stack.push_back(PackedIndex(i, w));
      Flood(w, whole, stack, seen, false, within, [&](std::size_t j) { part[j] = id; });
    }
    const int best =
      static_cast<int>(std::max_element(partStrokePixels.begin(), partStrokePixels.end()) -
        partStrokePixels.begin());
    // The new region, its holes filled whatever earlier regions hold there (the overlap rule
    // decides below).
    Reshape(own, w, h, 1, 0);
    int box[4] = { w, -1, h, -1 };
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const std::size_t i = static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x;
        if (seen[i] && part[i] == best)
        {
          own.data[i] = 1;
          GrowBox(box, x, y);
        }
      }
    }
    FillHoles(
      own, box, [&](std::size_t j) { return own.data[j] == 1; }, [](std::size_t) { return true; },
      1, ws.holeSeen, stack);
    // Overlap with each earlier region decides whether the new one covers it there.
    const int label = static_cast<int>(k) + 1;
    std::vector<std::size_t> earlierSize(static_cast<std::size_t>(label), 0);
    std::vector<std::size_t> overlap(static_cast<std::size_t>(label), 0);
    for (std::size_t i = 0; i < n; ++i)
    {
      const int old = regions.data[i];
      earlierSize[static_cast<std::size_t>(old)] += old != 0;
      overlap[static_cast<std::size_t>(old)] += old != 0 && own.data[i];
    }
    for (std::size_t i = 0; i < n; ++i)
    {
      const std::size_t old = static_cast<std::size_t>(regions.data[i]);
      if (own.data[i] &&
        (old == 0 || static_cast<double>(overlap[old]) >= options.coverFraction * earlierSize[old]))
      {
        regions.data[i] = label;
      }
    }
    if (progress && !progress(0.9 * static_cast<double>(k + 1) / strokes.size()))
    {
      regions = Raster<int>();
      strokeRegions.clear();
      return false;
    }
  }
  if (strokes.size() > 1)
  {
    KeepLargestParts(regions, ws);
    CloseGaps(regions, options.gapWidth, ws.before);
    KeepLargestParts(regions, ws); // a gap pixel joined only diagonally is not 4-connected
  }
  std::vector<int> renumber(strokes.size() + 1, 0);
  std::vector<std::array<int, 4>> boxes(strokes.size() + 1, std::array<int, 4>{ w, -1, h, -1 });
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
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
    if (strokes.size() > 1)
    {
      const int l = static_cast<int>(label);
      FillHoles(
        regions, boxes[label].data(), [&](std::size_t j) { return regions.data[j] == l; },
        [&](std::size_t j) { return regions.data[j] == 0; }, l, ws.holeSeen, stack);
    }
  }
  for (int& v : regions.data)
  {
    v = renumber[static_cast<std::size_t>(v)];
  }
  strokeRegions.assign(strokes.size(), 0);
  for (std::size_t k = 0; k < strokes.size(); ++k)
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
  if (progress)
  {
    progress(1.0);
  }
  return true;
}

Segmentation SegmentStrokes(const Raster<float>& image, const std::vector<Stroke>& strokes,
  const SegmentationOptions& options, const BoundarySplineOptions& splineOptions,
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
  for (std::size_t k = 0; k < strokes.size(); ++k)
  {
    StrokePixels(strokes[k], image.width, image.height, static_cast<int>(k)); // checks only
  }
  auto report = [&](double f) { return !progress || progress(f); };
  SegmentationWorkspace local;
  SegmentationWorkspace& ws = workspace ? *workspace : local;
  Segmentation result;
  GreyImage(image, ws.grey);
  SmoothGrey(ws.grey, options, ws.smooth, &ws.bytes);
  SobelGradient(ws.smooth, ws.gradient);
  const GeodesicSteps steps = MakeGeodesicSteps(ws.smooth, ws.gradient, options.gamma);
  if (!report(0.2))
  {
    return {};
  }
  const bool done = SegmentRegions(
    strokes, steps, options, result.regions, result.strokeRegions,
    [&](double f) { return report(0.2 + 0.6 * f); }, &ws);
  if (!done || !report(0.8))
  {
    return {};
  }
  result.boundaries = ExtractLineSingularities(result.regions, splineOptions);
  report(1.0);
  return result;
}

} // namespace tfd
