// Design: a replayable recipe for a planar tensor field: a sampling domain, a default decay and a
// list of design elements (paper 1, section VI-A). The field is the sum of the elements' basis
// fields, or, combined "exact", a sum in which each singular element is alone near its centre
// (BasisField.h).
#ifndef tfd_Design_h
#define tfd_Design_h

#include "DesignElement.h"

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace tfd
{

struct Domain
{
  std::array<double, 4> bounds = { -1.0, 1.0, -1.0, 1.0 }; ///< xmin, xmax, ymin, ymax
  std::array<int, 2> resolution = { 256, 256 }; ///< grid points along x and y, each >= 2
  /// A surface design's mesh file as the design names it (relative to the design file's
  /// folder unless absolute); empty for a planar design, which uses bounds and resolution.
  std::string surface;
};

/// A field a surface design adds its elements to: `field` (only "curvature", the surface's
/// curvature tensor) times `weight` (paper 1, VII: curvature plus elements).
struct InputField
{
  std::string field = "curvature";
  double weight = 1.0;
};

/// A field edit of a design's `edits` list (paper 1, VI-B), replayed in order after the
/// elements are summed (FieldEdits.h).
enum class EditType
{
  Rotate,  ///< turn the eigenvectors by `angle` (inside `region`, or everywhere)
  Reflect, ///< mirror them in the line at `angle` (inside `region`, or everywhere)
  Smooth,  ///< harmonic fill inside `region` (`iterations`, `uniform` weights)
  Cancel,  ///< cancel the degenerate points nearest `first` and `second`
  Move     ///< move the degenerate point nearest `first` to `second`
};

struct FieldEdit
{
  EditType type = EditType::Rotate;
  double angle = 0.0; ///< radians
  std::vector<std::array<double, 2>> region; ///< polygon; empty: everywhere (rotate, reflect)
  int iterations = 0;
  bool uniform = false;
  std::array<double, 2> first = { 0.0, 0.0 };
  std::array<double, 2> second = { 0.0, 0.0 };
  double radius = 0.0; ///< cancel, move: the least radius of the region changed (0: any)
  /// Surface designs: the region as a closed polyline of [x, y, z] points on the surface
  /// (SurfaceRegion.h; empty: everywhere), and first and second in 3D.
  std::vector<std::array<double, 3>> surfaceRegion;
  std::array<double, 3> surfaceFirst = { 0.0, 0.0, 0.0 };
  std::array<double, 3> surfaceSecond = { 0.0, 0.0, 0.0 };
};

/// How the elements' basis fields make the field.
enum class Combination
{
  Sum,  ///< paper 1's plain sum (the default)
  Exact ///< every singular element's centre is a degenerate point of its index and pattern
};

/// "sum", "exact".
const char* CombinationName(Combination combination);

/// Inverse of CombinationName; false for an unknown name.
bool ParseCombination(const std::string& name, Combination& combination);

struct Design
{
  std::string name; ///< free text, optional
  Combination combine = Combination::Sum;
  Domain domain;
  double decay = 1.0; ///< default decay d for elements that do not set their own; >= 0
  std::vector<DesignElement> elements;
  std::vector<FieldEdit> edits;
  /// Surface designs only: the field the elements are added to, if any.
  std::optional<InputField> input;
};

/// True for a design whose domain is a surface.
inline bool IsSurfaceDesign(const Design& design)
{
  return !design.domain.surface.empty();
}

/// Empty if the domain is usable; otherwise why not (non-finite or empty bounds, fewer than two
/// points along an axis, more than maxPoints points in all).
std::string ValidateDomain(const Domain& domain, long long maxPoints);

/// Empty if the elements can be combined as the design asks; otherwise why not (exact: two
/// singular elements share a centre, where neither could be alone).
std::string ValidateCombination(const Design& design);

/// The decay that applies to one element of a design.
inline double EffectiveDecay(const Design& design, const DesignElement& element)
{
  return element.decay ? *element.decay : design.decay;
}

/// Sum of the elements' indices: the total index the design asks for (paper 1, VI-A).
double TotalIndex(const Design& design);

} // namespace tfd

#endif
