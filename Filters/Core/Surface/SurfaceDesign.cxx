#include "SurfaceDesign.h"

#include "Error.h"
#include "Parallel.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numeric>
#include <sstream>
#include <string>
#include <utility>

namespace tfd
{

namespace
{
using Vector3 = Eigen::Vector3d;

Vector3 ToEigen(const SurfaceMesh::Vector& a)
{
  return { a[0], a[1], a[2] };
}

bool Finite(const SurfaceMesh::Vector& a)
{
  return std::isfinite(a[0]) && std::isfinite(a[1]) && std::isfinite(a[2]);
}

std::string Name(std::size_t index)
{
  return "surface element " + std::to_string(index);
}

std::string Format(const SurfaceMesh::Vector& a)
{
  std::ostringstream s;
  s << "(" << a[0] << ", " << a[1] << ", " << a[2] << ")";
  return s.str();
}

// The part of `direction` in the plane normal to `normal`, unit; zero where it has none.
Vector3 Tangent(const Vector3& direction, const Vector3& normal)
{
  const Vector3 t = direction - direction.dot(normal) * normal;
  return t.norm() > 1e-9 * direction.norm() ? Vector3(t.normalized()) : Vector3(Vector3::Zero());
}
} // namespace

SurfaceMesh::Vector DefaultReferenceAxis(const SurfaceMesh::Vector& normal)
{
  if (std::abs(normal[0]) > std::cos(25.0 * 3.14159265358979323846 / 180.0))
  {
    return { 0.0, 1.0, 0.0 };
  }
  return { 1.0, 0.0, 0.0 };
}

SurfaceDesign::SurfaceDesign(const SurfaceMesh& mesh, double decay, double tolerance)
  : Mesh(&mesh)
  , Mapper(mesh)
  , Locator(mesh)
  , Decay(decay)
  , Tolerance(tolerance)
{
  if (!(decay >= 0.0) || !std::isfinite(decay) || !(tolerance >= 0.0) || !std::isfinite(tolerance))
  {
    throw Error("a surface design's decay and tolerance must be finite numbers >= 0");
  }
}

PlacedElement SurfaceDesign::Place(const SurfaceElement& element, std::size_t index) const
{
  PlacedElement placed = this->Locate(element, index);
  this->Carry(placed);
  return placed;
}

PlacedElement SurfaceDesign::Locate(const SurfaceElement& element, std::size_t index) const
{
  const SurfaceMesh& m = *this->Mesh;
  if (!Finite(element.center))
  {
    throw Error(Name(index) + ": its centre must be finite");
  }
  if ((element.reference && !Finite(*element.reference)) ||
    (element.direction && !Finite(*element.direction)))
  {
    throw Error(Name(index) + ": its reference and direction must be finite");
  }
  DesignElement pattern = element.pattern;
  pattern.center = { 0.0, 0.0 };
  if (element.direction && pattern.type == ElementType::Regular)
  {
    pattern.direction = { 1.0, 0.0 }; // checked below, in 3D
  }
  const std::string why = ValidateElement(pattern);
  if (!why.empty())
  {
    throw Error(Name(index) + ": " + why);
  }

  PlacedElement placed;
  double distance = 0.0;
  placed.point = this->Locator.Closest(element.center, &distance);
  const double far = 0.05 * m.BoundingDiagonal();
  if (distance > far)
  {
    std::ostringstream s;
    s << Name(index) << ": its centre " << Format(element.center) << " is " << distance
      << " from the surface, farther than 5% of the surface's bounding-box diagonal (" << far
      << ")";
    throw Error(s.str());
  }
  const Vector3 normal = ToEigen(PointNormal(m, placed.point));
  const Vector3 axis = ToEigen(element.reference ? *element.reference
                                                : DefaultReferenceAxis(PointNormal(m, placed.point)));
  const Vector3 reference = Tangent(axis, normal);
  if (reference.isZero())
  {
    throw Error(Name(index) + ": its reference direction " + Format({ axis[0], axis[1], axis[2] }) +
      " is along the surface normal at its centre");
  }
  placed.reference = { reference[0], reference[1], reference[2] };
  if (element.direction && pattern.type == ElementType::Regular)
  {
    const Vector3 d = Tangent(ToEigen(*element.direction), normal);
    if (d.isZero())
    {
      throw Error(Name(index) + ": its direction " + Format(*element.direction) +
        " is the zero vector or along the surface normal at its centre");
    }
    const double angle = std::atan2(normal.dot(reference.cross(d)), reference.dot(d));
    pattern.direction = { std::cos(angle), std::sin(angle) };
  }

  Design defaults;
  defaults.decay = this->Decay;
  placed.term = CompileTerm(pattern, EffectiveDecay(defaults, pattern), this->Tolerance);
  placed.reach = placed.term.cutoffRadius;
  return placed;
}

void SurfaceDesign::Carry(PlacedElement& placed) const
{
  placed.map = this->Mapper.Map(placed.point, placed.reference, placed.reach);
  const std::size_t n = placed.map.vertices.size();
  placed.u.resize(n);
  placed.v.resize(n);
  for (std::size_t j = 0; j < n; ++j)
  {
    const double r = placed.map.distance[j], theta = placed.map.angle[j];
    double u = 0.0, v = 0.0;
    AccumulateTerm(placed.term, r * std::cos(theta), r * std::sin(theta), 1.0, u, v);
    const std::complex<double> w = SurfaceMesh::Transport({ u, v }, placed.map.frame[j]);
    placed.u[j] = w.real();
    placed.v[j] = w.imag();
  }
}

void SurfaceDesign::SetElements(const std::vector<SurfaceElement>& elements)
{
  const std::int64_t n = static_cast<std::int64_t>(elements.size());
  std::vector<PlacedElement> placed(elements.size());
  ParallelForEach(0, n, [&](std::int64_t i) {
    placed[i] = this->Locate(elements[i], static_cast<std::size_t>(i));
  });
  // The maps, farthest reach first: an element's work grows with the area it reaches, so the
  // big ones start first and the small ones fill in behind them (ties in element order).
  std::vector<std::size_t> order(elements.size());
  std::iota(order.begin(), order.end(), std::size_t{ 0 });
  std::stable_sort(order.begin(), order.end(),
    [&](std::size_t a, std::size_t b) { return placed[a].reach > placed[b].reach; });
  ParallelForEach(0, n, [&](std::int64_t i) { this->Carry(placed[order[i]]); });
  this->Elements = elements;
  this->Placements = std::move(placed);
}

std::size_t SurfaceDesign::AddElement(const SurfaceElement& element)
{
  PlacedElement placed = this->Place(element, this->Elements.size());
  this->Elements.push_back(element);
  this->Placements.push_back(std::move(placed));
  return this->Elements.size() - 1;
}

void SurfaceDesign::SetElement(std::size_t i, const SurfaceElement& element)
{
  if (i >= this->Elements.size())
  {
    throw Error(Name(i) + " does not exist (the design has " +
      std::to_string(this->Elements.size()) + ")");
  }
  this->Placements[i] = this->Place(element, i);
  this->Elements[i] = element;
}

void SurfaceDesign::RemoveElement(std::size_t i)
{
  if (i >= this->Elements.size())
  {
    throw Error(Name(i) + " does not exist (the design has " +
      std::to_string(this->Elements.size()) + ")");
  }
  this->Elements.erase(this->Elements.begin() + static_cast<std::ptrdiff_t>(i));
  this->Placements.erase(this->Placements.begin() + static_cast<std::ptrdiff_t>(i));
}

void SurfaceDesign::SetInput(const SurfaceField& field, double weight)
{
  const std::size_t np = static_cast<std::size_t>(this->Mesh->NumberOfPoints());
  if (!std::isfinite(weight))
  {
    throw Error("a surface design's input weight must be finite");
  }
  if (weight != 0.0 &&
    (field.u.size() != np || field.v.size() != np || (!field.mu.empty() && field.mu.size() != np)))
  {
    throw Error("a surface design's input field needs one value per vertex (" +
      std::to_string(np) + "); it has " + std::to_string(field.u.size()));
  }
  this->Input = weight != 0.0 ? field : SurfaceField{};
  this->InputWeight = weight;
}

SurfaceField SurfaceDesign::Field() const
{
  const std::size_t np = static_cast<std::size_t>(this->Mesh->NumberOfPoints());
  SurfaceField f;
  f.u.assign(np, 0.0);
  f.v.assign(np, 0.0);
  if (this->InputWeight != 0.0)
  {
    for (std::size_t p = 0; p < np; ++p)
    {
      f.u[p] = this->InputWeight * this->Input.u[p];
      f.v[p] = this->InputWeight * this->Input.v[p];
    }
    for (double mu : this->Input.mu)
    {
      f.mu.push_back(this->InputWeight * mu);
    }
  }
  for (const PlacedElement& e : this->Placements)
  {
    for (std::size_t j = 0; j < e.map.vertices.size(); ++j)
    {
      f.u[e.map.vertices[j]] += e.u[j];
      f.v[e.map.vertices[j]] += e.v[j];
    }
  }
  return f;
}

std::vector<SurfaceElement> SurfaceElementsOf(const Design& design)
{
  std::vector<SurfaceElement> elements;
  for (const DesignElement& e : design.elements)
  {
    SurfaceElement s;
    s.pattern = e;
    s.center = e.worldCenter;
    s.reference = e.reference;
    if (e.type == ElementType::Regular)
    {
      s.direction = e.worldDirection;
    }
    elements.push_back(s);
  }
  return elements;
}

} // namespace tfd
