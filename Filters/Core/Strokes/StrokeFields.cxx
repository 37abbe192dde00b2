#include "StrokeFields.h"

#include "detail/BandWindows.h"
#include "DistanceTransform.h"
#include "Error.h"
#include "Parallel.h"
#include "detail/FieldCombination.h"
#include "detail/GaussianKernels.h"
#include "detail/LineGradient.h"
#include "detail/NearestLanes.h"
#include "PointTree.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <type_traits>

namespace tfd
{

namespace
{

using detail::DirectionTensor;
using detail::Falling;
using detail::FallingScale;
using detail::UnitTrace;

// Rows (or stripes, or bands) [begin, end) in parallel, f(i) for each.
template <typename F>
void ForRows(int begin, int end, F f)
{
  ParallelForEach(begin, end, [&f](std::int64_t i) { f(static_cast<int>(i)); });
}

struct Box
{
  int x0 = std::numeric_limits<int>::max(), y0 = std::numeric_limits<int>::max();
  int x1 = -1, y1 = -1; // inclusive
  bool Empty() const { return x1 < x0; }
};

// The bounding box of every label 0..maxLabel (label 0's box is set to the whole image). Rows
// are read as runs of one label, so a box is touched once per run, not once per pixel. A few
// stripes of rows (at most four, so that an image of very many labels holds few copies of their
// boxes) find their own boxes in parallel, merged at the end.
std::vector<Box> LabelBoxes(const Raster<int>& regions, int& maxLabel)
{
  const int W = regions.width, H = regions.height;
  const int stripes = std::max(1, std::min({ 4, ParallelConcurrency(), H }));
  std::vector<std::vector<Box>> found(static_cast<std::size_t>(stripes));
  // A label is at most the number of pixels (labels are 1..K for K regions); one outside
  // [0, W H] is kept per stripe and reported after the stripes.
  const long long largest = static_cast<long long>(W) * H;
  std::vector<int> wrong(found.size(), 0);
  ForRows(0, stripes, [&](int k) {
    std::vector<Box>& boxes = found[static_cast<std::size_t>(k)];
    int bad = 0;
    for (int y = k * H / stripes; y < (k + 1) * H / stripes; ++y)
    {
      const int* row = regions.data.data() + static_cast<std::size_t>(y) * W;
      for (int x = 0; x < W;)
      {
        const int v = row[x];
        int end = x + 1;
        while (end < W && row[end] == v)
        {
          ++end;
        }
        if (v < 0 || v > largest)
        {
          bad = v;
        }
        else
        {
          if (static_cast<std::size_t>(v) >= boxes.size())
          {
            boxes.resize(static_cast<std::size_t>(v) + 1);
          }
          Box& b = boxes[static_cast<std::size_t>(v)];
          b.x0 = std::min(b.x0, x);
          b.x1 = std::max(b.x1, end - 1);
          b.y0 = std::min(b.y0, y);
          b.y1 = std::max(b.y1, y);
        }
        x = end;
      }
    }
    wrong[static_cast<std::size_t>(k)] = bad;
  });
  for (const int v : wrong)
  {
    if (v != 0)
    {
      throw Error("region labels must be >= 0 and at most the number of pixels (found " +
        std::to_string(v) + ")");
    }
  }
  std::size_t labels = 1;
  for (const std::vector<Box>& f : found)
  {
    labels = std::max(labels, f.size());
  }
  std::vector<Box> boxes(labels);
  for (const std::vector<Box>& f : found)
  {
    for (std::size_t v = 0; v < f.size(); ++v)
    {
      Box& b = boxes[v];
      b.x0 = std::min(b.x0, f[v].x0);
      b.x1 = std::max(b.x1, f[v].x1);
      b.y0 = std::min(b.y0, f[v].y0);
      b.y1 = std::max(b.y1, f[v].y1);
    }
  }
  maxLabel = static_cast<int>(labels) - 1;
  boxes[0] = { 0, 0, W - 1, H - 1 };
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

// v grown to at least n elements (never shrunk, so buffers of different boxes share memory).
template <typename T>
T* Grow(std::vector<T>& v, std::size_t n)
{
  if (v.size() < n)
  {
    v.resize(n);
  }
  return v.data();
}

// A spline sample a quarter pixel from the next (box frame) and its unit normal.
struct Sample
{
  float x, y, nx, ny;
  int ix, iy; // the pixel it falls in
};
static_assert(sizeof(Sample) % sizeof(float) == 0, "LineGradient.h reads the normals in place");
} // namespace

// Scratch memory of the fields, kept by a workspace between calls. The three fields are kept
// per pixel in single precision (what they are computed in) and turned into doubles only where
// a result is written: by the combination, or by the single-field functions.
struct StrokeFieldWorkspace::Scratch
{
  // The line field of one region's box at a time.
  std::vector<Sample> samples;
  std::vector<unsigned char> source;
  std::vector<float> distance, near2, rowMax;
  std::vector<int> nearest;
  // Whole-image rasters, written at the pixels of the labels that have the field.
  std::vector<float> lineDistance;    // d_L
  std::vector<float> lineDirection;   // 2 per pixel: the direction T_L is eq. 4 of
  std::vector<float> userField; // 4 per pixel: T_U (xx, xy, yy) and d_U
  std::vector<float> structure;       // 4 per pixel: the colour structure tensor and its e_1
  std::vector<float> integrated;      // the same averaged (its fourth: the confidence)
  // Per label: whether the line (user) field exists there, and d_L^max (d_U^max).
  std::vector<unsigned char> lineHas, userHas;
  std::vector<float> lineMax, userMax;
  std::vector<double> lineScale, userScale; // 1 / d_L^max, 1 / d_U^max
  std::vector<PointTree::Neighbours> corners;
  std::vector<float> blockMax;
  // Colour: 1 / e_1^max, and the e_1 below which there is no gradient.
  double colorScale = 0.0, colorFloor = 0.0;
  cv::Mat channel;
  std::vector<cv::Mat> bandDx, bandDy;
};

StrokeFieldWorkspace::StrokeFieldWorkspace()
  : scratch(new Scratch)
{
}

StrokeFieldWorkspace::~StrokeFieldWorkspace() = default;

namespace
{
using Scratch = StrokeFieldWorkspace::Scratch;

// Does this spline shape the field of `region` (see the header)?
bool Counts(const LineSingularitySpline& s, int region)
{
  return s.region == region ? s.inwardContinuous : s.outwardContinuous;
}

// The line field of one region inside its box, into the scratch's whole-image rasters. d_L: the
// exact Euclidean distance transform to the pixels the counting splines pass through; within
// Band pixels of a spline, where the pixel staircase would bend the gradient, the distance to the
// spline's own samples instead. Its Sobel gradient gives the direction; where that gradient
// nearly vanishes (on a line, or on a ridge between two lines) the normal of the nearest spline
// sample is used when one is within the band.
constexpr int Band = 6;

bool RegionLineField(const Raster<int>& regions, const std::vector<LineSingularitySpline>& splines,
  int region, Box box, int margin, Scratch& scratch)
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

  // Samples a quarter pixel apart (box frame) and their unit normals; the pixels they fall in
  // are the distance transform's sources.
  std::vector<Sample>& samples = scratch.samples;
  samples.clear();
  unsigned char* source = Grow(scratch.source, bn);
  std::fill(source, source + bn, 0);
  bool sources = false;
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
      samples.push_back({ static_cast<float>(x), static_cast<float>(y),
        static_cast<float>(-v[1] / norm), static_cast<float>(v[0] / norm), ix, iy });
      if (ix >= 0 && iy >= 0 && ix < bw && iy < bh)
      {
        source[static_cast<std::size_t>(iy) * bw + ix] = 1;
        sources = true;
      }
    }
  }
  // No line pixel in the box: every sample lies outside it, farther than the margin from the
  // region's pixels, so beyond the band too; nothing shapes this region.
  if (!sources)
  {
    return false;
  }
  // d_L: the exact Euclidean distance transform of the sources (DistanceTransform.h), its
  // column pass here and its row pass band by band below, each band's rows then still in cache
  // for the sub-pixel band.
  float* distance = Grow(scratch.distance, bn);
  detail::ColumnDistances(source, bw, bh, distance);
  // The band: distance to the nearest sample, and which sample it is (nearest is set where
  // near2 is finite, which is where a sample's square reached).
  float* near2 = Grow(scratch.near2, bn);
  int* nearest = Grow(scratch.nearest, bn);
  // In bands of rows at once: the distance transform's row pass, then the windows of the
  // samples near the band, visited in the same order in every band (so a pixel keeps the same
  // nearest sample on a tie as one pass over all samples would), then the band's square roots.
  constexpr int BandRows = 16;
  const float band2 = static_cast<float>(Band * Band);
  ForRows(0, (bh + BandRows - 1) / BandRows, [&](int chunk) {
    const int r0 = chunk * BandRows, r1 = std::min(bh, r0 + BandRows) - 1;
    thread_local detail::RowBuffers envelope;
    detail::RowDistances(distance, bw, r0, r1 + 1, envelope);
    std::fill(near2 + static_cast<std::ptrdiff_t>(r0) * bw,
      near2 + static_cast<std::ptrdiff_t>(r1 + 1) * bw, std::numeric_limits<float>::infinity());
    for (std::size_t i = 0; i < samples.size(); ++i)
    {
      const Sample& q = samples[i];
      const int cy = q.iy;
      if (cy + Band < r0 || cy - Band > r1)
      {
        continue;
      }
      const int cx = q.ix;
      detail::BandWindow(q.x, q.y, std::max(0, cx - Band), std::min(bw - 1, cx + Band),
        std::max(r0, cy - Band), std::min(r1, cy + Band), static_cast<int>(i), bw, near2, nearest);
    }
    for (int y = r0; y <= r1; ++y)
    {
      float* d = distance + static_cast<std::size_t>(y) * bw;
      const float* b = near2 + static_cast<std::size_t>(y) * bw;
      for (int x = 0; x < bw; ++x)
      {
        // The root of a value beyond the band (+inf there) is computed and thrown away: the
        // loop then has no branch.
        const float root = std::sqrt(b[x]);
        d[x] = b[x] <= band2 ? root : d[x];
      }
    }
  });
  // The region's pixels: d_L, the direction (the 3x3 Sobel gradient of d_L, replicated at the
  // box's edges, scaled so that a unit slope gives a unit gradient; or the nearest sample's
  // normal), and the largest d_L of each row.
  float* rowMax = Grow(scratch.rowMax, static_cast<std::size_t>(bh));
  ForRows(0, bh, [&](int y) {
    const std::size_t row = static_cast<std::size_t>(y + box.y0) * W + box.x0;
    detail::LineRow r;
    r.labels = regions.data.data() + row;
    r.region = region;
    r.d = distance + static_cast<std::size_t>(y) * bw;
    r.up = y > 0 ? r.d - bw : r.d;
    r.down = y < bh - 1 ? r.d + bw : r.d;
    r.near2 = near2 + static_cast<std::size_t>(y) * bw;
    r.nearest = nearest + static_cast<std::size_t>(y) * bw;
    r.normals = &samples.data()->nx;
    r.normalStride = static_cast<int>(sizeof(Sample) / sizeof(float));
    r.width = bw;
    r.distance = scratch.lineDistance.data() + row;
    r.direction = scratch.lineDirection.data() + 2 * row;
    rowMax[y] = detail::LineRowPixels(r);
  });
  const float dmax = *std::max_element(rowMax, rowMax + bh);
  scratch.lineMax[static_cast<std::size_t>(region)] = dmax;
  scratch.lineScale[static_cast<std::size_t>(region)] = FallingScale(dmax);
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


// Every region's line field into the scratch (lineHas, lineMax per label).
void LineStage(const Raster<int>& regions, const std::vector<Box>& boxes,
  const std::vector<LineSingularitySpline>& splines, const StrokeFieldOptions& options,
  Scratch& scratch)
{
  const std::size_t n = regions.data.size();
  Grow(scratch.lineDistance, n);
  Grow(scratch.lineDirection, 2 * n);
  scratch.lineHas.assign(boxes.size(), 0);
  scratch.lineMax.assign(boxes.size(), 0.0f);
  scratch.lineScale.assign(boxes.size(), 0.0);
  for (std::size_t k = 0; k < boxes.size(); ++k)
  {
    scratch.lineHas[k] = !boxes[k].Empty() &&
      RegionLineField(regions, splines, static_cast<int>(k), boxes[k], options.lineMargin, scratch);
  }
}

// Pixel `at` of label l: T_L, w_L = 1 - d_L / d_L^max and d_L (zero, zero and infinity where the
// label has no line field), from the pieces the combination takes them with
// (FieldCombination.h), so LineTensorField gives the combination's values.
inline void LineAt(const Scratch& s, int l, std::size_t at, SymmetricTensor& t, double& w, double& d)
{
  if (!s.lineHas[static_cast<std::size_t>(l)])
  {
    t = {};
    w = 0.0;
    d = std::numeric_limits<double>::infinity();
    return;
  }
  d = s.lineDistance[at];
  w = Falling(d, s.lineMax[static_cast<std::size_t>(l)], s.lineScale[static_cast<std::size_t>(l)]);
  t = DirectionTensor(s.lineDirection[2 * at], s.lineDirection[2 * at + 1]);
}

// w_U = 1 - d_U / d_U^max of a pixel of label l that has a user field.
inline double UserWeight(const Scratch& s, int l, float d)
{
  return Falling(d, s.userMax[static_cast<std::size_t>(l)], s.userScale[static_cast<std::size_t>(l)]);
}

// Side of the pixel blocks that share one candidate list in the user field.
constexpr int UserBlock = 32;

// The user field (eq. 5) of every region with strokes: sink(at, T_U, d_U) for each of its
// pixels; userHas and userMax per label into the scratch. With Exact the k nearest points are
// the exact ones (squared distances in double precision) and b and the sum are evaluated in
// double precision, so a field whose T_j are all the same is that T_j to double rounding.
// Without it (for the combination) the five nearest, b and the sum are evaluated in float
// lanes (NearestLanes.h), to a relative error of about 1e-7.
template <bool Exact, typename Sink>
void UserStage(const Raster<int>& regions, const std::vector<Box>& boxes,
  const std::vector<Stroke>& strokes, const std::vector<int>& strokeRegions,
  const StrokeFieldOptions& options, Scratch& scratch, Sink sink)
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
  const int maxLabel = static_cast<int>(boxes.size()) - 1;
  scratch.userHas.assign(boxes.size(), 0);
  scratch.userMax.assign(boxes.size(), 0.0f);
  scratch.userScale.assign(boxes.size(), 0.0);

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
  const float invLengthF = static_cast<float>(invLength);
  for (int r = 1; r <= maxLabel; ++r)
  {
    const Box box = boxes[static_cast<std::size_t>(r)];
    const std::vector<PixelPoint>& p = points[static_cast<std::size_t>(r)];
    if (box.Empty() || p.empty())
    {
      continue;
    }
    const PointTree tree(p);
    const std::vector<SymmetricTensor>& t = tensors[static_cast<std::size_t>(r)];
    const int kk = std::min({ k, static_cast<int>(p.size()), PointTree::MaxNeighbours });
    // Blocks of pixels on a grid over the region's box: one candidate list per block
    // (PointTree::BoxCandidates) holds every pixel's k nearest stroke points, found by scanning
    // that short list. The k nearest of each grid corner are found once, for the four blocks
    // that meet there.
    const int bw = box.x1 - box.x0 + 1, bh = box.y1 - box.y0 + 1;
    const int nbx = (bw + UserBlock - 1) / UserBlock, nby = (bh + UserBlock - 1) / UserBlock;
    const auto cornerX = [&](int i) { return static_cast<double>(std::min(box.x0 + i * UserBlock, box.x1)); };
    const auto cornerY = [&](int j) { return static_cast<double>(std::min(box.y0 + j * UserBlock, box.y1)); };
    std::vector<PointTree::Neighbours>& corners = scratch.corners;
    corners.resize(static_cast<std::size_t>(nbx + 1) * static_cast<std::size_t>(nby + 1));
    ForRows(0, nby + 1, [&](int j) {
      for (int i = 0; i <= nbx; ++i)
      {
        tree.CornerQuery({ cornerX(i), cornerY(j) }, kk,
          corners[static_cast<std::size_t>(j) * (nbx + 1) + i]);
      }
    });
    float* blockMax = Grow(scratch.blockMax, static_cast<std::size_t>(nby));
    ForRows(0, nby, [&](int by) {
      std::vector<int> candidates;
      std::vector<double> cx, cy, e2;
      std::vector<float> fx, fy2;
      std::vector<float> ft; // the candidates' T_j in float, for NearestLanes.h
      float m = 0.0f;
      const int y0 = box.y0 + by * UserBlock, y1 = std::min(box.y1, y0 + UserBlock - 1);
      for (int bx = 0; bx < nbx; ++bx)
      {
        const int x0 = box.x0 + bx * UserBlock, x1 = std::min(box.x1, x0 + UserBlock - 1);
        // The bounding box of the block's own pixels of the region: each row's first and last,
        // searched from either end (a row inside the region stops at once).
        int lx0 = x1 + 1, lx1 = x0 - 1, ly0 = y1 + 1, ly1 = y0 - 1;
        for (int y = y0; y <= y1; ++y)
        {
          const int* labels = regions.data.data() + static_cast<std::size_t>(y) * W;
          int a = x0;
          while (a <= x1 && labels[a] != r)
          {
            ++a;
          }
          if (a > x1)
          {
            continue;
          }
          int b = x1;
          while (labels[b] != r)
          {
            --b;
          }
          lx0 = std::min(lx0, a);
          lx1 = std::max(lx1, b);
          ly0 = std::min(ly0, y);
          ly1 = y;
        }
        if (lx1 < lx0)
        {
          continue;
        }
        const std::size_t c = static_cast<std::size_t>(by) * (nbx + 1) + bx;
        const PointTree::Neighbours* const four[4] = { &corners[c], &corners[c + 1],
          &corners[c + nbx + 1], &corners[c + nbx + 2] };
        tree.BoxCandidates({ cornerX(bx), cornerY(by), cornerX(bx + 1), cornerY(by + 1) }, kk,
          four, candidates);
        // Nearest to the centre of the block's pixels first: a pixel's scan then meets its own
        // nearest points early and rejects the rest on a well-predicted branch.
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
        if (!Exact && kk == 5 && nc >= 5)
        {
          // Several pixels at a time (NearestLanes.h): the five nearest, their distances, b and
          // eq. 5's mean in float lanes (where two candidates are within about 1e-7 of each
          // other in squared distance either may be taken).
          fx.resize(candidates.size());
          fy2.resize(candidates.size());
          const int stride = NearestTensorStride(nc);
          ft.assign(3 * static_cast<std::size_t>(stride), 0.0f);
          for (std::size_t i = 0; i < candidates.size(); ++i)
          {
            fx[i] = static_cast<float>(cx[i] - lx0);
            const SymmetricTensor& tj = t[static_cast<std::size_t>(candidates[i])];
            ft[i] = static_cast<float>(tj.xx);
            ft[static_cast<std::size_t>(stride) + i] = static_cast<float>(tj.xy);
            ft[2 * static_cast<std::size_t>(stride) + i] = static_cast<float>(tj.yy);
          }
          for (int y = ly0; y <= ly1; ++y)
          {
            const int* labels = regions.data.data() + static_cast<std::size_t>(y) * W;
            for (std::size_t i = 0; i < candidates.size(); ++i)
            {
              const float ey = static_cast<float>(cy[i] - y);
              fy2[i] = ey * ey;
            }
            for (int x = lx0; x <= lx1; x += NearestLanes)
            {
              const int lanes = std::min(NearestLanes, lx1 - x + 1);
              bool any = false;
              for (int j = 0; j < lanes; ++j)
              {
                any = any || labels[x + j] == r;
              }
              if (!any)
              {
                continue;
              }
              // The five nearest, d_U and T_U of each lane.
              alignas(64) int id[5 * NearestLanes];
              alignas(64) float du[NearestLanes], b[4 * NearestLanes];
              alignas(64) float mean[3 * NearestLanes];
              FiveNearestBasis(fx.data(), fy2.data(), nc, static_cast<float>(x - lx0), invLengthF,
                ft.data(), stride, id, du, b, mean);
              for (int j = 0; j < lanes; ++j)
              {
                if (labels[x + j] != r)
                {
                  continue;
                }
                sink(static_cast<std::size_t>(y) * W + x + j,
                  SymmetricTensor{ mean[j], mean[NearestLanes + j], mean[2 * NearestLanes + j] },
                  du[j]);
                m = std::max(m, du[j]);
              }
            }
          }
          continue;
        }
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
              int n = count < kk ? count++ : kk - 1;
              while (n > 0 && d2[n - 1] > e)
              {
                d2[n] = d2[n - 1];
                id[n] = id[n - 1];
                --n;
              }
              d2[n] = e;
              id[n] = i;
            }
            const double d0 = std::sqrt(d2[0]);
            // The nearest point's b is exp(0) = 1.
            SymmetricTensor sum = t[static_cast<std::size_t>(candidates[static_cast<std::size_t>(id[0])])];
            double wsum = 1.0;
            for (int n = 1; !Exact && n < count; n += 4)
            {
              // Four at a time; lanes past the count have b = 0.
              const int lanes = std::min(4, count - n);
              alignas(16) float dd[4] = { 0.0f, 0.0f, 0.0f, 0.0f }, b[4];
              for (int m = 0; m < lanes; ++m)
              {
                dd[m] = static_cast<float>(d2[n + m]);
              }
              alignas(16) float x4[4];
              for (int m = 0; m < 4; ++m)
              {
                x4[m] = (static_cast<float>(d0) - std::sqrt(dd[m])) * static_cast<float>(invLength);
              }
              ExpLanes4(x4, b);
              for (int m = 0; m < lanes; ++m)
              {
                const SymmetricTensor& tj =
                  t[static_cast<std::size_t>(candidates[static_cast<std::size_t>(id[n + m])])];
                const double bm = b[m];
                sum.xx += bm * tj.xx;
                sum.xy += bm * tj.xy;
                sum.yy += bm * tj.yy;
                wsum += bm;
              }
            }
            for (int n = 1; Exact && n < count; ++n)
            {
              // b relative to the nearest point's, which stays finite far from the strokes.
              const double b = std::exp(-(std::sqrt(d2[n]) - d0) * invLength);
              const SymmetricTensor& tj =
                t[static_cast<std::size_t>(candidates[static_cast<std::size_t>(id[n])])];
              sum.xx += b * tj.xx;
              sum.xy += b * tj.xy;
              sum.yy += b * tj.yy;
              wsum += b;
            }
            const std::size_t at = static_cast<std::size_t>(y) * W + x;
            const float du = static_cast<float>(d0);
            sink(at, SymmetricTensor{ sum.xx / wsum, sum.xy / wsum, sum.yy / wsum }, du);
            m = std::max(m, du);
          }
        }
      }
      blockMax[by] = m;
    });
    scratch.userHas[static_cast<std::size_t>(r)] = 1;
    const float dmax = *std::max_element(blockMax, blockMax + nby);
    scratch.userMax[static_cast<std::size_t>(r)] = dmax;
    scratch.userScale[static_cast<std::size_t>(r)] = FallingScale(dmax);
  }
}

// Rows of the colour field filtered at once (small enough for the derivatives to stay cached).
constexpr int ColorRows = 32;

// e_1, the major eigenvalue of the structure tensor, in float: every term is positive, so there
// is no cancellation, and the result is within a few units in the last place.
inline float MajorEigenvalue(float xx, float xy, float yy)
{
  const float d = xx - yy;
  return 0.5f * ((xx + yy) + std::sqrt(d * d + 4.0f * xy * xy));
}

// The structure tensors (summed over the Channels channels, in channel order) of a band's
// derivatives and their e_1 into s, four floats per pixel; returns the band's largest e_1.
// One row of StructureRows; the pointers are restrict, so the loop vectorizes.
template <int Channels>
float StructureRow(const float* __restrict gx, const float* __restrict gy, int width,
  float* __restrict row)
{
  float e1 = 0.0f;
  for (int x = 0; x < width; ++x)
  {
    float xx = 0.0f, xy = 0.0f, yy = 0.0f;
    for (int c = 0; c < Channels; ++c)
    {
      const float u = gx[x * Channels + c], v = gy[x * Channels + c];
      xx += u * u;
      xy += u * v;
      yy += v * v;
    }
    const float major = MajorEigenvalue(xx, xy, yy);
    row[4 * x] = xx;
    row[4 * x + 1] = xy;
    row[4 * x + 2] = yy;
    row[4 * x + 3] = major;
    e1 = std::max(e1, major);
  }
  return e1;
}

template <int Channels>
double StructureRows(const cv::Mat& dx, const cv::Mat& dy, int width, float* s)
{
  float e1 = 0.0f;
  for (int y = 0; y < dx.rows; ++y)
  {
    e1 = std::max(e1, StructureRow<Channels>(dx.ptr<float>(y), dy.ptr<float>(y), width,
      s + 4 * static_cast<std::size_t>(y) * width));
  }
  return e1;
}

// Whether the n values are all finite, and their range (meaningful only when they are).
bool FiniteRange(const float* v, std::size_t n, float& lo, float& hi)
{
  float l = std::numeric_limits<float>::infinity(), h = -l;
  bool bad = false;
  for (std::size_t i = 0; i < n; ++i)
  {
    bad |= v[i] - v[i] != 0.0f; // NaN for an infinite or NaN value
    l = std::min(l, v[i]);
    h = std::max(h, v[i]);
  }
  lo = l;
  hi = h;
  return !bad;
}

// The structure tensors averaged by a Gaussian of options.colorScale times the larger side,
// with the coherence confidence in the fourth float: into the scratch's `structure`, in place of
// the per-pixel ones, and the floor and scale set so that ColorConfidence gives it as it is.
void IntegrateStructure(int W, int H, const StrokeFieldOptions& options, Scratch& scratch)
{
  if (!(options.colorScale <= 1.0) || !(options.colorContrast >= 0.0))
  {
    throw Error("the colour scale must be in [0, 1] and the colour contrast >= 0");
  }
  const std::size_t n = static_cast<std::size_t>(W) * H;
  float* out = Grow(scratch.integrated, 4 * n);
  const cv::Mat all(H, W, CV_32FC4, scratch.structure.data());
  // The image's mean e_1 + e_2 (the trace), which the averaging keeps.
  double trace = 0.0;
  for (std::size_t k = 0; k < n; ++k)
  {
    trace += static_cast<double>(scratch.structure[4 * k]) + scratch.structure[4 * k + 2];
  }
  const double eps = options.colorContrast * trace / static_cast<double>(n);
  const bool flat = !(trace / static_cast<double>(n) > scratch.colorFloor);
  cv::Mat averaged(H, W, CV_32FC4, out);
  detail::GaussianAverage(all, averaged, detail::IntegrationSigma(options.colorScale, W, H));
  if (averaged.data != reinterpret_cast<uchar*>(out))
  {
    averaged.copyTo(cv::Mat(H, W, CV_32FC4, out));
  }
  ForRows(0, H, [&](int y) {
    const std::size_t end = 4 * static_cast<std::size_t>(y + 1) * W;
    for (std::size_t k = 4 * static_cast<std::size_t>(y) * W; k < end; k += 4)
    {
      out[k + 3] =
        flat ? 0.0f : static_cast<float>(detail::Coherence(out[k], out[k + 1], out[k + 2], eps));
    }
  });
  std::swap(scratch.structure, scratch.integrated);
  scratch.colorFloor = -1.0; // every pixel's confidence is the coherence itself, or 0
  scratch.colorScale = 1.0;
}

// The colour field's structure tensors into the scratch (and its scale and floor).
void ColorStage(const Raster<float>& image, const StrokeFieldOptions& options, Scratch& scratch)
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
  cv::Mat smooth, derivative;
  detail::GaussianKernels(options.colorSigma, smooth, derivative);
  float* structure = Grow(scratch.structure, 4 * static_cast<std::size_t>(W) * H);
  // Bands of rows on both cores. A band's derivatives are filtered from a view of its rows in
  // the whole image, so OpenCV reads the rows above and below from the image itself (the
  // replicated border only at the image's edges): the values of one whole-image pass. Each band
  // also checks that its values are finite and finds their range, and its largest e_1.
  const int bands = (H + ColorRows - 1) / ColorRows;
  std::vector<float> lows(static_cast<std::size_t>(bands)), highs(lows.size());
  std::vector<unsigned char> finite(lows.size(), 1);
  std::vector<double> e1max(lows.size(), 0.0);
  // A few stripes of bands per thread, each with its own derivative buffers (kept in the
  // scratch: fresh ones would be fresh pages every build).
  const int stripes = std::max(1, std::min(bands, 2 * ParallelConcurrency()));
  scratch.bandDx.resize(static_cast<std::size_t>(stripes));
  scratch.bandDy.resize(scratch.bandDx.size());
  ForRows(0, stripes, [&](int stripe) {
    cv::Mat& dx = scratch.bandDx[static_cast<std::size_t>(stripe)];
    cv::Mat& dy = scratch.bandDy[static_cast<std::size_t>(stripe)];
    const int first = stripe * bands / stripes, last = (stripe + 1) * bands / stripes;
    for (int b = first; b < last; ++b)
    {
      const int y0 = b * ColorRows, y1 = std::min(H, y0 + ColorRows);
      float lo = std::numeric_limits<float>::infinity(), hi = -lo;
      bool ok = true;
      if (C == used)
      {
        // The band's values are contiguous.
        ok = FiniteRange(image.data.data() + static_cast<std::size_t>(y0) * W * C,
          static_cast<std::size_t>(y1 - y0) * W * C, lo, hi);
      }
      for (int y = y0; C != used && y < y1; ++y)
      {
        const float* row = image.data.data() + static_cast<std::size_t>(y) * W * C;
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
      }
      lows[static_cast<std::size_t>(b)] = lo;
      highs[static_cast<std::size_t>(b)] = hi;
      finite[static_cast<std::size_t>(b)] = ok;
      if (!ok)
      {
        continue;
      }
      float* out = structure + 4 * static_cast<std::size_t>(y0) * W;
      const cv::Mat rows = channels.rowRange(y0, y1);
      cv::sepFilter2D(
        rows, dx, CV_32F, derivative, smooth, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
      cv::sepFilter2D(
        rows, dy, CV_32F, smooth, derivative, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
      e1max[static_cast<std::size_t>(b)] =
        used == 3 ? StructureRows<3>(dx, dy, W, out) : StructureRows<1>(dx, dy, W, out);
    }
  });
  if (std::find(finite.begin(), finite.end(), 0) != finite.end())
  {
    throw Error("the image holds NaN or infinite values");
  }
  // Rounding leaves derivatives of a flat image at about 1e-7 of its values, not zero: a
  // gradient below 1e-5 of the image's value range (squared for e_1) is no gradient at all.
  const float lo = *std::min_element(lows.begin(), lows.end());
  const float hi = *std::max_element(highs.begin(), highs.end());
  const double range = static_cast<double>(hi) - static_cast<double>(lo);
  scratch.colorFloor =
    range > 0.0 ? 1e-10 * range * range : std::numeric_limits<double>::infinity();
  const double top = *std::max_element(e1max.begin(), e1max.end());
  scratch.colorScale = top > scratch.colorFloor ? 1.0 / top : 0.0;
  if (options.colorScale > 0.0)
  {
    IntegrateStructure(W, H, options, scratch);
  }
}

// Pixel `at`: T_C (unit trace) and the confidence e_1 / e_1^max (zero where there is no
// gradient), from the pieces the combination takes them with (FieldCombination.h), so
// ColorTensorField gives the combination's values.
inline void ColorAt(const Scratch& s, std::size_t at, SymmetricTensor& t, double& confidence)
{
  const float* c = s.structure.data() + 4 * at;
  confidence = detail::ColorConfidence(c[3], s.colorFloor, s.colorScale);
  t = confidence > 0.0 ? UnitTrace({ c[0], c[1], c[2] }) : SymmetricTensor{};
}

void SizeRaster(WeightedTensorRaster& out, int width, int height, bool distances)
{
  const std::size_t n = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  out.width = width;
  out.height = height;
  out.tensors.resize(n);
  out.weights.resize(n);
  if (distances)
  {
    out.distances.resize(n);
  }
  else
  {
    out.distances.clear();
  }
}

// Eq. 3 of the scratch's three fields into `out`: each row in runs of one label
// (FieldCombination.h).
void Combine(const Raster<int>& regions, const Scratch& s, const StrokeFieldOptions& options,
  CombinedTensorField& out)
{
  if (!(options.continuityBand >= 0.0))
  {
    throw Error("the continuity band must be >= 0 pixels");
  }
  const int W = regions.width, H = regions.height;
  const std::size_t n = regions.data.size();
  out.width = W;
  out.height = H;
  out.tensors.resize(n);
  out.lineWeights.resize(n);
  out.userWeights.resize(n);
  out.colorWeights.resize(n);
  ForRows(0, H, [&](int y) {
    const std::size_t begin = static_cast<std::size_t>(y) * W;
    const int* labels = regions.data.data() + begin;
    for (int x = 0; x < W;)
    {
      const int l = labels[x];
      int end = x + 1;
      while (end < W && labels[end] == l)
      {
        ++end;
      }
      const std::size_t label = static_cast<std::size_t>(l), first = begin + x;
      detail::CombineRun run;
      if (s.lineHas[label])
      {
        run.lineDistance = s.lineDistance.data() + first;
        run.lineDirection = s.lineDirection.data() + 2 * first;
        run.lineMax = s.lineMax[label];
        run.lineScale = s.lineScale[label];
      }
      if (s.userHas[label])
      {
        run.user = s.userField.data() + 4 * first;
        run.userMax = s.userMax[label];
        run.userScale = s.userScale[label];
      }
      run.structure = s.structure.data() + 4 * first;
      run.colorFloor = s.colorFloor;
      run.colorScale = s.colorScale;
      run.band = options.continuityBand;
      run.tensors = out.tensors.data() + first;
      run.lineWeights = out.lineWeights.data() + first;
      run.userWeights = out.userWeights.data() + first;
      run.colorWeights = out.colorWeights.data() + first;
      detail::CombinePixels(run, 0, end - x);
      x = end;
    }
  });
}
} // namespace

WeightedTensorRaster LineTensorField(const Raster<int>& regions,
  const std::vector<LineSingularitySpline>& splines, const StrokeFieldOptions& options)
{
  CheckLabels(regions);
  StrokeFieldWorkspace workspace;
  Scratch& s = *workspace.scratch;
  int maxLabel = 0;
  LineStage(regions, LabelBoxes(regions, maxLabel), splines, options, s);
  WeightedTensorRaster out;
  SizeRaster(out, regions.width, regions.height, true);
  ForRows(0, regions.height, [&](int y) {
    const std::size_t begin = static_cast<std::size_t>(y) * regions.width;
    for (std::size_t k = begin; k < begin + static_cast<std::size_t>(regions.width); ++k)
    {
      LineAt(s, regions.data[k], k, out.tensors[k], out.weights[k], out.distances[k]);
    }
  });
  return out;
}

WeightedTensorRaster UserTensorField(const Raster<int>& regions,
  const std::vector<Stroke>& strokes, const std::vector<int>& strokeRegions,
  const StrokeFieldOptions& options)
{
  CheckLabels(regions);
  StrokeFieldWorkspace workspace;
  Scratch& s = *workspace.scratch;
  int maxLabel = 0;
  WeightedTensorRaster out;
  SizeRaster(out, regions.width, regions.height, false);
  UserStage<true>(regions, LabelBoxes(regions, maxLabel), strokes, strokeRegions, options, s,
    [&](std::size_t at, const SymmetricTensor& t, float d) {
      out.tensors[at] = t;
      out.weights[at] = d; // d_U for now, the weight below
    });
  ForRows(0, regions.height, [&](int y) {
    const std::size_t begin = static_cast<std::size_t>(y) * regions.width;
    for (std::size_t k = begin; k < begin + static_cast<std::size_t>(regions.width); ++k)
    {
      const int l = regions.data[k];
      if (s.userHas[static_cast<std::size_t>(l)])
      {
        out.weights[k] = UserWeight(s, l, static_cast<float>(out.weights[k]));
      }
      else
      {
        out.tensors[k] = {};
        out.weights[k] = 0.0;
      }
    }
  });
  return out;
}

WeightedTensorRaster ColorTensorField(const Raster<float>& image, const StrokeFieldOptions& options)
{
  StrokeFieldWorkspace workspace;
  Scratch& s = *workspace.scratch;
  ColorStage(image, options, s);
  WeightedTensorRaster out;
  SizeRaster(out, image.width, image.height, false);
  ForRows(0, image.height, [&](int y) {
    const std::size_t begin = static_cast<std::size_t>(y) * image.width;
    for (std::size_t k = begin; k < begin + static_cast<std::size_t>(image.width); ++k)
    {
      ColorAt(s, k, out.tensors[k], out.weights[k]);
    }
  });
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
  const bool fade = line.distances.size() == n;
  const double band = options.continuityBand;
  out.lineWeights.resize(n);
  out.userWeights.resize(n);
  out.colorWeights.resize(n);
  ForRows(0, line.height, [&](int y) {
    const std::size_t begin = static_cast<std::size_t>(y) * line.width;
    for (std::size_t k = begin; k < begin + static_cast<std::size_t>(line.width); ++k)
    {
      detail::EquationThree(line.tensors[k], line.weights[k],
        fade ? line.distances[k] : std::numeric_limits<double>::infinity(), user.tensors[k],
        user.weights[k], [&color, k] { return color.tensors[k]; }, color.weights[k], band,
        out.tensors[k], out.lineWeights[k], out.userWeights[k], out.colorWeights[k]);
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
  Scratch& s = *workspace.scratch;
  CheckLabels(regions);
  int maxLabel = 0;
  const std::vector<Box> boxes = LabelBoxes(regions, maxLabel);
  LineStage(regions, boxes, splines, options, s);
  float* user = Grow(s.userField, 4 * regions.data.size());
  UserStage<false>(regions, boxes, strokes, strokeRegions, options, s,
    [user](std::size_t at, const SymmetricTensor& t, float d) {
      float* u = user + 4 * at;
      u[0] = static_cast<float>(t.xx);
      u[1] = static_cast<float>(t.xy);
      u[2] = static_cast<float>(t.yy);
      u[3] = d;
    });
  ColorStage(image, options, s);
  Combine(regions, s, options, out);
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
