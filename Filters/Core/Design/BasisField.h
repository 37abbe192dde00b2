// BasisField: the design's tensor field as a sum of decaying basis fields, ready to evaluate.
//
// Every element of paper 1 (section VI-A) reduces to one complex formula for the deviator
// w = (Txx - Tyy) / 2 + i Txy (see SymmetricTensor.h). With zeta = (x - x0) + i (y - y0):
//
//   w(zeta) = exp(-d |zeta|^2) * (A zeta^N + B conj(zeta)^N)
//
// N = 0 for a regular element (eq. 5), N = 1 or 2 for the elements of eq. (6), any N for the
// N-th order formula. A and B fold in the element's matrix, rotation, twist and scale
// (docs/design-elements.md derives them). Designed fields are traceless.
//
// Combined "exact" (Design::combine), every other term is also multiplied by an isolation factor
// of each singular element j, a radial function that vanishes at its centre c_j and is 1 away
// from it:
//
//   m_j(zeta) = 1 - exp(-(|zeta - c_j|^2 / rho_j^2)^p_j).
//
// rho_j is half the distance from c_j to the nearest other element's centre, and at most
// 1 / sqrt(d_j) where j decays. m_j vanishes to order 2 p_j > N_j at c_j, so there every term
// but j's own is smaller than j's A zeta^N + B conj(zeta)^N: w is a positive factor times j's
// pattern plus terms of higher order, and c_j is a degenerate point of j's index and type.
// p_j is the smallest such power that also keeps the other terms, damped, below a sixteenth of
// j's own pattern on the disk of radius IsolationDisk * rho_j (from bounds on both: |A| - |B| and |A| + |B| times
// the largest weight on the disk), so that no other zero lies in that disk; at most
// MaximumIsolationPower. The weaker an element beside its neighbours, the higher p_j and the
// sharper the rim of its disk. m_j is exactly 1 beyond rho_j (60 ln 2)^(1 / (2 p_j)), where
// exp(...) < 2^-60, and is computed only within that box: a point costs one factor per
// singular element whose box holds it, and elsewhere the field is the plain sum's. Degenerate
// points that Poincare-Hopf asks for still appear, outside the disks.
//
// Decay cut-off: a term is skipped where |zeta_x| or |zeta_y| exceeds a radius R beyond which
// (|A| + |B|) r^N exp(-d r^2) <= tolerance for every r >= R. Each point's |w| then differs from
// the full sum by at most (number of elements) * tolerance. A tolerance of 0 still skips terms
// below 1e-300, which cannot change a double sum.
#ifndef tfd_BasisField_h
#define tfd_BasisField_h

#include "Design.h"
#include "Grid.h"

#include <cstddef>
#include <vector>

namespace tfd
{

/// The grid a domain asks for: bounds as the outer points, resolution points per axis.
Grid DomainGrid(const Domain& domain);

/// One element in evaluation form: w = g * (P Re(zeta^N) + Q Im(zeta^N)), P = A + B,
/// Q = i (A - B), g = exp(-decay |zeta|^2).
struct BasisTerm
{
  double x0 = 0.0, y0 = 0.0;
  double decay = 0.0;
  double cutoffRadius = 0.0; ///< infinite when decay is 0
  int order = 0;
  double pr = 0.0, pi = 0.0, qr = 0.0, qi = 0.0;
  int factor = -1; ///< the term's own isolation factor (exact designs), -1 if none
};

/// The per-element formula (eq. 5, eq. 6 and the N-th order formula, with the rotation, twist
/// and scale folded in): the term of a valid element, centred at the origin, with the given
/// decay and the cut-off radius of `tolerance` (>= 0, as BasisField's). The plane and surfaces
/// (SurfaceDesign.h, at geodesic polar coordinates) both evaluate elements through it.
BasisTerm CompileTerm(const DesignElement& element, double decay, double tolerance);

/// Adds the term's deviator at zeta = (zx, zy) from its centre, times weight (an exact
/// design's isolation factors, else 1), to u and v: weight g (P Re zeta^N + Q Im zeta^N). No
/// cut-off.
void AccumulateTerm(const BasisTerm& term, double zx, double zy, double weight, double& u,
  double& v);

/// The disk around a singular element's centre, in units of its rho, where it is alone.
constexpr double IsolationDisk = 0.75;

/// The largest power p of an isolation factor.
constexpr int MaximumIsolationPower = 64;

/// The isolation factor of one singular element of an exact design:
/// m = 1 - exp(-(|zeta|^2 / rho^2)^power), exactly 1 where |zeta_x| or |zeta_y| > cutoffRadius.
struct IsolationFactor
{
  double x0 = 0.0, y0 = 0.0;
  double inverseRadius2 = 0.0; ///< 1 / rho^2
  int power = 1;
  double cutoffRadius = 0.0;

  double operator()(double zx, double zy) const;
};

class BasisField
{
public:
  /// Compiles a design whose elements have passed ValidateElement. tolerance >= 0 is the
  /// cut-off described above.
  explicit BasisField(const Design& design, double tolerance = 0.0);

  const std::vector<BasisTerm>& Terms() const { return this->Terms_; }
  /// Empty unless the design is combined exact.
  const std::vector<IsolationFactor>& Factors() const { return this->Factors_; }

  /// Deviator at one point.
  void Evaluate(double x, double y, double& u, double& v) const;

  /// Deviators at n points xy[k * stride], xy[k * stride + 1]; writes u[k], v[k].
  void EvaluatePoints(const double* xy, std::size_t n, std::size_t stride, double* u,
    double* v) const;

  /// Deviators at every grid point (size[0] * size[1] values each), row by row.
  void EvaluateGrid(const Grid& grid, double* u, double* v) const;

private:
  std::vector<BasisTerm> Terms_;
  std::vector<IsolationFactor> Factors_;
};

/// Evaluates a basis field on a grid, row range by row range. The weight is separable,
/// exp(-d(zx^2 + zy^2)) = exp(-d zx^2) exp(-d zy^2), so the sampler computes one exp per column
/// and term once, and one per row and term as it goes, instead of one per point and term.
/// EvaluateRows is const and rows are independent: disjoint ranges may run in parallel.
class GridSampler
{
public:
  GridSampler(const BasisField& field, const Grid& grid);

  /// Writes rows [rowBegin, rowEnd); u and v hold the grid's rows from firstRow on (the whole
  /// grid by default; a piece of it in a distributed run, with the same values bit for bit).
  void EvaluateRows(int rowBegin, int rowEnd, double* u, double* v, int firstRow = 0) const;

private:
  struct Span
  {
    int begin = 0, end = 0; ///< columns within the term's (or factor's) cut-off radius
  };
  // Exact designs: the factors of row y into `values` (one row per factor, within its span on
  // the row, into `spans`) and their product into `product`; the factors that reach the row into
  // `active`.
  void EvaluateFactors(double y, std::vector<double>& values, std::vector<double>& product,
    std::vector<Span>& spans, std::vector<int>& active) const;

  const BasisField& Field;
  Grid Grid_;
  std::vector<Span> Spans;
  std::vector<double> ColumnWeights; ///< exp(-d zx^2), one row of size[0] per term
  std::vector<Span> FactorSpans;
};

} // namespace tfd

#endif
