// tfdAnisotropicRemeshing: a torus along its curvature tensor through VTK (quads, on the surface
// by VTK's own locator, every edge in at most two faces walked opposite ways), the same field
// given on input 1, and the errors of bad input.
#include "../Design/ErrorObserver.h"
#include "Meshes.h"

#include "tfdAnisotropicRemeshing.h"
#include "tfdCurvatureTensor.h"
#include "tfdOFFReader.h"
#include "tfdSurfaceFieldIO.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkGenericCell.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>

namespace
{
vtkSmartPointer<vtkPolyData> TorusPolyData()
{
  const auto soup = tfdtest::Torus(100, 40, 1.0, 0.4);
  return tfd::TrianglePolyData(soup.xyz, soup.triangles);
}

// The error text of running remesh.
std::string ErrorOf(tfdAnisotropicRemeshing* remesh)
{
  vtkNew<tfdtest::ErrorObserver> errors;
  errors->Watch(remesh);
  errors->Watch(remesh->GetExecutive());
  remesh->Update();
  EXPECT_EQ(remesh->GetOutput()->GetNumberOfCells(), 0);
  return errors->Errors;
}
} // namespace

TEST(RemeshingFilter, TorusFromItsCurvatureIsQuadsOnTheSurface)
{
  vtkSmartPointer<vtkPolyData> torus = TorusPolyData();
  vtkNew<tfdAnisotropicRemeshing> remesh;
  remesh->SetInputData(torus);
  remesh->SetSpacing(0.07);
  remesh->Update();
  EXPECT_TRUE(remesh->GetUsedCurvatureTensor());
  vtkPolyData* out = remesh->GetOutput();
  ASSERT_GT(out->GetNumberOfPolys(), 500);
  EXPECT_GE(remesh->GetQuadFraction(), 0.95);
  EXPECT_EQ(remesh->GetNumberOfDegeneratePoints(), 0); // a torus has no umbilics
  EXPECT_LE(remesh->GetMaximumVertexDistance(), 0.005);
  EXPECT_GT(remesh->GetMaximumCentroidDistance(), remesh->GetMaximumVertexDistance());
  EXPECT_EQ(remesh->GetOutput(1)->GetNumberOfLines(),
    remesh->GetNumberOfMajorLines() + remesh->GetNumberOfMinorLines());

  // Independently: VTK's locator on the input, the quads counted from the cells.
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(torus);
  locator->BuildLocator();
  vtkNew<vtkGenericCell> cell;
  double worst = 0.0;
  for (vtkIdType p = 0; p < out->GetNumberOfPoints(); ++p)
  {
    double x[3], closest[3], d2;
    vtkIdType id;
    int sub;
    out->GetPoint(p, x);
    locator->FindClosestPoint(x, closest, cell, id, sub, d2);
    worst = std::max(worst, std::sqrt(d2));
  }
  double bounds[6];
  torus->GetBounds(bounds);
  const double diagonal = std::sqrt((bounds[1] - bounds[0]) * (bounds[1] - bounds[0]) +
    (bounds[3] - bounds[2]) * (bounds[3] - bounds[2]) + (bounds[5] - bounds[4]) * (bounds[5] - bounds[4]));
  EXPECT_LE(worst, 0.005 * diagonal);
  vtkIdType quads = 0;
  std::map<std::pair<vtkIdType, vtkIdType>, int> directed;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < out->GetNumberOfCells(); ++c)
  {
    out->GetCellPoints(c, ids);
    quads += ids->GetNumberOfIds() == 4 ? 1 : 0;
    EXPECT_EQ(out->GetCellData()->GetArray("Sides")->GetTuple1(c), ids->GetNumberOfIds());
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
    {
      ++directed[{ ids->GetId(k), ids->GetId((k + 1) % ids->GetNumberOfIds()) }];
    }
  }
  EXPECT_DOUBLE_EQ(remesh->GetQuadFraction(), static_cast<double>(quads) / out->GetNumberOfCells());
  for (const auto& [edge, count] : directed)
  {
    EXPECT_EQ(count, 1);
  }

  // The curvature field given on input 1 makes the same mesh.
  vtkNew<tfdCurvatureTensor> curvature;
  curvature->SetInputData(torus);
  vtkNew<tfdAnisotropicRemeshing> given;
  given->SetInputData(torus);
  given->SetFieldConnection(curvature->GetOutputPort());
  given->SetSpacing(0.07);
  given->Update();
  EXPECT_FALSE(given->GetUsedCurvatureTensor());
  EXPECT_EQ(given->GetOutput()->GetNumberOfCells(), out->GetNumberOfCells());
  EXPECT_EQ(given->GetOutput()->GetNumberOfPoints(), out->GetNumberOfPoints());
}

TEST(RemeshingFilter, BadInputGetsItsError)
{
  vtkSmartPointer<vtkPolyData> torus = TorusPolyData();
  for (const double spacing : { 0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity() })
  {
    vtkNew<tfdAnisotropicRemeshing> remesh;
    remesh->SetInputData(torus);
    remesh->SetSpacing(spacing);
    EXPECT_NE(ErrorOf(remesh).find("the spacing must be a positive number"), std::string::npos)
      << spacing;
  }
  // A field on another mesh.
  const auto sphere = tfdtest::Icosphere(3);
  vtkNew<tfdCurvatureTensor> other;
  other->SetInputData(tfd::TrianglePolyData(sphere.xyz, sphere.triangles));
  vtkNew<tfdAnisotropicRemeshing> remesh;
  remesh->SetInputData(torus);
  remesh->SetFieldConnection(other->GetOutputPort());
  remesh->SetSpacing(0.1);
  EXPECT_NE(ErrorOf(remesh).find("the field is on another mesh"), std::string::npos);
  // A non-manifold mesh: three triangles on one edge.
  const std::vector<double> xyz = { 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1 };
  const std::vector<tfd::SurfaceMesh::Id> tris = { 0, 1, 2, 1, 0, 3, 0, 1, 4 };
  vtkNew<tfdAnisotropicRemeshing> fan;
  fan->SetInputData(tfd::TrianglePolyData(xyz, tris));
  fan->SetSpacing(0.1);
  const std::string why = ErrorOf(fan);
  EXPECT_NE(why.find("edge"), std::string::npos) << why;
  // Non-finite tensors.
  vtkNew<tfdCurvatureTensor> curvature;
  curvature->SetInputData(torus);
  curvature->Update();
  vtkNew<vtkPolyData> broken;
  broken->DeepCopy(curvature->GetOutput());
  broken->GetPointData()->GetTensors()->SetComponent(7, 0, std::nan(""));
  vtkNew<tfdAnisotropicRemeshing> nan;
  nan->SetInputData(broken);
  nan->SetSpacing(0.1);
  EXPECT_NE(ErrorOf(nan), "");
}
