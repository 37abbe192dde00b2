// tfdIBFVImage: the CPU IBFV filter on images and meshes: the streaks follow the field, the
// picture matches the core algorithm, frames continue the running simulation exactly, the colour
// overlay, and bad input.
#include "tfdIBFVImage.h"

#include "tfdDesign.h"
#include "tfdDesignField.h"

#include "IBFV.h"
#include "SampledField.h"
#include "TextureOrientation.h"
#include "WedgeAndTrisector.h"

#include "../Design/ErrorObserver.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

using tfdtest::WedgeAndTrisector;

std::vector<double> Grey(vtkImageData* image)
{
  vtkDataArray* s = image->GetPointData()->GetScalars();
  std::vector<double> g(s->GetNumberOfTuples());
  for (vtkIdType k = 0; k < s->GetNumberOfTuples(); ++k)
  {
    g[k] = s->GetComponent(k, 0) / 255.0;
  }
  return g;
}

// The field's deviators at the points of a data set, for the reference computations.
tfdtest::SampledField Deviators(vtkDataSet* field, const tfd::TriangleMesh& mesh)
{
  tfdtest::SampledField f{ mesh, {}, {} };
  vtkDataArray* t = field->GetPointData()->GetTensors();
  for (vtkIdType p = 0; p < field->GetNumberOfPoints(); ++p)
  {
    double v[9];
    t->GetTuple(p, v);
    f.u.push_back(0.5 * (v[0] - v[4]));
    f.v.push_back(v[1]);
  }
  return f;
}

TEST(IBFVImage, StreaksFollowTheFieldOnAnImage)
{
  vtkNew<tfdDesignField> field;
  field->SetDesign(WedgeAndTrisector());
  vtkNew<tfdIBFVImage> ibfv;
  ibfv->SetInputConnection(field->GetOutputPort());
  ibfv->SetSize(256, 256);
  ibfv->Update();
  vtkImageData* out = ibfv->GetOutput();
  int dims[3];
  out->GetDimensions(dims);
  ASSERT_EQ(dims[0], 256);
  ASSERT_EQ(dims[1], 256);
  EXPECT_EQ(out->GetPointData()->GetScalars()->GetNumberOfComponents(), 1);
  EXPECT_STREQ(out->GetPointData()->GetScalars()->GetName(), "IBFV");
  // Pixel centres span the field's bounds.
  EXPECT_NEAR(out->GetOrigin()[0], -1.0 + 1.0 / 256, 1e-12);
  EXPECT_NEAR(out->GetSpacing()[1], 2.0 / 256, 1e-12);

  auto* image = vtkImageData::SafeDownCast(field->GetOutput());
  tfd::Grid grid;
  grid.origin[0] = grid.origin[1] = -1.0;
  grid.spacing[0] = grid.spacing[1] = 2.0 / 80;
  grid.size[0] = grid.size[1] = 81;
  const auto f = Deviators(image, tfd::TriangleMesh::FromGrid(grid));
  const auto at = tfdtest::SampleFieldAtPixels(
    f.mesh, f.u.data(), f.v.data(), { -1.0, 1.0, -1.0, 1.0 }, 256, 256, false, 5.0, 12);
  const auto streaks = tfdtest::StreakAngles(Grey(out), 256, 256);
  EXPECT_GE(tfdtest::AgreementFraction(streaks, at, 10.0, [](double) { return true; }), 0.9);
}

TEST(IBFVImage, MatchesTheCoreAndContinuesFrames)
{
  vtkNew<tfdDesignField> field;
  field->SetDesign(WedgeAndTrisector());
  field->Update();
  vtkNew<tfdIBFVImage> ibfv;
  ibfv->SetInputConnection(field->GetOutputPort());
  ibfv->SetSize(96, 64);
  ibfv->SetWarmUpFrames(20);
  ibfv->SetSeed(5);
  ibfv->Update();
  const std::vector<double> frame0 = Grey(ibfv->GetOutput());

  // The core on the same field gives the same 8-bit picture.
  tfd::Grid grid;
  grid.origin[0] = grid.origin[1] = -1.0;
  grid.spacing[0] = grid.spacing[1] = 2.0 / 80;
  grid.size[0] = grid.size[1] = 81;
  const auto f = Deviators(vtkImageData::SafeDownCast(field->GetOutput()),
    tfd::TriangleMesh::FromGrid(grid));
  tfd::IBFVParameters p;
  p.warmUpFrames = 20;
  p.seed = 5;
  tfd::IBFVSimulation sim(p, tfd::SampleIBFVDirections(f.mesh, f.u.data(), f.v.data(),
                               { -1.0, 1.0, -1.0, 1.0 }, 96, 64, false,
                               tfd::IBFVMargin(p, 96, 64)));
  sim.Advance(20);
  std::vector<std::uint8_t> core(96 * 64);
  sim.Compose(core.data());
  ASSERT_EQ(frame0.size(), core.size());
  for (std::size_t k = 0; k < core.size(); ++k)
  {
    ASSERT_EQ(frame0[k], core[k] / 255.0) << k;
  }

  // Frame 7 reached by continuing equals frame 7 computed from scratch; it differs from frame 0.
  ibfv->SetFrame(7);
  ibfv->Update();
  const std::vector<double> continued = Grey(ibfv->GetOutput());
  vtkNew<tfdIBFVImage> fresh;
  fresh->SetInputConnection(field->GetOutputPort());
  fresh->SetSize(96, 64);
  fresh->SetWarmUpFrames(20);
  fresh->SetSeed(5);
  fresh->SetFrame(7);
  fresh->Update();
  EXPECT_EQ(continued, Grey(fresh->GetOutput()));
  EXPECT_NE(continued, frame0);
  // Going back restarts: frame 0 again.
  ibfv->SetFrame(0);
  ibfv->Update();
  EXPECT_EQ(Grey(ibfv->GetOutput()), frame0);
  // Changing the input's tensors restarts too.
  field->GetOutput()->GetPointData()->GetTensors()->Modified();
  ibfv->Update();
  EXPECT_EQ(Grey(ibfv->GetOutput()), frame0);
}

TEST(IBFVImage, MeshInputBlackOutside)
{
  // A triangulated disk of radius 1 in its bounding square: the corners are outside the mesh.
  vtkNew<vtkPoints> pts;
  vtkNew<vtkCellArray> tris;
  const int rings = 12, sectors = 48;
  pts->InsertNextPoint(0.0, 0.0, 0.0);
  for (int r = 1; r <= rings; ++r)
  {
    for (int s = 0; s < sectors; ++s)
    {
      const double a = 2.0 * 3.14159265358979323846 * s / sectors;
      const double rad = static_cast<double>(r) / rings;
      pts->InsertNextPoint(rad * std::cos(a), rad * std::sin(a), 0.0);
    }
  }
  const auto id = [&](int r, int s) -> vtkIdType {
    return r == 0 ? 0 : 1 + (r - 1) * sectors + (s % sectors);
  };
  for (int r = 0; r < rings; ++r)
  {
    for (int s = 0; s < sectors; ++s)
    {
      if (r == 0)
      {
        const vtkIdType t[3] = { 0, id(1, s), id(1, s + 1) };
        tris->InsertNextCell(3, t);
        continue;
      }
      const vtkIdType a[3] = { id(r, s), id(r + 1, s), id(r + 1, s + 1) };
      const vtkIdType b[3] = { id(r, s), id(r + 1, s + 1), id(r, s + 1) };
      tris->InsertNextCell(3, a);
      tris->InsertNextCell(3, b);
    }
  }
  vtkNew<vtkPolyData> disk;
  disk->SetPoints(pts);
  disk->SetPolys(tris);
  vtkNew<tfdDesign> design;
  design->SetDecay(0.5);
  design->AddElement("center", 0.1, 0.0);
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  field->SetInputData(disk);
  vtkNew<tfdIBFVImage> ibfv;
  ibfv->SetInputConnection(field->GetOutputPort());
  ibfv->SetSize(200, 200);
  ibfv->Update();
  vtkImageData* out = ibfv->GetOutput();
  const std::vector<double> grey = Grey(out);
  ASSERT_EQ(grey.size(), 200u * 200u);
  EXPECT_EQ(grey[0], 0.0); // the lower-left corner is outside the disk
  EXPECT_EQ(grey[200 * 200 - 1], 0.0);
  // The streaks of a center are circles around it, inside the disk.
  const auto mesh = tfd::TriangleMesh::FromTriangles(
    [&] {
      std::vector<double> xy;
      for (vtkIdType p = 0; p < pts->GetNumberOfPoints(); ++p)
      {
        xy.push_back(pts->GetPoint(p)[0]);
        xy.push_back(pts->GetPoint(p)[1]);
      }
      return xy;
    }(),
    [&] {
      std::vector<tfd::TriangleMesh::Id> ids;
      for (vtkIdType c = 0; c < disk->GetNumberOfCells(); ++c)
      {
        for (int k = 0; k < 3; ++k)
        {
          ids.push_back(disk->GetCell(c)->GetPointId(k));
        }
      }
      return ids;
    }());
  const auto f = Deviators(vtkDataSet::SafeDownCast(field->GetOutput()), mesh);
  auto at = tfdtest::SampleFieldAtPixels(
    f.mesh, f.u.data(), f.v.data(), { -1.0, 1.0, -1.0, 1.0 }, 200, 200, false, 2.0, 12);
  // Away from the rim too, where the structure tensor sees the black outside.
  for (int j = 0; j < 200; ++j)
  {
    for (int i = 0; i < 200; ++i)
    {
      const double x = -1.0 + (i + 0.5) / 100, y = -1.0 + (j + 0.5) / 100;
      if (std::hypot(x, y) > 0.85)
      {
        at.usable[j * 200 + i] = 0;
      }
    }
  }
  const auto streaks = tfdtest::StreakAngles(grey, 200, 200);
  long counted = 0;
  EXPECT_GE(
    tfdtest::AgreementFraction(streaks, at, 10.0, [](double) { return true; }, &counted), 0.9);
  EXPECT_GT(counted, 10000);
}

TEST(IBFVImage, ColorOverlayMultipliesTheTexture)
{
  vtkNew<tfdDesignField> field;
  field->SetDesign(WedgeAndTrisector());
  vtkNew<tfdIBFVImage> grey;
  grey->SetInputConnection(field->GetOutputPort());
  grey->SetSize(64, 64);
  grey->Update();
  vtkNew<vtkLookupTable> red;
  red->SetHueRange(0.0, 0.0);
  red->SetSaturationRange(1.0, 1.0);
  red->SetValueRange(1.0, 1.0);
  red->SetTableRange(0.0, 1.0);
  red->Build();
  vtkNew<tfdIBFVImage> coloured;
  coloured->SetInputConnection(field->GetOutputPort());
  coloured->SetSize(64, 64);
  coloured->ColorByAnisotropyOn();
  coloured->SetLookupTable(red);
  coloured->Update();
  vtkDataArray* g = grey->GetOutput()->GetPointData()->GetScalars();
  vtkDataArray* c = coloured->GetOutput()->GetPointData()->GetScalars();
  ASSERT_EQ(c->GetNumberOfComponents(), 3);
  ASSERT_EQ(c->GetNumberOfTuples(), g->GetNumberOfTuples());
  for (vtkIdType k = 0; k < g->GetNumberOfTuples(); ++k)
  {
    ASSERT_EQ(c->GetComponent(k, 0), g->GetComponent(k, 0)); // red: grey times 255 / 255
    ASSERT_EQ(c->GetComponent(k, 1), 0.0);
    ASSERT_EQ(c->GetComponent(k, 2), 0.0);
  }
}

TEST(IBFVImage, BadInputIsAnError)
{
  vtkNew<vtkImageData> plain;
  plain->SetDimensions(8, 8, 1);
  vtkNew<tfdIBFVImage> ibfv;
  vtkNew<tfdtest::ErrorObserver> errors;
  errors.Get()->Watch(ibfv);
  errors.Get()->Watch(ibfv->GetExecutive());
  ibfv->SetInputData(plain);
  ibfv->Update();
  EXPECT_NE(errors.Get()->Errors.find("no point tensors"), std::string::npos)
    << errors.Get()->Errors;
  EXPECT_EQ(ibfv->GetOutput()->GetNumberOfPoints(), 0);

  vtkNew<tfdDesignField> field;
  field->SetDesign(WedgeAndTrisector());
  ibfv->SetInputConnection(field->GetOutputPort());
  const auto expectError = [&](const char* words) {
    errors.Get()->Errors.clear();
    ibfv->Update();
    EXPECT_NE(errors.Get()->Errors.find(words), std::string::npos) << errors.Get()->Errors;
    EXPECT_EQ(ibfv->GetOutput()->GetNumberOfPoints(), 0);
  };
  ibfv->SetBlendAlpha(1.5);
  expectError("blend alpha");
  ibfv->SetBlendAlpha(0.1);
  ibfv->SetSize(1, 100);
  expectError("Size");
  ibfv->SetSize(64, 64);
  ibfv->SetAdvectionStep(std::nan(""));
  expectError("advection step");
  ibfv->SetAdvectionStep(2.0);

  // NaN tensors.
  field->Update();
  vtkNew<vtkImageData> bad;
  bad->DeepCopy(field->GetOutput());
  bad->GetPointData()->GetTensors()->SetComponent(10, 0, std::nan(""));
  ibfv->SetInputData(bad);
  errors.Get()->Errors.clear();
  ibfv->Update();
  EXPECT_FALSE(errors.Get()->Errors.empty());
  EXPECT_EQ(ibfv->GetOutput()->GetNumberOfPoints(), 0);
}

} // namespace
