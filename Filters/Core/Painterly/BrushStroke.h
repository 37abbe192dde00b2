// BrushStroke: one stroke of a painting (Hertzmann 1998): a centre line swept by a round brush,
// one colour, and the layer that placed it. Coordinates are pixel coordinates as Raster.h
// defines them (x right, y down, pixel centres at integers).
#ifndef tfd_BrushStroke_h
#define tfd_BrushStroke_h

#include <array>
#include <vector>

namespace tfd
{

struct BrushStroke
{
  /// The centre line, in painting order; a single point is a round dab.
  std::vector<std::array<double, 2>> points;
  double radius = 1.0;                             ///< half the stroke's width, pixels (> 0)
  std::array<double, 3> color = { 0.0, 0.0, 0.0 }; ///< R, G, B in 0..255
  int layer = 0;                                   ///< 0 the coarsest
};

} // namespace tfd

#endif
