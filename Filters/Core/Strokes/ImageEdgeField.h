// ImageEdgeField: the image edge fields of paper 1, section III, in the pixel frame of
// LineSingularity.h.
//
// Where the image gradient is strong the edge direction is known: perpendicular to the gradient.
// A photograph's gradient is noise at the scale of a pixel, so by default the direction is the
// gradient's structure tensor averaged over a scale that follows the image's size, and strong
// means coherent there. Elsewhere it is propagated from there, here by the discrete harmonic fill of RegionSmoothing.h
// (the strong pixels held fixed, the weak ones solved for).
// - TIEF, the tensor-based field: at strong pixels the unit tensor t t^T of the edge direction t
//   (so the minor eigenvector lies along the gradient); its three components are filled.
// - VIEF, the vector-based field: at strong pixels the gradient turned by pi/2 counterclockwise,
//   normalised; its two components are filled, and the result v is given as the tensor v v^T.
//   Opposite vectors on the two walls of a shape cancel in between, which is why the paper
//   prefers TIEF.
// Both results have the edge direction as their major eigenvector.
#ifndef tfd_ImageEdgeField_h
#define tfd_ImageEdgeField_h

#include "LineSingularity.h"
#include "SymmetricTensor.h"

#include <vector>

namespace tfd
{

enum class EdgeFieldKind
{
  Tensor, ///< TIEF
  Vector  ///< VIEF
};

struct ImageEdgeFieldOptions
{
  EdgeFieldKind kind = EdgeFieldKind::Tensor;
  double sigma = 1.0;          ///< Gaussian derivative filters on the grey image (pixels)
  double strongFraction = 0.2; ///< without a scale: strong where |grad| >= strongFraction * max |grad|, in (0, 1]
  /// The integration scale of the gradient's structure tensor, a fraction of the image's larger
  /// side (0.02: 12 pixels for 600 x 400). A pixel is strong where the averaged tensor's
  /// coherence (e_1 - e_2) / (e_1 + e_2 + contrast * mean(e_1 + e_2)) is at least `confidence`,
  /// and its edge direction is the tensor's minor eigenvector. 0: the paper's per-pixel
  /// gradient and strongFraction.
  double scale = 0.02;
  double confidence = 0.5; ///< in [0, 1]
  double contrast = 0.1;   ///< >= 0
  int iterations = 0;          ///< 0: exact harmonic fill; n > 0: n Gauss-Seidel sweeps
};

struct ImageEdgeField
{
  int width = 0;
  int height = 0;
  std::vector<SymmetricTensor> tensors;  ///< per pixel, row order, y down
  std::vector<unsigned char> strong;      ///< 1 where the gradient fixed the value
  std::vector<double> vectors;            ///< VIEF only: the filled vector field, x y per pixel
};

/// The edge field of an image (1, 3 or 4 channels; grey is the mean of the colour channels).
/// Throws tfd::Error for an empty image, bad options, or an image without any gradient.
ImageEdgeField ComputeImageEdgeField(
  const Raster<float>& image, const ImageEdgeFieldOptions& options = {});

} // namespace tfd

#endif
