// DesignElement: one regular or singular design element (paper 1, section VI-A).
//
// Every element contributes a basis field  s * exp(-d |p - p0|^2) * B(p - p0)  to the design,
// where B is given by eq. (5) for a regular element, by eq. (6) and the matrices after it for a
// wedge, trisector, node, center or saddle, and by the N-th order formula for an element of any
// order. docs/design-elements.md writes the formulas out.
#ifndef tfd_DesignElement_h
#define tfd_DesignElement_h

#include <array>
#include <optional>
#include <string>

namespace tfd
{

enum class ElementType
{
  Regular,
  Wedge,
  Trisector,
  Node,
  Center,
  Saddle,
  Order
};

/// "regular", "wedge", "trisector", "node", "center", "saddle", "order".
const char* ElementTypeName(ElementType type);

/// Inverse of ElementTypeName; false for an unknown name.
bool ParseElementType(const std::string& name, ElementType& type);

struct DesignElement
{
  ElementType type = ElementType::Wedge;
  std::array<double, 2> center = { 0.0, 0.0 }; ///< p0
  /// Turns the element's pattern about its center, counterclockwise, radians:
  /// T'(p) = R T(R^-1 (p - p0)) R^T. Default 0.
  double rotation = 0.0;
  double scale = 1.0; ///< strength s; default 1
  /// Decay d >= 0 of the weight exp(-d |p - p0|^2); unset means "use the design's decay".
  std::optional<double> decay;
  /// Singular elements only: turns the tensor values (not the positions) by this angle,
  /// T'(p) = R T(p) R^T. A node or center with a twist strictly between 0 and pi/2 is a focus.
  /// Default 0.
  double twist = 0.0;
  /// Regular elements only: the eigenvector direction (need not be unit) and the magnitude rho0
  /// of eq. (5). Defaults (1, 0) and 1.
  std::array<double, 2> direction = { 1.0, 0.0 };
  double magnitude = 1.0;
  /// Order elements only: N >= 1 and the full-rank matrix [[a, b], [c, d]] (row major) of the
  /// N-th order formula; the index is sign(ad - bc) N / 2. Defaults 1 and the identity.
  /// N is at most MaximumOrder.
  int order = 1;
  std::array<double, 4> matrix = { 1.0, 0.0, 0.0, 1.0 };
  /// Surface designs only, in world space: the centre as given (snapped to the closest surface
  /// point when sampled), the direction the rotation is measured from (projected on the tangent
  /// plane; unset: the x axis, or y where x is nearly normal), and a regular element's
  /// direction (projected likewise). `center` and `direction` above are then unused.
  std::array<double, 3> worldCenter = { 0.0, 0.0, 0.0 };
  std::optional<std::array<double, 3>> reference;
  std::array<double, 3> worldDirection = { 1.0, 0.0, 0.0 };
};

/// The largest order an element may have.
constexpr int MaximumOrder = 64;

/// True for every type but Regular.
inline bool IsSingular(ElementType type)
{
  return type != ElementType::Regular;
}

/// The order N and matrix [[a, b], [c, d]] that the N-th order formula needs to reproduce a named
/// singular element (wedge: 1, I; trisector: 1, diag(1, -1); node: 2, I; center: 2, -I;
/// saddle: 2, diag(1, -1)); Order elements return their own.
void OrderForm(const DesignElement& element, int& order, std::array<double, 4>& matrix);

/// The tensor index the element produces at its center: +-N/2 for singular elements, 0 for
/// regular ones.
double ElementIndex(const DesignElement& element);

/// Empty if the element is well formed; otherwise what is wrong with it (non-finite numbers,
/// zero direction, singular matrix, order outside [1, MaximumOrder], negative decay).
std::string ValidateElement(const DesignElement& element);

} // namespace tfd

#endif
