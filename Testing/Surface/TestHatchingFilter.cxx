// tfdHatching: both families of lines as the contract's polylines, each point on the triangle its
// CellId names; a designed field hatched instead of the curvature; bad input reported with an
// empty output.
#include "../Design/ErrorObserver.h"
#include "Meshes.h"

#include "tfdCurvatureTensor.h"
#include "tfdHatching.h"
#include "tfdOFFReader.h"
#include "tfdSurfaceFieldIO.h"

#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>

namespace
{
std::string HatchErrors(tfdHatching* hatching, vtkPolyData* input)
{
  vtkNew<tfdtest::ErrorObserver> obs;
  obs->Watch(hatching);
  obs->Watch(hatching->GetExecutive());
  hatching->SetInputData(input);
  hatching->Update();
  return obs->Errors;
}
} // namespace

TEST(HatchingFilter, BothFamiliesLieOnTheTrianglesTheyName)
{
  const tfd::SurfaceMesh mesh = tfdtest::Build(tfdtest::Ellipsoid(4, 1.0, 0.7, 0.45));
  const auto surface = tfd::SurfacePolyData(mesh);
  vtkNew<tfdHatching> hatching;
  hatching->SetSpacing(0.04);
  ASSERT_EQ(HatchErrors(hatching, surface), "");
  vtkPolyData* out = hatching->GetOutput();
  ASSERT_GT(out->GetNumberOfCells(), 10);
  vtkDataArray* family = out->GetCellData()->GetArray("Family");
  ASSERT_NE(family, nullptr);
  std::set<int> families;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    families.insert(static_cast<int>(family->GetTuple1(c)));
    EXPECT_EQ(out->GetCellData()->GetArray("SeedPointId")->GetTuple1(c), -1.0);
  }
  EXPECT_EQ(families, (std::set<int>{ 0, 1 }));
  auto* cells = vtkIdTypeArray::SafeDownCast(out->GetPointData()->GetArray("CellId"));
  ASSERT_NE(cells, nullptr);
  ASSERT_EQ(cells->GetNumberOfTuples(), out->GetNumberOfPoints());
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double x[3];
    out->GetPoint(p, x);
    const tfd::SurfaceMesh::Id t = cells->GetValue(p);
    ASSERT_GE(t, 0);
    ASSERT_LT(t, mesh.NumberOfTriangles());
    const auto n = mesh.TriangleNormal(t);
    const auto a = mesh.Point(mesh.Triangle(t)[0]);
    ASSERT_LT(std::abs((x[0] - a[0]) * n[0] + (x[1] - a[1]) * n[1] + (x[2] - a[2]) * n[2]), 1e-9);
    const auto b = mesh.Barycentric(t, { x[0], x[1], x[2] });
    ASSERT_GT(std::min({ b[0], b[1], b[2] }), -1e-7);
  }
  // The curvature computed by tfdCurvatureTensor and hatched as a field gives the same lines.
  vtkNew<tfdCurvatureTensor> curvature;
  curvature->SetInputData(surface);
  curvature->Update();
  vtkNew<tfdHatching> designed;
  designed->SetSpacing(0.04);
  designed->UseCurvatureOff();
  ASSERT_EQ(HatchErrors(designed, curvature->GetOutput()), "");
  EXPECT_EQ(designed->GetOutput()->GetNumberOfCells(), out->GetNumberOfCells());
  EXPECT_EQ(designed->GetOutput()->GetNumberOfPoints(), out->GetNumberOfPoints());
}

TEST(HatchingFilter, BadInputGetsItsError)
{
  const auto sphere = tfd::SurfacePolyData(tfdtest::Build(tfdtest::Icosphere(2)));
  {
    vtkNew<tfdHatching> h;
    h->SetSpacing(std::nan(""));
    EXPECT_NE(HatchErrors(h, sphere).find("positive number"), std::string::npos);
    EXPECT_EQ(h->GetOutput()->GetNumberOfPoints(), 0);
  }
  {
    vtkNew<tfdHatching> h;
    h->SetSpacing(0.0);
    EXPECT_NE(HatchErrors(h, sphere).find("positive number"), std::string::npos);
  }
  {
    vtkNew<tfdHatching> h;
    h->UseCurvatureOff();
    EXPECT_NE(HatchErrors(h, sphere).find("no tensor array"), std::string::npos);
    EXPECT_EQ(h->GetOutput()->GetNumberOfPoints(), 0);
  }
  {
    vtkNew<tfdOFFReader> reader;
    reader->SetFileName(TFD_DATA_DIR "/../Testing/Data/Meshes/nonmanifold_edge.off");
    reader->Update();
    vtkNew<tfdHatching> h;
    EXPECT_NE(HatchErrors(h, reader->GetOutput()).find("shared by 3 triangles"), std::string::npos);
    EXPECT_EQ(h->GetOutput()->GetNumberOfPoints(), 0);
  }
}
