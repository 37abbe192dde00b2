// SymmetricTensor: a 2x2 symmetric tensor in the plane and its eigen-structure.
//
// Paper 1, section II, eq. (1): T = S + A, with S = mu * I the isotropic part and
// A = rho * [[cos t, sin t], [sin t, -cos t]] the deviator. The major eigenvector is at angle t/2,
// the minor one at t/2 + pi/2; the eigenvalues are mu + rho and mu - rho. A point where rho = 0 is
// degenerate: every direction is an eigenvector there.
//
// The deviator is handled as the complex number w = rho * e^{i t} = (xx - yy) / 2 + i xy, which
// turns rotations of tensor values into multiplications (R_r T R_r^T  <->  w e^{2 i r}).
#ifndef tfd_SymmetricTensor_h
#define tfd_SymmetricTensor_h

#include <complex>

namespace tfd
{

struct SymmetricTensor
{
  double xx = 0.0;
  double xy = 0.0;
  double yy = 0.0;
};

/// mu of eq. (1): half the trace, the scale of T's isotropic part S = mu I.
inline double IsotropicPart(const SymmetricTensor& t)
{
  return 0.5 * (t.xx + t.yy);
}

/// The deviator of T as the complex number (xx - yy) / 2 + i xy.
inline std::complex<double> Deviator(const SymmetricTensor& t)
{
  return { 0.5 * (t.xx - t.yy), t.xy };
}

/// The isotropic tensor mu I: what is left of T = S + A (eq. 1) once the deviator is taken out.
inline SymmetricTensor IsotropicTensor(double mu)
{
  return { mu, 0.0, mu };
}

/// The traceless tensor whose deviator is w: [[Re w, Im w], [Im w, -Re w]].
inline SymmetricTensor FromDeviator(std::complex<double> w)
{
  return { w.real(), w.imag(), -w.real() };
}

/// Eigenvalues, unit eigenvectors and anisotropy of one tensor.
struct EigenStructure
{
  double majorValue = 0.0; ///< mu + rho
  double minorValue = 0.0; ///< mu - rho
  double major[2] = { 0.0, 0.0 }; ///< unit major eigenvector; (0, 0) where rho == 0
  double minor[2] = { 0.0, 0.0 }; ///< unit minor eigenvector; (0, 0) where rho == 0
  double anisotropy = 0.0; ///< majorValue - minorValue = 2 rho
};

/// Eigen-structure of T. The eigenvector sign is chosen with angle t/2 in (-pi/2, pi/2].
EigenStructure Decompose(const SymmetricTensor& t);

} // namespace tfd

#endif
