// Degenerate points on surfaces: Poincare-Hopf on closed meshes of genus 0, 1 and 2, the planar
// code's points on a flat sheet anywhere in 3D, invariance under rotation, the poles of a
// projected constant tensor, and a zero exactly at a vertex counted once.
#include "SurfaceFields.h"

#include "BasisField.h"
#include "SampledField.h"
#include "SurfaceDegeneratePoints.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>

using tfd::DegenerateType;
using tfd::SurfaceDegeneratePoint;
using tfd::SurfaceMesh;

namespace
{
double IndexSum(const std::vector<SurfaceDegeneratePoint>& points)
{
  double s = 0.0;
  for (const auto& p : points)
  {
    s += p.index;
  }
  return s;
}

std::vector<SurfaceDegeneratePoint> Points(
  const tfd::SurfaceTransport& transport, const tfd::SurfaceField& field, bool merge)
{
  tfd::DegeneratePointOptions o;
  o.merge = merge;
  return tfd::FindSurfaceDegeneratePoints(transport, field, o);
}

struct ClosedCase
{
  std::string name;
  int euler;
};

class ClosedSurface : public ::testing::TestWithParam<ClosedCase>
{
};

tfd::TriangleSoup ClosedSoup(const std::string& name)
{
  if (name == "icosphere")
  {
    return tfdtest::Icosphere(4);
  }
  if (name == "torus")
  {
    return tfdtest::Torus(64, 28);
  }
  if (name == "ellipsoid")
  {
    return tfdtest::Ellipsoid(3, 2.0, 1.0, 0.5);
  }
  return tfdtest::CgalMesh(name);
}
} // namespace

TEST_P(ClosedSurface, TensorIndicesSumToTheEulerCharacteristicFor50RandomFields)
{
  const ClosedCase c = GetParam();
  const tfd::TriangleSoup soup = ClosedSoup(c.name);
  if (soup.triangles.empty())
  {
    GTEST_SKIP() << "CGAL's data set was not found at configure time";
  }
  const SurfaceMesh mesh = tfdtest::Build(soup);
  ASSERT_EQ(mesh.EulerCharacteristic(), c.euler);
  ASSERT_EQ(mesh.NumberOfBoundaryLoops(), 0);
  const tfd::SurfaceTransport transport(mesh);
  std::mt19937 rng(std::hash<std::string>()(c.name) % 1000);
  int total = 0, beyond = 0;
  for (int trial = 0; trial < 50; ++trial)
  {
    const tfd::SurfaceField field =
      tfdtest::Restrict(mesh, tfdtest::RandomAmbientField(rng, mesh.BoundingDiagonal()));
    const auto unmerged = Points(transport, field, false);
    const auto merged = Points(transport, field, true);
    ASSERT_EQ(IndexSum(unmerged), c.euler) << c.name << " field " << trial;
    ASSERT_EQ(IndexSum(merged), c.euler) << c.name << " field " << trial;
    ASSERT_LE(merged.size(), unmerged.size());
    for (const auto& p : unmerged)
    {
      ASSERT_TRUE(std::abs(p.index) == 0.5 || std::abs(p.index) == 1.0);
      // The point lies in its triangle: its barycentric coordinates give it back.
      const auto t = mesh.Triangle(p.triangle);
      for (int a = 0; a < 3; ++a)
      {
        double at = 0.0;
        for (int k = 0; k < 3; ++k)
        {
          ASSERT_GE(p.barycentric[k], 0.0);
          at += p.barycentric[k] * mesh.Point(t[k])[a];
        }
        ASSERT_NEAR(at, (&p.x)[a], 1e-12 * mesh.BoundingDiagonal());
      }
    }
    total += static_cast<int>(unmerged.size());
    beyond += unmerged.size() > static_cast<std::size_t>(2 * std::abs(c.euler));
  }
  // The fields are not trivial: most of them have more points than the topology asks for.
  EXPECT_GT(beyond, 25) << c.name << ": " << total << " points in all";
}

INSTANTIATE_TEST_SUITE_P(Meshes, ClosedSurface,
  ::testing::Values(ClosedCase{ "icosphere", 2 }, ClosedCase{ "torus", 0 },
    ClosedCase{ "ellipsoid", 2 }, ClosedCase{ "sphere", 2 }, ClosedCase{ "bunny00", 2 },
    ClosedCase{ "knot1", 0 }, ClosedCase{ "eight", -2 }, ClosedCase{ "elephant", -4 }),
  [](const ::testing::TestParamInfo<ClosedCase>& info) { return info.param.name; });

namespace
{
// A planar design on an n x n grid over [-1, 1]^2 and the same grid as a flat sheet moved by a
// random rotation and shift, with the design carried into the sheet's vertex frames.
struct FlatCase
{
  tfd::TriangleMesh plane;
  std::vector<double> u, v;
  tfdtest::Matrix3 R;
  std::array<double, 3> shift;
  SurfaceMesh sheet;
  tfd::SurfaceField field;
};

// `count` singular elements of every type at random, decay 4, combined exact (so that nodes,
// centers and saddles stay whole and merge).
tfd::Design SingularDesign(std::mt19937& rng, int count)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  tfd::Design d;
  d.decay = 4.0;
  d.combine = tfd::Combination::Exact;
  d.elements.resize(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k)
  {
    // Wedge, trisector, node, center, saddle, wedge, ...
    d.elements[k].type = static_cast<tfd::ElementType>(1 + k % 5);
    d.elements[k].center = { 0.85 * unit(rng), 0.85 * unit(rng) };
    d.elements[k].rotation = 3.0 * unit(rng);
  }
  return d;
}

FlatCase MakeFlatCase(std::mt19937& rng, int n, const tfd::Design& design)
{
  FlatCase f;
  tfd::Domain domain;
  domain.bounds = { -1.0, 1.0, -1.0, 1.0 };
  domain.resolution = { n, n };
  const tfd::Grid grid = tfd::DomainGrid(domain);
  f.plane = tfd::TriangleMesh::FromGrid(grid);
  f.u.resize(static_cast<std::size_t>(n) * n);
  f.v.resize(f.u.size());
  tfd::BasisField(design).EvaluateGrid(grid, f.u.data(), f.v.data());
  f.R = tfdtest::RandomRotation(rng);
  std::uniform_real_distribution<double> far(-50.0, 50.0);
  f.shift = { far(rng), far(rng), far(rng) };
  f.sheet = tfdtest::Build(tfdtest::FlatSheet(n, f.R, f.shift));
  f.field.u.resize(f.u.size());
  f.field.v.resize(f.u.size());
  for (SurfaceMesh::Id p = 0; p < f.sheet.NumberOfPoints(); ++p)
  {
    const std::complex<double> w = tfdtest::PlanarToFrame(f.sheet, p, f.R, f.u[p], f.v[p]);
    f.field.u[p] = w.real();
    f.field.v[p] = w.imag();
  }
  return f;
}
} // namespace

TEST(SurfaceDegeneratePoints, FlatSheetAnywhereHasThePlanarPointsMovedRigidly)
{
  std::mt19937 rng(7);
  int compared = 0, mergedPoints = 0;
  for (int trial = 0; trial < 6; ++trial)
  {
    const FlatCase f = MakeFlatCase(rng, 101, SingularDesign(rng, 10));
    const tfd::SurfaceTransport transport(f.sheet);
    for (bool merge : { false, true })
    {
      tfd::DegeneratePointOptions o;
      o.merge = merge;
      const auto planar = tfd::FindDegeneratePoints(f.plane, f.u.data(), f.v.data(), o);
      const auto surface = tfd::FindSurfaceDegeneratePoints(transport, f.field, o);
      ASSERT_EQ(surface.size(), planar.size()) << "trial " << trial << " merge " << merge;
      // Both lists are in the order of the first member's triangle.
      for (std::size_t k = 0; k < planar.size(); ++k)
      {
        const auto moved = tfdtest::Apply(f.R, { planar[k].x, planar[k].y, 0.0 }, f.shift);
        const double scale = 1e-9 * (2.0 * std::sqrt(2.0) + 50.0 * std::sqrt(3.0));
        EXPECT_NEAR(surface[k].x, moved[0], scale) << "point " << k;
        EXPECT_NEAR(surface[k].y, moved[1], scale) << "point " << k;
        EXPECT_NEAR(surface[k].z, moved[2], scale) << "point " << k;
        EXPECT_EQ(surface[k].index, planar[k].index) << "point " << k;
        EXPECT_EQ(surface[k].type, planar[k].type) << "point " << k;
        EXPECT_EQ(surface[k].members, planar[k].members) << "point " << k;
        if (!merge || planar[k].members == 1)
        {
          EXPECT_EQ(surface[k].triangle, planar[k].triangle) << "point " << k;
        }
        ++compared;
        mergedPoints += planar[k].members > 1;
      }
    }
  }
  EXPECT_GT(compared, 40);
  EXPECT_GT(mergedPoints, 3); // the designs' nodes, centers and saddles merge
}

TEST(SurfaceDegeneratePoints, RotatingTheSurfaceAndItsFieldMovesOnlyTheCoordinates)
{
  std::mt19937 rng(11);
  const tfd::TriangleSoup soups[] = { tfdtest::Icosphere(3), tfdtest::Torus(40, 18),
    tfdtest::CgalMesh("knot1") };
  for (const tfd::TriangleSoup& soup : soups)
  {
    if (soup.triangles.empty())
    {
      continue;
    }
    const SurfaceMesh mesh = tfdtest::Build(soup);
    const tfdtest::AmbientField ambient = tfdtest::RandomAmbientField(rng, mesh.BoundingDiagonal());
    const tfdtest::Matrix3 R = tfdtest::RandomRotation(rng);
    const std::array<double, 3> shift = { 3.0, -2.0, 7.5 };
    const SurfaceMesh moved = tfdtest::Build(tfdtest::Moved(soup, R, shift));
    const tfd::SurfaceTransport t0(mesh), t1(moved);
    const tfd::SurfaceField f0 = tfdtest::Restrict(mesh, ambient);
    const tfd::SurfaceField f1 = tfdtest::Restrict(moved, tfdtest::Moved(ambient, R, shift));
    for (bool merge : { false, true })
    {
      const auto a = Points(t0, f0, merge), b = Points(t1, f1, merge);
      ASSERT_EQ(a.size(), b.size());
      ASSERT_FALSE(a.empty());
      for (std::size_t k = 0; k < a.size(); ++k)
      {
        const auto at = tfdtest::Apply(R, { a[k].x, a[k].y, a[k].z }, shift);
        const double tolerance = 1e-9 * moved.BoundingDiagonal();
        EXPECT_NEAR(b[k].x, at[0], tolerance);
        EXPECT_NEAR(b[k].y, at[1], tolerance);
        EXPECT_NEAR(b[k].z, at[2], tolerance);
        EXPECT_EQ(b[k].index, a[k].index);
        EXPECT_EQ(b[k].type, a[k].type);
        EXPECT_EQ(b[k].triangle, a[k].triangle);
      }
    }
  }
}

TEST(SurfaceDegeneratePoints, AProjectedConstantTensorHasANodeOrACenterAtEachPole)
{
  // On a sphere, a a^T restricted to the tangent planes is radial around the poles +-a (two
  // nodes); (n x a)(n x a)^T goes around them (two centers).
  const SurfaceMesh sphere = tfdtest::Build(tfdtest::Icosphere(4));
  const tfd::SurfaceTransport transport(sphere);
  const std::array<double, 3> a = { 0.3, -0.5, 0.81 };
  const double len = std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
  for (bool around : { false, true })
  {
    tfd::SurfaceField field;
    for (SurfaceMesh::Id p = 0; p < sphere.NumberOfPoints(); ++p)
    {
      const auto n = sphere.VertexNormal(p);
      const std::array<double, 3> d = around
        ? std::array<double, 3>{ n[1] * a[2] - n[2] * a[1], n[2] * a[0] - n[0] * a[2],
            n[0] * a[1] - n[1] * a[0] }
        : a;
      double T[9];
      for (int r = 0; r < 3; ++r)
      {
        for (int c = 0; c < 3; ++c)
        {
          T[3 * r + c] = d[r] * d[c];
        }
      }
      const std::complex<double> w = sphere.ToFrame(p, T);
      field.u.push_back(w.real());
      field.v.push_back(w.imag());
    }
    const auto points = Points(transport, field, true);
    ASSERT_EQ(points.size(), 2u);
    for (const auto& p : points)
    {
      EXPECT_EQ(p.index, 1.0);
      EXPECT_EQ(p.type, around ? DegenerateType::Center : DegenerateType::Node);
      // At a pole: along +-a, within a few edge lengths.
      const double r = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
      const double along = std::abs(p.x * a[0] + p.y * a[1] + p.z * a[2]) / (r * len);
      EXPECT_GT(along, std::cos(3.0 * sphere.TypicalEdgeLength()));
    }
  }
}

TEST(SurfaceDegeneratePoints, AZeroExactlyAtAVertexIsCountedOnce)
{
  // A wedge whose centre is a vertex of the sheet: w = 0 there exactly, and the point is found
  // once, at that vertex, however the sheet lies in space.
  std::mt19937 rng(3);
  for (int trial = 0; trial < 5; ++trial)
  {
    const int n = 41;
    const double h = 2.0 / (n - 1);
    const double cx = -1.0 + h * (10 + 3 * trial), cy = -1.0 + h * (25 - 2 * trial);
    const FlatCase f =
      MakeFlatCase(rng, n, tfdtest::OneElement(tfd::ElementType::Wedge, cx, cy, 0.4 * trial));
    const SurfaceMesh::Id centre = (25 - 2 * trial) * n + 10 + 3 * trial;
    ASSERT_EQ(f.field.u[centre], 0.0);
    ASSERT_EQ(f.field.v[centre], 0.0);
    const tfd::SurfaceTransport transport(f.sheet);
    const auto points = Points(transport, f.field, false);
    ASSERT_EQ(points.size(), 1u);
    EXPECT_EQ(points[0].index, 0.5);
    EXPECT_EQ(points[0].type, DegenerateType::Wedge);
    const auto vertex = f.sheet.Point(centre);
    EXPECT_NEAR(points[0].x, vertex[0], 1e-9);
    EXPECT_NEAR(points[0].y, vertex[1], 1e-9);
    EXPECT_NEAR(points[0].z, vertex[2], 1e-9);
  }
}

TEST(SurfaceDegeneratePoints, TheOctantShortcutAgreesWithTheArctangentsEverywhere)
{
  // Rough fields on coarse meshes: many edges whose values are far apart, so both ways of
  // deciding a triangle are used; the detector's triangles are exactly those of nonzero index.
  std::mt19937 rng(5);
  for (const tfd::TriangleSoup& soup : { tfdtest::Icosphere(2), tfdtest::Torus(24, 10) })
  {
    const SurfaceMesh mesh = tfdtest::Build(soup);
    const tfd::SurfaceTransport transport(mesh);
    for (int trial = 0; trial < 20; ++trial)
    {
      const tfd::SurfaceField field = tfdtest::Restrict(
        mesh, tfdtest::RandomAmbientField(rng, mesh.BoundingDiagonal(), 8, 6.0));
      std::vector<tfd::SurfaceZero> zeros;
      std::vector<SurfaceMesh::Id> regions;
      tfd::FindSurfaceZeros(transport, field, tfd::OctantCodes(field), 0,
        mesh.NumberOfTriangles(), zeros, regions);
      EXPECT_TRUE(regions.empty());
      std::size_t next = 0;
      int sum = 0;
      for (SurfaceMesh::Id t = 0; t < mesh.NumberOfTriangles(); ++t)
      {
        const int index = transport.TriangleIndex(field.u.data(), field.v.data(), t);
        sum += index;
        if (index != 0)
        {
          ASSERT_LT(next, zeros.size());
          EXPECT_EQ(zeros[next].triangle, t);
          EXPECT_EQ(zeros[next].sign, index);
          ++next;
        }
      }
      EXPECT_EQ(next, zeros.size());
      EXPECT_EQ(sum, 2 * mesh.EulerCharacteristic());
    }
  }
}
