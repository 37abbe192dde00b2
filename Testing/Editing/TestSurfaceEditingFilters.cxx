// The editing filters on surface fields: cancellation by ids keeps the Euler characteristic,
// smoothing inside a closed polyline is harmonic under the connection, reflection negates an
// index, a design file's edits replay on its surface as the filters do, and bad input (a planar
// polygon on a surface, ids off the mesh, a same-sign pair, a field of another mesh) is an error.
#include "SurfaceFields.h"

#include "tfdDegeneratePoints.h"
#include "tfdDesign.h"
#include "tfdDesignField.h"
#include "tfdMatrixAction.h"
#include "tfdPairCancellation.h"
#include "tfdRegionSmoothing.h"
#include "tfdSurfaceFieldIO.h"

#include "SurfaceSmoothing.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <random>

namespace
{
using tfd::SurfaceMesh;

// A random smooth field on an icosphere, as a surface vtkPolyData with the contract arrays.
vtkSmartPointer<vtkPolyData> SphereField(const SurfaceMesh& mesh, unsigned seed)
{
  std::mt19937 rng(seed);
  tfd::SurfaceField f = tfdtest::Restrict(mesh, tfdtest::RandomAmbientField(rng, 2.0, 6, 3.0));
  vtkSmartPointer<vtkPolyData> data = tfd::SurfacePolyData(mesh);
  EXPECT_TRUE(tfd::AddSurfaceFieldArrays(data, mesh, f));
  return data;
}

vtkPolyData* Points(vtkPolyData* field)
{
  static vtkNew<tfdDegeneratePoints> points;
  points->SetInputData(field);
  points->Update();
  return points->GetOutput();
}

double IndexSum(vtkPolyData* points)
{
  vtkDataArray* index = points->GetPointData()->GetArray("TensorIndex");
  double s = 0.0;
  for (vtkIdType k = 0; k < index->GetNumberOfTuples(); ++k)
  {
    s += index->GetTuple1(k);
  }
  return s;
}

// Runs the filter with warnings off; returns whether it produced an output.
bool Quietly(vtkAlgorithm* filter)
{
  vtkObject::GlobalWarningDisplayOff();
  filter->Update();
  vtkObject::GlobalWarningDisplayOn();
  return vtkPolyData::SafeDownCast(filter->GetOutputDataObject(0))->GetNumberOfPoints() > 0;
}
} // namespace

TEST(SurfaceEditingFilters, CancellationByIdsKeepsTheEulerCharacteristic)
{
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Icosphere(5));
  vtkSmartPointer<vtkPolyData> field = SphereField(mesh, 2);
  vtkNew<vtkPolyData> before;
  before->DeepCopy(Points(field));
  ASSERT_EQ(IndexSum(before), 2.0);
  // The closest opposite pair.
  vtkDataArray* index = before->GetPointData()->GetArray("TensorIndex");
  int a = -1, b = -1;
  double best = 1e300;
  for (vtkIdType i = 0; i < before->GetNumberOfPoints(); ++i)
  {
    for (vtkIdType j = i + 1; j < before->GetNumberOfPoints(); ++j)
    {
      double p[3], q[3];
      before->GetPoint(i, p);
      before->GetPoint(j, q);
      const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      if (index->GetTuple1(i) + index->GetTuple1(j) == 0.0 && d < best)
      {
        best = d;
        a = static_cast<int>(i);
        b = static_cast<int>(j);
      }
    }
  }
  ASSERT_GE(a, 0);
  vtkNew<tfdPairCancellation> cancel;
  cancel->SetInputData(field);
  cancel->SetPointIds(a, b);
  cancel->Update();
  vtkPolyData* out = vtkPolyData::SafeDownCast(cancel->GetOutput());
  ASSERT_EQ(out->GetNumberOfPoints(), field->GetNumberOfPoints());
  EXPECT_NE(out->GetPointData()->GetArray("MajorEigenvector"), nullptr);
  EXPECT_GT(cancel->GetChangedPoints(), 0);
  vtkPolyData* after = Points(out);
  EXPECT_EQ(after->GetNumberOfPoints() + 2, before->GetNumberOfPoints());
  EXPECT_EQ(IndexSum(after), 2.0);

  // By positions in 3D, the same pair.
  double pa[3], pb[3];
  before->GetPoint(a, pa);
  before->GetPoint(b, pb);
  vtkNew<tfdPairCancellation> byPosition;
  byPosition->SetInputData(field);
  byPosition->SetSurfacePositions(pa[0], pa[1], pa[2], pb[0], pb[1], pb[2]);
  byPosition->Update();
  EXPECT_EQ(byPosition->GetCancelledIds()[0], a);
  EXPECT_EQ(byPosition->GetCancelledIds()[1], b);

  // A pair of the same sign is refused.
  int c = -1;
  for (vtkIdType i = 0; i < before->GetNumberOfPoints(); ++i)
  {
    c = (i != a && index->GetTuple1(i) == index->GetTuple1(a)) ? static_cast<int>(i) : c;
  }
  ASSERT_GE(c, 0);
  vtkNew<tfdPairCancellation> same;
  same->SetInputData(field);
  same->SetPointIds(a, c);
  EXPECT_FALSE(Quietly(same));
}

TEST(SurfaceEditingFilters, SmoothingInsideAClosedPolylineIsHarmonicUnderTheConnection)
{
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Icosphere(5));
  vtkSmartPointer<vtkPolyData> field = SphereField(mesh, 3);
  vtkNew<tfdRegionSmoothing> smooth;
  smooth->SetInputData(field);
  const double c = 0.45, z = std::sqrt(1.0 - 2.0 * c * c);
  for (const auto& p : std::vector<std::array<double, 3>>{ { c, c, z }, { -c, c, z }, { -c, -c, z }, { c, -c, z } })
  {
    smooth->AddRegionSurfacePoint(p[0], p[1], p[2]);
  }
  smooth->Update();
  vtkPolyData* out = vtkPolyData::SafeDownCast(smooth->GetOutput());
  ASSERT_EQ(out->GetNumberOfPoints(), field->GetNumberOfPoints());
  tfd::SurfaceField f;
  ASSERT_EQ(tfd::ReadSurfaceField(out->GetPointData()->GetTensors(), mesh, f), "");
  std::vector<SurfaceMesh::Id> region;
  for (SurfaceMesh::Id p = 0; p < mesh.NumberOfPoints(); ++p)
  {
    // The cap inside the loop, short of the loop itself (where the tensors went through world
    // space and back).
    if (mesh.Point(p)[2] > 0.92) // the loop's great-circle sides reach z = 0.87
    {
      region.push_back(p);
    }
  }
  ASSERT_GT(region.size(), 200u);
  const tfd::SurfaceTransport transport(mesh);
  EXPECT_LT(tfd::SurfaceHarmonicResidual(transport, region, f), 1e-10);
  tfd::SurfaceField g;
  ASSERT_EQ(tfd::ReadSurfaceField(field->GetPointData()->GetTensors(), mesh, g), "");
  EXPECT_GT(tfd::SurfaceHarmonicResidual(transport, region, g), 1e-3);
  // Fewer degenerate points than before.
  vtkNew<vtkPolyData> before;
  before->DeepCopy(Points(field));
  EXPECT_LE(Points(out)->GetNumberOfPoints(), before->GetNumberOfPoints());
}

TEST(SurfaceEditingFilters, ADesignsEditsReplayOnItsSurface)
{
  const std::string sphere = testing::TempDir() + "edit-sphere.off";
  {
    const tfd::TriangleSoup soup = tfdtest::Icosphere(4);
    std::ofstream out(sphere);
    out << "OFF\n" << soup.xyz.size() / 3 << " " << soup.triangles.size() / 3 << " 0\n";
    out.precision(17);
    for (std::size_t i = 0; i < soup.xyz.size(); i += 3)
    {
      out << soup.xyz[i] << " " << soup.xyz[i + 1] << " " << soup.xyz[i + 2] << "\n";
    }
    for (std::size_t i = 0; i < soup.triangles.size(); i += 3)
    {
      out << "3 " << soup.triangles[i] << " " << soup.triangles[i + 1] << " " << soup.triangles[i + 2] << "\n";
    }
  }
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Icosphere(4));
  const std::string elements = R"("elements": [
      { "type": "center", "center": [1, 0, 0] }, { "type": "center", "center": [-1, 0, 0] },
      { "type": "center", "center": [0, 1, 0] }, { "type": "center", "center": [0, -1, 0] },
      { "type": "center", "center": [0, 0, 1] }, { "type": "center", "center": [0, 0, -1] }])";
  const std::string head = R"({"format": "tfd-design", "version": 1, "domain": {"surface": ")" +
    sphere + R"("}, "decay": 2.0, )" + elements;
  const std::string loop = "[[0.5, 0.5, 0.7071], [-0.5, 0.5, 0.7071], [-0.5, -0.5, 0.7071], [0.5, -0.5, 0.7071]]";
  const auto sample = [&](const std::string& json) {
    vtkNew<tfdDesign> design;
    EXPECT_TRUE(design->ReadString(json.c_str()));
    vtkNew<tfdDesignField> f;
    f->SetDesign(design);
    f->SetInputData(tfd::SurfacePolyData(mesh));
    f->Update();
    vtkSmartPointer<vtkPolyData> out = vtkSmartPointer<vtkPolyData>::New();
    out->DeepCopy(f->GetOutputDataObject(0));
    return out;
  };
  vtkSmartPointer<vtkPolyData> plain = sample(head + "}");
  vtkSmartPointer<vtkPolyData> edited =
    sample(head + R"(, "edits": [{"type": "rotate", "angle": 0.3}, {"type": "smooth", "region": )" + loop + "}]}");
  // The same edits by the filters.
  vtkNew<tfdMatrixAction> rotate;
  rotate->SetInputData(plain);
  rotate->SetAngle(0.3);
  vtkNew<tfdRegionSmoothing> smooth;
  smooth->SetInputConnection(rotate->GetOutputPort());
  for (const auto& p : std::vector<std::array<double, 3>>{ { 0.5, 0.5, 0.7071 }, { -0.5, 0.5, 0.7071 }, { -0.5, -0.5, 0.7071 }, { 0.5, -0.5, 0.7071 } })
  {
    smooth->AddRegionSurfacePoint(p[0], p[1], p[2]);
  }
  smooth->Update();
  vtkDataArray* a = edited->GetPointData()->GetTensors();
  vtkDataArray* b = smooth->GetOutput()->GetPointData()->GetTensors();
  ASSERT_NE(a, nullptr);
  ASSERT_EQ(a->GetNumberOfTuples(), b->GetNumberOfTuples());
  double worst = 0.0, moved = 0.0;
  vtkDataArray* c = plain->GetPointData()->GetTensors();
  for (vtkIdType k = 0; k < a->GetNumberOfTuples(); ++k)
  {
    for (int j = 0; j < 9; ++j)
    {
      worst = std::max(worst, std::abs(a->GetComponent(k, j) - b->GetComponent(k, j)));
      moved = std::max(moved, std::abs(a->GetComponent(k, j) - c->GetComponent(k, j)));
    }
  }
  EXPECT_LT(worst, 1e-9);
  EXPECT_GT(moved, 0.01);
  // A cancel edit names a pair that does not cancel: the design says which edit failed.
  vtkNew<tfdDesign> bad;
  ASSERT_TRUE(bad->ReadString((head + R"(, "edits": [{"type": "cancel", "points": [[1, 0, 0], [-1, 0, 0]]}]})").c_str()));
  vtkNew<tfdDesignField> f;
  f->SetDesign(bad);
  f->SetInputData(tfd::SurfacePolyData(mesh));
  EXPECT_FALSE(Quietly(f));
  std::remove(sphere.c_str());
}

TEST(SurfaceEditingFilters, BadInputGetsItsError)
{
  const SurfaceMesh mesh = tfdtest::Build(tfdtest::Icosphere(4));
  vtkSmartPointer<vtkPolyData> field = SphereField(mesh, 4);
  // A planar polygon on a surface.
  vtkNew<tfdRegionSmoothing> planar;
  planar->SetInputData(field);
  planar->AddRegionPoint(0, 0);
  planar->AddRegionPoint(1, 0);
  planar->AddRegionPoint(1, 1);
  EXPECT_FALSE(Quietly(planar));
  // Ids off the mesh; a polyline off the surface; no region at all.
  vtkNew<tfdRegionSmoothing> ids;
  ids->SetInputData(field);
  ids->AddRegionPointId(mesh.NumberOfPoints());
  EXPECT_FALSE(Quietly(ids));
  vtkNew<tfdMatrixAction> off;
  off->SetInputData(field);
  for (double x : { 5.0, 6.0, 7.0 })
  {
    off->AddRegionSurfacePoint(x, 5.0, 5.0);
  }
  EXPECT_FALSE(Quietly(off));
  vtkNew<tfdRegionSmoothing> none;
  none->SetInputData(field);
  EXPECT_FALSE(Quietly(none));
  // A tensor array of another mesh.
  vtkSmartPointer<vtkPolyData> other = tfd::SurfacePolyData(mesh);
  vtkNew<vtkDoubleArray> tensors;
  tensors->SetNumberOfComponents(9);
  tensors->SetNumberOfTuples(mesh.NumberOfPoints() - 10);
  tensors->Fill(0.0);
  other->GetPointData()->SetTensors(tensors);
  vtkNew<tfdMatrixAction> wrong;
  wrong->SetInputData(other);
  EXPECT_FALSE(Quietly(wrong));
  // A reflection in the whole field works, and a second one gives the field back.
  vtkNew<tfdMatrixAction> reflect;
  reflect->SetInputData(field);
  reflect->SetActionToReflect();
  reflect->SetAngle(0.7);
  vtkNew<tfdMatrixAction> again;
  again->SetInputConnection(reflect->GetOutputPort());
  again->SetActionToReflect();
  again->SetAngle(0.7);
  again->Update();
  vtkDataArray* a = again->GetOutput()->GetPointData()->GetTensors();
  vtkDataArray* b = field->GetPointData()->GetTensors();
  double worst = 0.0;
  for (vtkIdType k = 0; k < a->GetNumberOfTuples(); ++k)
  {
    for (int j = 0; j < 9; ++j)
    {
      worst = std::max(worst, std::abs(a->GetComponent(k, j) - b->GetComponent(k, j)));
    }
  }
  EXPECT_LT(worst, 1e-12);
}
