// Design: a replayable recipe for a planar tensor field: a sampling domain, a default decay and a
// list of design elements (paper 1, section VI-A). The field is the sum of the elements' basis
// fields (BasisField.h).
#ifndef tfd_Design_h
#define tfd_Design_h

#include "DesignElement.h"

#include <array>
#include <string>
#include <vector>

namespace tfd
{

struct Domain
{
  std::array<double, 4> bounds = { -1.0, 1.0, -1.0, 1.0 }; ///< xmin, xmax, ymin, ymax
  std::array<int, 2> resolution = { 256, 256 }; ///< grid points along x and y, each >= 2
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
};

struct Design
{
  std::string name; ///< free text, optional
  Domain domain;
  double decay = 1.0; ///< default decay d for elements that do not set their own; >= 0
  std::vector<DesignElement> elements;
  std::vector<FieldEdit> edits;
};

/// Empty if the domain is usable; otherwise why not (non-finite or empty bounds, fewer than two
/// points along an axis, more than maxPoints points in all).
std::string ValidateDomain(const Domain& domain, long long maxPoints);

/// The decay that applies to one element of a design.
inline double EffectiveDecay(const Design& design, const DesignElement& element)
{
  return element.decay ? *element.decay : design.decay;
}

/// Sum of the elements' indices: the total index the design asks for (paper 1, VI-A).
double TotalIndex(const Design& design);

} // namespace tfd

#endif
