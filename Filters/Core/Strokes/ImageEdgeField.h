// ImageEdgeField: the image edge fields of paper 1, section III, in the pixel frame of
// LineSingularity.h.
//
// Where the image gradient is strong the edge direction is known: perpendicular to the gradient.
// Elsewhere it is propagated from there, here by the discrete harmonic fill of RegionSmoothing.h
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
  double strongFraction = 0.2; ///< strong: |grad| >= strongFraction * max |grad|, in (0, 1]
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
