// tfdStrokeSegmentation: the VTK frame (y up, world coordinates), its four outputs, strokes from
// polydata or a file with spline changes, and the errors bad input gets.
#include "../Design/ErrorObserver.h"

#include "tfdStrokeSegmentation.h"

#include "LineSingularity.h"

#include "vtkAlgorithm.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace
{
// A 120 x 100 RGB image, spacing 0.5, origin (10, 20): a bright rectangle of pixels x 30..89,
// y 20..69 counted from the top (VTK rows 30..79 from the bottom) on a dark background.
constexpr int W = 120, H = 100;
bool InRect(int x, int yDown)
{
  return x >= 30 && x <= 89 && yDown >= 20 && yDown <= 69;
}

vtkSmartPointer<vtkImageData> Image()
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(W, H, 1);
  image->SetSpacing(0.5, 0.5, 1.0);
  image->SetOrigin(10.0, 20.0, 0.0);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("rgb");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(W * H);
  for (int j = 0; j < H; ++j)
  {
    for (int x = 0; x < W; ++x)
    {
      const bool in = InRect(x, H - 1 - j);
      const unsigned char c[3] = { static_cast<unsigned char>(in ? 250 : 10),
        static_cast<unsigned char>(in ? 220 : 20), static_cast<unsigned char>(in ? 200 : 30) };
      for (int k = 0; k < 3; ++k)
      {
        rgb->SetComponent(j * W + x, k, c[k]);
      }
    }
  }
  image->GetPointData()->SetScalars(rgb);
  return image;
}

// A stroke through the rectangle, in world coordinates: pixel (x, yDown) is at
// (10 + 0.5 x, 20 + 0.5 (H - 1 - yDown)).
vtkSmartPointer<vtkPolyData> Strokes(double xFrom, double xTo)
{
  auto pd = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(11);
  for (int k = 0; k <= 10; ++k)
  {
    const double x = xFrom + (xTo - xFrom) * k / 10.0, yDown = 45.0;
    lines->InsertCellPoint(points->InsertNextPoint(10 + 0.5 * x, 20 + 0.5 * (H - 1 - yDown), 0));
  }
  pd->SetPoints(points);
  pd->SetLines(lines);
  return pd;
}

TEST(StrokeSegmentationFilter, OutputsInTheImageFrame)
{
  vtkNew<tfdStrokeSegmentation> seg;
  seg->SetImageData(Image());
  seg->SetStrokesData(Strokes(40, 80));
  seg->SetTau(150);
  seg->Update();

  vtkImageData* regions = seg->GetRegionOutput();
  ASSERT_EQ(regions->GetNumberOfPoints(), W * H);
  EXPECT_DOUBLE_EQ(regions->GetSpacing()[0], 0.5);
  EXPECT_DOUBLE_EQ(regions->GetOrigin()[1], 20.0);
  vtkDataArray* id = regions->GetPointData()->GetArray("RegionId");
  ASSERT_NE(id, nullptr);
  EXPECT_EQ(id->GetDataType(), VTK_INT);
  long long both = 0, either = 0;
  for (int j = 0; j < H; ++j)
  {
    for (int x = 0; x < W; ++x)
    {
      const bool a = id->GetComponent(j * W + x, 0) == 1, b = InRect(x, H - 1 - j);
      both += a && b;
      either += a || b;
    }
  }
  EXPECT_GE(static_cast<double>(both) / either, 0.95);

  // Splines: world coordinates on the rectangle's border, pixel-frame coefficients.
  vtkPolyData* splines = seg->GetSplineOutput();
  ASSERT_GT(splines->GetNumberOfCells(), 4);
  for (const char* name : { "RegionId", "SplineId", "InwardContinuous", "OutwardContinuous", "Type",
         "Coefficients", "NeighbourRegion", "NeighbourSpline" })
  {
    ASSERT_NE(splines->GetCellData()->GetArray(name), nullptr) << name;
  }
  vtkStringArray* names =
    vtkStringArray::SafeDownCast(splines->GetCellData()->GetAbstractArray("TypeName"));
  ASSERT_NE(names, nullptr);
  EXPECT_EQ(names->GetValue(0), "single");
  EXPECT_EQ(splines->GetCellData()->GetArray("Type")->GetComponent(0, 0), 1.0);
  EXPECT_EQ(splines->GetCellData()->GetArray("Coefficients")->GetNumberOfComponents(), 8);
  const double xmin = 10 + 0.5 * 29.5, xmax = 10 + 0.5 * 89.5;
  const double ymin = 20 + 0.5 * (H - 1 - 69.5), ymax = 20 + 0.5 * (H - 1 - 19.5);
  for (vtkIdType p = 0; p < splines->GetNumberOfPoints(); ++p)
  {
    double xyz[3];
    splines->GetPoint(p, xyz);
    const double border = std::min({ std::abs(xyz[0] - xmin), std::abs(xyz[0] - xmax),
      std::abs(xyz[1] - ymin), std::abs(xyz[1] - ymax) });
    EXPECT_LT(border, 0.5) << xyz[0] << " " << xyz[1]; // within a pixel (0.5 world units)
  }
  // The pixel-frame coefficients give the first point of the first polyline.
  double c[8], first[3];
  splines->GetCellData()->GetArray("Coefficients")->GetTuple(0, c);
  splines->GetPoint(splines->GetCell(0)->GetPointId(0), first);
  EXPECT_NEAR(first[0], 10 + 0.5 * c[0], 1e-9);
  EXPECT_NEAR(first[1], 20 + 0.5 * (H - 1 - c[1]), 1e-9);

  // Boundaries: one closed polyline, key points as vertices and KeyPoint = 1.
  vtkPolyData* boundaries = seg->GetBoundaryOutput();
  EXPECT_EQ(boundaries->GetNumberOfLines(), 1);
  EXPECT_EQ(boundaries->GetNumberOfVerts(), splines->GetNumberOfCells());
  vtkDataArray* key = boundaries->GetPointData()->GetArray("KeyPoint");
  ASSERT_NE(key, nullptr);
  int keys = 0;
  for (vtkIdType p = 0; p < key->GetNumberOfTuples(); ++p)
  {
    keys += key->GetComponent(p, 0) == 1.0;
  }
  EXPECT_EQ(keys, boundaries->GetNumberOfVerts());
  EXPECT_EQ(boundaries->GetCellData()->GetArray("RegionId")->GetNumberOfTuples(),
    boundaries->GetNumberOfCells());
  EXPECT_EQ(seg->GetSegmentation().boundaries.size(), 1u);
}

TEST(StrokeSegmentationFilter, StrokesFileWithSplineChanges)
{
  const std::string path =
    (std::filesystem::temp_directory_path() / "tfd-test-segmentation-strokes.json").string();
  {
    std::ofstream out(path);
    out << R"({"strokes": [{"points": [[40, 45], [80, 45]]}],
               "splines": [{"region": 1, "spline": 0, "outward": "continuous"},
                           {"region": 1, "spline": 1, "inward": "discontinuous"}]})";
  }
  vtkNew<tfdStrokeSegmentation> seg;
  seg->SetImageData(Image());
  seg->SetStrokesFileName(path.c_str());
  seg->SetTau(150);
  seg->Update();
  std::remove(path.c_str());
  vtkDataArray* type = seg->GetSplineOutput()->GetCellData()->GetArray("Type");
  ASSERT_NE(type, nullptr);
  ASSERT_GT(type->GetNumberOfTuples(), 2);
  EXPECT_EQ(type->GetComponent(0, 0), 2.0); // separatrix: both sides continuous
  EXPECT_EQ(type->GetComponent(1, 0), 0.0); // dual: both discontinuous
  EXPECT_EQ(type->GetComponent(2, 0), 1.0); // untouched: single

  // Output 3 hands the file's strokes on in world coordinates, with the region of each, for
  // the field filters' strokes port.
  vtkPolyData* strokes = seg->GetStrokeOutput();
  ASSERT_EQ(strokes->GetNumberOfLines(), 1);
  ASSERT_EQ(strokes->GetNumberOfPoints(), 2);
  double p[3];
  strokes->GetPoint(0, p);
  EXPECT_EQ(p[0], 10 + 0.5 * 40);
  EXPECT_EQ(p[1], 20 + 0.5 * (H - 1 - 45));
  strokes->GetPoint(1, p);
  EXPECT_EQ(p[0], 10 + 0.5 * 80);
  vtkDataArray* region = strokes->GetCellData()->GetArray("RegionId");
  ASSERT_NE(region, nullptr);
  EXPECT_EQ(region->GetComponent(0, 0), 1.0);
}

TEST(StrokeSegmentationFilter, StrokeOutputFollowsThePolyDataInput)
{
  // Strokes from port 1 come out on port 3 at the same places (to rounding: they go through
  // the pixel frame), with the region each lies in.
  vtkSmartPointer<vtkPolyData> input = Strokes(40, 80);
  vtkNew<tfdStrokeSegmentation> seg;
  seg->SetImageData(Image());
  seg->SetStrokesData(input);
  seg->SetTau(150);
  seg->Update();
  vtkPolyData* strokes = seg->GetStrokeOutput();
  ASSERT_EQ(strokes->GetNumberOfPoints(), input->GetNumberOfPoints());
  for (vtkIdType k = 0; k < input->GetNumberOfPoints(); ++k)
  {
    double a[3], b[3];
    input->GetPoint(k, a);
    strokes->GetPoint(k, b);
    EXPECT_NEAR(a[0], b[0], 1e-12);
    EXPECT_NEAR(a[1], b[1], 1e-12);
  }
  vtkDataArray* region = strokes->GetCellData()->GetArray("RegionId");
  ASSERT_NE(region, nullptr);
  EXPECT_EQ(region->GetComponent(0, 0), 1.0);
}

// Records progress and, if asked to, aborts at the first report.
class ProgressWatch : public vtkCommand
{
public:
  static ProgressWatch* New() { return new ProgressWatch; }
  void Execute(vtkObject* caller, unsigned long, void* data) override
  {
    this->Values.push_back(*static_cast<double*>(data));
    if (this->Abort)
    {
      static_cast<vtkAlgorithm*>(caller)->SetAbortExecute(1);
    }
  }
  std::vector<double> Values;
  bool Abort = false;
};

TEST(StrokeSegmentationFilter, ReportsProgressAndHonoursAbort)
{
  vtkNew<tfdStrokeSegmentation> seg;
  vtkNew<ProgressWatch> watch;
  seg->AddObserver(vtkCommand::ProgressEvent, watch);
  seg->SetImageData(Image());
  seg->SetStrokesData(Strokes(40, 80));
  seg->SetTau(150);
  seg->Update();
  ASSERT_GE(watch->Values.size(), 3u);
  EXPECT_TRUE(std::is_sorted(watch->Values.begin(), watch->Values.end()));
  EXPECT_DOUBLE_EQ(watch->Values.back(), 1.0);
  EXPECT_GT(seg->GetSplineOutput()->GetNumberOfCells(), 0);

  vtkNew<tfdStrokeSegmentation> aborted;
  vtkNew<ProgressWatch> stop;
  stop->Abort = true;
  aborted->AddObserver(vtkCommand::ProgressEvent, stop);
  aborted->SetImageData(Image());
  aborted->SetStrokesData(Strokes(40, 80));
  aborted->SetTau(150);
  aborted->Update();
  EXPECT_EQ(aborted->GetSplineOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(aborted->GetRegionOutput()->GetNumberOfPoints(), 0);
  EXPECT_TRUE(aborted->GetSegmentation().boundaries.empty());
}

std::string ErrorsFor(
  vtkImageData* image, vtkPolyData* strokes, double tau, const char* file = nullptr)
{
  vtkNew<tfdStrokeSegmentation> seg;
  vtkNew<tfdtest::ErrorObserver> errors;
  errors->Watch(seg);
  errors->Watch(seg->GetExecutive());
  seg->SetImageData(image);
  if (strokes)
  {
    seg->SetStrokesData(strokes);
  }
  seg->SetStrokesFileName(file);
  seg->SetTau(tau);
  seg->Update();
  EXPECT_EQ(seg->GetSplineOutput()->GetNumberOfCells(), 0);
  EXPECT_EQ(seg->GetStrokeOutput()->GetNumberOfCells(), 0);
  return errors->Errors;
}

TEST(StrokeSegmentationFilter, BadInputIsAnError)
{
  EXPECT_NE(ErrorsFor(Image(), nullptr, 60).find("no strokes"), std::string::npos);
  EXPECT_NE(ErrorsFor(Image(), Strokes(40, 400), 60).find("outside the 120 x 100 image"),
    std::string::npos);
  EXPECT_NE(
    ErrorsFor(Image(), Strokes(40, 80), 0).find("tau must be a positive"), std::string::npos);
  EXPECT_NE(ErrorsFor(Image(), Strokes(40, 80), -2).find("tau"), std::string::npos);
  EXPECT_NE(ErrorsFor(Image(), nullptr, 60, "/nonexistent/strokes.json").find("strokes.json"),
    std::string::npos);
  const std::string bad =
    (std::filesystem::temp_directory_path() / "tfd-test-segmentation-bad.json").string();
  {
    std::ofstream out(bad);
    out
      << R"({"strokes": [{"points": [[40, 45], [80, 45]]}], "splines": [{"region": 1, "spline": 99, "inward": "discontinuous"}]})";
  }
  EXPECT_NE(ErrorsFor(Image(), nullptr, 150, bad.c_str()).find("no spline 99"), std::string::npos);
  {
    std::ofstream out(bad);
    out << R"({"strokes": [{"points": [[40, 45], [80, 45)";
  }
  EXPECT_NE(
    ErrorsFor(Image(), nullptr, 150, bad.c_str()).find("malformed JSON"), std::string::npos);
  std::remove(bad.c_str());
  vtkNew<vtkPolyData> empty;
  EXPECT_NE(ErrorsFor(Image(), empty, 60).find("polylines"), std::string::npos);
  auto grey2 = vtkSmartPointer<vtkImageData>::New();
  grey2->SetDimensions(8, 8, 1);
  grey2->AllocateScalars(VTK_FLOAT, 2);
  EXPECT_NE(ErrorsFor(grey2, Strokes(1, 2), 60).find("components"), std::string::npos);
  auto volume = vtkSmartPointer<vtkImageData>::New();
  volume->SetDimensions(8, 8, 3);
  volume->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
  EXPECT_NE(ErrorsFor(volume, Strokes(1, 2), 60).find("3D"), std::string::npos);
  auto huge = vtkSmartPointer<vtkImageData>::New(); // refused before any scalars are read
  huge->SetDimensions(9000, 8000, 1);
  EXPECT_NE(ErrorsFor(huge, Strokes(1, 2), 60).find("allowed"), std::string::npos);
  auto bare = vtkSmartPointer<vtkImageData>::New();
  bare->SetDimensions(8, 8, 1);
  EXPECT_NE(ErrorsFor(bare, Strokes(1, 2), 60).find("no point scalars"), std::string::npos);
}

} // namespace
