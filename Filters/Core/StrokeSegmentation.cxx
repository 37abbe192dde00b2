#include "StrokeSegmentation.h"

#include "Error.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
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

Raster<float> GreyImage(const Raster<float>& image)
{
  Raster<float> grey(image.width, image.height, 1);
  const std::size_t n = grey.data.size();
  const std::size_t c = static_cast<std::size_t>(image.channels);
  for (std::size_t i = 0; i < n; ++i)
  {
    const float* p = image.data.data() + i * c;
    grey.data[i] = c >= 3 ? 0.299f * p[0] + 0.587f * p[1] + 0.114f * p[2] : p[0];
  }
  return grey;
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
  if (options.bilateralDiameter <= 0)
  {
    return grey;
  }
  Raster<float> out(grey.width, grey.height, 1);
  cv::Mat dst = View(out);
  cv::bilateralFilter(View(grey), dst, options.bilateralDiameter, options.bilateralSigmaColor,
    options.bilateralSigmaSpace, cv::BORDER_REPLICATE);
  return out;
}

Raster<float> SobelGradient(const Raster<float>& grey)
{
  // The 3x3 Sobel kernel sums 8 central differences of one pixel each: scale 1/8 gives grey
  // levels per pixel, so an edge's integral across it is its contrast.
  Raster<float> gx(grey.width, grey.height, 1), gy(grey.width, grey.height, 1);
  cv::Mat mx = View(gx), my = View(gy);
  cv::Sobel(View(grey), mx, CV_32F, 1, 0, 3, 1.0 / 8.0, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(View(grey), my, CV_32F, 0, 1, 3, 1.0 / 8.0, 0.0, cv::BORDER_REPLICATE);
  Raster<float> g(grey.width, grey.height, 2);
  for (std::size_t i = 0; i < gx.data.size(); ++i)
  {
    g.data[2 * i] = gx.data[i];
    g.data[2 * i + 1] = gy.data[i];
  }
  return g;
}

Raster<unsigned char> StrokeMask(const Stroke& stroke, int width, int height, int strokeIndex)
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
  Raster<unsigned char> mask(width, height, 1, 0);
  auto mark = [&](double x, double y) {
    const int px = std::clamp(static_cast<int>(std::lround(x)), 0, width - 1);
    const int py = std::clamp(static_cast<int>(std::lround(y)), 0, height - 1);
    mask(px, py) = 1;
  };
  mark(stroke.points[0][0], stroke.points[0][1]);
  for (std::size_t k = 1; k < stroke.points.size(); ++k)
  {
    const PixelPoint& a = stroke.points[k - 1];
    const PixelPoint& b = stroke.points[k];
    const double length = std::hypot(b[0] - a[0], b[1] - a[1]);
    const int samples = static_cast<int>(std::ceil(2.0 * length));
    for (int s = 1; s <= samples; ++s)
    {
      const double t = static_cast<double>(s) / samples;
      mark(a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]));
    }
  }
  return mask;
}

GeodesicSteps MakeGeodesicSteps(const Raster<float>& grey, const Raster<float>& gradient, double gamma)
{
  if (grey.width != gradient.width || grey.height != gradient.height || gradient.channels != 2 ||
    grey.channels != 1)
  {
    throw Error("the grey image and its gradient differ in size");
  }
  GeodesicSteps s;
  s.width = gradient.width;
  s.height = gradient.height;
  const std::size_t n = static_cast<std::size_t>(s.width) * static_cast<std::size_t>(s.height);
  s.right.assign(n, std::numeric_limits<float>::infinity());
  s.down.assign(n, std::numeric_limits<float>::infinity());
  s.downRight.assign(n, std::numeric_limits<float>::infinity());
  s.downLeft.assign(n, std::numeric_limits<float>::infinity());
  const float g2 = static_cast<float>(gamma * gamma);
  const float* g = gradient.data.data();
  const float* I = grey.data.data();
  const int w = s.width;
  // Step cost of eq. 2 for a straight step d: the mean Sobel gradient of its two pixels along d,
  // but never less than the grey difference across the step, so that no path slips diagonally
  // between two pixels of different grey where both gradients happen to lie across the step
  // (where three regions meet).
  auto cost = [&](std::size_t a, std::size_t b, float dx, float dy) {
    const float gx = 0.5f * (g[2 * a] + g[2 * b]);
    const float gy = 0.5f * (g[2 * a + 1] + g[2 * b + 1]);
    const float along = std::max(std::abs(gx * dx + gy * dy), std::abs(I[b] - I[a]));
    return std::sqrt(dx * dx + dy * dy + g2 * along * along);
  };
  for (int y = 0; y < s.height; ++y)
  {
    const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(w);
    for (int x = 0; x + 1 < w; ++x)
    {
      s.right[row + x] = cost(row + x, row + x + 1, 1.0f, 0.0f);
    }
    if (y + 1 == s.height)
    {
      continue;
    }
    const std::size_t next = row + static_cast<std::size_t>(w);
    for (int x = 0; x < w; ++x)
    {
      s.down[row + x] = cost(row + x, next + x, 0.0f, 1.0f);
    }
    for (int x = 0; x + 1 < w; ++x)
    {
      s.downRight[row + x] = cost(row + x, next + x + 1, 1.0f, 1.0f);
    }
    for (int x = 1; x < w; ++x)
    {
      s.downLeft[row + x] = cost(row + x, next + x - 1, -1.0f, 1.0f);
    }
  }
  return s;
}

int GeodesicDistance(
  const Raster<unsigned char>& mask, const GeodesicSteps& steps, Raster<float>& distance)
{
  const int w = steps.width, h = steps.height;
  if (mask.width != w || mask.height != h)
  {
    throw Error("the stroke mask and the gradient image differ in size");
  }
  const float inf = std::numeric_limits<float>::infinity();
  distance = Raster<float>(w, h, 1, inf);
  float* D = distance.data.data();
  for (std::size_t i = 0; i < distance.data.size(); ++i)
  {
    if (mask.data[i])
    {
      D[i] = 0.0f;
    }
  }
  const float* right = steps.right.data();
  const float* down = steps.down.data();
  const float* dr = steps.downRight.data();
  const float* dl = steps.downLeft.data();
  const std::size_t W = static_cast<std::size_t>(w);
  int pairs = 0;
  bool changed = true;
  // Forward scans pull from the row above and the left, backward scans from the row below and
  // the right; the row-to-row part vectorizes, the in-row part is one sequential sweep. Curved
  // paths need several pairs; stop at the first pair that changes nothing.
  while (changed && pairs < 1000)
  {
    changed = false;
    ++pairs;
    for (int y = 0; y < h; ++y)
    {
      float* d = D + y * W;
      int rowChanged = 0;
      if (y > 0)
      {
        const float* u = d - W;
        const std::size_t up = (y - 1) * W;
        for (int x = 0; x < w; ++x)
        {
          float v = u[x] + down[up + x];
          if (x > 0)
          {
            v = std::min(v, u[x - 1] + dr[up + x - 1]);
          }
          if (x + 1 < w)
          {
            v = std::min(v, u[x + 1] + dl[up + x + 1]);
          }
          rowChanged |= v < d[x];
          d[x] = std::min(d[x], v);
        }
      }
      const float* r = right + y * W;
      for (int x = 1; x < w; ++x)
      {
        const float v = d[x - 1] + r[x - 1];
        if (v < d[x])
        {
          d[x] = v;
          rowChanged = 1;
        }
      }
      changed = changed || rowChanged;
    }
    for (int y = h - 1; y >= 0; --y)
    {
      float* d = D + y * W;
      int rowChanged = 0;
      if (y + 1 < h)
      {
        const float* b = d + W;
        const std::size_t here = y * W;
        for (int x = 0; x < w; ++x)
        {
          float v = b[x] + down[here + x];
          if (x + 1 < w)
          {
            v = std::min(v, b[x + 1] + dr[here + x]);
          }
          if (x > 0)
          {
            v = std::min(v, b[x - 1] + dl[here + x]);
          }
          rowChanged |= v < d[x];
          d[x] = std::min(d[x], v);
        }
      }
      const float* r = right + y * W;
      for (int x = w - 2; x >= 0; --x)
      {
        const float v = d[x + 1] + r[x];
        if (v < d[x])
        {
          d[x] = v;
          rowChanged = 1;
        }
      }
      changed = changed || rowChanged;
    }
  }
  return pairs;
}

namespace
{
// Flood fill from seeds over pixels where inside(i) holds, 4- or 8-connected; visit(i) is
// called once per pixel reached (seeds included, which must satisfy inside).
template <typename Inside, typename Visit>
void Flood(int w, int h, std::vector<std::size_t>& stack, std::vector<unsigned char>& seen,
  bool eight, Inside inside, Visit visit)
{
  while (!stack.empty())
  {
    const std::size_t i = stack.back();
    stack.pop_back();
    visit(i);
    const int x = static_cast<int>(i % static_cast<std::size_t>(w));
    const int y = static_cast<int>(i / static_cast<std::size_t>(w));
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        if ((dx == 0 && dy == 0) || (!eight && dx != 0 && dy != 0))
        {
          continue;
        }
        const int nx = x + dx, ny = y + dy;
        if (nx < 0 || ny < 0 || nx >= w || ny >= h)
        {
          continue;
        }
        const std::size_t j = static_cast<std::size_t>(ny) * static_cast<std::size_t>(w) +
          static_cast<std::size_t>(nx);
        if (!seen[j] && inside(j))
        {
          seen[j] = 1;
          stack.push_back(j);
        }
      }
    }
  }
}

// Sets label on every pixel of `regions` that `member` rejects but that no 8-connected path of
// rejected pixels joins to the border of member's bounding box (one pixel wider), and that
// `fillable` accepts: the holes of a 4-connected set.
template <typename Member, typename Fillable>
void FillHoles(Raster<int>& regions, int box[4], Member member, Fillable fillable, int label)
{
  const int w = regions.width, h = regions.height;
  const int x0 = std::max(box[0] - 1, 0), x1 = std::min(box[1] + 1, w - 1);
  const int y0 = std::max(box[2] - 1, 0), y1 = std::min(box[3] + 1, h - 1);
  const int bw = x1 - x0 + 1, bh = y1 - y0 + 1;
  std::vector<unsigned char> seen(static_cast<std::size_t>(bw) * bh, 0);
  std::vector<std::size_t> stack;
  auto global = [&](std::size_t i) {
    return static_cast<std::size_t>(y0 + static_cast<int>(i / bw)) * w +
      static_cast<std::size_t>(x0 + static_cast<int>(i % bw));
  };
  auto outside = [&](std::size_t i) { return !member(global(i)); };
  for (int y = 0; y < bh; ++y)
  {
    for (int x = 0; x < bw; ++x)
    {
      if (x != 0 && y != 0 && x != bw - 1 && y != bh - 1)
      {
        continue;
      }
      const std::size_t i = static_cast<std::size_t>(y) * bw + x;
      if (!seen[i] && outside(i))
      {
        seen[i] = 1;
        stack.push_back(i);
        Flood(bw, bh, stack, seen, true, outside, [](std::size_t) {});
      }
    }
  }
  for (std::size_t i = 0; i < seen.size(); ++i)
  {
    const std::size_t g = global(i);
    if (!seen[i] && !member(g) && fillable(g))
    {
      regions.data[g] = label;
    }
  }
}

void GrowBox(int box[4], std::size_t i, int w)
{
  const int x = static_cast<int>(i % static_cast<std::size_t>(w));
  const int y = static_cast<int>(i / static_cast<std::size_t>(w));
  box[0] = std::min(box[0], x);
  box[1] = std::max(box[1], x);
  box[2] = std::min(box[2], y);
  box[3] = std::max(box[3], y);
}

// Keeps each label's largest 4-connected part, clearing the others.
void KeepLargestParts(Raster<int>& regions)
{
  const int w = regions.width, h = regions.height;
  std::vector<unsigned char> seen(regions.data.size(), 0);
  std::vector<int> part(regions.data.size(), -1);
  std::vector<std::size_t> sizes;
  std::map<int, int> largest; // label -> part
  std::vector<std::size_t> stack;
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
    stack.push_back(i);
    Flood(w, h, stack, seen, false, [&](std::size_t j) { return regions.data[j] == label; },
      [&](std::size_t j) {
        part[j] = id;
        ++sizes[static_cast<std::size_t>(id)];
      });
    auto it = largest.find(label);
    if (it == largest.end() || sizes[static_cast<std::size_t>(it->second)] < sizes[id])
    {
      largest[label] = id;
    }
  }
  for (std::size_t i = 0; i < regions.data.size(); ++i)
  {
    if (regions.data[i] != 0 && largest[regions.data[i]] != part[i])
    {
      regions.data[i] = 0;
    }
  }
}

// Closes thin gaps between two regions: an unlabelled pixel with one region on one side and
// another region on the opposite side (along a row, a column or a diagonal), each within
// `width` pixels, joins the nearer one. Pixels beside a single region, or where a region meets
// the background, are left alone.
void CloseGaps(Raster<int>& regions, int width)
{
  const int w = regions.width, h = regions.height;
  const Raster<int> before = regions;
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
  const std::function<bool(double)>& progress)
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
  // Every stroke is checked before any work is done.
  std::vector<std::vector<std::size_t>> strokePixels(strokes.size());
  for (std::size_t k = 0; k < strokes.size(); ++k)
  {
    const Raster<unsigned char> mask = StrokeMask(strokes[k], w, h, static_cast<int>(k));
    for (std::size_t i = 0; i < mask.data.size(); ++i)
    {
      if (mask.data[i])
      {
        strokePixels[k].push_back(i);
      }
    }
  }
  regions = Raster<int>(w, h, 1, 0);
  const std::size_t n = regions.data.size();
  Raster<float> distance;
  std::vector<unsigned char> seen(n);
  std::vector<std::size_t> stack;
  std::vector<int> part(n);
  for (std::size_t k = 0; k < strokes.size(); ++k)
  {
    Raster<unsigned char> mask(w, h, 1, 0);
    for (std::size_t i : strokePixels[k])
    {
      mask.data[i] = 1;
    }
    GeodesicDistance(mask, steps, distance);
    const float tau = static_cast<float>(options.tau);
    auto within = [&](std::size_t j) { return distance.data[j] <= tau; };
    // The 4-connected part of {D <= tau} holding most of the stroke.
    std::fill(seen.begin(), seen.end(), 0);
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
      stack.push_back(i);
      Flood(w, h, stack, seen, false, within, [&](std::size_t j) { part[j] = id; });
    }
    const int best = static_cast<int>(
      std::max_element(partStrokePixels.begin(), partStrokePixels.end()) - partStrokePixels.begin());
    int box[4] = { w, -1, h, -1 };
    std::vector<std::size_t> pixels;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (seen[i] && part[i] == best)
      {
        pixels.push_back(i);
        GrowBox(box, i, w);
      }
    }
    // Fill its holes, whatever earlier regions hold there (the overlap rule decides below).
    Raster<int> own(w, h, 1, 0);
    for (std::size_t i : pixels)
    {
      own.data[i] = 1;
    }
    FillHoles(own, box, [&](std::size_t j) { return own.data[j] == 1; },
      [](std::size_t) { return true; }, 1);
    // Overlap with each earlier region decides whether the new one covers it there.
    std::map<int, std::size_t> earlierSize, overlap;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (regions.data[i] != 0)
      {
        ++earlierSize[regions.data[i]];
        if (own.data[i])
        {
          ++overlap[regions.data[i]];
        }
      }
    }
    const int label = static_cast<int>(k) + 1;
    for (std::size_t i = 0; i < n; ++i)
    {
      if (!own.data[i])
      {
        continue;
      }
      const int old = regions.data[i];
      if (old == 0 ||
        static_cast<double>(overlap[old]) >= options.coverFraction * earlierSize[old])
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
  KeepLargestParts(regions);
  std::map<int, int> renumber;
  for (int v : regions.data)
  {
    if (v != 0)
    {
      renumber[v] = 0;
    }
  }
  if (renumber.size() > 1)
  {
    CloseGaps(regions, options.gapWidth);
  }
  // Unlabelled holes left inside a region (after covering and gap closing) become that region.
  for (auto& entry : renumber)
  {
    const int label = entry.first;
    int box[4] = { w, -1, h, -1 };
    for (std::size_t i = 0; i < n; ++i)
    {
      if (regions.data[i] == label)
      {
        GrowBox(box, i, w);
      }
    }
    FillHoles(regions, box, [&](std::size_t j) { return regions.data[j] == label; },
      [&](std::size_t j) { return regions.data[j] == 0; }, label);
  }
  int next = 0;
  for (auto& entry : renumber)
  {
    entry.second = ++next;
  }
  for (int& v : regions.data)
  {
    if (v != 0)
    {
      v = renumber[v];
    }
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
  const std::function<bool(double)>& progress)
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
    StrokeMask(strokes[k], image.width, image.height, static_cast<int>(k)); // checks only
  }
  auto report = [&](double f) { return !progress || progress(f); };
  Segmentation result;
  const Raster<float> grey = SmoothGrey(GreyImage(image), options);
  const GeodesicSteps steps = MakeGeodesicSteps(grey, SobelGradient(grey), options.gamma);
  if (!report(0.2))
  {
    return {};
  }
  const bool done = SegmentRegions(strokes, steps, options, result.regions, result.strokeRegions,
    [&](double f) { return report(0.2 + 0.6 * f); });
  if (!done || !report(0.8))
  {
    return {};
  }
  result.boundaries = ExtractLineSingularities(result.regions, splineOptions);
  report(1.0);
  return result;
}

} // namespace tfd
