// StrokeFields: the three tensor fields of stroke-driven design and their combination
// (paper 2, section IV-B, eq. 3-5).
//
// Every field here is a raster in the pixel frame of LineSingularity.h (x right, y down) with one
// planar tensor and one weight per pixel, region by region: the pixels with region label k get
// region k's field, built from region k's own splines and strokes only.
//
// Conventions (docs/strokes.md):
// - The three fields are the paper's tensors, eq. 4 of a direction v: T = v v^T / |v|^2 (unit
//   trace). Their major eigenvector points ACROSS the designed lines: along the gradient of the
//   distance to the line singularities (T_L), perpendicular to the stroke tangent (T_U), along
//   the colour gradient (T_C). A pixel with no direction gets the zero tensor.
// - The combination (eq. 3) is turned by 90 degrees, T -> tr(T) I - T, which swaps the
//   eigenvectors and keeps the eigenvalues: the combined field's MAJOR eigenvector is the
//   designed line direction (tangent to continuous splines, along strokes, along colour edges).
// - Which splines shape a region's line field: a side of a spline that is flagged continuous
//   makes the field on that side follow the spline's tangent; a side flagged discontinuous
//   imposes nothing, and the field there follows its own data (strokes, colour). So region k
//   uses the splines of region k whose inward side is continuous and the splines of every other
//   region whose outward side is continuous (a dual line singularity shapes neither side).
// - Outside every region (label 0) there are no strokes: the field there is the colour field
//   plus the line field of the splines whose outward side is continuous.
#ifndef tfd_StrokeFields_h
#define tfd_StrokeFields_h

#include "LineSingularity.h"
#include "SymmetricTensor.h"

#include <memory>
#include <vector>

namespace tfd
{

/// A tensor per pixel and a weight per pixel (both in row order, y down).
struct WeightedTensorRaster
{
  int width = 0;
  int height = 0;
  std::vector<SymmetricTensor> tensors;
  std::vector<double> weights;
  /// The line field only: d_L per pixel (infinity where no line counts for the pixel's region).
  std::vector<double> distances;
};

struct StrokeFieldOptions
{
  double colorSigma = 1.0;  ///< standard deviation of the Gaussian derivative filters (pixels)
  /// The colour structure tensor's integration scale: the standard deviation of the Gaussian
  /// that averages it, as a fraction of the image's larger side (0.02: 12 pixels for 600 x 400).
  /// 0 leaves it per pixel, as paper 2 prints it, with the confidence e_1 / e_1^max.
  double colorScale = 0.02;
  /// With an integration scale, the confidence is the coherence (e_1 - e_2) / (e_1 + e_2 + eps),
  /// eps = colorContrast times the image's mean e_1 + e_2: a direction is trusted where it is
  /// clear and the image's contrast there is not far below its average.
  double colorContrast = 0.1;
  int tangentOffset = 3;    ///< zeta of v_j = (p_{j+zeta} - p_{j-zeta}) / 2
  int neighbours = 5;       ///< stroke points averaged for T_U (the nearest ones)
  double basisLength = 5.0; ///< b(x, p) = exp(-|x - p| / basisLength)
  int lineMargin = 8;       ///< a region's lines are searched in its bounding box grown by this
  /// Within this many pixels of a line that counts, the user and colour weights fade in as
  /// (d_L / band)^2, so the field is exactly tangent on a continuous side (0: eq. 3 as printed,
  /// which is not continuous wherever the other weights are not zero at the line).
  double continuityBand = 6.0;
};

/// The line tensor field T_L and its weight w_L = 1 - d_L / d_L^max, d_L^max the largest
/// distance in the pixel's region (pixels of a region with no line that counts get weight 0 and
/// the zero tensor). d_L is the exact Euclidean distance transform to the pixels the counting
/// splines pass through; its Sobel gradient gives the direction; on the lines themselves, where
/// that gradient vanishes, the spline's own normal is used. `regions` is the label image.
WeightedTensorRaster LineTensorField(const Raster<int>& regions,
  const std::vector<LineSingularitySpline>& splines, const StrokeFieldOptions& options = {});

/// The user tensor field T_U (eq. 5) of the strokes, strokeRegions[i] the region stroke i belongs
/// to, and its weight w_U = 1 - d_U / d_U^max (d_U the distance to the nearest stroke point of
/// the pixel's region). Strokes are resampled at unit spacing along their polylines first. Pixels
/// of label 0 and of regions without strokes get weight 0 and the zero tensor. A stroke of one
/// point has no tangent and is skipped.
WeightedTensorRaster UserTensorField(const Raster<int>& regions,
  const std::vector<Stroke>& strokes, const std::vector<int>& strokeRegions,
  const StrokeFieldOptions& options = {});

/// The colour tensor field T_C: the structure tensor of the Gaussian first derivatives of every
/// channel of `image` (1, 3 or 4 channels; a fourth, alpha, is ignored), averaged over
/// options.colorScale, scaled to unit trace, and its confidence in the weights (before the line
/// weight is taken off): the coherence described with colorContrast, or e_1 / e_1^max without
/// averaging.
WeightedTensorRaster ColorTensorField(
  const Raster<float>& image, const StrokeFieldOptions& options = {});

/// The combined field and the weights that made it.
struct CombinedTensorField
{
  int width = 0;
  int height = 0;
  std::vector<SymmetricTensor> tensors; ///< eq. 3 turned by 90 degrees (see above)
  std::vector<double> lineWeights, userWeights, colorWeights; ///< w_L, w_U, w_C (as used)
};

/// Eq. 3 with w_C = max(confidence - w_L, 0), w_U and w_C faded near counting lines as
/// options.continuityBand says. Where all three weights are zero the tensor is zero. The three
/// rasters must have the same size (throws tfd::Error otherwise).
CombinedTensorField CombineTensorFields(const WeightedTensorRaster& line,
  const WeightedTensorRaster& user, const WeightedTensorRaster& color,
  const StrokeFieldOptions& options = {});

/// All of it: T_L, T_U and T_C of one image and combined. The three fields are kept in single
/// precision (d_L, its gradient, the colour structure tensor, T_U and d_U) and combined pixel by
/// pixel in double precision; T_U's five nearest points are chosen in float lanes (where two are
/// within about 1e-7 of each other in squared distance either may be taken), and d_U, the basis
/// functions b and their weighted mean are evaluated there to about 1e-7 relative.
/// UserTensorField alone evaluates eq. 5 wholly in double precision.
CombinedTensorField StrokeTensorField(const Raster<float>& image, const Raster<int>& regions,
  const std::vector<LineSingularitySpline>& splines, const std::vector<Stroke>& strokes,
  const std::vector<int>& strokeRegions, const StrokeFieldOptions& options = {});

/// Buffers the construction reuses between calls: a caller that builds the field again and again
/// (an interactive pipeline, the benchmark) keeps one and saves allocating and first touching
/// fresh memory every time. The three fields are kept there in single precision and combined
/// pixel by pixel; only the combined field is written in double precision (LineTensorField,
/// UserTensorField and ColorTensorField give a field alone).
struct StrokeFieldWorkspace
{
  StrokeFieldWorkspace();
  ~StrokeFieldWorkspace();
  StrokeFieldWorkspace(const StrokeFieldWorkspace&) = delete;
  StrokeFieldWorkspace& operator=(const StrokeFieldWorkspace&) = delete;

  struct Scratch;
  std::unique_ptr<Scratch> scratch;
};

/// The same into `out`, with the workspace's buffers.
void StrokeTensorField(const Raster<float>& image, const Raster<int>& regions,
  const std::vector<LineSingularitySpline>& splines, const std::vector<Stroke>& strokes,
  const std::vector<int>& strokeRegions, const StrokeFieldOptions& options,
  CombinedTensorField& out, StrokeFieldWorkspace& workspace);

/// The tensor turned by 90 degrees, tr(T) I - T: same eigenvalues, eigenvectors swapped.
inline SymmetricTensor TurnQuarter(const SymmetricTensor& t)
{
  return { t.yy, -t.xy, t.xx };
}

} // namespace tfd

#endif
