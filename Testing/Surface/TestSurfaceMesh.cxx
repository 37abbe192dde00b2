// The checked surface mesh: topology counts, the connection and its curvature, frames, and the
// errors bad meshes get.
#include "Meshes.h"

#include "Error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>

using tfd::SurfaceMesh;
using tfdtest::Rotation;
using tfdtest::SurfacePi;

namespace
{
double TotalCurvature(const SurfaceMesh& m)
{
  double sum = 0.0;
  for (SurfaceMesh::Id t = 0; t < m.NumberOfTriangles(); ++t)
  {
    sum += m.Curvature(t);
  }
  return sum;
}

std::string ErrorOf(const tfd::TriangleSoup& soup)
{
  try
  {
    tfdtest::Build(soup);
  }
  catch (const tfd::Error& e)
  {
    return e.what();
  }
  return "";
}
} // namespace

TEST(SurfaceMesh, CountsAndTotalCurvatureOfClosedAndOpenSurfaces)
{
  const SurfaceMesh sphere = tfdtest::Build(tfdtest::Icosphere(3));
  EXPECT_EQ(sphere.EulerCharacteristic(), 2);
  EXPECT_EQ(sphere.NumberOfComponents(), 1);
  EXPECT_EQ(sphere.NumberOfBoundaryLoops(), 0);
  EXPECT_NEAR(TotalCurvature(sphere), 4.0 * SurfacePi, 1e-9);

  const SurfaceMesh torus = tfdtest::Build(tfdtest::Torus(48, 24));
  EXPECT_EQ(torus.EulerCharacteristic(), 0);
  EXPECT_NEAR(TotalCurvature(torus), 0.0, 1e-9);

  const SurfaceMesh cylinder = tfdtest::Build(tfdtest::Cylinder(40, 10));
  EXPECT_EQ(cylinder.EulerCharacteristic(), 0);
  EXPECT_EQ(cylinder.NumberOfBoundaryLoops(), 2);
  EXPECT_TRUE(cylinder.IsBoundaryVertex(0));
  EXPECT_FALSE(cylinder.IsBoundaryVertex(40 * 5));

  // Two spheres: two components.
  auto two = tfdtest::Icosphere(1);
  const auto other = tfdtest::Icosphere(1, 0.5);
  const std::int64_t offset = static_cast<std::int64_t>(two.xyz.size() / 3);
  for (std::size_t i = 0; i < other.xyz.size(); ++i)
  {
    two.xyz.push_back(other.xyz[i] + (i % 3 == 0 ? 3.0 : 0.0));
  }
  for (auto id : other.triangles)
  {
    two.triangles.push_back(id + offset);
  }
  const SurfaceMesh pair = tfdtest::Build(two);
  EXPECT_EQ(pair.NumberOfComponents(), 2);
  EXPECT_EQ(pair.EulerCharacteristic(), 4);
  EXPECT_NEAR(TotalCurvature(pair), 8.0 * SurfacePi, 1e-9);
}

TEST(SurfaceMesh, CgalMeshesHaveTheirGenus)
{
  const auto eight = tfdtest::CgalMesh("eight");
  if (eight.triangles.empty())
  {
    GTEST_SKIP() << "CGAL's data set was not found at configure time";
  }
  const SurfaceMesh m = tfdtest::Build(eight);
  EXPECT_EQ(m.EulerCharacteristic(), -2);
  EXPECT_NEAR(TotalCurvature(m), -4.0 * SurfacePi, 1e-8);
  const SurfaceMesh knot = tfdtest::Build(tfdtest::CgalMesh("knot1"));
  EXPECT_EQ(knot.EulerCharacteristic(), 0);
  const SurfaceMesh bunny = tfdtest::Build(tfdtest::CgalMesh("bunny00"));
  EXPECT_EQ(bunny.NumberOfPoints(), 37706);
  EXPECT_EQ(bunny.NumberOfTriangles(), 75408);
  EXPECT_NEAR(TotalCurvature(bunny), 2.0 * SurfacePi * bunny.EulerCharacteristic(), 1e-7);
}

TEST(SurfaceMesh, TransportCarriesAFlatSheetsConstantTensorExactly)
{
  // On a flat sheet anywhere in 3D the connection is the plane's: a constant world tensor seen
  // in each vertex's frame is carried along every edge to its value at the other end, and no
  // triangle has curvature.
  const auto R = Rotation(0.7, -0.4, 2.1);
  const SurfaceMesh m = tfdtest::Build(tfdtest::FlatSheet(9, R, { 0.3, -2.0, 5.0 }));
  const double a[3] = { R[0], R[3], R[6] }, b[3] = { R[1], R[4], R[7] };
  // T = 3 a a^T + 1 b b^T: major along the sheet's x axis.
  double T[9];
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      T[3 * r + c] = 3.0 * a[r] * a[c] + b[r] * b[c];
    }
  }
  for (SurfaceMesh::Id t = 0; t < m.NumberOfTriangles(); ++t)
  {
    EXPECT_NEAR(m.Curvature(t), 0.0, 1e-12);
    const auto v = m.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      const std::complex<double> from = m.ToFrame(v[k], T), to = m.ToFrame(v[(k + 1) % 3], T);
      EXPECT_LT(std::abs(SurfaceMesh::Transport(from, m.Connection(t, k)) - to), 1e-12);
      const SurfaceMesh::Id s = m.Neighbor(t, k);
      if (s >= 0)
      {
        EXPECT_NEAR(std::remainder(m.Connection(t, k) + m.Connection(s, m.NeighborEdge(t, k)),
                      2.0 * SurfacePi),
          0.0, 1e-12);
      }
    }
  }
  // In and out of world space: the deviator comes back, the tensor is tangent.
  for (SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); p += 7)
  {
    const std::complex<double> w = m.ToFrame(p, T);
    EXPECT_NEAR(std::abs(w), 1.0, 1e-12);
    double back[9];
    m.FromFrame(p, w, 2.0, back);
    for (int i = 0; i < 9; ++i)
    {
      EXPECT_NEAR(back[i], T[i], 1e-12);
    }
    const auto& n = m.VertexNormal(p);
    for (int r = 0; r < 3; ++r)
    {
      EXPECT_NEAR(back[3 * r] * n[0] + back[3 * r + 1] * n[1] + back[3 * r + 2] * n[2], 0.0, 1e-12);
    }
    const auto d = m.Direction(p, 0.9);
    EXPECT_NEAR(m.PolarAngle(p, d), 0.9, 1e-12);
  }
}

TEST(SurfaceMesh, TransportAroundASphereVertexTurnsByItsCurvature)
{
  // Carrying w once around the triangles' corners of one vertex (along the edges from it, back
  // and forth) returns it; around a triangle it turns by 2 Omega, and Omega is about the
  // triangle's area on the unit sphere (Gauss-Bonnet).
  const SurfaceMesh m = tfdtest::Build(tfdtest::Icosphere(3));
  for (SurfaceMesh::Id t = 0; t < m.NumberOfTriangles(); t += 13)
  {
    std::complex<double> w(1.0, 0.0);
    for (int k = 0; k < 3; ++k)
    {
      w = SurfaceMesh::Transport(w, m.Connection(t, k));
    }
    EXPECT_NEAR(std::arg(w), std::remainder(2.0 * m.Curvature(t), 2.0 * SurfacePi), 1e-12);
    EXPECT_NEAR(m.Curvature(t), m.TriangleArea(t), 0.1 * m.TriangleArea(t));
  }
}

TEST(SurfaceMesh, BadMeshesGetClearErrors)
{
  EXPECT_EQ(ErrorOf({ { 0, 0, 0 }, {} }), "the surface has no triangles");
  EXPECT_EQ(ErrorOf({ { 0, 0, 0, 1, 0, 0, 0, NAN, 0 }, { 0, 1, 2 } }),
    "vertex 2 has a coordinate that is not finite");
  EXPECT_EQ(ErrorOf({ { 0, 0, 0, 1, 0, 0, 2, 0, 0 }, { 0, 1, 2 } }),
    "triangle 0 (vertices 0, 1, 2) has zero area");
  EXPECT_EQ(ErrorOf({ { 0, 0, 0, 1, 0, 0, 0, 1, 0 }, { 0, 1, 3 } }),
    "triangle 0 has point id 3, out of range (the surface has 3 points)");
  EXPECT_EQ(ErrorOf({ { 0, 0, 0, 1, 0, 0, 0, 1, 0, 5, 5, 5 }, { 0, 1, 2 } }),
    "vertex 3 belongs to no triangle");
  // Flipped: the second triangle runs along edge (0, 2) the same way as the first.
  EXPECT_EQ(ErrorOf({ { 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0 }, { 0, 1, 2, 2, 0, 3 } }).find(
              "disagree in orientation across edge (0, 2)") != std::string::npos,
    true);
  // Three triangles on edge (0, 1).
  EXPECT_EQ(ErrorOf({ { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1 }, { 0, 1, 2, 1, 0, 3, 0, 1, 4 } }),
    "edge (0, 1) is shared by 3 triangles (a non-manifold edge)");
  // Two triangles meeting at vertex 0 only (a bow tie).
  EXPECT_EQ(ErrorOf({ { 0, 0, 0, 1, 0, 0, 0, 1, 0, -1, 0, 0, 0, -1, 0 }, { 0, 1, 2, 0, 3, 4 } }),
    "vertex 0 joins more than one fan of triangles (a non-manifold vertex)");
}

TEST(OffFile, ReadsCgalsFormatAndRefusesWhatItCannot)
{
  const auto soup = tfd::ParseOff("OFF\n# a comment\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n"
                                  "3 0 1 2\n3 1 3 2 255 0 0\n",
    "square.off");
  EXPECT_EQ(soup.xyz.size(), 12u);
  EXPECT_EQ(soup.triangles, (std::vector<std::int64_t>{ 0, 1, 2, 1, 3, 2 }));
  EXPECT_EQ(tfdtest::Build(soup).NumberOfBoundaryLoops(), 1);
  const auto fails = [](const std::string& text) {
    try
    {
      tfd::ParseOff(text, "bad.off");
    }
    catch (const tfd::Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(fails("OFF\n4 1 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n4 0 1 3 2\n"),
    "bad.off, line 7: face 0 has 4 corners; surfaces must be made of triangles");
  EXPECT_EQ(fails("OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n"),
    "bad.off, line 4: expected a vertex coordinate, got \"x\"");
  EXPECT_EQ(fails("OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 3\n"),
    "bad.off, line 6: a vertex id must be a whole number from 0 to 2");
  EXPECT_EQ(fails("OFF\n999999999 1 0\n0 0 0\n"),
    "bad.off, line 2: the counts (999999999 vertices, 1 faces) are more than the file can hold");
  EXPECT_EQ(fails("OFF\n3 1 0\n0 0 0\n"), "bad.off, line 4: the file ends where a vertex coordinate was expected");
  EXPECT_EQ(fails(""), "bad.off is empty");
}
