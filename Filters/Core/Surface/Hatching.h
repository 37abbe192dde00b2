// Hatching: pen-and-ink sketches of a surface from a tensor field on it (paper 1, section VIII:
// "pen-and-ink sketches"; Hertzmann and Zorin 2000 hatch with the principal curvature
// directions, which paper 1 replaces by a designed field).
//
// Two families of evenly spaced hyperstreamlines, major and minor, are traced over the whole
// surface (EvenlySpacedSurfaceHyperstreamlines, both families at once on two threads). A drawing
// then projects them orthographically for a view, keeps what a depth buffer of the mesh says is
// visible, and inks them by the surface's tone under a light fixed to the viewer: the major
// family where the surface is darker than `hatchTone`, the minor family as cross-hatching where
// it is darker than `crossTone`, each line wider where the surface is darker. Silhouettes (the
// edges between triangles facing towards and away from the viewer) and boundaries are drawn
// over them. The drawing is a set of screen polylines, rasterized (anti-aliased) or written as
// SVG for print.
#ifndef tfd_Hatching_h
#define tfd_Hatching_h

#include "Raster.h"
#include "SurfaceTracing.h"

#include <string>
#include <vector>

namespace tfd
{

struct HatchingOptions
{
  double spacing = 0.0;   ///< distance between neighbouring lines of a family (3D, required)
  double testRatio = 0.5; ///< a line stops this fraction of the spacing from another (default 0.5)
  double stepSize = 0.25; ///< trace step in typical edge lengths (default 0.25)
  bool stopAtDegeneratePoints = true; ///< end lines at the field's degenerate points (default)
};

struct HatchingLines
{
  std::vector<SurfaceTrace> major, minor;
};

/// Traces the two families. Throws tfd::Error for a spacing that is not a finite positive number,
/// below a quarter of the typical edge length, or more than 20000 times smaller than the
/// surface, and for a field whose size is not the mesh's or has non-finite values.
HatchingLines TraceHatching(
  const SurfaceTransport& transport, const SurfaceField& field, const HatchingOptions& options);

struct HatchingView
{
  double azimuth = 0.0;   ///< degrees about the view-up axis (world y), default 0: looking down -z
  double elevation = 0.0; ///< degrees above the horizon, default 0
  int width = 900;        ///< pixels (default 900)
  int height = 0;         ///< pixels; 0: the surface's projected aspect ratio
  double hatchTone = 0.4; ///< darkness (1 - Lambert shade) above which major lines are drawn
  double crossTone = 0.7; ///< darkness above which minor lines cross them
  double lineWidth = 1.5; ///< pixels, the widest hatch line (the darkest surface)
  double silhouetteWidth = 2.0; ///< pixels
};

/// A visible piece of a line on the screen: pixel coordinates (x right, y down, Raster.h) and
/// the pen's width at each point.
struct InkLine
{
  enum Kind
  {
    Major = 0,
    Minor = 1,
    Silhouette = 2
  };
  std::vector<double> xy;
  std::vector<double> width;
  Kind kind = Major;
};

struct HatchingDrawing
{
  int width = 0, height = 0;
  std::vector<InkLine> lines; ///< hatches first, silhouettes last
};

/// The drawing of the lines on mesh seen from view. A mesh whose triangles turn clockwise seen
/// from outside (negative enclosed volume) is lit and culled as if turned the right way.
HatchingDrawing DrawHatching(
  const SurfaceMesh& mesh, const HatchingLines& lines, const HatchingView& view);

/// Black ink on white paper, one grey channel, anti-aliased.
Raster<unsigned char> RasterizeDrawing(const HatchingDrawing& drawing);

/// The drawing as an SVG document (polylines with round caps, widths in steps of 0.25 px).
std::string DrawingSvg(const HatchingDrawing& drawing);

} // namespace tfd

#endif
