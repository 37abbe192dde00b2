// PainterlyRendering: a painting of an image whose brush strokes follow a tensor field on the
// image's grid (paper 1, VII; paper 2, V-B), layered after Hertzmann 1998 ("Painterly rendering
// with curved brush strokes of multiple sizes"):
//
// - Layers run coarse to fine, each with its brush radius R (halving by default). A layer blurs
//   the image with a Gaussian of standard deviation blurFactor * R (its reference) and lays a
//   grid of cells gridFactor * R wide over the painting so far. Where a cell's mean colour
//   distance between the painting and the reference exceeds `threshold`, a stroke starts at the
//   cell's pixel of largest distance (the first layer, on a bare canvas, starts one in the centre
//   of every cell, so the canvas is covered). A layer's strokes are drawn in an order shuffled
//   by the seed.
// - A stroke takes the reference's colour at its start and runs along the major eigenvector
//   of the field both ways: as a circular arc bent by the field's curvature there (paper 2,
//   the default) or traced step by step along the field (paper 1, Shape::Traced). Past
//   minLength each way it ends where the colour changes: where the reference is further than
//   `colorChange` from the stroke's colour, or (on a painted canvas) where the painting is
//   already closer to the reference than the stroke's colour is. It also ends at maxLength, at a
//   degenerate point, at the image border and where its layer is not allowed. Its centre line
//   keeps only the points it needs to stay within a quarter pixel of the path it took.
// - Where `finestLayer` is given (one entry per pixel), a pixel takes strokes of layers up to
//   its entry only: FinestLayersOfRegions makes it from a stroke design's regions (paper 2: large
//   strokes for the background, small ones for the details of the foreground).
//
// The result is deterministic for a seed, the same on any number of threads, and its stroke
// list drawn by RenderStrokes with the same render options gives the same bytes.
#ifndef tfd_PainterlyRendering_h
#define tfd_PainterlyRendering_h

#include "BrushStroke.h"
#include "Raster.h"
#include "StrokeRendering.h"
#include "SymmetricTensor.h"

#include <cstdint>
#include <functional>
#include <vector>

namespace tfd
{

struct PainterlyOptions
{
  enum class Shape
  {
    Bent,  ///< circular arcs of the field's curvature at the start (paper 2, V-B)
    Traced ///< polylines traced along the field (paper 1, VII; Hertzmann's spline strokes)
  };
  int layers = 3; ///< number of layers, 1 to 8, when `radii` is empty
  /// The coarsest brush radius as a fraction of the image's larger side; each finer layer
  /// halves it (every radius at least 2 pixels: a finer brush paints the pixel noise).
  double coarseRadius = 0.016;
  /// Explicit brush radii in pixels, coarse to fine (overrides layers and coarseRadius).
  std::vector<double> radii;
  double blurFactor = 0.5;  ///< reference blur sigma over R (0: the image itself)
  double gridFactor = 1.0;  ///< cell size over R, in (0, 4]
  double threshold = 12.0;  ///< mean colour distance (0..255 RGB) in a cell that earns a stroke
  double colorChange = 48.0; ///< colour distance from the stroke's colour that ends it
  double maxLength = 10.0;  ///< a stroke's longest centre line, in brush radii
  double minLength = 2.0;   ///< each half's length before the colour may end it, radii
  Shape shape = Shape::Bent;
  std::uint64_t seed = 1;
  StrokeRenderOptions render;
  /// Optional, width * height entries in row order: the finest layer a pixel takes strokes of.
  std::vector<int> finestLayer;
};

struct Painting
{
  Raster<unsigned char> image;      ///< RGB
  std::vector<BrushStroke> strokes; ///< in drawing order
};

/// Throws tfd::Error naming the option that is out of range.
void CheckPainterlyOptions(const PainterlyOptions& options);

/// The brush radii the options give for an image of this size, coarse to fine.
std::vector<double> BrushRadii(const PainterlyOptions& options, int width, int height);

/**
 * Paints `image` (1, 3 or 4 channels, values 0..255; grey is painted in grey, alpha ignored)
 * along `field` (width * height pixel-frame tensors, row order, y down: its major eigenvector is
 * the stroke direction). Throws tfd::Error for an empty image, another number of channels,
 * values that are not finite, a field of another size or with values that are not finite, a
 * finestLayer of another size, or options out of range. progress, when given, is called with a
 * fraction in [0, 1] and returns false to abort (the result is then empty).
 */
Painting Paint(const Raster<float>& image, const std::vector<SymmetricTensor>& field,
  const PainterlyOptions& options = {}, const std::function<bool(double)>& progress = {});

/// paper 2's layers of a stroke design: pixels of region 0 (outside every stroke's region, the
/// background) take the coarsest layer only, the regions' pixels every layer.
std::vector<int> FinestLayersOfRegions(const Raster<int>& regions, int layers);

} // namespace tfd

#endif
