// Anisotropic remeshing (paper 1, section VII, Fig. 15): a torus along its lines of curvature is
// quads, on the surface, and manifold; a constant field on a flat sheet is a grid of quads with
// its boundary band left open; cancelling a wedge-trisector pair leaves fewer irregular faces
// around it, on a flat sheet and on CGAL's bunny; bad options are refused.
#include "Remeshing.h"

#include "BasisField.h"
#include "CurvatureTensor.h"
#include "DegeneratePoints.h"
#include "Error.h"
#include "Meshes.h"
#include "PolarMap.h"
#include "SurfaceDesign.h"
#include "SurfaceEditing.h"
#include "SurfaceFields.h"
#include "TopologicalEditing.h"
#include "TriangleMesh.h"
#include "detail/Vector3.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace
{
using tfd::PolygonMesh;
using tfd::SurfaceMesh;
using Id = SurfaceMesh::Id;
using Vector = SurfaceMesh::Vector;
using tfd::detail::Dot;
using tfd::detail::Sub;

// The distance from p to triangle abc (Ericson, Real-Time Collision Detection, 5.1.5).
double TriangleDistance(const Vector& p, const Vector& a, const Vector& b, const Vector& c)
{
  const Vector ab = Sub(b, a), ac = Sub(c, a), ap = Sub(p, a);
  const auto dist = [&](const Vector& q) { return tfd::detail::Distance(p, q); };
  const double d1 = Dot(ab, ap), d2 = Dot(ac, ap);
  if (d1 <= 0.0 && d2 <= 0.0)
    return dist(a);
  const Vector bp = Sub(p, b);
  const double d3 = Dot(ab, bp), d4 = Dot(ac, bp);
  if (d3 >= 0.0 && d4 <= d3)
    return dist(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
  {
    const double v = d1 / (d1 - d3);
    return dist({ a[0] + v * ab[0], a[1] + v * ab[1], a[2] + v * ab[2] });
  }
  const Vector cp = Sub(p, c);
  const double d5 = Dot(ab, cp), d6 = Dot(ac, cp);
  if (d6 >= 0.0 && d5 <= d6)
    return dist(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
  {
    const double w = d2 / (d2 - d6);
    return dist({ a[0] + w * ac[0], a[1] + w * ac[1], a[2] + w * ac[2] });
  }
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
  {
    const double w = (d4 - d3) / ((d4 - d3) + (d5 - d6));
    return dist({ b[0] + w * (c[0] - b[0]), b[1] + w * (c[1] - b[1]), b[2] + w * (c[2] - b[2]) });
  }
  const double denom = 1.0 / (va + vb + vc), v = vb * denom, w = vc * denom;
  return dist({ a[0] + ab[0] * v + ac[0] * w, a[1] + ab[1] * v + ac[1] * w,
    a[2] + ab[2] * v + ac[2] * w });
}

// The largest distance of an output vertex to the input surface, by a scan of every triangle.
double FarthestVertex(const PolygonMesh& out, const SurfaceMesh& mesh)
{
  double worst = 0.0, reach = 0.0;
  for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
  {
    const auto c = mesh.Triangle(t);
    for (int k = 0; k < 3; ++k)
    {
      const Vector e = Sub(mesh.Point(c[k]), mesh.Point(c[(k + 1) % 3]));
      reach = std::max(reach, std::sqrt(Dot(e, e)));
    }
  }
  reach *= 2.0;
  for (Id p = 0; p < out.NumberOfPoints(); ++p)
  {
    const Vector q = { out.xyz[3 * p], out.xyz[3 * p + 1], out.xyz[3 * p + 2] };
    double best = std::numeric_limits<double>::infinity();
    for (Id t = 0; t < mesh.NumberOfTriangles(); ++t)
    {
      const auto c = mesh.Triangle(t);
      const Vector d = Sub(q, mesh.Point(c[0]));
      if (Dot(d, d) > reach * reach)
      {
        continue; // farther than the longest edge: some other triangle is nearer
      }
      best = std::min(best, TriangleDistance(q, mesh.Point(c[0]), mesh.Point(c[1]), mesh.Point(c[2])));
    }
    worst = std::max(worst, best);
  }
  return worst;
}

// Manifold and consistently oriented: every directed edge in at most one face (so an edge is in
// at most two, walked opposite ways), no face repeats a vertex. Returns how many edges have two
// faces and how many one.
std::pair<std::size_t, std::size_t> ExpectManifold(const PolygonMesh& out)
{
  std::map<std::pair<Id, Id>, int> directed;
  for (Id f = 0; f < out.NumberOfFaces(); ++f)
  {
    const int n = out.Sides(f);
    std::vector<Id> face(out.connectivity.begin() + out.offsets[f],
      out.connectivity.begin() + out.offsets[f + 1]);
    std::vector<Id> sorted = face;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "face " << f;
    for (int k = 0; k < n; ++k)
    {
      ++directed[{ face[k], face[(k + 1) % n] }];
    }
  }
  std::size_t two = 0, one = 0;
  for (const auto& [edge, count] : directed)
  {
    EXPECT_EQ(count, 1) << "edge " << edge.first << "-" << edge.second;
    if (edge.first < edge.second)
    {
      const bool twin = directed.count({ edge.second, edge.first }) > 0;
      two += twin ? 1 : 0;
    }
    one += directed.count({ edge.second, edge.first }) > 0 ? 0 : 1;
  }
  return { two, one };
}

tfd::PolygonMesh Remesh(const SurfaceMesh& mesh, const tfd::SurfaceField& f, double spacing,
  tfd::RemeshingStatistics* stats = nullptr, std::vector<tfd::SurfaceDegeneratePoint>* found = nullptr)
{
  const tfd::SurfaceTransport transport(mesh);
  const tfd::SurfaceEigenvectors field(transport, f);
  const auto points = tfd::FindSurfaceDegeneratePoints(transport, f);
  if (found)
  {
    *found = points;
  }
  tfd::RemeshingOptions options;
  options.spacing = spacing;
  return tfd::AnisotropicRemeshing(field, points, options, stats);
}

} // namespace

TEST(Remeshing, TorusAlongItsLinesOfCurvatureIsQuadsOnTheSurfaceAndManifold)
{
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Torus(100, 40, 1.0, 0.4));
  const tfd::CurvatureTensorField curvature = tfd::CurvatureTensor(mesh);
  tfd::RemeshingStatistics stats;
  const PolygonMesh out = Remesh(mesh, curvature.tensor, 0.07, &stats);
  ASSERT_GT(out.NumberOfFaces(), 1000);
  EXPECT_GE(tfd::QuadFraction(out), 0.95);
  EXPECT_GT(stats.majorLines, 50u);
  EXPECT_GT(stats.minorLines, 20u);
  EXPECT_LE(FarthestVertex(out, mesh), 0.005 * mesh.BoundingDiagonal());
  const auto [shared, open] = ExpectManifold(out);
  // A closed surface: the faces close up around nearly every edge.
  EXPECT_GT(shared, 20 * open);
}

TEST(Remeshing, ConstantFieldOnASheetIsAGridOfQuadsWithAnOpenBoundaryBand)
{
  const auto R = tfdtest::Rotation(0.4, -0.3, 0.9);
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::FlatSheet(41, R, { 0.5, -1.0, 2.0 }));
  tfd::SurfaceField f;
  // The planar field with major eigenvector at 20 degrees, everywhere.
  const double angle = 2.0 * 20.0 * tfdtest::SurfacePi / 180.0;
  for (Id p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    const auto w = tfdtest::PlanarToFrame(mesh, p, R, std::cos(angle), std::sin(angle));
    f.u.push_back(w.real());
    f.v.push_back(w.imag());
  }
  tfd::RemeshingStatistics stats;
  const double spacing = 0.2;
  const PolygonMesh out = Remesh(mesh, f, spacing, &stats);
  EXPECT_EQ(tfd::QuadFraction(out), 1.0);
  // The square of side 2 holds about (2 / 0.2)^2 = 100 cells, less the open band along its edge.
  EXPECT_GT(out.NumberOfFaces(), 50);
  EXPECT_LT(out.NumberOfFaces(), 110);
  EXPECT_LE(FarthestVertex(out, mesh), 1e-9 * mesh.BoundingDiagonal());
  const auto [shared, open] = ExpectManifold(out);
  EXPECT_GT(open, 0u); // the outer cycle is left open
  // One disc: V - E + F = 1.
  const auto E = static_cast<Id>(shared + open);
  EXPECT_EQ(out.NumberOfPoints() - E + out.NumberOfFaces(), 1);
  // Edges are close to the spacing long and follow the field: each face a near square.
  for (Id f0 = 0; f0 < out.NumberOfFaces(); ++f0)
  {
    for (Id k = out.offsets[f0]; k < out.offsets[f0 + 1]; ++k)
    {
      const Id a = out.connectivity[k];
      const Id b = out.connectivity[k + 1 < out.offsets[f0 + 1] ? k + 1 : out.offsets[f0]];
      const Vector d = Sub({ out.xyz[3 * a], out.xyz[3 * a + 1], out.xyz[3 * a + 2] },
        { out.xyz[3 * b], out.xyz[3 * b + 1], out.xyz[3 * b + 2] });
      const double len = std::sqrt(Dot(d, d));
      EXPECT_GT(len, 0.4 * spacing);
      EXPECT_LT(len, 1.6 * spacing);
    }
  }
}

// Fig. 15 on a flat sheet in 3D: a designed wedge-trisector pair in a regular field, cancelled
// by the planar pair cancellation and carried onto the sheet. The comparison itself (remesh,
// count the irregular faces in a region) takes any surface field.
TEST(Remeshing, CancellingAPairLeavesFewerIrregularFacesAroundIt)
{
  const int n = 101;
  tfd::Domain domain;
  domain.bounds = { -1.0, 1.0, -1.0, 1.0 };
  domain.resolution = { n, n };
  const tfd::Grid grid = tfd::DomainGrid(domain);
  tfd::Design design;
  design.decay = 10.0;
  for (const auto& [type, x, y] : { std::tuple{ tfd::ElementType::Regular, 0.0, 0.7 },
         std::tuple{ tfd::ElementType::Wedge, -0.2, 0.05 },
         std::tuple{ tfd::ElementType::Trisector, 0.15, -0.05 } })
  {
    tfd::DesignElement e;
    e.type = type;
    e.center = { x, y };
    design.elements.push_back(e);
  }
  const tfd::TriangleMesh plane = tfd::TriangleMesh::FromGrid(grid);
  std::vector<double> u(static_cast<std::size_t>(n) * n), v(u.size());
  tfd::BasisField(design).EvaluateGrid(grid, u.data(), v.data());
  tfd::DegeneratePointOptions unmerged;
  unmerged.merge = false;
  const auto planar = tfd::FindDegeneratePoints(plane, u.data(), v.data(), unmerged);
  std::size_t a = planar.size(), b = planar.size();
  for (std::size_t k = 0; k < planar.size(); ++k)
  {
    if (std::hypot(planar[k].x, planar[k].y) < 0.5)
    {
      (planar[k].index > 0 ? a : b) = k;
    }
  }
  ASSERT_LT(a, planar.size());
  ASSERT_LT(b, planar.size());

  const auto R = tfdtest::Rotation(-0.5, 0.35, 0.2);
  const std::array<double, 3> shift = { 1.0, 2.0, -0.5 };
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::FlatSheet(n, R, shift));
  const auto carried = [&](const std::vector<double>& pu, const std::vector<double>& pv) {
    tfd::SurfaceField f;
    for (Id p = 0; p < mesh.NumberOfPoints(); ++p)
    {
      const auto w = tfdtest::PlanarToFrame(mesh, p, R, pu[p], pv[p]);
      f.u.push_back(w.real());
      f.v.push_back(w.imag());
    }
    return f;
  };
  // The region: a disc around the pair, in 3D.
  const double mx = 0.5 * (planar[a].x + planar[b].x), my = 0.5 * (planar[a].y + planar[b].y);
  const std::vector<Vector> region = { { R[0] * mx + R[1] * my + shift[0],
    R[3] * mx + R[4] * my + shift[1], R[6] * mx + R[7] * my + shift[2] } };
  const double radius = 0.45, spacing = 0.08;

  std::vector<tfd::SurfaceDegeneratePoint> onSheet;
  const PolygonMesh before = Remesh(mesh, carried(u, v), spacing, nullptr, &onSheet);
  std::size_t inside = 0;
  for (const auto& p : onSheet)
  {
    const Vector d = Sub({ p.x, p.y, p.z }, region[0]);
    inside += Dot(d, d) < radius * radius ? 1 : 0;
  }
  EXPECT_EQ(inside, 2u); // the surface detector sees the planar pair

  const auto result = tfd::CancelPair(plane, u.data(), v.data(), planar[a], planar[b], planar);
  ASSERT_EQ(result.why, "");
  const PolygonMesh after = Remesh(mesh, carried(u, v), spacing, nullptr, &onSheet);
  inside = 0;
  for (const auto& p : onSheet)
  {
    const Vector d = Sub({ p.x, p.y, p.z }, region[0]);
    inside += Dot(d, d) < radius * radius ? 1 : 0;
  }
  EXPECT_EQ(inside, 0u);

  const std::size_t irregularBefore = tfd::IrregularFacesNear(before, region, radius);
  const std::size_t irregularAfter = tfd::IrregularFacesNear(after, region, radius);
  EXPECT_GT(irregularBefore, 0u);
  EXPECT_LT(irregularAfter, irregularBefore);
  ExpectManifold(before);
  ExpectManifold(after);
}

// Fig. 15 on a curved surface: CGAL's bunny (bunny00), a wedge-trisector pair designed on its
// hip in a weak regular field, cancelled by the surface pair cancellation; remeshed before and
// after with the same spacing, the disc around the pair has fewer irregular faces. (The
// curvature tensors of CGAL's animals have no such pair to cancel: their umbilics come in
// clusters, so the cancellation refuses nearly every pair for another point too near, and the
// one it did, on the camel, changed 47 vertices and no face count; docs/remeshing.md.)
TEST(Remeshing, CancellingADesignedPairOnTheBunnyLeavesFewerIrregularFacesAroundIt)
{
#ifdef TFD_SANITIZED
  GTEST_SKIP() << "a design, a cancellation and two remeshings of 37k vertices: release only";
#endif
  const tfd::TriangleSoup soup = tfdtest::CgalMesh("bunny00");
  if (soup.triangles.empty())
  {
    GTEST_SKIP() << "CGAL's data set was not found at configure time";
  }
  const SurfaceMesh mesh = tfdtest::Build(soup);
  const tfd::SurfaceTransport transport(mesh);
  const tfd::PolarMapper mapper(mesh);
  // As docs/remeshing.md's bunny-pair.json: decay 100, a regular element along x everywhere
  // (decay 0, magnitude 0.02), a wedge and a trisector 0.16 apart on the hip.
  tfd::SurfaceDesign design(mesh, 100.0);
  std::vector<tfd::SurfaceElement> elements(3);
  elements[0].pattern.type = tfd::ElementType::Regular;
  elements[0].pattern.decay = 0.0;
  elements[0].pattern.magnitude = 0.02;
  elements[0].center = { 0.05, -0.05, 0.29 };
  elements[0].direction = Vector{ 1.0, 0.0, 0.0 };
  elements[1].pattern.type = tfd::ElementType::Wedge;
  elements[1].center = { -0.03, -0.05, 0.29 };
  elements[2].pattern.type = tfd::ElementType::Trisector;
  elements[2].center = { 0.13, -0.05, 0.29 };
  design.SetElements(elements);
  tfd::SurfaceField field = design.Field();
  const auto before = tfd::FindSurfaceDegeneratePoints(transport, field);
  auto distance = [](const tfd::SurfaceDegeneratePoint& p, const Vector& q) {
    return tfd::detail::Distance({ p.x, p.y, p.z }, q);
  };
  // The designed wedge, and the trisector nearest it: the pair (the weak field puts it on the
  // wedge's other side).
  int a = -1, b = -1;
  for (int k = 0; k < static_cast<int>(before.size()); ++k)
  {
    if (before[k].type == tfd::DegenerateType::Wedge &&
      (a < 0 || distance(before[k], elements[1].center) < distance(before[a], elements[1].center)))
    {
      a = k;
    }
  }
  ASSERT_GE(a, 0);
  const Vector wedge = { before[a].x, before[a].y, before[a].z };
  ASSERT_LT(distance(before[a], elements[1].center), 0.03);
  for (int k = 0; k < static_cast<int>(before.size()); ++k)
  {
    if (before[k].type == tfd::DegenerateType::Trisector &&
      (b < 0 || distance(before[k], wedge) < distance(before[b], wedge)))
    {
      b = k;
    }
  }
  ASSERT_GE(b, 0);
  // The region: the disc of radius 0.12 around the pair's midpoint, both in it.
  const std::vector<Vector> region = { { 0.5 * (before[a].x + before[b].x),
    0.5 * (before[a].y + before[b].y), 0.5 * (before[a].z + before[b].z) } };
  const double radius = 0.12, spacing = 0.02;
  ASSERT_LT(distance(before[a], region[0]), radius);
  ASSERT_LT(distance(before[b], region[0]), radius);
  auto inRegion = [&](const std::vector<tfd::SurfaceDegeneratePoint>& points) {
    std::size_t n = 0;
    for (const auto& p : points)
    {
      n += distance(p, region[0]) < radius ? 1 : 0;
    }
    return n;
  };

  const PolygonMesh remeshedBefore = Remesh(mesh, field, spacing);
  const tfd::SurfaceEditResult edit =
    tfd::CancelSurfacePair(transport, mapper, field, before[a], before[b], before);
  ASSERT_EQ(edit.why, "");
  std::vector<tfd::SurfaceDegeneratePoint> after;
  const PolygonMesh remeshedAfter = Remesh(mesh, field, spacing, nullptr, &after);
  // Exactly the pair is gone, and the indices still sum to the Euler characteristic.
  EXPECT_EQ(after.size() + 2, before.size());
  EXPECT_EQ(inRegion(after) + 2, inRegion(before));
  double sum = 0.0;
  for (const auto& p : after)
  {
    sum += p.index;
  }
  EXPECT_EQ(sum, mesh.EulerCharacteristic());
  EXPECT_EQ(mesh.EulerCharacteristic(), 2);

  const std::size_t irregularBefore = tfd::IrregularFacesNear(remeshedBefore, region, radius);
  const std::size_t irregularAfter = tfd::IrregularFacesNear(remeshedAfter, region, radius);
  RecordProperty("irregularBefore", static_cast<int>(irregularBefore));
  RecordProperty("irregularAfter", static_cast<int>(irregularAfter));
  EXPECT_GT(irregularBefore, 0u);
  EXPECT_LT(irregularAfter, irregularBefore);
  ExpectManifold(remeshedBefore);
  ExpectManifold(remeshedAfter);
}

TEST(Remeshing, RefusesBadSpacingAndOptions)
{
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Torus(40, 16));
  const tfd::CurvatureTensorField curvature = tfd::CurvatureTensor(mesh);
  const tfd::SurfaceTransport transport(mesh);
  const tfd::SurfaceEigenvectors field(transport, curvature.tensor);
  const auto refused = [&](double spacing, double test, const std::string& says) {
    tfd::RemeshingOptions o;
    o.spacing = spacing;
    o.test = test;
    const std::string why = tfd::CheckRemeshingOptions(o, mesh);
    EXPECT_NE(why.find(says), std::string::npos) << spacing << ": " << why;
    EXPECT_THROW(tfd::AnisotropicRemeshing(field, {}, o), tfd::Error);
  };
  refused(0.0, 0.5, "positive");
  refused(-0.1, 0.5, "positive");
  refused(std::nan(""), 0.5, "positive");
  refused(std::numeric_limits<double>::infinity(), 0.5, "positive");
  refused(0.1 * mesh.TypicalEdgeLength(), 0.5, "below a tracing step");
  refused(0.2, 0.0, "test distance");
  refused(0.2, 1.5, "test distance");
  tfd::RemeshingOptions fine;
  fine.spacing = 0.2;
  EXPECT_EQ(tfd::CheckRemeshingOptions(fine, mesh), "");
}
