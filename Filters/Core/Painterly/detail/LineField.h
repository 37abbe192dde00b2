// LineField: what the painterly strokes ask of a tensor field on the image grid: the major
// eigenvector anywhere between pixels, and the curvature of its integral curves (paper 2, V-B:
// strokes bent by the curvature computed from the tensor instead of traced streamlines).
// Private to the Painterly sources; not installed.
#ifndef tfd_LineField_h
#define tfd_LineField_h

#include "SymmetricTensor.h"

#include <complex>
#include <vector>

namespace tfd
{
namespace detail
{

/// A pixel-frame tensor raster (row order, y down) read through its deviator w = rho e^{2 i t}
/// (SymmetricTensor.h), interpolated bilinearly between pixel centres and clamped at the border.
class LineField
{
public:
  /// tensors has width * height entries. A point is degenerate where the interpolated |w| is
  /// below `degenerateFraction` of the mean |w| over the image.
  LineField(int width, int height, const std::vector<SymmetricTensor>& tensors,
    double degenerateFraction = 1e-3);

  /// The unit major eigenvector (cos t, sin t) at (x, y); false at a degenerate point.
  bool Major(double x, double y, double e[2]) const;

  /// The curvature d t / d s of the major field's integral curve through (x, y) along e (the
  /// major eigenvector there): with u = w / |w| = e^{2 i t}, d(2t)/ds = Im(conj(u) du/ds), the
  /// derivative taken by central differences h pixels either side. 0 where either side is
  /// degenerate. Positive turns from +x towards +y (clockwise on screen, y down).
  double Curvature(double x, double y, const double e[2], double h = 1.0) const;

private:
  std::complex<double> Deviator(double x, double y) const;
  int Width, Height;
  std::vector<std::complex<double>> W;
  double Floor = 0.0;
};

} // namespace detail
} // namespace tfd

#endif
