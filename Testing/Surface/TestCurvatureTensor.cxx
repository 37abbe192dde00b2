// The curvature tensor on surfaces whose curvature is known (spheres, cylinders both ways out,
// flat sheets, a triaxial ellipsoid and its four umbilics), under rigid motions and scaling, and
// beside CGAL's jet fitting on a scanned bunny.
#include "CurvatureTensor.h"
#include "Meshes.h"
#include "Umbilics.h"

#ifdef TFD_HAVE_CGAL
#include "JetFitting.h"
#endif

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

using tfd::SurfaceMesh;
using tfdtest::SurfacePi;

namespace
{
double Dot(const SurfaceMesh::Vector& a, const SurfaceMesh::Vector& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

double Median(std::vector<double> values)
{
  auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// The angle in degrees between two lines.
double LineAngle(const SurfaceMesh::Vector& a, const SurfaceMesh::Vector& b)
{
  return std::acos(std::min(1.0, std::abs(Dot(a, b)))) * 180.0 / SurfacePi;
}

// The same surface with every triangle turned the other way: normals inward.
tfd::TriangleSoup InsideOut(tfd::TriangleSoup soup)
{
  for (std::size_t i = 0; i < soup.triangles.size(); i += 3)
  {
    std::swap(soup.triangles[i + 1], soup.triangles[i + 2]);
  }
  return soup;
}

const double EllipsoidAxes[3] = { 1.0, 0.8, 0.6 };

// The ellipsoid of the umbilic tests: fine (level 5, about 10k vertices), on an icosphere turned
// so that the four umbilics sit differently in their triangles.
tfd::TriangleSoup UmbilicEllipsoid()
{
  return tfdtest::TurnedEllipsoid(
    5, EllipsoidAxes[0], EllipsoidAxes[1], EllipsoidAxes[2], tfdtest::Rotation(0.3, 1.1, -0.7));
}

// Expects exactly four umbilics of index +1/2, each within two edge lengths of its own analytic
// position; returns the largest distance.
double ExpectFourUmbilics(const SurfaceMesh& m, const tfd::SurfaceField& field)
{
  const double h = m.TypicalEdgeLength();
  const auto found = tfdtest::FindUmbilics(m, field, 3.0 * h);
  EXPECT_EQ(found.size(), 4u);
  for (const auto& u : found)
  {
    EXPECT_EQ(u.index, 0.5);
  }
  const auto exact =
    tfdtest::EllipsoidUmbilics(EllipsoidAxes[0], EllipsoidAxes[1], EllipsoidAxes[2]);
  double worst = 0.0;
  for (double e : tfdtest::UmbilicErrors(found, exact))
  {
    EXPECT_LT(e, 2.0 * h);
    worst = std::max(worst, e);
  }
  // One found umbilic for each analytic one (the errors above could share a nearest one).
  for (const auto& u : found)
  {
    int near = 0;
    for (const auto& e : exact)
    {
      near += tfdtest::Distance(u.position, e) < 2.0 * h;
    }
    EXPECT_EQ(near, 1);
  }
  return worst;
}
} // namespace

TEST(CurvatureTensor, SphereIsUmbilicEverywhere)
{
  // Radius 2: k1 = k2 = 1/2 with outward normals, -1/2 inside out; the deviator is only the
  // discretisation's, and the directions are tangent and orthogonal wherever they are.
  for (const bool inward : { false, true })
  {
    const auto sphere = tfdtest::Icosphere(4, 2.0);
    const SurfaceMesh m = tfdtest::Build(inward ? InsideOut(sphere) : sphere);
    const auto c = tfd::CurvatureTensor(m);
    const double expected = inward ? -0.5 : 0.5;
    ASSERT_EQ(c.k1.size(), static_cast<std::size_t>(m.NumberOfPoints()));
    for (SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); ++p)
    {
      EXPECT_NEAR(c.tensor.mu[p], expected, 0.01 * 0.5);
      EXPECT_LT(std::hypot(c.tensor.u[p], c.tensor.v[p]), 0.02 * 0.5);
      EXPECT_GE(c.k1[p], c.k2[p]);
      EXPECT_NEAR(Dot(c.major[p], m.VertexNormal(p)), 0.0, 1e-12);
      EXPECT_NEAR(Dot(c.minor[p], m.VertexNormal(p)), 0.0, 1e-12);
      EXPECT_NEAR(Dot(c.major[p], c.minor[p]), 0.0, 1e-12);
    }
  }
}

TEST(CurvatureTensor, CylinderBendsAlongItsCirclesNotItsAxis)
{
  // Radius 1/2 with outward normals: k1 = 2 with the major direction around the circles, k2 = 0
  // along the axis (boundary rows included). Inside out: k1 = 0 along the axis, k2 = -2 around.
  for (const bool inward : { false, true })
  {
    const auto cylinder = tfdtest::Cylinder(64, 32, 0.5, 2.0);
    const SurfaceMesh m = tfdtest::Build(inward ? InsideOut(cylinder) : cylinder);
    const auto c = tfd::CurvatureTensor(m);
    for (SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); ++p)
    {
      const auto around = inward ? c.minor[p] : c.major[p],
                 along = inward ? c.major[p] : c.minor[p];
      EXPECT_NEAR(c.k1[p], inward ? 0.0 : 2.0, 1e-6);
      EXPECT_NEAR(c.k2[p], inward ? -2.0 : 0.0, 1e-6);
      EXPECT_NEAR(c.tensor.mu[p], inward ? -1.0 : 1.0, 1e-6);
      EXPECT_NEAR(std::abs(along[2]), 1.0, 1e-6);
      EXPECT_NEAR(around[2], 0.0, 1e-6);
      // Around the circle: orthogonal to the radius too.
      const auto x = m.Point(p);
      EXPECT_NEAR(around[0] * x[0] + around[1] * x[1], 0.0, 1e-6);
    }
  }
}

TEST(CurvatureTensor, FlatSheetHasNone)
{
  const SurfaceMesh m =
    tfdtest::Build(tfdtest::FlatSheet(12, tfdtest::Rotation(0.4, -1.2, 2.5), { 1.0, 2.0, -3.0 }));
  const auto c = tfd::CurvatureTensor(m);
  for (SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); ++p)
  {
    EXPECT_NEAR(c.k1[p], 0.0, 1e-12);
    EXPECT_NEAR(c.k2[p], 0.0, 1e-12);
  }
}

TEST(CurvatureTensor, EllipsoidHasItsAnalyticCurvatures)
{
  // On x^2/a^2 + y^2/b^2 + z^2/c^2 = 1, with g = |(x/a^2, y/b^2, z/c^2)|: Gaussian curvature
  // K = 1 / (a b c g^2)^2 and mean curvature H = (a^2 + b^2 + c^2 - |x|^2) / (2 (a b c)^2 g^3),
  // so k = H +- sqrt(H^2 - K). The mesh's vertices lie on the surface exactly.
  const SurfaceMesh m = tfdtest::Build(UmbilicEllipsoid());
  const auto c = tfd::CurvatureTensor(m);
  const double a = EllipsoidAxes[0], b = EllipsoidAxes[1], cc = EllipsoidAxes[2];
  std::vector<double> e1, e2;
  for (SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); ++p)
  {
    const auto x = m.Point(p);
    const double g = std::hypot(x[0] / (a * a), x[1] / (b * b), x[2] / (cc * cc));
    const double abc2 = a * a * b * b * cc * cc;
    const double H = (a * a + b * b + cc * cc - Dot(x, x)) / (2.0 * abc2 * g * g * g);
    const double K = 1.0 / (abc2 * g * g * g * g);
    const double split = std::sqrt(std::max(0.0, H * H - K));
    e1.push_back(std::abs(c.k1[p] - (H + split)) / (H + split));
    e2.push_back(std::abs(c.k2[p] - (H - split)) / (H - split));
  }
  // Measured: medians 0.09% and 0.05%, worst 0.9% (the worst are the icosahedron's twelve
  // five-valent vertices).
  EXPECT_LT(Median(e1), 0.005);
  EXPECT_LT(Median(e2), 0.005);
  EXPECT_LT(*std::max_element(e1.begin(), e1.end()), 0.03);
  EXPECT_LT(*std::max_element(e2.begin(), e2.end()), 0.03);
}

TEST(CurvatureTensor, TriaxialEllipsoidHasFourUmbilicsOfIndexHalf)
{
  // a > b > c: four umbilics in the xz-plane, each a wedge-like point of index +1/2, summing to
  // the sphere's Euler characteristic. Located by the winding of the transported deviator
  // (Umbilics.h) until topology on surfaces takes this over.
  const SurfaceMesh m = tfdtest::Build(UmbilicEllipsoid());
  const double worst = ExpectFourUmbilics(m, tfd::CurvatureTensor(m).tensor);
  RecordProperty(
    "worst_umbilic_error_in_edge_lengths", std::to_string(worst / m.TypicalEdgeLength()));
}

TEST(CurvatureTensor, RigidMotionsTurnTheTensorsAndNothingElse)
{
  // Turning and shifting the mesh leaves each vertex's frame where it was on the surface, so the
  // curvatures and the deviators in the frames stay (to rounding), the world-space directions
  // and tensors turn with the mesh; scaling by s divides every curvature by s.
  const auto soup = tfdtest::Ellipsoid(4, 1.0, 0.8, 0.6);
  const auto R = tfdtest::Rotation(2.0, -0.6, 0.9);
  const double s = 2.5;
  const SurfaceMesh m = tfdtest::Build(soup),
                    turned = tfdtest::Build(tfdtest::Moved(soup, R, { 3.0, -1.0, 0.5 })),
                    scaled = tfdtest::Build(tfdtest::Moved(soup, R, { 0.0, 0.0, 0.0 }, s));
  const auto c = tfd::CurvatureTensor(m), ct = tfd::CurvatureTensor(turned),
             cs = tfd::CurvatureTensor(scaled);
  const auto turn = [&R](const SurfaceMesh::Vector& d) {
    return SurfaceMesh::Vector{ R[0] * d[0] + R[1] * d[1] + R[2] * d[2],
      R[3] * d[0] + R[4] * d[1] + R[5] * d[2], R[6] * d[0] + R[7] * d[1] + R[8] * d[2] };
  };
  int compared = 0;
  for (SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); ++p)
  {
    const double tol = 1e-9 * std::abs(c.k1[p]);
    EXPECT_NEAR(ct.k1[p], c.k1[p], tol);
    EXPECT_NEAR(ct.k2[p], c.k2[p], tol);
    EXPECT_NEAR(ct.tensor.u[p], c.tensor.u[p], tol);
    EXPECT_NEAR(ct.tensor.v[p], c.tensor.v[p], tol);
    EXPECT_NEAR(ct.tensor.mu[p], c.tensor.mu[p], tol);
    EXPECT_NEAR(cs.k1[p], c.k1[p] / s, tol);
    EXPECT_NEAR(cs.k2[p], c.k2[p] / s, tol);
    double before[9], after[9];
    m.FromFrame(p, { c.tensor.u[p], c.tensor.v[p] }, c.tensor.mu[p], before);
    turned.FromFrame(p, { ct.tensor.u[p], ct.tensor.v[p] }, ct.tensor.mu[p], after);
    for (int r = 0; r < 3; ++r)
    {
      for (int col = 0; col < 3; ++col)
      {
        double expected = 0.0; // (R T R^T)[r][col]
        for (int i = 0; i < 3; ++i)
        {
          for (int j = 0; j < 3; ++j)
          {
            expected += R[3 * r + i] * before[3 * i + j] * R[3 * col + j];
          }
        }
        EXPECT_NEAR(after[3 * r + col], expected, 1e-9 * std::abs(c.k1[p]));
      }
    }
    // Directions where they are defined well (away from the umbilics).
    if (c.k1[p] - c.k2[p] > 1e-3 * c.k1[p])
    {
      ++compared;
      EXPECT_LT(LineAngle(turn(c.major[p]), ct.major[p]), 1e-5);
      EXPECT_LT(LineAngle(turn(c.minor[p]), cs.minor[p]), 1e-5);
    }
  }
  EXPECT_GT(compared, m.NumberOfPoints() * 9 / 10);
}

#ifdef TFD_HAVE_CGAL
namespace
{
struct Agreement
{
  double k1, k2, angle; // medians: relative differences, degrees
};

// Ours beside CGAL's jet fitting over 2-rings at every vertex: the median of
// |k_ours - k_jet| / max(|k1_jet|, |k2_jet|) for k1 and k2, and the median angle between the
// major directions where the anisotropy is clear (k1 - k2 > max(|k1|, |k2|) / 2, jet's figures).
Agreement CompareWithJetFitting(const SurfaceMesh& m)
{
  const auto c = tfd::CurvatureTensor(m);
  const auto jet = tfdtest::JetFittingCurvatures(m);
  std::vector<double> d1, d2, angle;
  for (SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); ++p)
  {
    const double scale = std::max(std::abs(jet.k1[p]), std::abs(jet.k2[p]));
    d1.push_back(std::abs(c.k1[p] - jet.k1[p]) / scale);
    d2.push_back(std::abs(c.k2[p] - jet.k2[p]) / scale);
    if (jet.k1[p] - jet.k2[p] > 0.5 * scale)
    {
      angle.push_back(LineAngle(c.major[p], jet.major[p]));
    }
  }
  EXPECT_GT(angle.size(), d1.size() / 4);
  return { Median(d1), Median(d2), Median(angle) };
}
} // namespace

TEST(CurvatureTensor, AgreesWithCgalsJetFitting)
{
  // The ellipsoid (level 4, 2562 vertices): measured 0.8% and 0.3%, 0.17 degrees. A sign
  // mistake gives differences near 2, swapped directions angles near 90 degrees.
  const Agreement smooth =
    CompareWithJetFitting(tfdtest::Build(tfdtest::Ellipsoid(4, 1.0, 0.8, 0.6)));
  EXPECT_LT(smooth.k1, 0.02);
  EXPECT_LT(smooth.k2, 0.02);
  EXPECT_LT(smooth.angle, 1.0);

  const auto bunny = tfdtest::CgalMesh("bunny00");
  if (bunny.triangles.empty())
  {
    GTEST_SKIP() << "CGAL's data set was not found at configure time";
  }
  // The scanned bunny (37,706 vertices) is rougher, and the two estimators smooth differently:
  // measured 6.3% and 5.0%, 2.2 degrees over 88% of the vertices.
  const Agreement scan = CompareWithJetFitting(tfdtest::Build(bunny));
  EXPECT_LT(scan.k1, 0.10);
  EXPECT_LT(scan.k2, 0.10);
  EXPECT_LT(scan.angle, 4.0);
}

TEST(CurvatureTensor, UmbilicsAtLeastAsCloseAsJetFittingPutsThem)
{
  // The same umbilic search on the jet-fitted tensor of the same ellipsoid: it finds the four
  // too, and ours are no farther from the analytic positions.
  const SurfaceMesh m = tfdtest::Build(UmbilicEllipsoid());
  const double ours = ExpectFourUmbilics(m, tfd::CurvatureTensor(m).tensor);
  const double jet = ExpectFourUmbilics(m, tfdtest::JetField(m, tfdtest::JetFittingCurvatures(m)));
  EXPECT_LE(ours, jet);
  RecordProperty("ours_in_edge_lengths", std::to_string(ours / m.TypicalEdgeLength()));
  RecordProperty("jet_in_edge_lengths", std::to_string(jet / m.TypicalEdgeLength()));
}
#endif
