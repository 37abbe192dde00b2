#include "StrokeFields.h"

#include "Error.h"
#include "GaussianKernels.h"
#include "PointTree.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace tfd
{

namespace
{

// Eq. 4 of a direction, scaled to unit trace; zero for a zero direction.
SymmetricTensor DirectionTensor(double vx, double vy)
{
  const double n = vx * vx + vy * vy;
  if (!(n > 0.0))
  {
    return {};
  }
  return { vx * vx / n, vx * vy / n, vy * vy / n };
}

SymmetricTensor UnitTrace(const SymmetricTensor& t)
{
  const double tr = t.xx + t.yy;
  if (!(tr > 0.0))
  {
    return {};
  }
  return { t.xx / tr, t.xy / tr, t.yy / tr };
}

// Rows [0, height) in parallel (OpenCV's thread pool; the core keeps OpenCV private).
template <typename F>
void ForRows(int begin, int end, F f)
{
  cv::parallel_for_(cv::Range(begin, end), [&](const cv::Range& r) {
    for (int y = r.start; y < r.end; ++y)
    {
      f(y);
    }
  });
}

struct Box
{
  int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max();
  int x1 = -1, y1 = -1; // inclusive
  bool Empty() const { return x1 < x0; }
};

// The bounding box of every label 0..maxLabel (label 0's box is set to the whole image). Rows
// are read as runs of one label, so a box is touched once per run, not once per pixel.
std::vector<Box> LabelBoxes(const Raster<int>& regions, int& maxLabel)
{
  maxLabel = 0;
  int lowest = 0;
  for (int v : regions.data)
  {
    maxLabel = std::max(maxLabel, v);
    lowest = std::min(lowest, v);
  }
  if (lowest < 0)
  {
    throw Error("region labels must be >= 0 (found " + std::to_string(lowest) + ")");
  }
  std::vector<Box> boxes(static_cast<std::size_t>(maxLabel) + 1);
  for (int y = 0; y < regions.height; ++y)
  {
    const int* row = regions.data.data() + static_cast<std::size_t>(y) * regions.width;
    for (int x = 0; x < regions.width;)
    {
      const int v = row[x];
      int end = x + 1;
      while (end < regions.width && row[end] == v)
      {
        ++end;
      }
      Box& b = boxes[static_cast<std::size_t>(v)];
      b.x0 = std::min(b.x0, x);
      b.x1 = std::max(b.x1, end - 1);
      b.y0 = std::min(b.y0, y);
      b.y1 = std::max(b.y1, y);
      x = end;
    }
  }
  boxes[0] = { 0, 0, regions.width - 1, regions.height - 1 };
  return boxes;
}

void CheckLabels(const Raster<int>& regions)
{
  if (regions.width <= 0 || regions.height <= 0 || regions.channels != 1 ||
    regions.data.size() !=
      static_cast<std::size_t>(regions.width) * static_cast<std::size_t>(regions.height))
  {
    throw Error("the region image is empty or not a one-channel raster");
  }
}

// A spline sample a quarter pixel from the next (box frame) and its unit normal.
struct Sample
{
  double x, y, nx, ny;
};
} // namespace

// Scratch memory of the fields, kept by a workspace between calls.
struct StrokeFieldWorkspace::Scratch
{
  std::vector<Sample> samples;
  // The line field's rasters of one region's box: headers over storage that only grows, so
  // boxes of different sizes reuse the same memory.
  std::vector<unsigned char> sourceStorage;
  std::vector<float> distanceStorage, gxStorage, gyStorage;
  cv::Mat source, distance, gx, gy;
  std::vector<float> near2, userDistance;
  std::vector<int> nearest;
  cv::Mat channel, dx, dy;
};

StrokeFieldWorkspace::StrokeFieldWorkspace()
  : scratch(new Scratch)
{
}

StrokeFieldWorkspace::~StrokeFieldWorkspace() = default;

namespace
{
using Scratch = StrokeFieldWorkspace::Scratch;

// A rows x cols matrix over `storage`, grown when too small (never shrunk).
template <typename T>
cv::Mat Header(std::vector<T>& storage, int rows, int cols, int type)
{
  const std::size_t n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  if (storage.size() < n)
  {
    storage.resize(n);
  }
  return cv::Mat(rows, cols, type, storage.data());
}

// Does this spline shape the field of `region` (see the header)?
bool Counts(const LineSingularitySpline& s, int region)
{
  return s.region == region ? s.inwardContinuous : s.outwardContinuous;
}

// The line field of one region inside its box. d_L: the exact Euclidean distance transform
// (OpenCV's precise L2, Felzenszwalb-Huttenlocher) to the pixels the counting splines pass
// through; within Band pixels of a spline, where the pixel staircase would bend the gradient, the
// distance to the spline's own samples instead. Its Sobel gradient gives the direction; where that
// gradient nearly vanishes (on a line, or on a ridge between two lines) the normal of the nearest
// spline sample is used when one is within the band.
constexpr int Band = 6;

bool RegionLineField(const Raster<int>& regions, const std::vector<LineSingularitySpline>& splines,
  int region, Box box, int margin, WeightedTensorRaster& out, Scratch& scratch)
{
  std::vector<const LineSingularitySpline*> lines;
  for (const LineSingularitySpline& s : splines)
  {
    if (Counts(s, region))
    {
      lines.push_back(&s);
    }
  }
  if (lines.empty())
  {
    return false; // zero tensors, zero weights
  }
  const int W = regions.width, H = regions.height;
  box.x0 = std::max(0, box.x0 - margin);
  box.y0 = std::max(0, box.y0 - margin);
  box.x1 = std::min(W - 1, box.x1 + margin);
  box.y1 = std::min(H - 1, box.y1 + margin);
  const int bw = box.x1 - box.x0 + 1, bh = box.y1 - box.y0 + 1;
  const std::size_t bn = static_cast<std::size_t>(bw) * static_cast<std::size_t>(bh);

  // Samples a quarter pixel apart (box frame) and their unit normals.
  std::vector<Sample>& samples = scratch.samples;
  samples.clear();
  cv::Mat& source = scratch.source;
  source = Header(scratch.sourceStorage, bh, bw, CV_8U);
  source.setTo(cv::Scalar(255));
  for (const LineSingularitySpline* s : lines)
  {
    double length = 0.0;
    PixelPoint previous = s->Evaluate(0.0);
    for (int k = 1; k <= 16; ++k)
    {
      const PixelPoint p = s->Evaluate(k / 16.0);
      length += std::hypot(p[0] - previous[0], p[1] - previous[1]);
      previous = p;
    }
    if (!std::isfinite(length))
    {
      throw Error("a spline of region " + std::to_string(s->region) + " is not finite");
    }
    const int count = static_cast<int>(std::min(1e6, std::ceil(4.0 * length))) + 1;
    for (int k = 0; k <= count; ++k)
    {
      const double t = static_cast<double>(k) / count;
      const PixelPoint p = s->Evaluate(t);
      const double x = p[0] - box.x0, y = p[1] - box.y0;
      const int ix = static_cast<int>(std::lround(x)), iy = static_cast<int>(std::lround(y));
      if (ix < -Band || iy < -Band || ix >= bw + Band || iy >= bh + Band)
      {
        continue;
      }
      const PixelPoint v = s->Tangent(t);
      const double norm = std::hypot(v[0], v[1]);
      if (!(norm > 0.0))
      {
        continue; // a degenerate point of the curve has no normal
      }
      samples.push_back({ x, y, -v[1] / norm, v[0] / norm });
      if (ix >= 0 && iy >= 0 && ix < bw && iy < bh)
      {
        source.at<unsigned char>(iy, ix) = 0;
      }
    }
  }
  if (samples.empty())
  {
    return false;
  }
  cv::Mat &distance = scratch.distance, &gx = scratch.gx, &gy = scratch.gy;
  distance = Header(scratch.distanceStorage, bh, bw, CV_32F);
  gx = Header(scratch.gxStorage, bh, bw, CV_32F);
  gy = Header(scratch.gyStorage, bh, bw, CV_32F);
  cv::distanceTransform(source, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
  // The band: distance to the nearest sample, and which sample it is.
  std::vector<float>& near2 = scratch.near2;
  std::vector<int>& nearest = scratch.nearest;
  near2.resize(bn);
  nearest.resize(bn);
  // In bands of rows at once, each band visiting the samples near it in the same order (so a
  // pixel keeps the same nearest sample on a tie as one pass over all samples would).
  constexpr int BandRows = 16;
  const float band2 = static_cast<float>(Band * Band);
  ForRows(0, (bh + BandRows - 1) / BandRows, [&](int chunk) {
    const int r0 = chunk * BandRows, r1 = std::min(bh, r0 + BandRows) - 1;
    std::fill(near2.begin() + static_cast<std::ptrdiff_t>(r0) * bw,
      near2.begin() + static_cast<std::ptrdiff_t>(r1 + 1) * bw,
      std::numeric_limits<float>::infinity());
    std::fill(nearest.begin() + static_cast<std::ptrdiff_t>(r0) * bw,
      nearest.begin() + static_cast<std::ptrdiff_t>(r1 + 1) * bw, -1);
    for (std::size_t i = 0; i < samples.size(); ++i)
    {
      const Sample& q = samples[i];
      const int cy = static_cast<int>(std::lround(q.y));
      if (cy + Band < r0 || cy - Band > r1)
      {
        continue;
      }
      const int cx = static_cast<int>(std::lround(q.x));
      for (int y = std::max(r0, cy - Band); y <= std::min(r1, cy + Band); ++y)
      {
        for (int x = std::max(0, cx - Band); x <= std::min(bw - 1, cx + Band); ++x)
        {
          const float d2 = static_cast<float>((x - q.x) * (x - q.x) + (y - q.y) * (y - q.y));
          const std::size_t at = static_cast<std::size_t>(y) * bw + x;
          if (d2 < near2[at])
          {
            near2[at] = d2;
            nearest[at] = static_cast<int>(i);
          }
        }
      }
    }
    for (int y = r0; y <= r1; ++y)
    {
      float* d = distance.ptr<float>(y);
      const float* b = near2.data() + static_cast<std::size_t>(y) * bw;
      for (int x = 0; x < bw; ++x)
      {
        if (b[x] <= band2)
        {
          d[x] = std::sqrt(b[x]);
        }
      }
    }
  });
  // Scaled so that a unit slope gives a unit gradient.
  cv::Sobel(distance, gx, CV_32F, 1, 0, 3, 0.125, 0.0, cv::BORDER_REPLICATE);
  cv::Sobel(distance, gy, CV_32F, 0, 1, 3, 0.125, 0.0, cv::BORDER_REPLICATE);

  float dmax = 0.0f;
  for (int y = 0; y < bh; ++y)
  {
    const int* labels = regions.data.data() + static_cast<std::size_t>(y + box.y0) * W + box.x0;
    const float* d = distance.ptr<float>(y);
    for (int x = 0; x < bw; ++x)
    {
      if (labels[x] == region)
      {
        dmax = std::max(dmax, d[x]);
      }
    }
  }
  ForRows(0, bh, [&](int y) {
    const std::size_t row = static_cast<std::size_t>(y + box.y0) * W + box.x0;
    const int* labels = regions.data.data() + row;
    const float* d = distance.ptr<float>(y);
    const float* dx = gx.ptr<float>(y);
    const float* dy = gy.ptr<float>(y);
    for (int x = 0; x < bw; ++x)
    {
      if (labels[x] != region)
      {
        continue;
      }
      const std::size_t at = static_cast<std::size_t>(y) * bw + x;
      const double g2 = static_cast<double>(dx[x]) * dx[x] + static_cast<double>(dy[x]) * dy[x];
      if (g2 < 0.25 && nearest[at] >= 0)
      {
        const Sample& q = samples[static_cast<std::size_t>(nearest[at])];
        out.tensors[row + x] = DirectionTensor(q.nx, q.ny);
      }
      else
      {
        out.tensors[row + x] = DirectionTensor(dx[x], dy[x]);
      }
      out.weights[row + x] = dmax > 0.0f ? 1.0 - static_cast<double>(d[x]) / dmax : 1.0;
      out.distances[row + x] = d[x];
    }
  });
  return true;
}

// A stroke resampled at unit spacing along its polyline (its end points kept).
std::vector<PixelPoint> Resample(const Stroke& stroke)
{
  std::vector<PixelPoint> out;
  if (stroke.points.empty())
  {
    return out;
  }
  out.push_back(stroke.points.front());
  double carried = 0.0; // length walked since the last emitted point
  for (std::size_t i = 1; i < stroke.points.size(); ++i)
  {
    const PixelPoint a = stroke.points[i - 1], b = stroke.points[i];
    const double len = std::hypot(b[0] - a[0], b[1] - a[1]);
    if (!std::isfinite(len))
    {
      throw Error("stroke points must be finite");
    }
    double s = 1.0 - carried;
    while (s <= len)
    {
      out.push_back({ a[0] + (b[0] - a[0]) * s / len, a[1] + (b[1] - a[1]) * s / len });
      s += 1.0;
    }
    carried = len - (s - 1.0);
  }
  const PixelPoint last = stroke.points.back();
  if (carried > 1e-9)
  {
    out.push_back(last);
  }
  return out;
}

} // namespace

namespace
{
// Sizes `out` to the label image and gives the zero tensor, zero weight (and an infinite
// distance, when `out` keeps distances) to every pixel whose label's field was not written.
void ClearUnwritten(
  const Raster<int>& regions, const std::vector<unsigned char>& written, WeightedTensorRaster& out)
{
  const int W = regions.width;
  ForRows(0, regions.height, [&](int y) {
    const std::size_t row = static_cast<std::size_t>(y) * W;
    const int* labels = regions.data.data() + row;
    const bool distances = !out.distances.empty();
    for (int x = 0; x < W; ++x)
    {
      if (!written[static_cast<std::size_t>(labels[x])])
      {
        out.tensors[row + x] = {};
        out.weights[row + x] = 0.0;
        if (distances)
        {
          out.distances[row + x] = std::numeric_limits<double>::infinity();
        }
      }
    }
  });
}

void LineField(const Raster<int>& regions, const std::vector<Box>& boxes,
  const std::vector<LineSingularitySpline>& splines, const StrokeFieldOptions& options,
  WeightedTensorRaster& out, Scratch& scratch)
{
  out.width = regions.width;
  out.height = regions.height;
  // Every pixel is written once: by its region's field, or cleared after.
  out.tensors.resize(regions.data.size());
  out.weights.resize(regions.data.size());
  out.distances.resize(regions.data.size());
  std::vector<unsigned char> written(boxes.size(), 0);
  for (std::size_t k = 0; k < boxes.size(); ++k)
  {
    written[k] = !boxes[k].Empty() &&
      RegionLineField(regions, splines, static_cast<int>(k), boxes[k], options.lineMargin, out,
        scratch);
  }
  ClearUnwritten(regions, written, out);
}

// Side of the pixel blocks that share one candidate list in the user field.
constexpr int UserBlock = 16;

void UserField(const Raster<int>& regions, const std::vector<Box>& boxes,
  const std::vector<Stroke>& strokes, const std::vector<int>& strokeRegions,
  const StrokeFieldOptions& options, WeightedTensorRaster& out, Scratch& scratch)
{
  if (strokeRegions.size() != strokes.size())
  {
    throw Error("every stroke needs its region (" + std::to_string(strokes.size()) +
      " strokes, " + std::to_string(strokeRegions.size()) + " regions)");
  }
  if (options.neighbours < 1 || options.tangentOffset < 1 || !(options.basisLength > 0.0))
  {
    throw Error("the user field needs neighbours >= 1, tangent offset >= 1, basis length > 0");
  }
  out.width = regions.width;
  out.height = regions.height;
  out.tensors.resize(regions.data.size());
  out.weights.resize(regions.data.size());
  out.distances.clear();
  const int maxLabel = static_cast<int>(boxes.size()) - 1;
  std::vector<unsigned char> written(boxes.size(), 0);

  // Per region: the resampled stroke points and the tensors T_j of their perpendiculars.
  std::vector<std::vector<PixelPoint>> points(static_cast<std::size_t>(maxLabel) + 1);
  std::vector<std::vector<SymmetricTensor>> tensors(points.size());
  for (std::size_t i = 0; i < strokes.size(); ++i)
  {
    const int r = strokeRegions[i];
    if (r < 1 || r > maxLabel)
    {
      continue; // a stroke whose region is not in the image shapes nothing
    }
    const std::vector<PixelPoint> p = Resample(strokes[i]);
    const int n = static_cast<int>(p.size());
    if (n < 2)
    {
      continue;
    }
    for (int j = 0; j < n; ++j)
    {
      const PixelPoint& a = p[static_cast<std::size_t>(std::min(n - 1, j + options.tangentOffset))];
      const PixelPoint& b = p[static_cast<std::size_t>(std::max(0, j - options.tangentOffset))];
      const double vx = 0.5 * (a[0] - b[0]), vy = 0.5 * (a[1] - b[1]);
      points[static_cast<std::size_t>(r)].push_back(p[static_cast<std::size_t>(j)]);
      tensors[static_cast<std::size_t>(r)].push_back(DirectionTensor(-vy, vx));
    }
  }

  const int W = regions.width;
  const int k = options.neighbours;
  const double invLength = 1.0 / options.basisLength;
  for (int r = 1; r <= maxLabel; ++r)
  {
    const Box box = boxes[static_cast<std::size_t>(r)];
    const std::vector<PixelPoint>& p = points[static_cast<std::size_t>(r)];
    if (box.Empty() || p.empty())
    {
      continue;
    }
    const PointTree tree(p);
    written[static_cast<std::size_t>(r)] = 1;
    const std::vector<SymmetricTensor>& t = tensors[static_cast<std::size_t>(r)];
    const int kk = std::min({ k, static_cast<int>(p.size()), PointTree::MaxNeighbours });
    std::vector<float>& dU = scratch.userDistance;
    dU.assign(static_cast<std::size_t>(box.x1 - box.x0 + 1) * (box.y1 - box.y0 + 1), -1.0f);
    const int bw = box.x1 - box.x0 + 1;
    // Blocks of pixels: one candidate list per block (PointTree::BoxCandidates) holds every
    // pixel's k nearest stroke points, found by scanning that short list.
    const int blockRows = (box.y1 - box.y0) / UserBlock + 1;
    ForRows(0, blockRows, [&](int by) {
      std::vector<int> candidates;
      std::vector<double> cx, cy, e2;
      const int y0 = box.y0 + by * UserBlock, y1 = std::min(box.y1, y0 + UserBlock - 1);
      for (int x0 = box.x0; x0 <= box.x1; x0 += UserBlock)
      {
        const int x1 = std::min(box.x1, x0 + UserBlock - 1);
        // The block's own pixels of the region, and their bounding box.
        int lx0 = x1 + 1, lx1 = x0 - 1, ly0 = y1 + 1, ly1 = y0 - 1;
        for (int y = y0; y <= y1; ++y)
        {
          const int* labels = regions.data.data() + static_cast<std::size_t>(y) * W;
          for (int x = x0; x <= x1; ++x)
          {
            if (labels[x] == r)
            {
              lx0 = std::min(lx0, x);
              lx1 = std::max(lx1, x);
              ly0 = std::min(ly0, y);
              ly1 = std::max(ly1, y);
            }
          }
        }
        if (lx1 < lx0)
        {
          continue;
        }
        tree.BoxCandidates({ static_cast<double>(lx0), static_cast<double>(ly0),
                             static_cast<double>(lx1), static_cast<double>(ly1) },
          kk, candidates);
        // Nearest to the block's centre first: a pixel's scan then meets its own nearest points
        // early and rejects the rest on a well-predicted branch.
        const double mx = 0.5 * (lx0 + lx1), my = 0.5 * (ly0 + ly1);
        std::sort(candidates.begin(), candidates.end(), [&](int a, int b) {
          const PixelPoint &pa = p[static_cast<std::size_t>(a)], &pb = p[static_cast<std::size_t>(b)];
          return (pa[0] - mx) * (pa[0] - mx) + (pa[1] - my) * (pa[1] - my) <
            (pb[0] - mx) * (pb[0] - mx) + (pb[1] - my) * (pb[1] - my);
        });
        cx.resize(candidates.size());
        cy.resize(candidates.size());
        e2.resize(candidates.size());
        for (std::size_t i = 0; i < candidates.size(); ++i)
        {
          cx[i] = p[static_cast<std::size_t>(candidates[i])][0];
          cy[i] = p[static_cast<std::size_t>(candidates[i])][1];
        }
        const int nc = static_cast<int>(candidates.size());
        for (int y = ly0; y <= ly1; ++y)
        {
          const int* labels = regions.data.data() + static_cast<std::size_t>(y) * W;
          for (int x = lx0; x <= lx1; ++x)
          {
            if (labels[x] != r)
            {
              continue;
            }
            // The kk smallest squared distances among the candidates, sorted.
            double d2[PointTree::MaxNeighbours];
            int id[PointTree::MaxNeighbours];
            int count = 0;
            for (int i = 0; i < nc; ++i)
            {
              const double ex = cx[static_cast<std::size_t>(i)] - x;
              const double ey = cy[static_cast<std::size_t>(i)] - y;
              e2[static_cast<std::size_t>(i)] = ex * ex + ey * ey;
            }
            for (int i = 0; i < nc; ++i)
            {
              const double e = e2[static_cast<std::size_t>(i)];
              if (count == kk && !(e < d2[kk - 1]))
              {
                continue;
              }
              int m = count < kk ? count++ : kk - 1;
              while (m > 0 && d2[m - 1] > e)
              {
                d2[m] = d2[m - 1];
                id[m] = id[m - 1];
                --m;
              }
              d2[m] = e;
              id[m] = i;
            }
            const double d0 = std::sqrt(d2[0]);
            // The nearest point's b is exp(0) = 1.
            SymmetricTensor sum = t[static_cast<std::size_t>(candidates[static_cast<std::size_t>(id[0])])];
            double wsum = 1.0;
            for (int m = 1; m < count; ++m)
            {
              // b relative to the nearest point's, which stays finite far from the strokes.
              const double b = std::exp(-(std::sqrt(d2[m]) - d0) * invLength);
              const SymmetricTensor& tj =
                t[static_cast<std::size_t>(candidates[static_cast<std::size_t>(id[m])])];
              sum.xx += b * tj.xx;
              sum.xy += b * tj.xy;
              sum.yy += b * tj.yy;
              wsum += b;
            }
            const std::size_t at = static_cast<std::size_t>(y) * W + x;
            out.tensors[at] = { sum.xx / wsum, sum.xy / wsum, sum.yy / wsum };
            dU[static_cast<std::size_t>(y - box.y0) * bw + (x - box.x0)] = static_cast<float>(d0);
          }
        }
      }
    });
    float dmax = 0.0f;
    for (float d : dU)
    {
      dmax = std::max(dmax, d);
    }
    ForRows(box.y0, box.y1 + 1, [&](int y) {
      const float* d = dU.data() + static_cast<std::size_t>(y - box.y0) * bw - box.x0;
      double* w = out.weights.data() + static_cast<std::size_t>(y) * W;
      for (int x = box.x0; x <= box.x1; ++x)
      {
        if (d[x] >= 0.0f)
        {
          w[x] = dmax > 0.0f ? 1.0 - static_cast<double>(d[x]) / dmax : 1.0;
        }
      }
    });
  }
  ClearUnwritten(regions, written, out);
}


void ColorField(const Raster<float>& image, const StrokeFieldOptions& options,
  WeightedTensorRaster& out, Scratch& scratch)
{
  const int W = image.width, H = image.height, C = image.channels;
  if (W <= 0 || H <= 0 || (C != 1 && C != 3 && C != 4) ||
    image.data.size() != static_cast<std::size_t>(W) * H * C)
  {
    throw Error("the image must be a non-empty raster with 1, 3 or 4 channels");
  }
  if (!(options.colorSigma > 0.0) || options.colorSigma > 100.0)
  {
    throw Error("the colour filter's sigma must be in (0, 100]");
  }
  const int used = C == 1 ? 1 : 3;
  // Rounding leaves derivatives of a flat image at about 1e-7 of its values, not zero: a
  // gradient below 1e-5 of the image's value range (squared for e_1) is no gradient at all.
  // The same pass checks that every value is finite.
  std::vector<float> lows(static_cast<std::size_t>(H), 0.0f), highs(lows.size(), 0.0f);
  std::vector<unsigned char> finite(lows.size(), 1);
  ForRows(0, H, [&](int y) {
    const float* row = image.data.data() + static_cast<std::size_t>(y) * W * C;
    float lo = std::numeric_limits<float>::infinity(), hi = -lo;
    bool ok = true;
    for (int x = 0; x < W; ++x)
    {
      for (int c = 0; c < used; ++c)
      {
        const float v = row[x * C + c];
        ok = ok && std::isfinite(v);
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    }
    lows[static_cast<std::size_t>(y)] = lo;
    highs[static_cast<std::size_t>(y)] = hi;
    finite[static_cast<std::size_t>(y)] = ok;
  });
  if (std::find(finite.begin(), finite.end(), 0) != finite.end())
  {
    throw Error("the image holds NaN or infinite values");
  }
  const float lo = *std::min_element(lows.begin(), lows.end());
  const float hi = *std::max_element(highs.begin(), highs.end());
  const double range = static_cast<double>(hi) - static_cast<double>(lo);
  const double floor = range > 0.0 ? 1e-10 * range * range : std::numeric_limits<double>::infinity();

  // The used channels as one 1- or 3-channel matrix, filtered at once (OpenCV filters every
  // channel of a matrix with the same kernels).
  const cv::Mat all(H, W, CV_32FC(C), const_cast<float*>(image.data.data()));
  cv::Mat channels = all; // a header: scratch.channel never points into the caller's image
  if (C == 4)
  {
    scratch.channel.create(H, W, CV_32FC3);
    const int pairs[] = { 0, 0, 1, 1, 2, 2 };
    cv::mixChannels(&all, 1, &scratch.channel, 1, pairs, 3);
    channels = scratch.channel;
  }
  cv::Mat &dx = scratch.dx, &dy = scratch.dy;
  detail::GaussianGradient(channels, options.colorSigma, dx, dy);
  out.width = W;
  out.height = H;
  out.tensors.resize(static_cast<std::size_t>(W) * H);
  out.weights.resize(out.tensors.size());
  // The structure tensor summed over the channels, e_1 (the major eigenvalue) into the weights
  // first; e_1^max after.
  ForRows(0, H, [&](int y) {
    const float* gx = dx.ptr<float>(y);
    const float* gy = dy.ptr<float>(y);
    for (int x = 0; x < W; ++x)
    {
      double xx = 0.0, xy = 0.0, yy = 0.0;
      for (int c = 0; c < used; ++c)
      {
        const double u = gx[x * used + c], v = gy[x * used + c];
        xx += u * u;
        xy += u * v;
        yy += v * v;
      }
      const std::size_t at = static_cast<std::size_t>(y) * W + x;
      const double e1 = 0.5 * (xx + yy + std::sqrt((xx - yy) * (xx - yy) + 4.0 * xy * xy));
      const bool some = e1 > floor;
      out.weights[at] = some ? e1 : 0.0;
      out.tensors[at] = some ? UnitTrace({ xx, xy, yy }) : SymmetricTensor{};
    }
  });
  double e1max = 0.0;
  for (double w : out.weights)
  {
    e1max = std::max(e1max, w);
  }
  const double scale = e1max > 0.0 ? 1.0 / e1max : 0.0;
  for (double& w : out.weights)
  {
    w = std::min(1.0, w * scale);
  }
}
} // namespace

WeightedTensorRaster LineTensorField(const Raster<int>& regions,
  const std::vector<LineSingularitySpline>& splines, const StrokeFieldOptions& options)
{
  WeightedTensorRaster out;
  StrokeFieldWorkspace workspace;
  CheckLabels(regions);
  int maxLabel = 0;
  LineField(regions, LabelBoxes(regions, maxLabel), splines, options, out, *workspace.scratch);
  return out;
}

WeightedTensorRaster UserTensorField(const Raster<int>& regions,
  const std::vector<Stroke>& strokes, const std::vector<int>& strokeRegions,
  const StrokeFieldOptions& options)
{
  WeightedTensorRaster out;
  StrokeFieldWorkspace workspace;
  CheckLabels(regions);
  int maxLabel = 0;
  UserField(regions, LabelBoxes(regions, maxLabel), strokes, strokeRegions, options, out,
    *workspace.scratch);
  return out;
}

WeightedTensorRaster ColorTensorField(const Raster<float>& image, const StrokeFieldOptions& options)
{
  WeightedTensorRaster out;
  StrokeFieldWorkspace workspace;
  ColorField(image, options, out, *workspace.scratch);
  return out;
}

void CombineTensorFields(const WeightedTensorRaster& line, const WeightedTensorRaster& user,
  const WeightedTensorRaster& color, const StrokeFieldOptions& options, CombinedTensorField& out)
{
  if (!(options.continuityBand >= 0.0))
  {
    throw Error("the continuity band must be >= 0 pixels");
  }
  const std::size_t n = line.tensors.size();
  for (const WeightedTensorRaster* f : { &line, &user, &color })
  {
    if (f->width != line.width || f->height != line.height || f->tensors.size() != n ||
      f->weights.size() != n)
    {
      throw Error("the line, user and colour fields must have the same size");
    }
  }
  out.width = line.width;
  out.height = line.height;
  out.tensors.resize(n);
  const bool fade = options.continuityBand > 0.0 && line.distances.size() == n;
  const double band = options.continuityBand;
  out.lineWeights.resize(n);
  out.userWeights.resize(n);
  out.colorWeights.resize(n);
  ForRows(0, line.height, [&](int y) {
    const std::size_t begin = static_cast<std::size_t>(y) * line.width;
    for (std::size_t k = begin; k < begin + static_cast<std::size_t>(line.width); ++k)
    {
      double f = 1.0;
      if (fade && line.distances[k] < band)
      {
        f = line.distances[k] / band;
        f *= f;
      }
      const double wl = line.weights[k], wu = f * user.weights[k];
      const double wc = f * std::max(color.weights[k] - wl, 0.0);
      out.lineWeights[k] = wl;
      out.userWeights[k] = wu;
      out.colorWeights[k] = wc;
      const double s = wl + wu + wc;
      if (!(s > 0.0))
      {
        out.tensors[k] = {};
        continue;
      }
      const SymmetricTensor &a = line.tensors[k], &b = user.tensors[k], &c = color.tensors[k];
      const SymmetricTensor t{ (wl * a.xx + wu * b.xx + wc * c.xx) / s,
        (wl * a.xy + wu * b.xy + wc * c.xy) / s, (wl * a.yy + wu * b.yy + wc * c.yy) / s };
      out.tensors[k] = TurnQuarter(t);
    }
  });
}

CombinedTensorField CombineTensorFields(const WeightedTensorRaster& line,
  const WeightedTensorRaster& user, const WeightedTensorRaster& color,
  const StrokeFieldOptions& options)
{
  CombinedTensorField out;
  CombineTensorFields(line, user, color, options, out);
  return out;
}

void StrokeTensorField(const Raster<float>& image, const Raster<int>& regions,
  const std::vector<LineSingularitySpline>& splines, const std::vector<Stroke>& strokes,
  const std::vector<int>& strokeRegions, const StrokeFieldOptions& options,
  CombinedTensorField& out, StrokeFieldWorkspace& workspace)
{
  if (image.width != regions.width || image.height != regions.height)
  {
    throw Error("the image (" + std::to_string(image.width) + " x " +
      std::to_string(image.height) + ") and the region image (" + std::to_string(regions.width) +
      " x " + std::to_string(regions.height) + ") differ in size");
  }
  Scratch& scratch = *workspace.scratch;
  CheckLabels(regions);
  int maxLabel = 0;
  const std::vector<Box> boxes = LabelBoxes(regions, maxLabel);
  LineField(regions, boxes, splines, options, workspace.line, scratch);
  UserField(regions, boxes, strokes, strokeRegions, options, workspace.user, scratch);
  ColorField(image, options, workspace.color, scratch);
  CombineTensorFields(workspace.line, workspace.user, workspace.color, options, out);
}

CombinedTensorField StrokeTensorField(const Raster<float>& image, const Raster<int>& regions,
  const std::vector<LineSingularitySpline>& splines, const std::vector<Stroke>& strokes,
  const std::vector<int>& strokeRegions, const StrokeFieldOptions& options)
{
  CombinedTensorField out;
  StrokeFieldWorkspace workspace;
  StrokeTensorField(image, regions, splines, strokes, strokeRegions, options, out, workspace);
  return out;
}

} // namespace tfd
