#include "StrokeSegmentation.h"

#include "Error.h"

#include <opencv2/core.hpp>
#include <opencv2/core/hal/intrin.hpp>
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

namespace
{
// Dijkstra over the 8-neighbour graph with a bucket queue of width 1 (Dial's algorithm): every
// step costs at least 1, so a pixel taken from bucket floor(D) can no longer be improved by
// anything still queued, and one sweep through the buckets gives the exact graph distance.
// Queued pixels are packed as y << 16 | x: no division to find a pixel's neighbours. The seeds
// are in bucket 0 with D = 0; ensure(x, y) is called before a pixel's steps are first read
// (the lazy smoothing of SegmentImage). Pixels beyond `maximum` are never queued. q.box gets the
// bounding box of the pixels reached.
// Queues pixel j (packed position p) at distance v.
inline void Queue(GeodesicQueue& q, float v, std::uint32_t p)
{
  const std::size_t b = static_cast<std::size_t>(v);
  if (b >= q.buckets.size())
  {
    q.buckets.resize(std::max(b + 1, 2 * q.buckets.size()));
  }
  q.buckets[b].push_back({ p, v });
}

// The eight steps from interior pixel i (packed position p, distance d) at once, four lanes at a
// time with OpenCV's portable SIMD: the same arithmetic as StepCost in the same order, so the
// same floats, but no branch per neighbour (whether a step improves is a coin toss for the branch
// predictor on a wave front). Neighbours in the order up-left, up, up-right, left | right,
// down-left, down, down-right.
inline void RelaxInterior(const GeodesicSteps& s, float* D, std::size_t i, std::uint32_t p,
  float d, float maximum, GeodesicQueue& q)
{
  using cv::v_float32x4;
  const std::size_t W = static_cast<std::size_t>(s.width);
  const std::size_t u = i - W, l = i + W;
  const v_float32x4 d0(D[u - 1], D[u], D[u + 1], D[i - 1]);
  const v_float32x4 d1(D[i + 1], D[l - 1], D[l], D[l + 1]);
  const v_float32x4 vd = cv::v_setall_f32(d);
  const v_float32x4 len0(2.0f, 1.0f, 2.0f, 1.0f), len1(1.0f, 2.0f, 1.0f, 2.0f);
  const v_float32x4 root0(1.41421356f, 1.0f, 1.41421356f, 1.0f);
  const v_float32x4 root1(1.0f, 1.41421356f, 1.0f, 1.41421356f);
  // A step costs at least its length: most pixels behind the front are done here.
  if (!cv::v_check_any((vd + root0 < d0) | (vd + root1 < d1)))
  {
    return;
  }
  const float* g = s.gradient;
  const float* grey = s.grey;
  const v_float32x4 half = cv::v_setall_f32(0.5f), g2 = cv::v_setall_f32(s.gamma2);
  const v_float32x4 gxi = cv::v_setall_f32(g[2 * i]), gyi = cv::v_setall_f32(g[2 * i + 1]);
  const v_float32x4 gri = cv::v_setall_f32(grey[i]);
  auto cost = [&](const v_float32x4& gx, const v_float32x4& gy, const v_float32x4& gr,
                const v_float32x4& dx, const v_float32x4& dy, const v_float32x4& len)
  {
    const v_float32x4 mx = half * (gxi + gx), my = half * (gyi + gy);
    const v_float32x4 along = cv::v_max(cv::v_abs(mx * dx + my * dy), cv::v_abs(gr - gri));
    return cv::v_sqrt(len + g2 * along * along);
  };
  const v_float32x4 v0 = vd +
    cost(v_float32x4(g[2 * (u - 1)], g[2 * u], g[2 * (u + 1)], g[2 * (i - 1)]),
      v_float32x4(g[2 * (u - 1) + 1], g[2 * u + 1], g[2 * (u + 1) + 1], g[2 * (i - 1) + 1]),
      v_float32x4(grey[u - 1], grey[u], grey[u + 1], grey[i - 1]),
      v_float32x4(-1.0f, 0.0f, 1.0f, -1.0f), v_float32x4(-1.0f, -1.0f, -1.0f, 0.0f), len0);
  const v_float32x4 v1 = vd +
    cost(v_float32x4(g[2 * (i + 1)], g[2 * (l - 1)], g[2 * l], g[2 * (l + 1)]),
      v_float32x4(g[2 * (i + 1) + 1], g[2 * (l - 1) + 1], g[2 * l + 1], g[2 * (l + 1) + 1]),
      v_float32x4(grey[i + 1], grey[l - 1], grey[l], grey[l + 1]),
      v_float32x4(1.0f, -1.0f, 0.0f, 1.0f), v_float32x4(0.0f, 1.0f, 1.0f, 1.0f), len1);
  const v_float32x4 top = cv::v_setall_f32(maximum);
  int better = cv::v_signmask((v0 < d0) & (v0 <= top)) |
    cv::v_signmask((v1 < d1) & (v1 <= top)) << 4;
  if (better == 0)
  {
    return;
  }
  alignas(16) float v[8];
  cv::v_store_aligned(v, v0);
  cv::v_store_aligned(v + 4, v1);
  const std::ptrdiff_t sw = static_cast<std::ptrdiff_t>(W);
  const std::ptrdiff_t offset[8] = { -sw - 1, -sw, -sw + 1, -1, 1, sw - 1, sw, sw + 1 };
  constexpr std::int32_t row = 1 << 16;
  constexpr std::int32_t packed[8] = { -row - 1, -row, -row + 1, -1, 1, row - 1, row, row + 1 };
  while (better != 0)
  {
    const int k = __builtin_ctz(static_cast<unsigned>(better));
    better &= better - 1;
    D[static_cast<std::ptrdiff_t>(i) + offset[k]] = v[k];
    Queue(q, v[k], static_cast<std::uint32_t>(static_cast<std::int32_t>(p) + packed[k]));
  }
}

template <typename Ensure>
int Sweep(const GeodesicSteps& steps, float* D, float maximum, GeodesicQueue& q, Ensure&& ensure)
{
  const int w = steps.width, h = steps.height;
  const std::size_t W = static_cast<std::size_t>(w);
  int settled = 0;
  const int whole[4] = { 0, w - 1, 0, h - 1 };
  std::copy(whole, whole + 4, q.box); // should anything throw, all is cleared next time
  int box[4] = { w, -1, h, -1 };
  float d = 0.0f;
  std::size_t i = 0;
  int x = 0, y = 0;
  // A step costs at least its length: when that cannot improve D[j] the square root is not
  // needed. A settled neighbour never passes the test (its D is below floor(D[i]) + 1), so a
  // pixel is queued only while it can still improve.
  auto relax = [&](int dx, int dy, float length)
  {
    const std::size_t j = static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) +
      static_cast<std::ptrdiff_t>(dy) * static_cast<std::ptrdiff_t>(W) + dx);
    const float lower = d + length;
    if (lower >= D[j] || lower > maximum)
    {
      return;
    }
    const float v = d + StepCost(steps, i, j, static_cast<float>(dx), static_cast<float>(dy));
    if (v < D[j] && v <= maximum)
    {
      D[j] = v;
      Queue(q, v, static_cast<std::uint32_t>(y + dy) << 16 | static_cast<std::uint32_t>(x + dx));
    }
  };
  constexpr float diagonal = 1.41421356f;
  for (std::size_t b = 0; b < q.buckets.size(); ++b)
  {
    for (std::size_t k = 0; k < q.buckets[b].size(); ++k)
    {
      const GeodesicQueue::Entry e = q.buckets[b][k];
      const std::uint32_t p = e.position;
      x = static_cast<int>(p & 0xffffu);
      y = static_cast<int>(p >> 16);
      i = static_cast<std::size_t>(y) * W + static_cast<std::size_t>(x);
      if (D[i] != e.distance)
      {
        continue; // queued again since at a shorter distance, settled from that entry
      }
      ++settled;
      ensure(x, y);
      box[0] = std::min(box[0], x);
      box[1] = std::max(box[1], x);
      box[2] = std::min(box[2], y);
      box[3] = std::max(box[3], y);
      d = D[i];
      if (x > 0 && y > 0 && x < w - 1 && y < h - 1)
      {
        RelaxInterior(steps, D, i, p, d, maximum, q);
        continue;
      }
      for (int dy = -1; dy <= 1; ++dy)
      {
        for (int dx = -1; dx <= 1; ++dx)
        {
          if ((dx != 0 || dy != 0) && x + dx >= 0 && x + dx < w && y + dy >= 0 && y + dy < h)
          {
            relax(dx, dy, dx != 0 && dy != 0 ? diagonal : 1.0f);
          }
        }
      }
    }
    q.buckets[b].clear();
  }
  std::copy(box, box + 4, q.box);
  return settled;
}

// Makes D the image's size, all +infinity, and the queue empty.
void ResetSweep(int w, int h, Raster<float>& distance, GeodesicQueue& q)
{
  const float inf = std::numeric_limits<float>::infinity();
  if (distance.width != w || distance.height != h || distance.channels != 1)
  {
    distance = Raster<float>(w, h, 1, inf);
  }
  else
  {
    std::fill(distance.data.begin(), distance.data.end(), inf);
  }
  for (auto& bucket : q.buckets)
  {
    bucket.clear();
  }
  if (q.buckets.empty())
  {
    q.buckets.resize(64);
  }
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
  GeodesicQueue local;
  GeodesicQueue& q = queue ? *queue : local;
  ResetSweep(w, h, distance, q);
  float* D = distance.data.data();
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      if (mask(x, y))
      {
        D[static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + x] = 0.0f;
        q.buckets[0].push_back(
          { static_cast<std::uint32_t>(y) << 16 | static_cast<std::uint32_t>(x), 0.0f });
      }
    }
  }
  return Sweep(steps, D, maximum, q, [](int, int) {});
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
    ws.boxLabels.assign(static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh), 0);
    cv::Mat labels(bh, bw, CV_32S, ws.boxLabels.data());
    for (int y = 1; y < bh - 1; ++y)
    {
      const float* row = D + static_cast<std::size_t>(y0 + y - 1) * w + x0;
      int* out = labels.ptr<int>(y) + 1;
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
    std::vector<std::size_t> overlap(static_cast<std::size_t>(label), 0);
    for (int y = 1; y < bh - 1; ++y)
    {
      const int* mine = labels.ptr<int>(y) + 1;
      const int* old = regions.data.data() + static_cast<std::size_t>(y0 + y - 1) * w + x0;
      for (int x = 0; x < bw - 2; ++x)
      {
        overlap[static_cast<std::size_t>(old[x])] += mine[x] != 2;
      }
    }
    overlap[0] = 0;
    for (int y = 1; y < bh - 1; ++y)
    {
      const int* mine = labels.ptr<int>(y) + 1;
      int* old = regions.data.data() + static_cast<std::size_t>(y0 + y - 1) * w + x0;
      for (int x = 0; x < bw - 2; ++x)
      {
        const std::size_t o = static_cast<std::size_t>(old[x]);
        if (mine[x] != 2 &&
          (o == 0 || static_cast<double>(overlap[o]) >= options.coverFraction * sizes[o]))
        {
          old[x] = label;
          --sizes[o];
          ++sizes[static_cast<std::size_t>(label)];
        }
      }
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
// Resizes r to the shape without touching its values when the shape is unchanged: what a lazy
// pass reads it writes first.
template <typename T>
void Resize(Raster<T>& r, int width, int height, int channels)
{
  r.width = width;
  r.height = height;
  r.channels = channels;
  r.data.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
    static_cast<std::size_t>(channels));
}

// The smoothed grey image and its gradient made tile by tile (grey levels 0..255; other ranges
// are smoothed whole at the start), the first time the geodesic sweep reaches a tile: a tile's step costs read the gradient one pixel beyond it, which reads the
// smoothed grey two pixels beyond it, which the bilateral filter makes from the grey image its
// radius further out. OpenCV's filters on a view into a larger image read the real pixels beyond
// the view, so every value is the one the whole-image pass gives.
class LazySmoothing
{
public:
  static constexpr int Shift = 6; // 64 x 64 tiles

  LazySmoothing(const SegmentationOptions& options, SegmentationWorkspace& ws)
    : Options(options)
    , Ws(ws)
    , W(ws.grey.width)
    , H(ws.grey.height)
  {
    Resize(ws.smooth, W, H, 1);
    Resize(ws.gradient, W, H, 2);
    TilesX = ((W - 1) >> Shift) + 1;
    ws.tileReady.assign(static_cast<std::size_t>(TilesX) * (((H - 1) >> Shift) + 1), 0);
    double low = 0.0, high = 0.0;
    cv::minMaxIdx(View(ws.grey), &low, &high);
    // Grey levels 0..255 are filtered as 8-bit values, as SmoothGrey does.
    EightBit = low >= 0.0 && high <= 255.0;
    if (EightBit && options.bilateralDiameter > 0)
    {
      ws.bytes.resize(2 * ws.grey.data.size());
    }
    else if (options.bilateralDiameter > 0)
    {
      // OpenCV's float bilateral filter scales its range table to the values in its view, so a
      // tile would not give the whole image's values: other grey ranges are smoothed at once.
      cv::Mat target = View(ws.smooth);
      cv::bilateralFilter(View(ws.grey), target, options.bilateralDiameter,
        options.bilateralSigmaColor, options.bilateralSigmaSpace, cv::BORDER_REPLICATE);
    }
  }

  void Ensure(int x, int y)
  {
    unsigned char& ready =
      Ws.tileReady[static_cast<std::size_t>(y >> Shift) * TilesX + (x >> Shift)];
    if (!ready)
    {
      Prepare(x >> Shift, y >> Shift);
      ready = 1;
    }
  }

private:
  // The box {x0, x1, y0, y1} of the tile grown by g pixels, within the image.
  cv::Rect Grown(int tx, int ty, int g) const
  {
    const int x0 = std::max((tx << Shift) - g, 0), y0 = std::max((ty << Shift) - g, 0);
    const int x1 = std::min(((tx + 1) << Shift) - 1 + g, W - 1);
    const int y1 = std::min(((ty + 1) << Shift) - 1 + g, H - 1);
    return cv::Rect(x0, y0, x1 - x0 + 1, y1 - y0 + 1);
  }

  void Prepare(int tx, int ty)
  {
    const cv::Rect smooth = Grown(tx, ty, 2);
    const int d = Options.bilateralDiameter;
    const std::vector<float>& grey = Ws.grey.data;
    std::vector<float>& out = Ws.smooth.data;
    auto rows = [&](const cv::Rect& r, auto f)
    {
      for (int y = r.y; y < r.y + r.height; ++y)
      {
        const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(W);
        for (std::size_t i = row + r.x; i < row + r.x + r.width; ++i)
        {
          f(i);
        }
      }
    };
    if (d <= 0)
    {
      rows(smooth, [&](std::size_t i) { out[i] = grey[i]; });
    }
    else if (EightBit)
    {
      const std::size_t n = grey.size();
      unsigned char* bytes = Ws.bytes.data();
      rows(Grown(tx, ty, 2 + d / 2),
        [&](std::size_t i) { bytes[i] = static_cast<unsigned char>(grey[i] + 0.5f); });
      cv::Mat in8(H, W, CV_8U, bytes);
      cv::Mat out8(H, W, CV_8U, bytes + n);
      cv::Mat target = out8(smooth);
      cv::bilateralFilter(in8(smooth), target, d, Options.bilateralSigmaColor,
        Options.bilateralSigmaSpace, cv::BORDER_REPLICATE);
      rows(smooth, [&](std::size_t i) { out[i] = bytes[n + i]; });
    }
    const cv::Rect g = Grown(tx, ty, 1);
    SobelRect(Ws.smooth, Ws.gradient, g.x, g.x + g.width - 1, g.y, g.y + g.height - 1);
  }

  const SegmentationOptions& Options;
  SegmentationWorkspace& Ws;
  int W, H, TilesX = 0;
  bool EightBit = true;
};

// Makes D +infinity again after a sweep that reached only q.box.
void ClearSweep(int w, int h, Raster<float>& distance, GeodesicQueue& q)
{
  if (distance.width != w || distance.height != h || distance.channels != 1 ||
    q.buckets.empty())
  {
    ResetSweep(w, h, distance, q);
    return;
  }
  for (auto& bucket : q.buckets)
  {
    bucket.clear();
  }
  const float inf = std::numeric_limits<float>::infinity();
  for (int y = q.box[2]; y <= q.box[3]; ++y)
  {
    const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(y) * w;
    std::fill(distance.data.begin() + row + q.box[0], distance.data.begin() + row + q.box[1] + 1,
      inf);
  }
}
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
  GreyImage(image, ws.grey);
  LazySmoothing lazy(options, ws);
  // The steps read ws.smooth and ws.gradient, filled where the sweep goes.
  GeodesicSteps steps;
  steps.width = w;
  steps.height = h;
  steps.grey = ws.smooth.data.data();
  steps.gradient = ws.gradient.data.data();
  steps.gamma2 = static_cast<float>(options.gamma * options.gamma);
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
      ClearSweep(w, h, ws.distance, ws.queue);
      float* D = ws.distance.data.data();
      for (std::size_t i : strokePixels[k])
      {
        D[i] = 0.0f;
        ws.queue.buckets[0].push_back(
          { static_cast<std::uint32_t>(i / w) << 16 | static_cast<std::uint32_t>(i % w), 0.0f });
      }
      Sweep(steps, D, tau, ws.queue, [&](int x, int y) { lazy.Ensure(x, y); });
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
