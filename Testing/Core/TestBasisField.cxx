// Basis fields against the paper's closed-form matrices, and the symmetries the design must have.
#include "BasisField.h"
#include "SymmetricTensor.h"

#include "ClosedForm.h"
#include "RandomDesign.h"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
using tfd::BasisField;
using tfd::Design;
using tfd::DesignElement;
using tfd::ElementType;

constexpr double Pi = 3.14159265358979323846;

Eigen::Matrix2d Sampled(const BasisField& field, double x, double y)
{
  double u, v;
  field.Evaluate(x, y, u, v);
  Eigen::Matrix2d t;
  t << u, v, v, -u;
  return t;
}

Eigen::Matrix2d Expected(const Design& d, double x, double y)
{
  Eigen::Matrix2d t = Eigen::Matrix2d::Zero();
  for (const DesignElement& e : d.elements)
  {
    t += tfdtest::Contribution(e, tfd::EffectiveDecay(d, e), x, y);
  }
  return t;
}

Eigen::Vector2d MajorOf(const Eigen::Matrix2d& t)
{
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(t);
  return solver.eigenvectors().col(1); // eigenvalues ascending: column 1 is the major one
}

Eigen::Vector2d DecomposedMajor(const BasisField& field, double x, double y)
{
  double u, v;
  field.Evaluate(x, y, u, v);
  const tfd::EigenStructure e = tfd::Decompose(tfd::FromDeviator({ u, v }));
  return { e.major[0], e.major[1] };
}

Design Single(ElementType type, double rotation, double scale)
{
  Design d;
  d.decay = 0.7;
  DesignElement e;
  e.type = type;
  e.center = { 0.3, -0.2 };
  e.rotation = rotation;
  e.scale = scale;
  d.elements.push_back(e);
  return d;
}

// The direction the major eigenvector must have at polar angle phi around an unrotated element:
// wedge phi/2, trisector -phi/2, node phi (radial), center phi + pi/2 (circles), saddle -phi.
double PatternAngle(ElementType type, double phi)
{
  switch (type)
  {
    case ElementType::Wedge:
      return phi / 2;
    case ElementType::Trisector:
      return -phi / 2;
    case ElementType::Node:
      return phi;
    case ElementType::Center:
      return phi + Pi / 2;
    case ElementType::Saddle:
      return -phi;
    default:
      return 0.0;
  }
}

class SingularElement : public ::testing::TestWithParam<ElementType>
{
};

TEST_P(SingularElement, MatchesClosedFormAtRotationsAndScales)
{
  for (double rotation : { 0.0, 0.4, -1.3, Pi / 2, 2.9 })
  {
    for (double scale : { 1.0, 0.25, 3.0 })
    {
      const Design d = Single(GetParam(), rotation, scale);
      const BasisField field(d);
      for (double r : { 0.05, 0.4, 1.1 })
      {
        for (int k = 0; k < 16; ++k)
        {
          const double phi = 2 * Pi * (k + 0.37) / 16;
          const double x = 0.3 + r * std::cos(phi), y = -0.2 + r * std::sin(phi);
          const Eigen::Matrix2d expected = Expected(d, x, y);
          const Eigen::Matrix2d got = Sampled(field, x, y);
          EXPECT_LT((got - expected).norm(), 1e-12 * (1.0 + expected.norm()));
          // Major eigenvector: the closed form's (Eigen's solver) and the pattern's own rule.
          const Eigen::Vector2d major = DecomposedMajor(field, x, y);
          EXPECT_LT(tfdtest::LineAngle(major, MajorOf(expected)), 1e-9);
          const double a = PatternAngle(GetParam(), phi - rotation) + rotation;
          EXPECT_LT(tfdtest::LineAngle(major, { std::cos(a), std::sin(a) }), 1e-9)
            << "rotation " << rotation << " phi " << phi;
        }
      }
    }
  }
}

TEST_P(SingularElement, IsTheOrderFormulaWithItsMatrix)
{
  const Design named = Single(GetParam(), 0.7, 1.3);
  Design order = named;
  DesignElement& e = order.elements[0];
  tfd::OrderForm(named.elements[0], e.order, e.matrix);
  e.type = ElementType::Order;
  const BasisField a(named), b(order);
  for (double x : { -0.9, 0.1, 0.8 })
  {
    for (double y : { -0.5, 0.35, 1.2 })
    {
      EXPECT_LT((Sampled(a, x, y) - Sampled(b, x, y)).norm(), 1e-14);
      EXPECT_LT((Sampled(b, x, y) - Expected(order, x, y)).norm(), 1e-12);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Elements, SingularElement,
  ::testing::Values(ElementType::Wedge, ElementType::Trisector, ElementType::Node,
    ElementType::Center, ElementType::Saddle),
  [](const auto& info) { return std::string(tfd::ElementTypeName(info.param)); });

TEST(RegularElement, GivesItsDirectionEverywhere)
{
  for (double rotation : { 0.0, 0.8 })
  {
    Design d;
    DesignElement e;
    e.type = ElementType::Regular;
    e.center = { 0.5, 0.5 };
    e.direction = { 1.0, 2.0 };
    e.magnitude = 2.5;
    e.rotation = rotation;
    d.elements.push_back(e);
    const BasisField field(d);
    const double a = std::atan2(2.0, 1.0) + rotation;
    for (double x = -2; x <= 2; x += 0.5)
    {
      for (double y = -2; y <= 2; y += 0.5)
      {
        EXPECT_LT(tfdtest::LineAngle(DecomposedMajor(field, x, y), { std::cos(a), std::sin(a) }),
          1e-12);
        // Eq. (5): the anisotropy is 2 rho0 times the decay weight.
        double u, v;
        field.Evaluate(x, y, u, v);
        const double w = std::exp(-d.decay * ((x - 0.5) * (x - 0.5) + (y - 0.5) * (y - 0.5)));
        EXPECT_NEAR(std::hypot(u, v), 2.5 * w, 1e-12);
      }
    }
  }
}

TEST(Design, SumOfTwoElementsIsTheSumOfTheirFields)
{
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial)
  {
    const Design both = tfdtest::RandomDesign(rng, 2);
    Design first = both, second = both;
    first.elements.pop_back();
    second.elements.erase(second.elements.begin());
    const BasisField fb(both), f1(first), f2(second);
    for (double x : { -1.2, 0.0, 0.7 })
    {
      for (double y : { -0.6, 0.2, 1.4 })
      {
        const Eigen::Matrix2d sum = Sampled(f1, x, y) + Sampled(f2, x, y);
        EXPECT_LT((Sampled(fb, x, y) - sum).norm(), 1e-13 * (1.0 + sum.norm()));
        EXPECT_LT((Sampled(fb, x, y) - Expected(both, x, y)).norm(), 1e-11 * (1.0 + sum.norm()));
      }
    }
  }
}

TEST(Design, RotatingTheDesignRotatesTheField)
{
  std::mt19937 rng(11);
  for (int trial = 0; trial < 25; ++trial)
  {
    const Design d = tfdtest::RandomDesign(rng, 8);
    const double phi = 0.3 + 0.5 * trial;
    const Eigen::Matrix2d r = tfdtest::Rotation(phi);
    Design turned = d;
    for (DesignElement& e : turned.elements)
    {
      const Eigen::Vector2d c = r * Eigen::Vector2d(e.center[0], e.center[1]);
      e.center = { c.x(), c.y() };
      e.rotation += phi;
    }
    const BasisField f(d), g(turned);
    std::uniform_real_distribution<double> unit(-1.5, 1.5);
    for (int k = 0; k < 50; ++k)
    {
      const Eigen::Vector2d p(unit(rng), unit(rng));
      const Eigen::Vector2d q = r.transpose() * p;
      const Eigen::Matrix2d expected = r * Sampled(f, q.x(), q.y()) * r.transpose();
      EXPECT_LT((Sampled(g, p.x(), p.y()) - expected).cwiseAbs().maxCoeff(), 1e-9);
    }
  }
}

// Winding number of the deviator w around a circle: twice the tensor index.
double Winding(const BasisField& f, double cx, double cy, double radius)
{
  const int steps = 2000;
  double total = 0.0, prev = 0.0;
  for (int k = 0; k <= steps; ++k)
  {
    const double a = 2 * Pi * k / steps;
    double u, v;
    f.Evaluate(cx + radius * std::cos(a), cy + radius * std::sin(a), u, v);
    const double t = std::atan2(v, u);
    if (k > 0)
    {
      double d = t - prev;
      d -= 2 * Pi * std::round(d / (2 * Pi));
      total += d;
    }
    prev = t;
  }
  return total / (2 * Pi);
}

TEST(OrderElement, IndexIsPlusMinusHalfTheOrder)
{
  for (int n = 1; n <= 8; ++n)
  {
    for (double sign : { 1.0, -1.0 })
    {
      Design d;
      DesignElement e;
      e.type = ElementType::Order;
      e.order = n;
      e.matrix = { 0.8, 0.3, -0.2 * sign, 1.1 * sign };
      e.center = { 0.1, 0.2 };
      e.rotation = 0.3;
      d.elements.push_back(e);
      const double index = 0.5 * Winding(BasisField(d), 0.1, 0.2, 0.3);
      EXPECT_NEAR(index, sign * n / 2.0, 1e-6) << "order " << n;
      EXPECT_DOUBLE_EQ(tfd::ElementIndex(e), sign * n / 2.0);
    }
  }
}

TEST(NamedElement, IndexMatchesItsType)
{
  const std::pair<ElementType, double> cases[] = { { ElementType::Wedge, 0.5 },
    { ElementType::Trisector, -0.5 }, { ElementType::Node, 1.0 }, { ElementType::Center, 1.0 },
    { ElementType::Saddle, -1.0 } };
  for (const auto& c : cases)
  {
    const Design d = Single(c.first, 0.9, 1.0);
    EXPECT_NEAR(0.5 * Winding(BasisField(d), 0.3, -0.2, 0.25), c.second, 1e-6);
    EXPECT_DOUBLE_EQ(tfd::ElementIndex(d.elements[0]), c.second);
  }
}

TEST(Twist, TurnsANodeIntoAFocusAndACenter)
{
  Design d = Single(ElementType::Node, 0.0, 1.0);
  d.elements[0].twist = Pi / 2;
  const BasisField twisted(d);
  const BasisField center(Single(ElementType::Center, 0.0, 1.0));
  for (double phi = 0.1; phi < 6.2; phi += 0.7)
  {
    const double x = 0.3 + 0.4 * std::cos(phi), y = -0.2 + 0.4 * std::sin(phi);
    EXPECT_LT((Sampled(twisted, x, y) - Sampled(center, x, y)).norm(), 1e-13);
  }
  d.elements[0].twist = Pi / 8; // a focus: spiral, neither radial nor tangential
  const BasisField focus(d);
  const Eigen::Vector2d major = DecomposedMajor(focus, 0.7, -0.2);
  EXPECT_NEAR(tfdtest::LineAngle(major, { 1.0, 0.0 }), Pi / 8, 1e-9);
  EXPECT_NEAR(0.5 * Winding(focus, 0.3, -0.2, 0.3), 1.0, 1e-6);
}

TEST(Cutoff, StaysWithinItsBoundAndSkipsTerms)
{
  std::mt19937 rng(3);
  Design d = tfdtest::RandomDesign(rng, 30);
  for (DesignElement& e : d.elements)
  {
    e.center = { 8.0 * e.center[0], 8.0 * e.center[1] };
    e.decay = 2.0;
  }
  const double tolerance = 1e-6;
  const BasisField exact(d, 0.0), cut(d, tolerance);
  int skipped = 0;
  for (const tfd::BasisTerm& t : cut.Terms())
  {
    EXPECT_LT(t.cutoffRadius, 6.0);
  }
  std::uniform_real_distribution<double> unit(-9.0, 9.0);
  double worst = 0.0;
  for (int k = 0; k < 20000; ++k)
  {
    const double x = unit(rng), y = unit(rng);
    double u0, v0, u1, v1;
    exact.Evaluate(x, y, u0, v0);
    cut.Evaluate(x, y, u1, v1);
    worst = std::max(worst, std::hypot(u1 - u0, v1 - v0));
    for (const tfd::BasisTerm& t : cut.Terms())
    {
      skipped += std::abs(x - t.x0) > t.cutoffRadius || std::abs(y - t.y0) > t.cutoffRadius;
    }
  }
  EXPECT_LE(worst, d.elements.size() * tolerance);
  EXPECT_GT(worst, 0.0); // something was actually cut
  EXPECT_GT(skipped, 20000 * 10);
}

TEST(Grid, AgreesWithPointEvaluation)
{
  std::mt19937 rng(5);
  for (double tolerance : { 0.0, 1e-8 })
  {
    const Design d = tfdtest::RandomDesign(rng, 12);
    tfd::Grid g;
    g.origin[0] = -1.3;
    g.origin[1] = -0.9;
    g.spacing[0] = 0.031;
    g.spacing[1] = 0.027;
    g.size[0] = 83;
    g.size[1] = 71;
    const BasisField f(d, tolerance);
    std::vector<double> u(83 * 71), v(83 * 71);
    f.EvaluateGrid(g, u.data(), v.data());
    for (int j = 0; j < g.size[1]; ++j)
    {
      for (int i = 0; i < g.size[0]; ++i)
      {
        double pu, pv;
        f.Evaluate(g.origin[0] + i * g.spacing[0], g.origin[1] + j * g.spacing[1], pu, pv);
        const std::size_t k = static_cast<std::size_t>(j) * g.size[0] + i;
        ASSERT_NEAR(u[k], pu, 1e-12 * (1.0 + std::abs(pu)) + 2 * 12 * tolerance);
        ASSERT_NEAR(v[k], pv, 1e-12 * (1.0 + std::abs(pv)) + 2 * 12 * tolerance);
      }
    }
  }
}

TEST(Decompose, AgreesWithEigenSolver)
{
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(-2.0, 2.0);
  for (int k = 0; k < 1000; ++k)
  {
    const tfd::SymmetricTensor t{ unit(rng), unit(rng), unit(rng) };
    Eigen::Matrix2d m;
    m << t.xx, t.xy, t.xy, t.yy;
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> solver(m);
    const tfd::EigenStructure e = tfd::Decompose(t);
    EXPECT_NEAR(e.majorValue, solver.eigenvalues()(1), 1e-12);
    EXPECT_NEAR(e.minorValue, solver.eigenvalues()(0), 1e-12);
    EXPECT_LT(tfdtest::LineAngle({ e.major[0], e.major[1] }, solver.eigenvectors().col(1)), 1e-7);
    EXPECT_NEAR(e.major[0] * e.minor[0] + e.major[1] * e.minor[1], 0.0, 1e-15);
  }
  const tfd::EigenStructure iso = tfd::Decompose({ 2.0, 0.0, 2.0 });
  EXPECT_EQ(iso.major[0], 0.0);
  EXPECT_EQ(iso.anisotropy, 0.0);
}

} // namespace
