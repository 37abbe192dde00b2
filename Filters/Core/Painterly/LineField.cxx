#include "detail/LineField.h"

#include <algorithm>
#include <cmath>

namespace tfd
{
namespace detail
{

LineField::LineField(
  int width, int height, const std::vector<SymmetricTensor>& tensors, double degenerateFraction)
  : Width(width)
  , Height(height)
  , W(tensors.size())
{
  double total = 0.0;
  for (std::size_t k = 0; k < tensors.size(); ++k)
  {
    this->W[k] = tfd::Deviator(tensors[k]);
    total += std::sqrt(std::norm(this->W[k])); // |W|, without std::hypot's cost
  }
  this->Floor = degenerateFraction * total / std::max<std::size_t>(1, tensors.size());
}

std::complex<double> LineField::Deviator(double x, double y) const
{
  x = std::min(std::max(x, 0.0), this->Width - 1.0);
  y = std::min(std::max(y, 0.0), this->Height - 1.0);
  const int x0 = std::min(static_cast<int>(x), std::max(0, this->Width - 2));
  const int y0 = std::min(static_cast<int>(y), std::max(0, this->Height - 2));
  const int x1 = std::min(x0 + 1, this->Width - 1), y1 = std::min(y0 + 1, this->Height - 1);
  const double fx = x - x0, fy = y - y0;
  const auto at = [this](int i, int j) { return this->W[static_cast<std::size_t>(j) * this->Width + i]; };
  return (1.0 - fy) * ((1.0 - fx) * at(x0, y0) + fx * at(x1, y0)) +
    fy * ((1.0 - fx) * at(x0, y1) + fx * at(x1, y1));
}

bool LineField::Major(double x, double y, double e[2]) const
{
  const std::complex<double> w = this->Deviator(x, y);
  if (!(std::norm(w) > this->Floor * this->Floor)) // |w| > Floor without std::hypot's cost
  {
    return false;
  }
  const double t = 0.5 * std::arg(w);
  e[0] = std::cos(t);
  e[1] = std::sin(t);
  return true;
}

double LineField::Curvature(double x, double y, const double e[2], double h) const
{
  const std::complex<double> ahead = this->Deviator(x + h * e[0], y + h * e[1]);
  const std::complex<double> behind = this->Deviator(x - h * e[0], y - h * e[1]);
  const std::complex<double> here = this->Deviator(x, y);
  // Moduli as square roots of the norms: std::abs is std::hypot, several times slower, and the
  // deviators are far from overflowing.
  const double a = std::sqrt(std::norm(ahead)), b = std::sqrt(std::norm(behind));
  const double c = std::sqrt(std::norm(here));
  if (!(a > this->Floor && b > this->Floor && c > this->Floor))
  {
    return 0.0;
  }
  const std::complex<double> du = (ahead / a - behind / b) / (2.0 * h);
  return 0.5 * (std::conj(here / c) * du).imag();
}

} // namespace detail
} // namespace tfd
