// tfdMatrixAction and tfdRegionSmoothing in pipelines, and their bad input.
#include "tfdDegeneratePoints.h"
#include "tfdDesign.h"
#include "tfdDesignField.h"
#include "tfdMatrixAction.h"
#include "tfdPairCancellation.h"
#include "tfdPointMovement.h"
#include "tfdRegionSmoothing.h"

#include "../Design/ErrorObserver.h"

#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace
{
constexpr double Pi = 3.14159265358979323846;

bool InsideSquare(const double* x, double half)
{
  return std::abs(x[0]) <= half && std::abs(x[1]) <= half;
}

void AddSquare(tfdFieldEdit* edit, double half)
{
  edit->AddRegionPoint(-half, -half);
  edit->AddRegionPoint(half, -half);
  edit->AddRegionPoint(half, half);
  edit->AddRegionPoint(-half, half);
}

std::string TypesOf(vtkAlgorithmOutput* field)
{
  vtkNew<tfdDegeneratePoints> points;
  points->SetInputConnection(field);
  points->Update();
  auto* names =
    vtkStringArray::SafeDownCast(points->GetOutput()->GetPointData()->GetAbstractArray("TypeName"));
  std::string all;
  for (vtkIdType k = 0; k < names->GetNumberOfValues(); ++k)
  {
    all += (k ? " " : "") + names->GetValue(k);
  }
  return all;
}

TEST(MatrixActionFilter, TurnsANodeIntoACenterAndLeavesTheOutsideAlone)
{
  vtkNew<tfdDesign> design;
  design->AddElement("node", 0.03, -0.02);
  design->SetResolution(61, 61);
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  EXPECT_EQ(TypesOf(field->GetOutputPort()), "node");

  vtkNew<tfdMatrixAction> rotate;
  rotate->SetInputConnection(field->GetOutputPort());
  rotate->SetAngle(Pi / 2);
  EXPECT_EQ(TypesOf(rotate->GetOutputPort()), "center");
  rotate->SetActionToReflect();
  rotate->SetAngle(0.0);
  EXPECT_EQ(TypesOf(rotate->GetOutputPort()), "saddle"); // reflecting negates the index

  // Inside a square only: outside, every tensor is exactly as it was.
  vtkNew<tfdMatrixAction> local;
  local->SetInputConnection(field->GetOutputPort());
  local->SetAngle(0.7);
  AddSquare(local, 0.4);
  local->Update();
  vtkDataSet* before = vtkDataSet::SafeDownCast(field->GetOutputDataObject(0));
  vtkDataSet* after = vtkDataSet::SafeDownCast(local->GetOutputDataObject(0));
  int changed = 0;
  for (vtkIdType k = 0; k < before->GetNumberOfPoints(); ++k)
  {
    double x[3], a[9], b[9];
    before->GetPoint(k, x);
    before->GetPointData()->GetTensors()->GetTuple(k, a);
    after->GetPointData()->GetTensors()->GetTuple(k, b);
    if (!InsideSquare(x, 0.4))
    {
      for (int c = 0; c < 9; ++c)
      {
        ASSERT_EQ(a[c], b[c]);
      }
    }
    else
    {
      changed += a[0] != b[0];
    }
  }
  EXPECT_GT(changed, 100);
}

TEST(RegionSmoothingFilter, SmoothsANoisyFieldInsideTheRegion)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(61, 61, 1);
  image->SetOrigin(-1, -1, 0);
  image->SetSpacing(2.0 / 60, 2.0 / 60, 1);
  vtkNew<vtkDoubleArray> t;
  t->SetName("Noise");
  t->SetNumberOfComponents(9);
  t->SetNumberOfTuples(image->GetNumberOfPoints());
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 1.0);
  for (vtkIdType k = 0; k < image->GetNumberOfPoints(); ++k)
  {
    const double xx = 1.0 + noise(rng), yy = noise(rng), xy = noise(rng);
    const double v[9] = { xx, xy, 0, xy, yy, 0, 0, 0, 0 };
    t->SetTuple(k, v);
  }
  image->GetPointData()->SetTensors(t);
  auto count = [](vtkAlgorithmOutput* port, double half) {
    vtkNew<tfdDegeneratePoints> points;
    points->SetInputConnection(port);
    points->MergeClustersOff();
    points->Update();
    int inside = 0;
    for (vtkIdType k = 0; k < points->GetOutput()->GetNumberOfPoints(); ++k)
    {
      double x[3];
      points->GetOutput()->GetPoint(k, x);
      inside += InsideSquare(x, half);
    }
    return inside;
  };
  vtkNew<tfdMatrixAction> identity; // the noisy field through the contract, unchanged
  identity->SetInputData(image);
  vtkNew<tfdRegionSmoothing> smooth;
  smooth->SetInputData(image);
  AddSquare(smooth, 0.5);
  const int before = count(identity->GetOutputPort(), 0.45);
  const int after = count(smooth->GetOutputPort(), 0.45);
  EXPECT_GT(before, 20);
  EXPECT_LT(after, before / 4) << before << " -> " << after;
  smooth->SetWeightsToUniform();
  smooth->SetIterations(30);
  EXPECT_LT(count(smooth->GetOutputPort(), 0.45), before);

  // The same region named by point ids, or by the cells inside it, smooths the same way.
  smooth->SetWeightsToCotangent();
  smooth->SetIterations(0);
  smooth->Update();
  vtkNew<vtkImageData> byPolygon;
  byPolygon->DeepCopy(smooth->GetOutput());
  vtkNew<tfdRegionSmoothing> byPoints, byCells;
  byPoints->SetInputData(image);
  byCells->SetInputData(image);
  for (vtkIdType k = 0; k < image->GetNumberOfPoints(); ++k)
  {
    double x[3];
    image->GetPoint(k, x);
    if (InsideSquare(x, 0.5 + 1e-9))
    {
      byPoints->AddRegionPointId(k);
    }
  }
  // Cells whose corners all lie in the square: their points are the square's points.
  for (vtkIdType c = 0; c < image->GetNumberOfCells(); ++c)
  {
    double bounds[6]; // x min, x max, y min, y max, ...
    image->GetCellBounds(c, bounds);
    if (InsideSquare(bounds, 0.5 + 1e-9) && InsideSquare(bounds + 2, 0.5 + 1e-9))
    {
      byCells->AddRegionCellId(c);
    }
  }
  ASSERT_GT(byPoints->GetNumberOfRegionPointIds(), 100);
  ASSERT_GT(byCells->GetNumberOfRegionCellIds(), 100);
  for (tfdRegionSmoothing* other : { byPoints.Get(), byCells.Get() })
  {
    other->Update();
    vtkDataArray* a = byPolygon->GetPointData()->GetTensors();
    vtkDataArray* b = other->GetOutput()->GetPointData()->GetTensors();
    ASSERT_NE(b, nullptr);
    double worst = 0.0;
    for (vtkIdType k = 0; k < a->GetNumberOfTuples(); ++k)
    {
      for (int c = 0; c < 9; ++c)
      {
        worst = std::max(worst, std::abs(a->GetComponent(k, c) - b->GetComponent(k, c)));
      }
    }
    EXPECT_LT(worst, 1e-12);
  }
}

TEST(TopologicalEditFilters, CancelByPositionThenMove)
{
  vtkNew<tfdDesign> design;
  design->LoadDefault();
  design->SetResolution(160, 120);
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  EXPECT_EQ(TypesOf(field->GetOutputPort()), "trisector center wedge trisector center trisector");
  vtkNew<tfdPairCancellation> cancel;
  cancel->SetInputConnection(field->GetOutputPort());
  cancel->SetPositions(0.07, 0.0, 0.49, 0.0); // the wedge and the trisector between the centers
  EXPECT_EQ(TypesOf(cancel->GetOutputPort()), "trisector center center trisector");
  EXPECT_EQ(cancel->GetCancelledIds()[0], 2);
  EXPECT_EQ(cancel->GetCancelledIds()[1], 3);
  // The region fades into the field around it: more than a thin strip changes.
  EXPECT_GT(cancel->GetChangedPoints(), 200);
  vtkNew<tfdPointMovement> move;
  move->SetInputConnection(cancel->GetOutputPort());
  move->SetPosition(0.0, 1.4);
  move->SetTarget(0.0, 0.5);
  vtkNew<tfdDegeneratePoints> points;
  points->SetInputConnection(move->GetOutputPort());
  points->Update();
  vtkPolyData* out = points->GetOutput();
  ASSERT_EQ(out->GetNumberOfPoints(), 4);
  bool arrived = false;
  for (vtkIdType k = 0; k < 4; ++k)
  {
    double x[3];
    out->GetPoint(k, x);
    arrived = arrived || std::hypot(x[0], x[1] - 0.5) < 0.05; // one cell
  }
  EXPECT_TRUE(arrived);
}

TEST(DesignEdits, ReplayInOrderAfterTheElements)
{
  vtkNew<tfdDesign> design;
  ASSERT_TRUE(design->ReadFile(TFD_DATA_DIR "/Designs/fig10.json")) << design->GetLastError();
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  // Paper 1, Fig. 10: both trisectors moved next to a wedge and cancelled with it; the centers
  // are left, with the four trisectors the sum of the decaying basis fields adds between the
  // elements (index -2, so that the field's total index is 0; see docs/editing.md).
  EXPECT_EQ(TypesOf(field->GetOutputPort()),
    "trisector center trisector center trisector trisector");
  vtkNew<tfdDegeneratePoints> points;
  points->SetInputConnection(field->GetOutputPort());
  points->Update();
  // Nothing is left where the wedges and the trisectors were, or where the trisectors went.
  const double gone[6][2] = { { 0.8, 0.6 }, { -0.8, -0.6 }, { 0.8, 1.0 }, { -0.8, -1.0 },
    { -0.6, 1.5 }, { 0.6, -1.5 } };
  for (vtkIdType k = 0; k < points->GetOutput()->GetNumberOfPoints(); ++k)
  {
    double x[3];
    points->GetOutput()->GetPoint(k, x);
    for (const auto& g : gone)
    {
      EXPECT_GT(std::hypot(x[0] - g[0], x[1] - g[1]), 0.2) << x[0] << ", " << x[1];
    }
  }

  // An edit that cannot be done: an error naming it, and no output.
  ASSERT_TRUE(design->ReadString(R"({"format": "tfd-design", "version": 1,
    "domain": {"bounds": [-1, 1, -1, 1], "resolution": [41, 41]}, "decay": 10,
    "elements": [{"type": "wedge", "center": [-0.5, 0]}, {"type": "wedge", "center": [0.5, 0]}],
    "edits": [{"type": "rotate", "angle": 0.3}, {"type": "cancel", "points": [[-0.5, 0], [0.5, 0]]}]})"));
  vtkNew<tfdtest::ErrorObserver> obs;
  obs->Watch(field);
  obs->Watch(field->GetExecutive());
  field->Update();
  EXPECT_NE(obs->Errors.find("design edits[1]: "), std::string::npos) << obs->Errors;
  EXPECT_NE(obs->Errors.find("do not cancel"), std::string::npos) << obs->Errors;
  EXPECT_EQ(field->GetOutput()->GetNumberOfPoints(), 0);
}

std::string ErrorsOf(tfdFieldEdit* edit)
{
  vtkNew<tfdtest::ErrorObserver> obs;
  obs->Watch(edit);
  obs->Watch(edit->GetExecutive());
  edit->Update();
  return obs->Errors;
}

TEST(EditingFilters, RejectBadInput)
{
  vtkNew<tfdDesign> design;
  design->AddElement("wedge", 0.0, 0.0);
  design->SetResolution(11, 11);
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);

  vtkNew<tfdRegionSmoothing> noRegion;
  noRegion->SetInputConnection(field->GetOutputPort());
  EXPECT_NE(ErrorsOf(noRegion).find("no region"), std::string::npos);

  vtkNew<tfdMatrixAction> line;
  line->SetInputConnection(field->GetOutputPort());
  line->AddRegionPoint(0, 0);
  line->AddRegionPoint(1, 1);
  EXPECT_NE(ErrorsOf(line).find("at least 3 points"), std::string::npos);

  vtkNew<tfdRegionSmoothing> away;
  away->SetInputConnection(field->GetOutputPort());
  away->AddRegionPoint(5, 5);
  away->AddRegionPoint(6, 5);
  away->AddRegionPoint(6, 6);
  EXPECT_NE(ErrorsOf(away).find("holds no point"), std::string::npos);

  vtkNew<tfdRegionSmoothing> all;
  all->SetInputConnection(field->GetOutputPort());
  AddSquare(all, 10.0);
  EXPECT_NE(ErrorsOf(all).find("covers the whole field"), std::string::npos);

  vtkNew<tfdRegionSmoothing> badPoint, badCell;
  badPoint->SetInputConnection(field->GetOutputPort());
  badPoint->AddRegionPointId(121);
  EXPECT_NE(ErrorsOf(badPoint).find("region point id 121 is out of range (the field has 121 points)"),
    std::string::npos);
  badCell->SetInputConnection(field->GetOutputPort());
  badCell->AddRegionCellId(-1);
  EXPECT_NE(ErrorsOf(badCell).find("region cell id -1 is out of range"), std::string::npos);

  vtkNew<tfdPairCancellation> noPair;
  noPair->SetInputConnection(field->GetOutputPort());
  EXPECT_NE(ErrorsOf(noPair).find("no such pair"), std::string::npos);
  vtkNew<tfdPointMovement> outside;
  outside->SetInputConnection(field->GetOutputPort());
  outside->SetPointId(0);
  outside->SetTarget(5.0, 5.0);
  EXPECT_NE(ErrorsOf(outside).find("outside the field"), std::string::npos);
  vtkNew<tfdPointMovement> negative;
  negative->SetInputConnection(field->GetOutputPort());
  negative->SetPointId(0);
  negative->SetMinimumRadius(-0.5);
  EXPECT_NE(ErrorsOf(negative).find("the radius must be a finite number, 0 or more, not -0.5"),
    std::string::npos);

  vtkNew<vtkImageData> bare;
  bare->SetDimensions(4, 4, 1);
  vtkNew<tfdMatrixAction> noTensors;
  noTensors->SetInputData(bare);
  EXPECT_NE(ErrorsOf(noTensors).find("no point tensors"), std::string::npos);
}

} // namespace
