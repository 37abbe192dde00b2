#include "DesignElement.h"

#include <cmath>
#include <sstream>

namespace tfd
{

namespace
{
struct TypeName
{
  ElementType type;
  const char* name;
};

constexpr TypeName TypeNames[] = { { ElementType::Regular, "regular" },
  { ElementType::Wedge, "wedge" }, { ElementType::Trisector, "trisector" },
  { ElementType::Node, "node" }, { ElementType::Center, "center" },
  { ElementType::Saddle, "saddle" }, { ElementType::Order, "order" } };

bool Finite(double v)
{
  return std::isfinite(v);
}
} // namespace

const char* ElementTypeName(ElementType type)
{
  for (const TypeName& t : TypeNames)
  {
    if (t.type == type)
    {
      return t.name;
    }
  }
  return "unknown";
}

bool ParseElementType(const std::string& name, ElementType& type)
{
  for (const TypeName& t : TypeNames)
  {
    if (name == t.name)
    {
      type = t.type;
      return true;
    }
  }
  return false;
}

void OrderForm(const DesignElement& element, int& order, std::array<double, 4>& matrix)
{
  // Eq. (6) and the matrices after it are the N-th order formula with these (N, matrix):
  // D^N (cos N theta, sin N theta) is (x, y) for N = 1 and (x^2 - y^2, 2xy) for N = 2.
  switch (element.type)
  {
    case ElementType::Wedge:
      order = 1;
      matrix = { 1.0, 0.0, 0.0, 1.0 };
      return;
    case ElementType::Trisector:
      order = 1;
      matrix = { 1.0, 0.0, 0.0, -1.0 };
      return;
    case ElementType::Node:
      order = 2;
      matrix = { 1.0, 0.0, 0.0, 1.0 };
      return;
    case ElementType::Center:
      order = 2;
      matrix = { -1.0, 0.0, 0.0, -1.0 };
      return;
    case ElementType::Saddle:
      order = 2;
      matrix = { 1.0, 0.0, 0.0, -1.0 };
      return;
    case ElementType::Order:
      order = element.order;
      matrix = element.matrix;
      return;
    case ElementType::Regular:
      order = 0;
      matrix = { 1.0, 0.0, 0.0, 1.0 };
      return;
  }
}

double ElementIndex(const DesignElement& element)
{
  if (!IsSingular(element.type))
  {
    return 0.0;
  }
  int order = 0;
  std::array<double, 4> m{};
  OrderForm(element, order, m);
  const double det = m[0] * m[3] - m[1] * m[2];
  return (det > 0.0 ? 0.5 : -0.5) * order;
}

std::string ValidateElement(const DesignElement& e)
{
  std::ostringstream why;
  if (!Finite(e.center[0]) || !Finite(e.center[1]))
  {
    why << "center must be finite";
  }
  else if (!Finite(e.rotation) || !Finite(e.scale) || !Finite(e.twist))
  {
    why << "rotation, scale and twist must be finite";
  }
  else if (e.decay && (!Finite(*e.decay) || *e.decay < 0.0))
  {
    why << "decay must be a finite number >= 0";
  }
  else if (e.type == ElementType::Regular)
  {
    if (!Finite(e.direction[0]) || !Finite(e.direction[1]) || !Finite(e.magnitude))
    {
      why << "direction and magnitude must be finite";
    }
    else if (e.direction[0] == 0.0 && e.direction[1] == 0.0)
    {
      why << "direction must not be the zero vector";
    }
  }
  else if (e.type == ElementType::Order)
  {
    const auto& m = e.matrix;
    if (e.order < 1 || e.order > MaximumOrder)
    {
      why << "order must be an integer from 1 to " << MaximumOrder;
    }
    else if (!Finite(m[0]) || !Finite(m[1]) || !Finite(m[2]) || !Finite(m[3]))
    {
      why << "matrix entries must be finite";
    }
    else if (m[0] * m[3] - m[1] * m[2] == 0.0)
    {
      why << "matrix must have full rank (ad - bc != 0)";
    }
  }
  return why.str();
}

} // namespace tfd
