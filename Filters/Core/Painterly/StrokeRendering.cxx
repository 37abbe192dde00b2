#include "StrokeRendering.h"
#include "detail/StrokeCompositing.h"

#include "Dispatch.h"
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
constexpr int BlockColumns = 32;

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
TFD_SIMD_INLINE void NearerToSegment(std::int32_t* distance2, std::int32_t* side, int i0,
  int i1, float ax, float apy, float abx, float aby, float length2)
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

// A segment ab of a stroke's centre line, in one cache line: in float relative to the stroke
// box's first column for the pixels' distances, the rows it can reach, and what the chords of
// its capsule cost per row precomputed.
struct alignas(64) Segment
{
  float ax, abx, aby, length2;
  int y0, y1;
  float a[2], b[2], grow;
  // The middle band, in x - ax of row dy = y - ay: along, x in dy * alongSlope + [alongLo,
  // alongHi] (abx != 0); across, x in dy * acrossSlope + [-acrossHalf, acrossHalf] (aby != 0).
  float alongSlope = 0.0f, alongLo = 0.0f, alongHi = 0.0f, acrossSlope = 0.0f, acrossHalf = 0.0f;
  float reach = 0.0f;

  Segment(const std::array<double, 2>& p, const std::array<double, 2>& q, double g, int x0)
    : a{ static_cast<float>(p[0]), static_cast<float>(p[1]) }
    , b{ static_cast<float>(q[0]), static_cast<float>(q[1]) }
    , grow(static_cast<float>(g))
  {
    const double dx = q[0] - p[0], dy = q[1] - p[1], ab2 = dx * dx + dy * dy;
    reach = static_cast<float>(g * std::sqrt(ab2));
    if (dx != 0.0)
    {
      alongSlope = static_cast<float>(-dy / dx);
      alongLo = static_cast<float>(std::min(0.0, ab2 / dx));
      alongHi = static_cast<float>(std::max(0.0, ab2 / dx));
    }
    if (dy != 0.0)
    {
      acrossSlope = static_cast<float>(dx / dy);
      acrossHalf = static_cast<float>(std::abs(g * std::sqrt(ab2) / dy));
    }
    ax = static_cast<float>(p[0] - x0);
    abx = static_cast<float>(dx);
    aby = static_cast<float>(dy);
    length2 = abx * abx + aby * aby;
  }

  // The pixels of row y within `grow` of the segment: the row's chord of the capsule around it,
  // which is convex, so the union of the chords of its end disks and of its middle band (between
  // the ends along the segment, within grow across it). Returns [lo, hi] (empty when lo > hi),
  // the x of pixel centres, within float rounding (DrawRow widens it: a pixel that is not within
  // `grow` of the centre line gets no paint).
  TFD_SIMD_INLINE void Chord(float y, float& lo, float& hi) const
  {
    lo = std::numeric_limits<float>::infinity();
    hi = -lo;
    for (const float* p : { a, b })
    {
      const float dy = y - p[1];
      if (dy * dy <= grow * grow)
      {
        const float half = std::sqrt(grow * grow - dy * dy);
        lo = std::min(lo, p[0] - half);
        hi = std::max(hi, p[0] + half);
      }
    }
    if (!(length2 > 0.0f))
    {
      return;
    }
    const float dy = y - a[1], all = std::numeric_limits<float>::infinity();
    float l = -all, h = all;
    if (abx != 0.0f)
    {
      l = dy * alongSlope + alongLo;
      h = dy * alongSlope + alongHi;
    }
    else if (dy * aby < 0.0f || dy * aby > length2)
    {
      return;
    }
    if (aby != 0.0f)
    {
      l = std::max(l, dy * acrossSlope - acrossHalf);
      h = std::min(h, dy * acrossSlope + acrossHalf);
    }
    else if (std::abs(abx * dy) > reach)
    {
      return;
    }
    if (l <= h)
    {
      lo = std::min(lo, a[0] + l);
      hi = std::max(hi, a[0] + h);
    }
  }
};

// The per-stroke constants of DrawRow.
struct Brush
{
  float outer, opacity, inverseRadius, relief, ridge, phase;
  float color[3];
  std::int32_t far;
};

// What a stroke draws: its pixel box, its segments (a dab is one segment of length 0), the
// first of them itself (most strokes have one or two), and its brush. Each band holds a copy
// of the strokes it draws, so that it reads them in one stream.
struct alignas(64) StrokeGeometry
{
  Segment first;
  PixelBox box;
  std::uint32_t segment0 = 0, segments = 0;
  Brush brush;
  explicit StrokeGeometry(const Segment& s)
    : first(s)
  {
  }
  const Segment& SegmentAt(std::size_t s, const std::vector<Segment>& rest) const
  {
    return s == 0 ? first : rest[segment0 + s - 1];
  }
};

// One band of rows, composited front to back: its strokes are drawn last to first, each under
// the ones after it. Per pixel the planes hold the paint laid so far (colour and height, already
// weighted) and `clear`, the fraction of what lies beneath that still shows through. Where a
// stroke covers a pixel fully, `clear` becomes 0 and no earlier stroke is computed there: a row
// of a stroke is trimmed to its pixels that still show through, and skipped when none does.
struct Band
{
  int y0 = 0, rows = 0, width = 0;
  std::vector<float> red, green, blue, height, clear;
  /// One row of a stroke: squared distances to the centre line as the bits of the floats (for
  /// non-negative floats their order as integers is the order of the values, and integer
  /// comparisons let NearerToSegment vectorize), and the side of the line (+1 or -1).
  std::vector<std::int32_t> distance2, side;
  std::vector<std::array<int, 3>> chords;    ///< one row's chords: segment, first, last pixel
  /// Pixels that still show through, per block of BlockColumns columns: per row of the band
  /// (rows * blocks) and per block of the whole band (blocks).
  std::vector<int> rowOpen, blockOpen;
  int blocks = 0;

  void Reset(int first, int count, int w)
  {
    y0 = first;
    rows = count;
    width = w;
    const std::size_t n = static_cast<std::size_t>(count) * w;
    for (auto* plane : { &red, &green, &blue, &height })
    {
      plane->assign(n, 0.0f);
    }
    clear.assign(n, 1.0f);
    distance2.resize(w);
    side.resize(w);
    blocks = (w + BlockColumns - 1) / BlockColumns;
    rowOpen.resize(static_cast<std::size_t>(count) * blocks);
    blockOpen.resize(blocks);
    for (int k = 0; k < blocks; ++k)
    {
      const int open = std::min(BlockColumns, w - k * BlockColumns);
      blockOpen[k] = open * count;
      for (int r = 0; r < count; ++r)
      {
        rowOpen[static_cast<std::size_t>(r) * blocks + k] = open;
      }
    }
  }

  // Whether any pixel of columns [x0, x1] in the band still shows through.
  bool Open(int x0, int x1) const
  {
    for (int k = x0 / BlockColumns; k <= x1 / BlockColumns; ++k)
    {
      if (blockOpen[k] > 0)
      {
        return true;
      }
    }
    return false;
  }
};

Brush BrushOf(const BrushStroke& stroke, std::size_t k, const StrokeRenderOptions& options)
{
  const double grow = stroke.radius + 0.5;
  Brush brush;
  brush.outer = static_cast<float>(grow);
  brush.opacity = static_cast<float>(options.opacity);
  brush.inverseRadius = static_cast<float>(1.0 / stroke.radius);
  brush.relief = static_cast<float>(options.embossRelief * stroke.radius);
  brush.ridge = static_cast<float>(1.0 / options.bristleSpacing);
  brush.phase = static_cast<float>(BristlePhase(k)) + 4096.0f; // f below stays positive
  for (int c = 0; c < 3; ++c)
  {
    brush.color[c] = static_cast<float>(stroke.color[c]);
  }
  brush.far = Bits(static_cast<float>(grow * grow));
  return brush;
}

// Lays one row of a stroke beneath what the band holds. Branch-free in the pixel loops, so that
// they vectorize: clamps as (x + |x|) / 2, the fraction by truncation.
template <bool Emboss>
TFD_SIMD_INLINE void DrawRow(
  const StrokeGeometry& g, const std::vector<Segment>& segments, int y, Band& band)
{
  const Brush& brush = g.brush;
  const int x0 = g.box.x0, bw = g.box.x1 - x0 + 1;
  int lo = bw, hi = 0;
  band.chords.clear();
  for (std::size_t s = 0; s < g.segments; ++s)
  {
    const Segment& segment = g.SegmentAt(s, segments);
    if (y < segment.y0 || y > segment.y1)
    {
      continue;
    }
    float l, h;
    segment.Chord(static_cast<float>(y), l, h);
    // Widened by more than the rounding, clipped to the box in float first: an empty chord is
    // (+inf, -inf), not an int.
    l = std::max(l - 1e-3f * (1.0f + std::abs(l)), static_cast<float>(x0));
    h = std::min(h + 1e-3f * (1.0f + std::abs(h)), static_cast<float>(g.box.x1));
    if (!(l <= h))
    {
      continue;
    }
    const int i0 = static_cast<int>(std::ceil(l)) - x0;
    const int i1 = static_cast<int>(std::floor(h)) - x0 + 1;
    if (i0 < i1)
    {
      band.chords.push_back({ static_cast<int>(s), i0, i1 });
      lo = std::min(lo, i0);
      hi = std::max(hi, i1);
    }
  }
  // Trimmed to the pixels that still show through: closed blocks at once, then pixel by pixel.
  const std::size_t row = static_cast<std::size_t>(y - band.y0) * band.width + x0;
  float* clear = band.clear.data() + row;
  int* open = band.rowOpen.data() + static_cast<std::size_t>(y - band.y0) * band.blocks;
  while (lo < hi)
  {
    const int k = (x0 + lo) / BlockColumns;
    if (open[k] == 0)
    {
      lo = (k + 1) * BlockColumns - x0;
    }
    else if (clear[lo] == 0.0f)
    {
      ++lo;
    }
    else
    {
      break;
    }
  }
  while (hi > lo)
  {
    const int k = (x0 + hi - 1) / BlockColumns;
    if (open[k] == 0)
    {
      hi = k * BlockColumns - x0;
    }
    else if (clear[hi - 1] == 0.0f)
    {
      --hi;
    }
    else
    {
      break;
    }
  }
  if (lo >= hi)
  {
    return;
  }
  std::int32_t* distance2 = band.distance2.data();
  std::int32_t* side = band.side.data();
  std::fill(distance2 + lo, distance2 + hi, brush.far);
  std::fill(side + lo, side + hi, 1);
  for (const auto& chord : band.chords)
  {
    const Segment& s = g.SegmentAt(chord[0], segments);
    const int i0 = std::max(lo, chord[1]), i1 = std::min(hi, chord[2]);
    const float apy = static_cast<float>(y) - s.a[1];
    if (s.length2 > 0.0f)
    {
      NearerToSegment(distance2, side, i0, i1, s.ax, apy, s.abx, s.aby, s.length2);
      continue;
    }
    for (int i = i0; i < i1; ++i) // a dab: the distance to its point
    {
      const float apx = static_cast<float>(i) - s.ax;
      distance2[i] = std::min(distance2[i], Bits(apx * apx + apy * apy));
    }
  }
  float* red = band.red.data() + row;
  float* green = band.green.data() + row;
  float* blue = band.blue.data() + row;
  float* height = band.height.data() + row;
  const float c0 = brush.color[0], c1 = brush.color[1], c2 = brush.color[2];
  // Block by block, counting the pixels that close.
  for (int first = lo; first < hi;)
  {
    const int k = (x0 + first) / BlockColumns;
    const int last = std::min(hi, (k + 1) * BlockColumns - x0);
    int closed = 0;
    for (int i = first; i < last; ++i)
    {
      const float d = std::sqrt(FromBits(distance2[i]));
      const float edge = brush.outer - d; // in [0, 1] on the anti-aliased rim, 1 or more inside
      const float alpha = brush.opacity * 0.5f * (edge + 1.0f - std::fabs(edge - 1.0f));
      const float before = clear[i], weight = before * alpha, after = before - weight;
      red[i] += weight * c0;
      green[i] += weight * c1;
      blue[i] += weight * c2;
      clear[i] = after; // exactly 0 where alpha is 1
      closed += static_cast<int>(before != 0.0f) & static_cast<int>(after == 0.0f);
      if (Emboss)
      {
        // The bead across the stroke, ridged by bristles that run along it: parabolic ridges
        // 4 f (1 - f) of the fraction f of a spacing across it, creases where f wraps.
        const float u = 1.0f - d * brush.inverseRadius;
        const float v = 1.0f - 0.5f * (u + std::fabs(u)); // min(1, d / r)
        const float bead = std::sqrt(1.0f - v * v);
        float f = brush.ridge * static_cast<float>(side[i]) * d + brush.phase;
        f -= static_cast<float>(static_cast<std::int32_t>(f));
        height[i] += weight * (brush.relief * bead * (0.7f + 1.2f * f * (1.0f - f)));
      }
    }
    open[k] -= closed;
    band.blockOpen[k] -= closed;
    first = last;
  }
}

// The band's paint over what the canvas held beneath it.
void Settle(const Band& band, StrokeCanvas& canvas, bool emboss)
{
  for (int r = 0; r < band.rows; ++r)
  {
    const std::size_t row = static_cast<std::size_t>(r) * band.width;
    float* color = &canvas.color.data[canvas.color.Index(0, band.y0 + r)];
    float* height = &canvas.height.data[canvas.height.Index(0, band.y0 + r)];
    for (int x = 0; x < band.width; ++x)
    {
      const float through = band.clear[row + x];
      color[3 * x] = band.red[row + x] + through * color[3 * x];
      color[3 * x + 1] = band.green[row + x] + through * color[3 * x + 1];
      color[3 * x + 2] = band.blue[row + x] + through * color[3 * x + 2];
      if (emboss)
      {
        height[x] = band.height[row + x] + through * height[x];
      }
    }
  }
}
using BandStrokes = std::vector<StrokeGeometry>;

// One band's strokes (in list order) drawn front to back into `band`.
// Its pixel loops are the hot ones of a painting: also built for x86-64-v3 (simd/Dispatch.h).
template <bool Emboss>
TFD_SIMD_INLINE void DrawBandBody(
  const BandStrokes& mine, const std::vector<Segment>& segments, Band& band)
{
  const int y1 = band.y0 + band.rows - 1;
  for (auto it = mine.rbegin(); it != mine.rend(); ++it)
  {
    const StrokeGeometry& g = *it;
    if (!band.Open(g.box.x0, g.box.x1))
    {
      continue; // covered in this band by the strokes after it
    }
    for (int y = std::max(band.y0, g.box.y0); y <= std::min(y1, g.box.y1); ++y)
    {
      DrawRow<Emboss>(g, segments, y, band);
    }
  }
}

void DrawBandBaseline(
  const BandStrokes& mine, const std::vector<Segment>& segments, bool emboss, Band& band)
{
  emboss ? DrawBandBody<true>(mine, segments, band)
         : DrawBandBody<false>(mine, segments, band);
}

#if TFD_SIMD_HAVE_V3
TFD_SIMD_V3 void DrawBandV3(
  const BandStrokes& mine, const std::vector<Segment>& segments, bool emboss, Band& band)
{
  emboss ? DrawBandBody<true>(mine, segments, band)
         : DrawBandBody<false>(mine, segments, band);
}
#endif

void DrawBand(const BandStrokes& mine, const std::vector<Segment>& segments, bool emboss,
  bool baseline, Band& band)
{
#if TFD_SIMD_HAVE_V3
  if (!baseline && simd::UseV3())
  {
    DrawBandV3(mine, segments, emboss, band);
    return;
  }
#endif
  DrawBandBaseline(mine, segments, emboss, band);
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
  detail::CompositeStrokes(strokes, first, last, canvas, options, false);
}

void detail::CompositeStrokes(const std::vector<BrushStroke>& strokes, std::size_t first,
  std::size_t last, StrokeCanvas& canvas, const StrokeRenderOptions& options, bool baseline)
{
  CheckStrokeRenderOptions(options);
  last = std::min(last, strokes.size());
  if (last <= first)
  {
    return;
  }
  const int w = canvas.color.width, h = canvas.color.height;
  const int bands = (h + BandRows - 1) / BandRows;
  std::vector<Segment> segments, own; // the segments after each stroke's first; one stroke's
  std::vector<BandStrokes> inBand(bands); // each band's strokes, in list order
  for (std::size_t k = first; k < last; ++k)
  {
    const BrushStroke& stroke = strokes[k];
    CheckStroke(stroke, k);
    const PixelBox box = BoxOf(stroke, w, h);
    if (box.x1 < box.x0 || box.y1 < box.y0)
    {
      continue;
    }
    const double grow = stroke.radius + 0.5;
    own.clear();
    for (std::size_t s = 0; s < std::max<std::size_t>(1, stroke.points.size() - 1); ++s)
    {
      const auto& p = stroke.points[s];
      const auto& q = stroke.points[std::min(s + 1, stroke.points.size() - 1)];
      Segment segment(p, q, grow, box.x0);
      // Clamped in double first, so that rows far outside do not overflow an int.
      const double y0 = std::min(p[1], q[1]), y1 = std::max(p[1], q[1]);
      segment.y0 = std::max(box.y0, static_cast<int>(std::ceil(std::max(-1.0, y0 - grow))));
      segment.y1 = std::min(
        box.y1, static_cast<int>(std::floor(std::min(static_cast<double>(h), y1 + grow))));
      own.push_back(segment);
    }
    StrokeGeometry g(own[0]);
    g.box = box;
    g.brush = BrushOf(stroke, k, options);
    g.segment0 = static_cast<std::uint32_t>(segments.size());
    g.segments = static_cast<std::uint32_t>(own.size());
    segments.insert(segments.end(), own.begin() + 1, own.end());
    for (int b = box.y0 / BandRows; b <= box.y1 / BandRows; ++b)
    {
      inBand[b].push_back(g);
    }
  }
  ParallelFor(0, bands, [&](std::int64_t begin, std::int64_t end) {
    Band band;
    for (std::int64_t b = begin; b < end; ++b)
    {
      const int y0 = static_cast<int>(b) * BandRows;
      const int y1 = std::min(h - 1, y0 + BandRows - 1);
      band.Reset(y0, y1 - y0 + 1, w);
      DrawBand(inBand[b], segments, options.emboss, baseline, band);
      Settle(band, canvas, options.emboss);
    }
  });
}

Raster<unsigned char> FinishPainting(
  const StrokeCanvas& canvas, const StrokeRenderOptions& options)
{
  const int w = canvas.color.width, h = canvas.color.height;
  Raster<unsigned char> out(w, h, 3);
  ParallelFor(0, h, [&](std::int64_t begin, std::int64_t end) {
    std::vector<double> shade(w, 1.0);
    for (std::int64_t row = begin; row < end; ++row)
    {
      const int y = static_cast<int>(row);
      if (options.emboss)
      {
        // The height field's normal n = (-hx, -hy, 1) / |.| lit by a light from the top left,
        // L ~ (-1, -1, 1.5) (y down), relative to a flat surface's n . L; central differences,
        // the border pixel standing in for its missing neighbour.
        const float* above = &canvas.height.data[canvas.height.Index(0, std::max(0, y - 1))];
        const float* here = &canvas.height.data[canvas.height.Index(0, y)];
        const float* below = &canvas.height.data[canvas.height.Index(0, std::min(h - 1, y + 1))];
        const auto lit = [&](int x, double left, double right) {
          const double hx = 0.5 * (right - left);
          const double hy = 0.5 * (static_cast<double>(below[x]) - static_cast<double>(above[x]));
          return std::max(0.2, (hx + hy + 1.5) / (1.5 * std::sqrt(1.0 + hx * hx + hy * hy)));
        };
        for (int x = 1; x < w - 1; ++x)
        {
          shade[x] = lit(x, here[x - 1], here[x + 1]);
        }
        shade[0] = lit(0, here[0], here[std::min(w - 1, 1)]);
        shade[w - 1] = lit(w - 1, here[std::max(0, w - 2)], here[w - 1]);
      }
      const float* color = &canvas.color.data[canvas.color.Index(0, y)];
      unsigned char* target = &out.data[out.Index(0, y)];
      for (int x = 0; x < w; ++x)
      {
        for (int ch = 0; ch < 3; ++ch)
        {
          const double v = std::min(255.0, std::max(0.0, shade[x] * color[3 * x + ch]));
          target[3 * x + ch] = static_cast<unsigned char>(std::floor(v + 0.5));
        }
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
  // A run of strokes of one layer at a time, as Paint composites them: the same sums, so the
  // same bytes.
  for (std::size_t first = 0, last = 0; first < strokes.size(); first = last)
  {
    for (last = first + 1; last < strokes.size() && strokes[last].layer == strokes[first].layer;)
    {
      ++last;
    }
    CompositeStrokes(strokes, first, last, canvas, options);
  }
  return FinishPainting(canvas, options);
}

} // namespace tfd
