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

const char* CombinationName(Combination combination)
{
  return combination == Combination::Exact ? "exact" : "sum";
}

bool ParseCombination(const std::string& name, Combination& combination)
{
  for (Combination c : { Combination::Sum, Combination::Exact })
  {
    if (name == CombinationName(c))
    {
      combination = c;
      return true;
    }
  }
  return false;
}

std::string ValidateCombination(const Design& design)
{
  if (design.combine != Combination::Exact)
  {
    return {};
  }
  const std::vector<DesignElement>& e = design.elements;
  for (std::size_t i = 0; i < e.size(); ++i)
  {
    for (std::size_t j = i + 1; j < e.size() && IsSingular(e[i].type); ++j)
    {
      const bool shared = IsSurfaceDesign(design) ? e[i].worldCenter == e[j].worldCenter
                                                  : e[i].center == e[j].center;
      if (IsSingular(e[j].type) && shared)
      {
        std::ostringstream why;
        why << "elements " << i << " and " << j << " are both singular at (";
        if (IsSurfaceDesign(design))
        {
          why << e[i].worldCenter[0] << ", " << e[i].worldCenter[1] << ", " << e[i].worldCenter[2];
        }
        else
        {
          why << e[i].center[0] << ", " << e[i].center[1];
        }
        why << "): combined exact, each needs a centre of its own";
        return why.str();
      }
    }
  }
  return {};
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
