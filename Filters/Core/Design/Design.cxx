#include "Design.h"

#include <cmath>
#include <sstream>

namespace tfd
{

std::string ValidateDomain(const Domain& d, long long maxPoints)
{
  std::ostringstream why;
  const auto& b = d.bounds;
  for (double v : b)
  {
    if (!std::isfinite(v))
    {
      return "bounds must be finite";
    }
  }
  if (!(b[0] < b[1]) || !(b[2] < b[3]))
  {
    why << "bounds must satisfy xmin < xmax and ymin < ymax (got [" << b[0] << ", " << b[1]
        << ", " << b[2] << ", " << b[3] << "])";
  }
  else if (!std::isfinite(b[1] - b[0]) || !std::isfinite(b[3] - b[2]))
  {
    // The grid's spacing would be infinite and its points NaN.
    why << "bounds must span a width and height below 1.8e308 (got [" << b[0] << ", " << b[1]
        << ", " << b[2] << ", " << b[3] << "])";
  }
  else if (d.resolution[0] < 2 || d.resolution[1] < 2)
  {
    why << "resolution must be at least 2 x 2 (got " << d.resolution[0] << " x "
        << d.resolution[1] << ")";
  }
  else if (static_cast<long long>(d.resolution[0]) * d.resolution[1] > maxPoints)
  {
    why << "resolution " << d.resolution[0] << " x " << d.resolution[1] << " exceeds the limit of "
        << maxPoints << " points";
  }
  else if (!((b[1] - b[0]) / (d.resolution[0] - 1) > 0.0) ||
    !((b[3] - b[2]) / (d.resolution[1] - 1) > 0.0))
  {
    // The spacing rounds to zero: every point of a row (or column) would be the same point.
    why << "bounds [" << b[0] << ", " << b[1] << ", " << b[2] << ", " << b[3]
        << "] are too close together for " << d.resolution[0] << " x " << d.resolution[1]
        << " points";
  }
  return why.str();
}

double TotalIndex(const Design& design)
{
  double sum = 0.0;
  for (const DesignElement& e : design.elements)
  {
    sum += ElementIndex(e);
  }
  return sum;
}

} // namespace tfd
