// Surfaces through VTK: the OFF reader, vtkPolyData to SurfaceMesh with its errors, and surface
// fields in and out of the contract arrays.
#include "Meshes.h"

#include "tfdOFFReader.h"
#include "tfdSurfaceFieldIO.h"

#include "vtkCellArray.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>

using tfd::SurfaceMesh;

TEST(SurfaceFilters, OFFReaderReadsCgalsBunnyAndRefusesQuads)
{
#ifndef TFD_TEST_MESHES
  GTEST_SKIP() << "CGAL's data set was not found at configure time";
#else
  vtkNew<tfdOFFReader> reader;
  reader->SetFileName(TFD_TEST_MESHES "/bunny00.off");
  reader->Update();
  vtkPolyData* bunny = reader->GetOutput();
  EXPECT_EQ(bunny->GetNumberOfPoints(), 37706);
  EXPECT_EQ(bunny->GetNumberOfPolys(), 75408);
  EXPECT_TRUE(tfd::IsSurface(bunny));
  SurfaceMesh mesh;
  EXPECT_EQ(tfd::ReadSurfaceMesh(bunny, mesh), "");
  EXPECT_EQ(mesh.NumberOfTriangles(), 75408);
  // The same numbers as the core reader's.
  const auto soup = tfdtest::CgalMesh("bunny00");
  for (vtkIdType p = 0; p < bunny->GetNumberOfPoints(); p += 997)
  {
    EXPECT_EQ(bunny->GetPoint(p)[1], soup.xyz[3 * p + 1]);
  }
#endif
  const std::string path = testing::TempDir() + "quad.off";
  std::ofstream(path) << "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n";
  vtkNew<tfdOFFReader> quads;
  quads->SetFileName(path.c_str());
  quads->GlobalWarningDisplayOff();
  quads->Update();
  EXPECT_EQ(quads->GetOutput()->GetNumberOfPoints(), 0);
  std::remove(path.c_str());
}

TEST(SurfaceFilters, PolyDataThatIsNoSurfaceGetsItsError)
{
  vtkNew<vtkPolyData> quad;
  vtkNew<vtkPoints> points;
  for (const auto& p : { std::array<double, 3>{ 0, 0, 0 }, { 1, 0, 0 }, { 1, 1, 1 }, { 0, 1, 0 } })
  {
    points->InsertNextPoint(p.data());
  }
  quad->SetPoints(points);
  vtkNew<vtkCellArray> polys;
  const vtkIdType ids[4] = { 0, 1, 2, 3 };
  polys->InsertNextCell(4, ids);
  quad->SetPolys(polys);
  SurfaceMesh mesh;
  EXPECT_EQ(tfd::ReadSurfaceMesh(quad, mesh),
    "cell 0 has 4 corners; surfaces must be made of triangles (vtkTriangleFilter makes them)");
  vtkNew<vtkPolyData> empty;
  EXPECT_EQ(tfd::ReadSurfaceMesh(empty, mesh), "the surface has no points");
  // A flipped triangle: the mesh's own words.
  const auto flipped = tfd::TrianglePolyData(
    { 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 1 }, { 0, 1, 2, 2, 0, 3 });
  EXPECT_NE(tfd::ReadSurfaceMesh(flipped, mesh).find("disagree in orientation"), std::string::npos);
  EXPECT_FALSE(tfd::IsSurface(tfd::TrianglePolyData({ 0, 0, 0, 1, 0, 0, 0, 1, 0 }, { 0, 1, 2 })));
}

TEST(SurfaceFilters, ContractArraysAreTangentAndComeBack)
{
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Torus(40, 20));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  tfd::SurfaceField field;
  for (SurfaceMesh::Id p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    field.u.push_back(unit(rng));
    field.v.push_back(unit(rng));
    field.mu.push_back(unit(rng));
  }
  auto poly = tfd::SurfacePolyData(mesh);
  ASSERT_TRUE(tfd::AddSurfaceFieldArrays(poly, mesh, field));
  vtkDataArray* tensors = poly->GetPointData()->GetTensors();
  vtkDataArray* major = poly->GetPointData()->GetVectors();
  vtkDataArray* anisotropy = poly->GetPointData()->GetArray("Anisotropy");
  ASSERT_NE(tensors, nullptr);
  ASSERT_NE(poly->GetPointData()->GetNormals(), nullptr);
  for (SurfaceMesh::Id p = 0; p < mesh.NumberOfPoints(); p += 11)
  {
    double T[9], e[3];
    tensors->GetTuple(p, T);
    major->GetTuple(p, e);
    const auto& n = mesh.VertexNormal(p);
    const double lambda = field.mu[p] + std::hypot(field.u[p], field.v[p]);
    EXPECT_NEAR(std::hypot(e[0], std::hypot(e[1], e[2])), 1.0, 1e-12);
    EXPECT_NEAR(e[0] * n[0] + e[1] * n[1] + e[2] * n[2], 0.0, 1e-12);
    for (int r = 0; r < 3; ++r)
    {
      EXPECT_NEAR(T[3 * r] * n[0] + T[3 * r + 1] * n[1] + T[3 * r + 2] * n[2], 0.0, 1e-12); // T n = 0
      EXPECT_NEAR(T[3 * r] * e[0] + T[3 * r + 1] * e[1] + T[3 * r + 2] * e[2], lambda * e[r], 1e-12);
    }
    EXPECT_NEAR(anisotropy->GetTuple1(p), 2.0 * std::hypot(field.u[p], field.v[p]), 1e-12);
  }
  tfd::SurfaceField back;
  ASSERT_EQ(tfd::ReadSurfaceField(tensors, mesh, back), "");
  for (SurfaceMesh::Id p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    EXPECT_NEAR(back.u[p], field.u[p], 1e-12);
    EXPECT_NEAR(back.v[p], field.v[p], 1e-12);
    EXPECT_NEAR(back.mu[p], field.mu[p], 1e-12);
  }
  // Bad arrays.
  vtkNew<vtkDoubleArray> four;
  four->SetName("T");
  four->SetNumberOfComponents(4);
  four->SetNumberOfTuples(mesh.NumberOfPoints());
  EXPECT_EQ(tfd::ReadSurfaceField(four, mesh, back),
    "tensor array 'T' has 4 components; expected 9 (3x3 row major) or 6 (XX, YY, ZZ, XY, YZ, XZ)");
  vtkNew<vtkDoubleArray> nan;
  nan->SetName("T");
  nan->SetNumberOfComponents(9);
  nan->SetNumberOfTuples(mesh.NumberOfPoints());
  nan->Fill(0.0);
  nan->SetComponent(17, 4, std::nan(""));
  EXPECT_EQ(tfd::ReadSurfaceField(nan, mesh, back),
    "tensor array 'T' has a value that is not finite at point 17");
}
