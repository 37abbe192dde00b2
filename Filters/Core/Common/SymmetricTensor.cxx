#include "SymmetricTensor.h"

#include <algorithm>
#include <cmath>

namespace tfd
{

EigenStructure Decompose(const SymmetricTensor& t)
{
  EigenStructure e;
  const double mu = IsotropicPart(t);
  const std::complex<double> w = Deviator(t);
  // sqrt rather than hypot: several times faster, and exact enough short of 1e154.
  double rho = std::sqrt(w.real() * w.real() + w.imag() * w.imag());
  if (!std::isfinite(rho))
  {
    rho = std::hypot(w.real(), w.imag());
  }
  e.majorValue = mu + rho;
  e.minorValue = mu - rho;
  e.anisotropy = 2.0 * rho;
  if (rho > 0.0)
  {
    // With w = rho e^{it}: (rho + Re w, Im w) = 2 rho cos(t/2) (cos t/2, sin t/2) and
    // (Im w, rho - Re w) = 2 rho sin(t/2) (cos t/2, sin t/2); take the one without cancellation.
    double x, y;
    if (w.real() >= 0.0)
    {
      x = rho + w.real();
      y = w.imag();
    }
    else
    {
      x = w.imag();
      y = rho - w.real();
    }
    const double n = std::sqrt(x * x + y * y);
    x /= n;
    y /= n;
    if (x < 0.0 || (x == 0.0 && y < 0.0))
    {
      x = -x;
      y = -y;
    }
    e.major[0] = x;
    e.major[1] = y;
    e.minor[0] = -y;
    e.minor[1] = x;
  }
  return e;
}

} // namespace tfd
