// StrokeRendering: drawing a list of brush strokes into a painting, in list order, each stroke
// over the ones before it, and the emboss that lights the paint's relief (Hertzmann 2002, "Fast
// paint texture": every stroke also lays a height texture, composited like its colour, and the
// height field is shaded by one light).
//
// A stroke covers the pixels within `radius` of its centre line; its edge is anti-aliased by the
// coverage clamp(radius + 1/2 - d, 0, 1) of a pixel centre at distance d. Its height texture
// is a bead across the stroke (sqrt(1 - v^2), v the distance across it over the radius) ridged
// by bristles that run along it; the bristles' phase follows from the stroke's place in
// the list, so the same list always gives the same bytes.
//
// Drawing is per band of rows and front to back: a band's strokes are laid last to first, each
// beneath the ones after it, and where the paint above covers a pixel fully the strokes beneath
// are not computed there (a painting's first layer covers each pixel many times over). The
// result is the back-to-front one within float rounding.
#ifndef tfd_StrokeRendering_h
#define tfd_StrokeRendering_h

#include "BrushStroke.h"
#include "Raster.h"

#include <cstddef>
#include <vector>

namespace tfd
{

struct StrokeRenderOptions
{
  double opacity = 1.0; ///< in (0, 1]: how much of what lies beneath a stroke covers
  bool emboss = true;   ///< light the height field (false: the flat colours)
  /// The height of a stroke's bead over its radius: the paint's slopes, and so the emboss'
  /// contrast, grow with it, the same for every brush size.
  double embossRelief = 0.15;
  /// Pixels between the ridges of a stroke's bristles (>= 2: finer ridges alias into a moire
  /// that runs across the strokes).
  double bristleSpacing = 3.0;
};

/// The paint as it builds up: R, G, B (0..255) and the height of the paint per pixel.
struct StrokeCanvas
{
  Raster<float> color;  ///< 3 channels
  Raster<float> height; ///< 1 channel
  StrokeCanvas() = default;
  StrokeCanvas(int width, int height);
};

/// Throws tfd::Error naming the option that is out of range.
void CheckStrokeRenderOptions(const StrokeRenderOptions& options);

/// Draws strokes[first, last) into canvas in order; strokes[k]'s bristles are those of place k.
/// Bands of rows are drawn in parallel, each in a fixed order, so the result does not depend on
/// the number of threads. The height is laid only where the options emboss. Throws tfd::Error naming the stroke for
/// an empty centre line, a radius that is not a positive number or a point that is not finite.
void CompositeStrokes(const std::vector<BrushStroke>& strokes, std::size_t first,
  std::size_t last, StrokeCanvas& canvas, const StrokeRenderOptions& options);

/// The canvas as an 8-bit RGB image: the colours, lit by the emboss when the options ask for it
/// (a light from the top left; a flat area keeps its colour), rounded to whole levels.
Raster<unsigned char> FinishPainting(
  const StrokeCanvas& canvas, const StrokeRenderOptions& options);

/// CompositeStrokes of the list on a black canvas, a run of strokes of one layer at a time, then
/// FinishPainting: what Paint gives for its own stroke list and render options
/// (PainterlyRendering.h). Throws tfd::Error for a
/// size below 1 x 1 and as CompositeStrokes does.
Raster<unsigned char> RenderStrokes(const std::vector<BrushStroke>& strokes, int width,
  int height, const StrokeRenderOptions& options = {});

} // namespace tfd

#endif
