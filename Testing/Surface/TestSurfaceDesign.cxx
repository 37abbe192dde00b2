// Design elements on surfaces: on a flat sheet anywhere in 3D they are the planar design, the
// design turns with the surface, paper 1's six centres on a sphere, the reach and the input
// field, incremental updates, and the errors bad elements get.
#include "Meshes.h"
#include "Rotations.h"

#include "BasisField.h"
#include "Error.h"
#include "SurfaceDesign.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <complex>
#include <random>
#include <string>

using tfd::DesignElement;
using tfd::ElementType;
using tfd::SurfaceDesign;
using tfd::SurfaceElement;
using tfd::SurfaceMesh;
using tfdtest::SurfacePi;
using Vector3 = Eigen::Vector3d;

namespace
{
SurfaceMesh::Vector A(const Vector3& v)
{
  return { v[0], v[1], v[2] };
}
Vector3 E(const SurfaceMesh::Vector& a)
{
  return { a[0], a[1], a[2] };
}

Eigen::Matrix3d Matrix(const std::array<double, 9>& r)
{
  Eigen::Matrix3d m;
  m << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  return m;
}

Eigen::Matrix3d WorldTensor(const SurfaceMesh& m, const tfd::SurfaceField& f, SurfaceMesh::Id p)
{
  double t[9];
  m.FromFrame(p, { f.u[p], f.v[p] }, f.mu.empty() ? 0.0 : f.mu[p], t);
  return Matrix({ t[0], t[1], t[2], t[3], t[4], t[5], t[6], t[7], t[8] });
}

std::string ErrorOf(SurfaceDesign& design, const SurfaceElement& e)
{
  try
  {
    design.AddElement(e);
  }
  catch (const tfd::Error& error)
  {
    return error.what();
  }
  return "";
}

// One planar element of each kind (a focus is a twisted node; two orders with matrices of
// either sign), at random places, rotations, scales and decays in [-1, 1]^2.
std::vector<DesignElement> EveryKind(std::mt19937& random)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::vector<DesignElement> elements;
  for (ElementType type : { ElementType::Regular, ElementType::Regular, ElementType::Wedge,
         ElementType::Trisector, ElementType::Node, ElementType::Center, ElementType::Saddle,
         ElementType::Node, ElementType::Order, ElementType::Order })
  {
    DesignElement e;
    e.type = type;
    e.center = { 0.6 * unit(random), 0.6 * unit(random) };
    e.rotation = SurfacePi * unit(random);
    e.scale = 1.0 + 0.5 * unit(random);
    if (elements.size() % 2 == 1)
    {
      e.decay = 2.0 + unit(random);
    }
    e.direction = { unit(random), unit(random) };
    e.magnitude = 1.5;
    elements.push_back(e);
  }
  elements[7].twist = 0.5;
  elements[8].order = 3;
  elements[8].matrix = { 1.0, 0.5, -0.3, 2.0 };
  elements[9].order = 4;
  elements[9].matrix = { 0.2, 1.0, 1.0, 0.4 };
  return elements;
}
} // namespace

TEST(SurfaceDesign, OnAFlatSheetAnywhereIn3DIsThePlanarDesign)
{
  std::mt19937 random(2);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto R = tfdtest::RandomRotation(random);
  const Eigen::Matrix3d Q = Matrix(R);
  const Vector3 shift(1.5, 0.3, -0.7);
  const SurfaceMesh m = tfdtest::Build(tfdtest::FlatSheet(41, R, A(shift)));
  const std::vector<DesignElement> planar = EveryKind(random);
  // Each kind alone, then all together.
  for (std::size_t kind = 0; kind <= planar.size(); ++kind)
  {
    tfd::Design design;
    design.decay = 1.5;
    SurfaceDesign surface(m, design.decay, 1e-15);
    std::vector<SurfaceElement> elements;
    for (std::size_t i = 0; i < planar.size(); ++i)
    {
      if (kind < planar.size() && i != kind)
      {
        continue;
      }
      DesignElement e = planar[i];
      SurfaceElement s;
      s.pattern = e;
      s.center = A(Q * Vector3(e.center[0], e.center[1], 0.0) + shift);
      // A reference at angle beta in the sheet, tilted off it (it is projected): the planar
      // pattern then turns by beta more. The first regular element gives its direction in 3D.
      const double beta = i % 3 == 0 ? 0.0 : SurfacePi * unit(random);
      s.reference = A(Q * Vector3(std::cos(beta), std::sin(beta), 0.5 * unit(random)));
      if (i == 0)
      {
        s.direction = A(Q * Vector3(e.direction[0], e.direction[1], 0.7));
      }
      else
      {
        e.rotation += beta;
      }
      elements.push_back(s);
      design.elements.push_back(e);
    }
    surface.SetElements(elements);
    const tfd::SurfaceField field = surface.Field();
    const tfd::BasisField basis(design);
    double worst = 0.0;
    for (SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); ++p)
    {
      const Vector3 x = Q.transpose() * (E(m.Point(p)) - shift);
      double u = 0.0, v = 0.0;
      basis.Evaluate(x[0], x[1], u, v);
      Eigen::Matrix3d T = Eigen::Matrix3d::Zero();
      T.topLeftCorner<2, 2>() << u, v, v, -u;
      worst = std::max(worst, (Q * T * Q.transpose() - WorldTensor(m, field, p)).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(worst, 1e-9) << (kind < planar.size() ? tfd::ElementTypeName(planar[kind].type) : "all");
  }
}

TEST(SurfaceDesign, TurnsWithTheSurface)
{
  // Rotating the surface with the elements' centres, references and directions changes the
  // deviators in the vertex frames not at all, and turns the world tensors with it.
  std::mt19937 random(9);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto soup = tfdtest::Ellipsoid(4, 1.0, 0.8, 0.55);
  const Eigen::Matrix3d Q = Matrix(tfdtest::RandomRotation(random));
  auto turned = soup;
  for (std::size_t i = 0; i < soup.xyz.size(); i += 3)
  {
    const Vector3 x = Q * Vector3(soup.xyz[i], soup.xyz[i + 1], soup.xyz[i + 2]);
    for (int c = 0; c < 3; ++c)
    {
      turned.xyz[i + c] = x[c];
    }
  }
  const SurfaceMesh a = tfdtest::Build(soup), b = tfdtest::Build(turned);
  std::vector<SurfaceElement> first, second;
  for (const DesignElement& pattern : EveryKind(random))
  {
    SurfaceElement e;
    e.pattern = pattern;
    const Vector3 c = Vector3(unit(random), unit(random), unit(random)).normalized();
    e.center = A(c.cwiseProduct(Vector3(1.0, 0.8, 0.55)));
    e.reference = A(Vector3(unit(random), unit(random), unit(random)));
    if (pattern.type == ElementType::Regular && first.empty())
    {
      e.direction = A(Vector3(unit(random), unit(random), unit(random)));
    }
    first.push_back(e);
    e.center = A(Q * E(e.center));
    e.reference = A(Q * E(*e.reference));
    if (e.direction)
    {
      e.direction = A(Q * E(*e.direction));
    }
    second.push_back(e);
  }
  SurfaceDesign da(a, 2.0), db(b, 2.0);
  da.SetElements(first);
  db.SetElements(second);
  const tfd::SurfaceField fa = da.Field(), fb = db.Field();
  double worst = 0.0, worstWorld = 0.0, largest = 0.0;
  for (SurfaceMesh::Id p = 0; p < a.NumberOfPoints(); ++p)
  {
    worst = std::max({ worst, std::abs(fa.u[p] - fb.u[p]), std::abs(fa.v[p] - fb.v[p]) });
    largest = std::max(largest, std::hypot(fa.u[p], fa.v[p]));
    const Eigen::Matrix3d Ta = WorldTensor(a, fa, p), Tb = WorldTensor(b, fb, p);
    worstWorld = std::max(worstWorld, (Q * Ta * Q.transpose() - Tb).cwiseAbs().maxCoeff());
  }
  EXPECT_GT(largest, 0.1);
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(worstWorld, 1e-9);
}

TEST(SurfaceDesign, SixCentersOnASphereMakePaperOnesFigure11Field)
{
  // Paper 1, Fig. 11 (left): a center at each of the six axis points of the unit sphere.
  const SurfaceMesh m = tfdtest::Build(tfdtest::Icosphere(5));
  SurfaceDesign design(m, 2.0);
  std::vector<SurfaceElement> elements;
  for (int axis = 0; axis < 3; ++axis)
  {
    for (double sign : { -1.0, 1.0 })
    {
      SurfaceElement e;
      e.pattern.type = ElementType::Center;
      e.center = { 0.0, 0.0, 0.0 };
      e.center[axis] = sign;
      elements.push_back(e);
    }
  }
  design.SetElements(elements);
  const tfd::SurfaceField f = design.Field();

  // Near each centre its own pattern: the major eigenvector goes around it. In the centre's
  // frame, w e^{-2 i theta} is negative real where the major direction is at theta + pi/2.
  for (std::size_t i = 0; i < elements.size(); ++i)
  {
    const tfd::PlacedElement& placed = design.Placed(i);
    ASSERT_GE(tfd::PointVertex(m, placed.point), 0) << "the axis points are vertices";
    int near = 0;
    for (std::size_t j = 0; j < placed.map.vertices.size(); ++j)
    {
      const double r = placed.map.distance[j];
      if (r < 0.05 || r > 0.4)
      {
        continue;
      }
      const SurfaceMesh::Id q = placed.map.vertices[j];
      const std::complex<double> w(f.u[q], f.v[q]);
      const std::complex<double> own =
        SurfaceMesh::Transport(w, -placed.map.frame[j] - placed.map.angle[j]);
      EXPECT_LT(own.real(), -std::cos(2.0 * 10.0 * SurfacePi / 180.0) * std::abs(w))
        << "centre " << i << ", vertex " << q << " at distance " << r;
      ++near;
    }
    EXPECT_GT(near, 100);
  }

  // Continuous: along every edge, the value carried from one end differs from the other's by
  // at most a small multiple of the edge's length times the field's largest value (a frame
  // off by a quarter turn anywhere would differ by about the value itself).
  double largest = 0.0;
  for (SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); ++p)
  {
    largest = std::max(largest, std::hypot(f.u[p], f.v[p]));
  }
  double steepest = 0.0;
  for (SurfaceMesh::Id t = 0; t < m.NumberOfTriangles(); ++t)
  {
    const auto v = m.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      const SurfaceMesh::Id i = v[k], j = v[(k + 1) % 3];
      const std::complex<double> carried =
        SurfaceMesh::Transport({ f.u[i], f.v[i] }, m.Connection(t, k));
      const double length = (E(m.Point(i)) - E(m.Point(j))).norm();
      steepest = std::max(steepest, std::abs(carried - std::complex<double>(f.u[j], f.v[j])) /
          (length * largest));
    }
  }
  EXPECT_LT(steepest, 4.0);
  std::printf("six centres: largest |w| %.3g, steepest relative change %.3g per unit length\n",
    largest, steepest);
}

TEST(SurfaceDesign, ReachInputAndIncrementalUpdates)
{
  std::mt19937 random(4);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const SurfaceMesh m = tfdtest::Build(tfdtest::Ellipsoid(4, 1.0, 0.7, 0.5));
  std::vector<SurfaceElement> elements;
  for (const DesignElement& pattern : EveryKind(random))
  {
    SurfaceElement e;
    e.pattern = pattern;
    e.pattern.decay = 20.0;
    e.center = A(Vector3(unit(random), unit(random), unit(random)).normalized().cwiseProduct(
      Vector3(1.0, 0.7, 0.5)));
    elements.push_back(e);
  }
  // The reach: beyond it each element is below the tolerance, so the field differs from the
  // whole sums' by at most the number of elements times the tolerance; and it leaves vertices
  // out.
  SurfaceDesign whole(m, 1.0, 0.0), cut(m, 1.0, 1e-6);
  whole.SetElements(elements);
  cut.SetElements(elements);
  const tfd::SurfaceField fw = whole.Field(), fc = cut.Field();
  double difference = 0.0;
  for (SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); ++p)
  {
    difference = std::max(difference, std::hypot(fw.u[p] - fc.u[p], fw.v[p] - fc.v[p]));
  }
  EXPECT_LT(difference, elements.size() * 1e-6);
  for (std::size_t i = 0; i < elements.size(); ++i)
  {
    EXPECT_LT(static_cast<SurfaceMesh::Id>(cut.Placed(i).map.vertices.size()), m.NumberOfPoints() / 2);
    EXPECT_EQ(static_cast<SurfaceMesh::Id>(whole.Placed(i).map.vertices.size()), m.NumberOfPoints());
  }

  // An input field with a weight adds to the elements' sum, its mu too.
  tfd::SurfaceField input;
  for (SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); ++p)
  {
    input.u.push_back(unit(random));
    input.v.push_back(unit(random));
    input.mu.push_back(unit(random));
  }
  cut.SetInput(input, 0.25);
  const tfd::SurfaceField fi = cut.Field();
  ASSERT_EQ(fi.mu.size(), input.mu.size());
  for (SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); ++p)
  {
    EXPECT_NEAR(fi.u[p], fc.u[p] + 0.25 * input.u[p], 1e-12);
    EXPECT_NEAR(fi.v[p], fc.v[p] + 0.25 * input.v[p], 1e-12);
    EXPECT_NEAR(fi.mu[p], 0.25 * input.mu[p], 1e-12);
  }
  cut.SetInput({}, 0.0);

  // Moving one element recomputes its map only, and gives the field of the moved design.
  std::vector<tfd::PlacedElement> before;
  for (std::size_t i = 0; i < elements.size(); ++i)
  {
    before.push_back(cut.Placed(i));
  }
  elements[3].center = A(Vector3(0.0, 0.7, 0.05));
  elements[3].pattern.rotation += 0.4;
  cut.SetElement(3, elements[3]);
  for (std::size_t i = 0; i < elements.size(); ++i)
  {
    const bool same = cut.Placed(i).map.vertices == before[i].map.vertices &&
      cut.Placed(i).u == before[i].u && cut.Placed(i).v == before[i].v;
    EXPECT_EQ(same, i != 3) << "element " << i;
  }
  SurfaceDesign fresh(m, 1.0, 1e-6);
  fresh.SetElements(elements);
  const tfd::SurfaceField fm = cut.Field(), ff = fresh.Field();
  EXPECT_EQ(fm.u, ff.u);
  EXPECT_EQ(fm.v, ff.v);
  cut.RemoveElement(3);
  EXPECT_EQ(cut.NumberOfElements(), elements.size() - 1);
}

TEST(SurfaceDesign, BadElementsGetClearErrors)
{
  const SurfaceMesh m = tfdtest::Build(tfdtest::Icosphere(2));
  SurfaceDesign design(m);
  SurfaceElement e;
  e.center = { 3.0, 0.0, 0.0 };
  EXPECT_NE(ErrorOf(design, e).find("farther than 5% of the surface's bounding-box diagonal"),
    std::string::npos)
    << ErrorOf(design, e);
  e.center = { std::nan(""), 0.0, 1.0 };
  EXPECT_NE(ErrorOf(design, e).find("centre must be finite"), std::string::npos);
  e.center = { 0.0, 0.0, 1.0 };
  e.reference = SurfaceMesh::Vector{ 0.0, 0.0, 2.0 };
  EXPECT_NE(ErrorOf(design, e).find("along the surface normal"), std::string::npos);
  e.reference.reset();
  e.pattern.type = ElementType::Order;
  e.pattern.order = 0;
  EXPECT_NE(ErrorOf(design, e).find("order must be"), std::string::npos);
  EXPECT_EQ(design.NumberOfElements(), 0u);
  // Just off the surface is fine: the element sits at the closest point.
  e.pattern.type = ElementType::Wedge;
  e.center = { 0.0, 0.0, 1.04 };
  EXPECT_EQ(ErrorOf(design, e), "");
  EXPECT_THROW(design.SetInput(tfd::SurfaceField{ { 1.0 }, { 1.0 }, {} }, 1.0), tfd::Error);
  EXPECT_THROW(design.SetElement(5, e), tfd::Error);
  EXPECT_THROW(SurfaceDesign(m, -1.0), tfd::Error);
}
