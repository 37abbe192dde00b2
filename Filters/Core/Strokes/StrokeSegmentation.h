// StrokeSegmentation: the regions a user's strokes select in a reference image (paper 2,
// section IV-A, eq. 1-2).
//
// Each stroke is rasterized into a mask M; the grey image, smoothed by a bilateral filter to
// suppress noise, gives a Sobel gradient grad I; the geodesic distance
//   D(x; M, grad I) = min over paths from M to x of  integral sqrt(|G'|^2 + gamma^2 (grad I . u)^2)
// is computed on the 8-neighbour graph of the pixels; the region of the stroke is {D <= tau}.
// With grey levels 0..255 and the Sobel gradient scaled to grey levels per pixel, crossing an
// edge of contrast c costs about gamma * c on top of the path length, so tau reads as "pixels of
// path plus grey levels crossed".
//
// Strokes are segmented in drawing order into one index image (0 outside every region, k inside
// region k): see SegmentRegions for how a new region meets earlier ones. All coordinates are the
// pixel frame of LineSingularity.h.
#ifndef tfd_StrokeSegmentation_h
#define tfd_StrokeSegmentation_h

#include "BoundarySplines.h"
#include "LargeBuffer.h"
#include "LineSingularity.h"

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

namespace tfd
{

struct SegmentationOptions
{
  double tau = 60.0;                 ///< region threshold on D (pixels + gamma * grey levels)
  double gamma = 1.0;                ///< geodesic factor of eq. 2 (the paper uses 1)
  int bilateralDiameter = 5;         ///< bilateral filter neighbourhood in pixels; 0 turns it off
  double bilateralSigmaColor = 20.0; ///< bilateral filter range sigma, grey levels
  double bilateralSigmaSpace = 3.0;  ///< bilateral filter spatial sigma, pixels
  /// A new region covers (takes over) an earlier region's pixels when it overlaps at least this
  /// fraction of the earlier region; otherwise it keeps out of the earlier region.
  double coverFraction = 0.5;
  /// Thin gaps of unlabelled pixels between two regions (a region within this many pixels on
  /// each side) join the nearer region, so neighbouring regions share their boundary exactly.
  int gapWidth = 2;
};

/// Throws tfd::Error when an option is out of range (tau <= 0 or not finite, gamma < 0, ...).
void CheckSegmentationOptions(const SegmentationOptions& options);

/// The grey image (0.299 R + 0.587 G + 0.114 B for 3 or 4 channels; alpha is ignored).
Raster<float> GreyImage(const Raster<float>& image);
void GreyImage(const Raster<float>& image, Raster<float>& grey);

/// The grey image after the bilateral filter of the options (a copy when it is off).
Raster<float> SmoothGrey(const Raster<float>& grey, const SegmentationOptions& options);
/// (Grey levels all within 0..255 are rounded to whole levels and filtered by the project's own
/// filter, which SegmentImage applies tile by tile; other ranges by OpenCV's float filter.
/// scratch, when given, holds the levels between calls.)
void SmoothGrey(const Raster<float>& grey, const SegmentationOptions& options, Raster<float>& out,
  std::vector<std::uint8_t>* scratch = nullptr);

/// The 3x3 Sobel gradient, scaled to grey levels per pixel: channel 0 d/dx, channel 1 d/dy.
Raster<float> SobelGradient(const Raster<float>& grey);
void SobelGradient(const Raster<float>& grey, Raster<float>& gradient);

/// The stroke mask M: 1 on every pixel the polyline passes through (each point rounded to its
/// pixel, segments sampled every half pixel). Throws tfd::Error naming the point when the stroke
/// is empty or a point lies outside the image (beyond the half-pixel border).
Raster<unsigned char> StrokeMask(const Stroke& stroke, int width, int height, int strokeIndex = 0);
/// The same as pixel indices (y * width + x), ascending, each once.
std::vector<std::size_t> StrokePixels(
  const Stroke& stroke, int width, int height, int strokeIndex = 0);

/// What the step costs of eq. 2 between 8-neighbours are made of, a view of the smoothed grey
/// image and its gradient (both must outlive it). The cost of a step d between two pixels is
/// sqrt(|d|^2 + gamma^2 a^2) with a = max(|g . d|, |grey difference|), g the mean Sobel gradient
/// of the two pixels (the grey difference keeps paths from slipping diagonally through
/// junctions of three regions, where both gradients can lie across the step).
struct GeodesicSteps
{
  int width = 0;
  int height = 0;
  const float* grey = nullptr;
  const float* gradient = nullptr; ///< interleaved d/dx, d/dy
  float gamma2 = 1.0f;
};
GeodesicSteps MakeGeodesicSteps(
  const Raster<float>& grey, const Raster<float>& gradient, double gamma);

/// What GeodesicDistance works with; keep one to reuse its memory between calls.
struct GeodesicQueue
{
  /// A queued pixel (y << 16 | x). A pixel is queued in bucket floor(D) when its D first falls
  /// into that bucket; an entry in a bucket above the pixel's floor(D) was superseded by a
  /// shorter path, so every pixel is settled once.
  struct Entry
  {
    std::uint32_t position;
  };
  /// The bucket queue: what it queued with floor(D) = b is in near[b % Near] while b is
  /// less than Near buckets ahead of the one being settled (memory that stays in cache), and in
  /// far[b] otherwise.
  struct Buckets
  {
    static constexpr std::size_t Near = 16;
    std::vector<Entry> near[Near];
    std::vector<std::vector<Entry>> far;
  };
  Buckets buckets;
  /// Eight step costs per pixel, made where the sweep goes (see GeodesicSweep.h in the sources);
  /// only those are ever written, so the memory of the others is never touched.
  LargeBufferVector<float> costs;
  int box[4] = { 0, -1, 0, -1 }; ///< pixels reached by the last call: x0, x1, y0, y1
};

/// D(x; M, grad I) of eq. 1 on the 8-neighbour graph of the pixels with the step costs above:
/// 0 on the mask, +infinity where no path reaches or where D would exceed `maximum` (paths are
/// not followed beyond it: a region D <= tau needs nothing more). Exact for that graph (a
/// Dijkstra sweep with a bucket queue on the calling thread, see GeodesicSweep.h in the
/// sources). distance is reused when it has the right size. Returns the number of pixels
/// reached.
int GeodesicDistance(const Raster<unsigned char>& mask, const GeodesicSteps& steps,
  Raster<float>& distance, float maximum = std::numeric_limits<float>::infinity(),
  GeodesicQueue* queue = nullptr);

/// Buffers the segmentation reuses between calls: a caller that segments again and again (an
/// interactive pipeline) keeps one and saves allocating fresh memory each time.
struct SegmentationWorkspace
{
  Raster<float> grey, smooth, distance;
  GeodesicQueue queue;
  Raster<unsigned char> mask;
  Raster<int> before;
  std::vector<int> part, boxLabels;
  std::vector<unsigned char> seen, holeSeen;
  std::vector<std::size_t> stack;
};

/**
 * Segments the strokes in order into an index image. Stroke k's region is the 4-connected part
 * of {D <= tau} that holds most of its mask, with its holes of unlabelled pixels filled. Where
 * it overlaps an earlier region j by at least coverFraction of j's pixels, it covers j there;
 * otherwise it leaves j's pixels to j. A region that loses all its pixels disappears; labels are
 * renumbered 1..K in order of the strokes that made them; each region keeps only its largest
 * 4-connected part. strokeRegions[k] is the label holding most of stroke k's mask (0 if none).
 * progress, when given, is called with a fraction in [0, 1] and returns false to abort (then the
 * result is empty).
 */
bool SegmentRegions(const std::vector<Stroke>& strokes, const GeodesicSteps& steps,
  const SegmentationOptions& options, Raster<int>& regions, std::vector<int>& strokeRegions,
  const std::function<bool(double)>& progress = {}, SegmentationWorkspace* workspace = nullptr);

/**
 * Grey image, bilateral smoothing, Sobel gradient and SegmentRegions in one call, with the same
 * result as those steps on the whole image; but the smoothing and the gradient are made only in
 * the 32 x 32 tiles the geodesic distance reaches (D <= tau), and the region steps work in the
 * box of the pixels reached. Bad input throws tfd::Error as for SegmentStrokes; progress as for
 * SegmentRegions.
 */
bool SegmentImage(const Raster<float>& image, const std::vector<Stroke>& strokes,
  const SegmentationOptions& options, Raster<int>& regions, std::vector<int>& strokeRegions,
  const std::function<bool(double)>& progress = {}, SegmentationWorkspace* workspace = nullptr);

/**
 * The whole of section IV-A on an image of 1, 3 or 4 channels (grey levels 0..255): grey,
 * bilateral smoothing, Sobel gradient, the regions of the strokes, their boundaries, key points
 * and splines with shared boundaries unified. Throws tfd::Error on bad input (an empty image,
 * another number of channels, no strokes, a stroke outside the image, options out of range).
 * progress as for SegmentRegions; on abort the result is empty.
 */
Segmentation SegmentStrokes(const Raster<float>& image, const std::vector<Stroke>& strokes,
  const SegmentationOptions& options, const BoundarySplineOptions& splineOptions = {},
  const std::function<bool(double)>& progress = {}, SegmentationWorkspace* workspace = nullptr);

} // namespace tfd

#endif
