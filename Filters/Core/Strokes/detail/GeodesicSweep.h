// GeodesicSweep: the geodesic distance of eq. 1 (paper 2) over the 8-neighbour graph of the
// pixels, from step costs made tile by tile where the sweep goes.
//
// The sweep is Dijkstra's algorithm with a bucket queue of width 1 (Dial's): every step costs at
// least its length, 1 or sqrt 2, so a pixel taken from bucket floor(D) = b can no longer be
// improved by anything queued in b or later, and whatever it lowers goes to a later bucket.
//
// Step costs are kept eight to a pixel, one per neighbour in the order up-left, up, up-right,
// left, right, down-left, down, down-right: settling a pixel reads its own 32 bytes only, and
// needs its own tile only. (A step costs the same both ways, to the bit, so each cost is made
// twice, once from each end.) They are made for a 32 x 32 tile the first time the sweep needs
// one of its pixels. The sweep runs on the calling thread.
// Internal to tfdCoreStrokes: StrokeSegmentation.h is the public face.
#ifndef tfd_GeodesicSweep_h
#define tfd_GeodesicSweep_h

#include "StrokeSegmentation.h"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace tfd
{

/// Tiles of 1 << StepTileShift pixels a side: the unit in which step costs are made.
constexpr int StepTileShift = 5;
constexpr int StepTileSize = 1 << StepTileShift;

/// What one tile's step costs are made from, on fixed rectangles around the tile whose first
/// pixel is (X, Y): the smoothed grey levels on the tile grown by 2 pixels (Grey, rows of
/// GreyStride) and their gradient on the tile grown by 1 (Gx, Gy, rows of GradientStride).
/// Positions beyond the image hold the value of the nearest pixel inside it (the replicated
/// border of the Sobel filter); costs of steps leaving the image are never read.
struct StepTile
{
  static constexpr int GreyStride = StepTileSize + 4;
  static constexpr int GradientStride = StepTileSize + 2;
  int X = 0, Y = 0;
  std::vector<float> Grey = std::vector<float>(GreyStride * GreyStride);
  std::vector<float> Gx = std::vector<float>(GradientStride * GradientStride);
  std::vector<float> Gy = std::vector<float>(GradientStride * GradientStride);
  std::vector<std::uint8_t> Levels; ///< scratch for a preparer
};

/// Fills tile.Grey with grey(clamp(x), clamp(y)) around the tile, grey being a w x h image.
void FillTileGrey(StepTile& tile, const float* grey, int w, int h);
/// Fills tile.Gx and tile.Gy from an interleaved (d/dx, d/dy) w x h gradient, clamped likewise.
void FillTileGradient(StepTile& tile, const float* gradient, int w, int h);
/// Fills tile.Gx and tile.Gy with the 3x3 Sobel gradient (1/8 scaled, see SobelGradient) of
/// tile.Grey; at the image border the same values as SobelGradient of the whole image.
void TileSobel(StepTile& tile);

/// Fills tile.Grey and tile.Gx, tile.Gy for the tile at (tile.X, tile.Y); called the first time
/// the sweep needs the tile, once per tile and sweep.
using StepTilePreparer = std::function<void(StepTile& tile)>;

/**
 * D of eq. 1 from the seed pixels (indices y * w + x, D = 0), exact for the 8-neighbour graph
 * with the costs of GeodesicSteps, and +infinity where D would exceed `maximum`. `distance` must
 * hold +infinity at every pixel (see ResetGeodesicDistance). Uses q.costs for the step costs and
 * q.buckets for the queue; sets q.box. Returns the number of pixels reached. An exception from
 * `prepare` ends the sweep and propagates.
 */
int GeodesicSweep(int w, int h, const std::vector<std::size_t>& seeds, float gamma2,
  float maximum, Raster<float>& distance, GeodesicQueue& q, const StepTilePreparer& prepare);

/// Makes `distance` w x h and +infinity everywhere; when it has that shape already and
/// `onlyReached`, only the box q.box the last sweep reached is reset (the rest still is).
void ResetGeodesicDistance(int w, int h, Raster<float>& distance, const GeodesicQueue& q,
  bool onlyReached);

} // namespace tfd

#endif
