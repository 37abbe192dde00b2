// Geodesic polar maps: exact on flat sheets anywhere in 3D, close to the analytic distance,
// azimuth and parallel transport on a sphere, and close to CGAL's exact geodesic distances on
// the bunny.
#include "Meshes.h"
#include "Rotations.h"

#include "Error.h"
#include "PolarMap.h"

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>

#ifdef TFD_HAVE_CGAL
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#endif

using tfd::PolarMap;
using tfd::PolarMapper;
using tfd::SurfaceMesh;
using tfd::SurfacePoint;
using tfdtest::SurfacePi;
using Vector3 = Eigen::Vector3d;

namespace
{
Vector3 E(const SurfaceMesh::Vector& a)
{
  return { a[0], a[1], a[2] };
}

double AngleDifference(double a, double b)
{
  return std::abs(std::remainder(a - b, 2.0 * SurfacePi));
}

struct SphereErrors
{
  double distance = 0.0, angle = 0.0, frame = 0.0; ///< the largest errors
  int missing = 0, extra = 0; ///< vertices 0.01 within the reach not mapped; beyond it, mapped
};

// The map from p (unit) with the given tangent reference against the unit sphere's great
// circles: distance errors everywhere, angle and frame errors where the exact distance is in
// [near, far] (the azimuth is ill-conditioned at the source and at its antipode).
SphereErrors CompareWithSphere(const SurfaceMesh& m, const PolarMap& map, double reach,
  const Vector3& p, const Vector3& reference, double near, double far)
{
  SphereErrors e;
  const auto exact = [&](SurfaceMesh::Id q) {
    return std::acos(std::clamp(E(m.Point(q)).normalized().dot(p), -1.0, 1.0));
  };
  std::vector<char> mapped(static_cast<std::size_t>(m.NumberOfPoints()), 0);
  const Vector3 side = p.cross(reference);
  for (std::size_t j = 0; j < map.vertices.size(); ++j)
  {
    const SurfaceMesh::Id id = map.vertices[j];
    mapped[id] = 1;
    const Vector3 q = E(m.Point(id)).normalized();
    const double r = exact(id);
    e.distance = std::max(e.distance, std::abs(map.distance[j] - r));
    e.extra += r > reach + 0.01;
    if (r < near || r > far)
    {
      continue;
    }
    // The great circle leaves p along `start` and arrives at q along `arrival`.
    const Vector3 start = (q - q.dot(p) * p).normalized();
    const double azimuth = std::atan2(side.dot(start), reference.dot(start));
    e.angle = std::max(e.angle, AngleDifference(map.angle[j], azimuth));
    const Vector3 arrival = (q * std::cos(r) - p).normalized();
    const Vector3 carried = std::cos(azimuth) * arrival - std::sin(azimuth) * q.cross(arrival);
    e.frame = std::max(e.frame,
      AngleDifference(map.frame[j], m.PolarAngle(id, { carried[0], carried[1], carried[2] })));
  }
  for (SurfaceMesh::Id q = 0; q < m.NumberOfPoints(); ++q)
  {
    e.missing += !mapped[q] && exact(q) < reach - 0.01;
  }
  return e;
}

// A point inside a random triangle, at random barycentric weights.
SurfacePoint RandomPoint(const SurfaceMesh& m, std::mt19937& random)
{
  std::uniform_real_distribution<double> unit(0.05, 1.0);
  SurfacePoint p;
  p.triangle = std::uniform_int_distribution<SurfaceMesh::Id>(0, m.NumberOfTriangles() - 1)(random);
  const double a = unit(random), b = unit(random), c = unit(random);
  p.barycentric = { a / (a + b + c), b / (a + b + c), c / (a + b + c) };
  return p;
}
} // namespace

TEST(PolarMap, IsExactOnAFlatSheetAnywhereIn3D)
{
  // Flat: every distance is the straight one, every polar angle that of the straight segment
  // from the source, and the carried reference is the reference itself, seen in each frame.
  std::mt19937 random(7);
  const auto R = tfdtest::RandomRotation(random);
  const Vector3 shift(0.4, -1.5, 2.0);
  const SurfaceMesh m = tfdtest::Build(tfdtest::FlatSheet(21, R, { shift[0], shift[1], shift[2] }));
  Eigen::Matrix3d Q;
  Q << R[0], R[1], R[2], R[3], R[4], R[5], R[6], R[7], R[8];
  const PolarMapper mapper(m);
  for (int trial = 0; trial < 4; ++trial)
  {
    const SurfacePoint source = trial == 0 ? tfd::VertexPoint(m, 21 * 10 + 7) : RandomPoint(m, random);
    const double turn = std::uniform_real_distribution<double>(-SurfacePi, SurfacePi)(random);
    // The reference in sheet coordinates, slightly off the sheet (it is projected).
    const Vector3 reference = Q * Vector3(std::cos(turn), std::sin(turn), 0.3);
    const Vector3 origin = Q.transpose() * (E(tfd::PointPosition(m, source)) - shift);
    const PolarMap map = mapper.Map(source, { reference[0], reference[1], reference[2] });
    ASSERT_EQ(static_cast<SurfaceMesh::Id>(map.vertices.size()), m.NumberOfPoints());
    double worst = 0.0, worstAngle = 0.0, worstFrame = 0.0;
    for (std::size_t j = 0; j < map.vertices.size(); ++j)
    {
      const SurfaceMesh::Id q = map.vertices[j];
      const Vector3 d = Q.transpose() * (E(m.Point(q)) - shift) - origin;
      worst = std::max(worst, std::abs(map.distance[j] - d.head<2>().norm()));
      if (d.head<2>().norm() > 1e-9)
      {
        worstAngle = std::max(worstAngle, AngleDifference(map.angle[j], std::atan2(d[1], d[0]) - turn));
      }
      worstFrame = std::max(worstFrame,
        AngleDifference(map.frame[j], m.PolarAngle(q, { reference[0], reference[1], reference[2] })));
    }
    EXPECT_LT(worst, 1e-12) << "trial " << trial;
    EXPECT_LT(worstAngle, 1e-10) << "trial " << trial;
    EXPECT_LT(worstFrame, 1e-10) << "trial " << trial;
  }
}

TEST(PolarMap, FollowsGreatCirclesOnASphere)
{
  // On the unit sphere: the distance is the great-circle one, the polar angle the azimuth of
  // the great circle at the source, and the carried reference keeps its angle to the circle.
  // The errors are of first order in the edge length: they halve from one subdivision to the
  // next.
  std::mt19937 random(3);
  const double infinite = std::numeric_limits<double>::infinity();
  SphereErrors coarser;
  for (int level : { 4, 5 })
  {
    const SurfaceMesh m = tfdtest::Build(tfdtest::Icosphere(level));
    const PolarMapper mapper(m);
    SphereErrors worst;
    for (int trial = 0; trial < 3; ++trial)
    {
      const SurfacePoint source = trial == 0 ? tfd::VertexPoint(m, 17) : RandomPoint(m, random);
      const Vector3 p = E(tfd::PointPosition(m, source)).normalized();
      const Vector3 reference = p.cross(Vector3(0.3, -0.2, 0.9)).normalized();
      const double reach = trial == 2 ? 1.2 : infinite;
      const PolarMap map = mapper.Map(source, { reference[0], reference[1], reference[2] }, reach);
      const SphereErrors e = CompareWithSphere(m, map, reach, p, reference, 0.1, 0.5 * SurfacePi);
      EXPECT_LT(e.distance, 0.02 * std::min(reach, SurfacePi)) << "level " << level;
      EXPECT_EQ(e.missing, 0) << "level " << level << ", trial " << trial;
      EXPECT_EQ(e.extra, 0) << "level " << level << ", trial " << trial;
      worst.distance = std::max(worst.distance, e.distance);
      worst.angle = std::max(worst.angle, e.angle);
      worst.frame = std::max(worst.frame, e.frame);
    }
    std::printf("icosphere %d: largest errors: distance %.3g, angle %.3g, frame %.3g\n", level,
      worst.distance, worst.angle, worst.frame);
    if (level == 5)
    {
      EXPECT_LT(worst.distance, 0.01 * SurfacePi);
      EXPECT_LT(worst.angle, 0.015);
      EXPECT_LT(worst.frame, 0.03);
      EXPECT_LT(worst.distance, 0.65 * coarser.distance);
      EXPECT_LT(worst.angle, 0.65 * coarser.angle);
      EXPECT_LT(worst.frame, 0.65 * coarser.frame);
    }
    coarser = worst;
  }
}

TEST(PolarMap, RefusesBadSourcesAndReferences)
{
  const SurfaceMesh m = tfdtest::Build(tfdtest::Icosphere(2));
  const PolarMapper mapper(m);
  SurfacePoint outside;
  outside.triangle = m.NumberOfTriangles();
  EXPECT_THROW(mapper.Map(outside, { 1.0, 0.0, 0.0 }), tfd::Error);
  const SurfacePoint at = tfd::VertexPoint(m, 3);
  try
  {
    mapper.Map(at, m.VertexNormal(3));
    ADD_FAILURE() << "a reference along the normal was taken";
  }
  catch (const tfd::Error& e)
  {
    EXPECT_NE(std::string(e.what()).find("reference direction"), std::string::npos) << e.what();
  }
}

TEST(PolarMap, ClosestSurfacePointIsOnTheSurfaceAndNearest)
{
  const SurfaceMesh m = tfdtest::Build(tfdtest::Icosphere(3));
  std::mt19937 random(11);
  std::normal_distribution<double> normal;
  for (int trial = 0; trial < 20; ++trial)
  {
    const Vector3 x = Vector3(normal(random), normal(random), normal(random)).normalized() *
      std::uniform_real_distribution<double>(0.8, 1.2)(random);
    double distance = 0.0;
    const SurfacePoint p = tfd::ClosestSurfacePoint(m, { x[0], x[1], x[2] }, &distance);
    const Vector3 y = E(tfd::PointPosition(m, p));
    EXPECT_NEAR((y - x).norm(), distance, 1e-12);
    // No vertex and no point of the triangles around the found one is closer.
    for (SurfaceMesh::Id q = 0; q < m.NumberOfPoints(); ++q)
    {
      EXPECT_GE((E(m.Point(q)) - x).norm(), distance - 1e-12);
    }
    for (int k = 0; k < 3; ++k)
    {
      const SurfaceMesh::Id t = m.Neighbor(p.triangle, k);
      const auto v = m.Triangle(t);
      const Vector3 c = (E(m.Point(v[0])) + E(m.Point(v[1])) + E(m.Point(v[2]))) / 3.0;
      EXPECT_GE((c - x).norm(), distance - 1e-12);
    }
  }
}

#ifdef TFD_HAVE_CGAL
TEST(PolarMap, MatchesCgalsExactGeodesicsOnTheBunny)
{
#ifdef TFD_SANITIZED
  GTEST_SKIP() << "CGAL's exact geodesics take minutes under the sanitizers; the release suite "
                  "runs this comparison";
#endif
  const auto soup = tfdtest::CgalMesh("bunny00");
  if (soup.triangles.empty())
  {
    GTEST_SKIP() << "CGAL's data set was not found at configure time";
  }
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
  using Traits = CGAL::Surface_mesh_shortest_path_traits<Kernel, Mesh>;
  using ShortestPaths = CGAL::Surface_mesh_shortest_path<Traits>;
  const SurfaceMesh m = tfdtest::Build(soup);
  Mesh cgal;
  for (std::size_t i = 0; i < soup.xyz.size(); i += 3)
  {
    cgal.add_vertex(Kernel::Point_3(soup.xyz[i], soup.xyz[i + 1], soup.xyz[i + 2]));
  }
  for (std::size_t i = 0; i < soup.triangles.size(); i += 3)
  {
    const auto f = cgal.add_face(Mesh::Vertex_index(static_cast<Mesh::size_type>(soup.triangles[i])),
      Mesh::Vertex_index(static_cast<Mesh::size_type>(soup.triangles[i + 1])),
      Mesh::Vertex_index(static_cast<Mesh::size_type>(soup.triangles[i + 2])));
    ASSERT_EQ(static_cast<std::size_t>(f), i / 3);
  }
  const PolarMapper mapper(m);
  std::mt19937 random(5);
  const double diagonal = m.BoundingDiagonal();
  // Two sources (CGAL's exact distances take about 20 s each): a vertex and a point inside a
  // triangle.
  for (int trial = 0; trial < 2; ++trial)
  {
    const SurfacePoint source = trial == 0 ? tfd::VertexPoint(m, 1234) : RandomPoint(m, random);
    // CGAL's barycentric weights follow its face's halfedges, from source(halfedge(f)).
    const Mesh::Face_index f(static_cast<Mesh::size_type>(source.triangle));
    const auto corners = m.Triangle(source.triangle);
    auto h = cgal.halfedge(f);
    std::array<double, 3> w{};
    for (int k = 0; k < 3; ++k, h = cgal.next(h))
    {
      const auto id = static_cast<SurfaceMesh::Id>(cgal.source(h));
      w[k] = source.barycentric[id == corners[0] ? 0 : (id == corners[1] ? 1 : 2)];
    }
    ShortestPaths paths(cgal);
    paths.add_source_point(f, ShortestPaths::Barycentric_coordinates{ { w[0], w[1], w[2] } });
    paths.build_sequence_tree();
    std::vector<double> exact;
    for (SurfaceMesh::Id q = 0; q < m.NumberOfPoints(); ++q)
    {
      exact.push_back(
        paths.shortest_distance_to_source_points(Mesh::Vertex_index(static_cast<Mesh::size_type>(q))).first);
    }
    const double farthest = *std::max_element(exact.begin(), exact.end());
    // A reach of a quarter of the diagonal, then the whole surface.
    for (const double reach : { 0.25 * diagonal, std::numeric_limits<double>::infinity() })
    {
      const PolarMap map = mapper.Map(source, { 1.0, 0.0, 0.0 }, reach);
      const double scale = std::min(reach, farthest);
      double worst = 0.0;
      std::vector<char> mapped(exact.size(), 0);
      for (std::size_t j = 0; j < map.vertices.size(); ++j)
      {
        worst = std::max(worst, std::abs(map.distance[j] - exact[map.vertices[j]]));
        mapped[map.vertices[j]] = 1;
      }
      EXPECT_LT(worst, 0.02 * scale) << "source " << trial << ", reach " << reach;
      // And nothing well within the reach is left out.
      int missing = 0;
      for (std::size_t q = 0; q < exact.size(); ++q)
      {
        missing += !mapped[q] && exact[q] < 0.98 * reach;
      }
      EXPECT_EQ(missing, 0) << "source " << trial << ", reach " << reach;
      std::printf("bunny, source %d, reach %.3g: %zu vertices, largest error %.2g%% of the reach\n",
        trial, scale, map.vertices.size(), 100.0 * worst / scale);
    }
  }
}
#endif
