// Surfaces through VTK: the OFF reader, vtkPolyData to SurfaceMesh with its errors, and surface
// fields in and out of the contract arrays.
#include "Meshes.h"

#include "tfdDegeneratePoints.h"
#include "tfdDesign.h"
#include "tfdDesignField.h"
#include "tfdOFFReader.h"
#include "tfdSurfaceFieldIO.h"

#include "DefaultDesign.h"
#include "DegeneratePoints.h"
#include "SurfaceShapes.h"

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
  vtkObject::GlobalWarningDisplayOff(); // a global switch: back on below
  quads->Update();
  vtkObject::GlobalWarningDisplayOn();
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

TEST(SurfaceFilters, SixCentersOnASphereGiveEightTrisectorsAtTheCubesCorners)
{
  // Paper 1's Fig. 11 through the filters: the embedded surface design on an icosphere.
  const auto soup = tfd::Icosphere(5);
  vtkSmartPointer<vtkPolyData> sphere = tfd::TrianglePolyData(soup.xyz, soup.triangles);
  vtkNew<tfdDesign> design;
  ASSERT_TRUE(design->ReadString(tfd::DefaultSurfaceDesignJSON()));
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  field->SetInputData(sphere);
  vtkNew<tfdDegeneratePoints> points;
  points->SetInputConnection(field->GetOutputPort());
  points->Update();
  vtkPolyData* found = points->GetOutput();
  const double edge = tfdtest::Build(soup).TypicalEdgeLength();
  ASSERT_EQ(found->GetNumberOfPoints(), 14);
  vtkDataArray* type = found->GetPointData()->GetArray("Type");
  vtkDataArray* element = found->GetPointData()->GetArray("ElementId");
  int centers = 0, trisectors = 0;
  for (vtkIdType k = 0; k < found->GetNumberOfPoints(); ++k)
  {
    double x[3];
    found->GetPoint(k, x);
    const auto t = static_cast<tfd::DegenerateType>(static_cast<int>(type->GetTuple1(k)));
    if (t == tfd::DegenerateType::Center)
    {
      // At an axis point: one coordinate +-1, the others 0; and it is that element's point.
      const int axis = std::abs(x[0]) > 0.5 ? 0 : (std::abs(x[1]) > 0.5 ? 1 : 2);
      const double target[3] = { axis == 0 ? std::copysign(1.0, x[0]) : 0.0,
        axis == 1 ? std::copysign(1.0, x[1]) : 0.0, axis == 2 ? std::copysign(1.0, x[2]) : 0.0 };
      EXPECT_LT(std::hypot(x[0] - target[0], std::hypot(x[1] - target[1], x[2] - target[2])),
        2.0 * edge);
      EXPECT_EQ(static_cast<int>(element->GetTuple1(k)), 2 * axis + (target[axis] < 0.0 ? 1 : 0));
      ++centers;
    }
    else if (t == tfd::DegenerateType::Trisector)
    {
      const double c = 1.0 / std::sqrt(3.0);
      EXPECT_LT(std::hypot(std::abs(x[0]) - c, std::hypot(std::abs(x[1]) - c, std::abs(x[2]) - c)),
        2.0 * edge);
      EXPECT_EQ(static_cast<int>(element->GetTuple1(k)), -1);
      ++trisectors;
    }
  }
  EXPECT_EQ(centers, 6);
  EXPECT_EQ(trisectors, 8);
}
