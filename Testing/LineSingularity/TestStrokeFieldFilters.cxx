// The stroke-field filters and the image edge field filter as a VTK pipeline sees them: images in
// VTK's y-up frame, strokes and splines as polydata, errors as vtkErrorMacro.
#include "../Design/ErrorObserver.h"

#include "tfdColorTensorField.h"
#include "tfdCombinedTensorField.h"
#include "tfdDegeneratePoints.h"
#include "tfdImageEdgeField.h"
#include "tfdLineTensorField.h"
#include "tfdUserTensorField.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace
{
const double Pi = 3.14159265358979323846;

// Angle in degrees between a unit major eigenvector (VTK frame) and a direction, in [0, 90].
double Angle(const double* e, double dx, double dy)
{
  return std::atan2(std::abs(e[0] * dy - e[1] * dx), std::abs(e[0] * dx + e[1] * dy)) * 180.0 / Pi;
}

// An RGB unsigned-char image with origin (10, -5) and spacing 0.5, filled by f(i, j) (VTK
// indices, j up).
template <typename F>
vtkSmartPointer<vtkImageData> MakeImage(int w, int h, F f)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->SetOrigin(10.0, -5.0, 0.0);
  image->SetSpacing(0.5, 0.5, 1.0);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("RGB");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      const double v = f(i, j);
      for (int c = 0; c < 3; ++c)
      {
        rgb->SetComponent(static_cast<vtkIdType>(j) * w + i, c, std::clamp(v + 20.0 * c, 0.0, 255.0));
      }
    }
  }
  image->GetPointData()->SetScalars(rgb);
  return image;
}

vtkSmartPointer<vtkPolyData> Strokes(const std::vector<std::array<double, 2>>& worldPoints)
{
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<int>(worldPoints.size()));
  for (const auto& p : worldPoints)
  {
    lines->InsertCellPoint(points->InsertNextPoint(p[0], p[1], 0.0));
  }
  data->SetPoints(points);
  data->SetLines(lines);
  return data;
}

vtkDoubleArray* Major(vtkImageData* out)
{
  return vtkDoubleArray::SafeDownCast(out->GetPointData()->GetArray("MajorEigenvector"));
}
} // namespace

TEST(StrokeFieldFilters, UserFieldRunsAlongAStrokeInWorldCoordinates)
{
  // A stroke at 30 degrees in the image's world frame (y up): the user field's and the combined
  // field's major eigenvectors are along it, which checks the y flip of rows and tensors.
  auto image = MakeImage(60, 40, [](int, int) { return 100.0; });
  const double a = 30.0 * Pi / 180.0;
  auto strokes = Strokes({ { 20.0, 3.0 }, { 20.0 + 8.0 * std::cos(a), 3.0 + 8.0 * std::sin(a) } });
  for (int which = 0; which < 2; ++which)
  {
    vtkSmartPointer<tfdStrokeFieldAlgorithm> filter;
    if (which == 0)
    {
      filter = vtkSmartPointer<tfdUserTensorField>::New();
    }
    else
    {
      filter = vtkSmartPointer<tfdCombinedTensorField>::New();
    }
    filter->SetInputData(image);
    filter->SetStrokesData(strokes);
    filter->Update();
    vtkImageData* out = filter->GetOutput();
    ASSERT_EQ(out->GetNumberOfPoints(), 60 * 40);
    double* spacing = out->GetSpacing();
    EXPECT_DOUBLE_EQ(spacing[0], 0.5);
    vtkDoubleArray* major = Major(out);
    ASSERT_NE(major, nullptr);
    ASSERT_NE(out->GetPointData()->GetTensors(), nullptr);
    vtkDataArray* weight = out->GetPointData()->GetArray("UserWeight");
    ASSERT_NE(weight, nullptr);
    ASSERT_NE(out->GetPointData()->GetArray("RegionId"), nullptr);
    double worst = 0.0;
    for (vtkIdType k = 0; k < out->GetNumberOfPoints(); ++k)
    {
      const double e = Angle(major->GetPointer(3 * k), std::cos(a), std::sin(a));
      worst = std::max(worst, e);
      EXPECT_GE(weight->GetComponent(k, 0), 0.0);
      EXPECT_LE(weight->GetComponent(k, 0), 1.0);
    }
    EXPECT_LT(worst, 1e-4) << filter->GetClassName();
  }
}

namespace
{
// The disk scene of the core tests in VTK form: a 100 x 100 image (spacing 1, origin 0) of
// stripes, a region image with a disk of radius 30 (label 1) and eight cubic splines on its
// circle in pixel coordinates (centre (50, 50) both in pixels and, as the image is square with
// origin 0, in world coordinates after the flip y_world = 99 - y_pixel).
struct DiskPipeline
{
  vtkSmartPointer<vtkImageData> image;
  vtkNew<vtkImageData> regions;
  vtkNew<vtkPolyData> splines;

  explicit DiskPipeline(bool inward, bool outward)
  {
    image = MakeImage(100, 100, [](int i, int j) {
      return 128.0 + 100.0 * std::sin(2.0 * Pi * (0.6 * i + 0.8 * j) / 9.0);
    });
    image->SetOrigin(0.0, 0.0, 0.0);
    image->SetSpacing(1.0, 1.0, 1.0);
    regions->SetDimensions(100, 100, 1);
    vtkNew<vtkIntArray> id;
    id->SetName("RegionId");
    id->SetNumberOfTuples(100 * 100);
    for (int j = 0; j < 100; ++j)
    {
      for (int i = 0; i < 100; ++i)
      {
        const int y = 99 - j; // pixel row
        id->SetValue(j * 100 + i, std::hypot(i - 50.0, y - 50.0) <= 30.0 ? 1 : 0);
      }
    }
    regions->GetPointData()->AddArray(id);
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    vtkNew<vtkIntArray> region, in, out;
    vtkNew<vtkDoubleArray> coefficients;
    region->SetName("RegionId");
    in->SetName("InwardContinuous");
    out->SetName("OutwardContinuous");
    coefficients->SetName("Coefficients");
    coefficients->SetNumberOfComponents(8);
    for (int s = 0; s < 8; ++s)
    {
      const double a = s * Pi / 4.0, b = (s + 1) * Pi / 4.0, r = 30.0;
      const double k = 4.0 / 3.0 * std::tan((b - a) / 4.0);
      const double p0[2] = { 50.0 + r * std::cos(a), 50.0 + r * std::sin(a) };
      const double p3[2] = { 50.0 + r * std::cos(b), 50.0 + r * std::sin(b) };
      const double p1[2] = { p0[0] - k * r * std::sin(a), p0[1] + k * r * std::cos(a) };
      const double p2[2] = { p3[0] + k * r * std::sin(b), p3[1] - k * r * std::cos(b) };
      double c[8];
      for (int d = 0; d < 2; ++d)
      {
        c[d] = p0[d];
        c[2 + d] = 3.0 * (p1[d] - p0[d]);
        c[4 + d] = 3.0 * (p0[d] - 2.0 * p1[d] + p2[d]);
        c[6 + d] = -p0[d] + 3.0 * p1[d] - 3.0 * p2[d] + p3[d];
      }
      coefficients->InsertNextTuple(c);
      region->InsertNextValue(1);
      in->InsertNextValue(inward ? 1 : 0);
      out->InsertNextValue(outward ? 1 : 0);
      lines->InsertNextCell(2);
      lines->InsertCellPoint(points->InsertNextPoint(p0[0], 99.0 - p0[1], 0.0));
      lines->InsertCellPoint(points->InsertNextPoint(p3[0], 99.0 - p3[1], 0.0));
    }
    splines->SetPoints(points);
    splines->SetLines(lines);
    splines->GetCellData()->AddArray(region);
    splines->GetCellData()->AddArray(in);
    splines->GetCellData()->AddArray(out);
    splines->GetCellData()->AddArray(coefficients);
  }

  // Worst angle to the circle's tangent (world frame) at points 1 to 3 pixels inside or outside.
  static double WorstTangent(vtkImageData* out, bool inside)
  {
    vtkDoubleArray* major = Major(out);
    double worst = 0.0;
    for (int j = 0; j < 100; ++j)
    {
      for (int i = 0; i < 100; ++i)
      {
        const double dx = i - 50.0, dy = j - 49.0; // world centre: (50, 99 - 50)
        const double r = std::hypot(dx, dy);
        const bool band = inside ? (r >= 27.0 && r <= 29.0) : (r >= 31.0 && r <= 33.0);
        if (band)
        {
          worst = std::max(worst, Angle(major->GetPointer(3 * (j * 100 + i)), -dy, dx));
        }
      }
    }
    return worst;
  }
};
} // namespace

TEST(StrokeFieldFilters, CombinedFieldIsTangentOnContinuousSidesOnly)
{
  for (const bool outward : { false, true })
  {
    DiskPipeline scene(true, outward);
    vtkNew<tfdCombinedTensorField> filter;
    filter->SetInputData(scene.image);
    filter->SetRegionsData(scene.regions);
    filter->SetSplinesData(scene.splines);
    filter->SetStrokesData(Strokes({ { 40.0, 40.0 }, { 60.0, 60.0 } }));
    filter->Update();
    vtkImageData* out = filter->GetOutput();
    ASSERT_NE(Major(out), nullptr);
    EXPECT_LT(DiskPipeline::WorstTangent(out, true), 5.0);
    if (outward)
    {
      EXPECT_LT(DiskPipeline::WorstTangent(out, false), 5.0);
    }
    else
    {
      EXPECT_GT(DiskPipeline::WorstTangent(out, false), 45.0); // the stripes, not the circle
    }
    for (const char* name : { "LineWeight", "UserWeight", "ColorWeight" })
    {
      vtkDataArray* w = out->GetPointData()->GetArray(name);
      ASSERT_NE(w, nullptr) << name;
      double range[2];
      w->GetRange(range);
      EXPECT_GE(range[0], 0.0) << name;
      EXPECT_LE(range[1], 1.0) << name;
      EXPECT_GT(range[1], 0.5) << name;
    }
    // The stroke found its region from the region image.
    vtkDataArray* userWeight = out->GetPointData()->GetArray("UserWeight");
    EXPECT_GT(userWeight->GetComponent(49 * 100 + 50, 0), 0.9);
    EXPECT_EQ(userWeight->GetComponent(5 * 100 + 5, 0), 0.0);
  }
  // The line field alone: tangent (after the turn) inside, nothing outside.
  DiskPipeline scene(true, false);
  vtkNew<tfdLineTensorField> line;
  line->SetInputData(scene.image);
  line->SetRegionsData(scene.regions);
  line->SetSplinesData(scene.splines);
  line->Update();
  EXPECT_LT(DiskPipeline::WorstTangent(line->GetOutput(), true), 5.0);
  EXPECT_EQ(line->GetOutput()->GetPointData()->GetArray("LineWeight")->GetComponent(0, 0), 0.0);
}

TEST(StrokeFieldFilters, TopologyInsideATangentBoundarySumsToOne)
{
  // The combined field is tangent to the disk's boundary on the inside, so by Poincare-Hopf the
  // degenerate points inside sum to index +1, whatever the stroke and the colour make of the
  // interior; tfdDegeneratePoints reads the output as it is.
  for (const std::array<double, 4>& stroke : { std::array<double, 4>{ 40.0, 40.0, 60.0, 60.0 },
         std::array<double, 4>{ 35.0, 52.0, 62.0, 45.0 } })
  {
    DiskPipeline scene(true, false);
    vtkNew<tfdCombinedTensorField> field;
    field->SetInputData(scene.image);
    field->SetRegionsData(scene.regions);
    field->SetSplinesData(scene.splines);
    field->SetStrokesData(Strokes({ { stroke[0], stroke[1] }, { stroke[2], stroke[3] } }));
    vtkNew<tfdDegeneratePoints> points;
    points->SetInputConnection(field->GetOutputPort());
    points->Update();
    vtkPolyData* out = points->GetOutput();
    vtkDataArray* index = out->GetPointData()->GetArray("TensorIndex");
    ASSERT_NE(index, nullptr);
    double sum = 0.0;
    int inside = 0;
    for (vtkIdType k = 0; k < out->GetNumberOfPoints(); ++k)
    {
      double p[3];
      out->GetPoint(k, p);
      if (std::hypot(p[0] - 50.0, p[1] - 49.0) < 27.0)
      {
        sum += index->GetComponent(k, 0);
        ++inside;
      }
    }
    EXPECT_GE(inside, 1);
    EXPECT_DOUBLE_EQ(sum, 1.0);
  }
}

TEST(StrokeFieldFilters, ColorFieldRunsAlongStripes)
{
  // Stripes whose crests run at 40 degrees in the world frame.
  const double a = 40.0 * Pi / 180.0;
  auto image = MakeImage(80, 60, [&](int i, int j) {
    return 128.0 + 90.0 * std::sin(2.0 * Pi * (-std::sin(a) * i + std::cos(a) * j) / 11.0);
  });
  vtkNew<tfdColorTensorField> filter;
  filter->SetInputData(image);
  filter->Update();
  vtkImageData* out = filter->GetOutput();
  vtkDoubleArray* major = Major(out);
  vtkDataArray* confidence = out->GetPointData()->GetArray("ColorWeight");
  ASSERT_NE(major, nullptr);
  ASSERT_NE(confidence, nullptr);
  EXPECT_EQ(out->GetPointData()->GetArray("RegionId"), nullptr); // reads only the image
  double worst = 0.0;
  for (int j = 5; j < 55; ++j)
  {
    for (int i = 5; i < 75; ++i)
    {
      const vtkIdType k = j * 80 + i;
      if (confidence->GetComponent(k, 0) > 0.05)
      {
        worst = std::max(worst, Angle(major->GetPointer(3 * k), std::cos(a), std::sin(a)));
      }
    }
  }
  EXPECT_LT(worst, 2.0); // unsigned-char rounding of the stripes
}

TEST(StrokeFieldFilters, ImageEdgeFieldTensorStaysWhereVectorCancels)
{
  // A bright upright rectangle: inside it, TIEF is vertical and VIEF's vectors cancel.
  auto image = MakeImage(100, 100, [](int i, int j) {
    return (i >= 40 && i < 60 && j >= 10 && j < 90) ? 220.0 : 20.0;
  });
  vtkNew<tfdImageEdgeField> tief;
  tief->SetInputData(image);
  tief->SetScale(0.0); // the paper's per-pixel gradient, as in its Fig. 3
  tief->Update();
  vtkNew<tfdImageEdgeField> vief;
  vief->SetInputData(image);
  vief->SetKindToVector();
  vief->SetScale(0.0);
  vief->Update();
  const vtkIdType centre = 50 * 100 + 50, wall = 50 * 100 + 40;
  EXPECT_LT(Angle(Major(tief->GetOutput())->GetPointer(3 * centre), 0.0, 1.0), 2.0);
  EXPECT_GT(tief->GetOutput()->GetPointData()->GetArray("Anisotropy")->GetComponent(centre, 0), 0.5);
  EXPECT_EQ(tief->GetOutput()->GetPointData()->GetArray("Strong")->GetComponent(wall, 0), 1.0);
  EXPECT_EQ(tief->GetOutput()->GetPointData()->GetArray("EdgeVector"), nullptr);
  vtkDataArray* v = vief->GetOutput()->GetPointData()->GetArray("EdgeVector");
  ASSERT_NE(v, nullptr);
  EXPECT_LT(std::hypot(v->GetComponent(centre, 0), v->GetComponent(centre, 1)), 0.1);
  // On the left and right walls VIEF points up and down: opposite y components.
  EXPECT_LT(v->GetComponent(wall, 1) * v->GetComponent(50 * 100 + 59, 1), -0.5);
}

namespace
{
// Runs the filter and returns its error text; the output must be empty.
std::string ErrorOf(vtkAlgorithm* filter)
{
  vtkNew<tfdtest::ErrorObserver> errors;
  errors->Watch(filter);
  errors->Watch(filter->GetExecutive());
  filter->Update();
  vtkImageData* out = vtkImageData::SafeDownCast(filter->GetOutputDataObject(0));
  EXPECT_TRUE(!out || out->GetPointData()->GetTensors() == nullptr);
  return errors->Errors;
}
} // namespace

TEST(StrokeFieldFilters, BadInputIsAnErrorWithEmptyOutput)
{
  auto image = MakeImage(20, 20, [](int i, int) { return 10.0 * i; });
  {
    vtkNew<tfdCombinedTensorField> f; // no image at all
    EXPECT_NE(ErrorOf(f), "");
  }
  {
    vtkNew<vtkImageData> volume; // 3D
    volume->SetDimensions(5, 5, 5);
    volume->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    vtkNew<tfdColorTensorField> f;
    f->SetInputData(volume);
    EXPECT_NE(ErrorOf(f).find("3D"), std::string::npos);
  }
  {
    vtkNew<vtkImageData> twoComponents;
    twoComponents->SetDimensions(5, 5, 1);
    twoComponents->AllocateScalars(VTK_FLOAT, 2);
    vtkNew<tfdCombinedTensorField> f;
    f->SetInputData(twoComponents);
    EXPECT_NE(ErrorOf(f).find("2 components"), std::string::npos);
  }
  {
    vtkNew<vtkImageData> regions; // wrong size
    regions->SetDimensions(10, 20, 1);
    vtkNew<vtkIntArray> id;
    id->SetName("RegionId");
    id->SetNumberOfTuples(200);
    id->FillValue(1);
    regions->GetPointData()->AddArray(id);
    vtkNew<tfdCombinedTensorField> f;
    f->SetInputData(image);
    f->SetRegionsData(regions);
    EXPECT_NE(ErrorOf(f).find("region image is 10 x 20"), std::string::npos);
  }
  {
    vtkNew<vtkPolyData> splines; // a cell without the spline arrays
    vtkNew<vtkPoints> points;
    points->InsertNextPoint(0.0, 0.0, 0.0);
    points->InsertNextPoint(1.0, 1.0, 0.0);
    vtkNew<vtkCellArray> lines;
    vtkIdType ids[2] = { 0, 1 };
    lines->InsertNextCell(2, ids);
    splines->SetPoints(points);
    splines->SetLines(lines);
    vtkNew<tfdLineTensorField> f;
    f->SetInputData(image);
    f->SetSplinesData(splines);
    EXPECT_NE(ErrorOf(f).find("cell array RegionId"), std::string::npos);
  }
  {
    vtkNew<tfdUserTensorField> f; // no strokes
    f->SetInputData(image);
    EXPECT_NE(ErrorOf(f).find("no strokes"), std::string::npos);
  }
  {
    auto strokes = Strokes({ { 11.0, -4.0 }, { std::nan(""), 0.0 } });
    vtkNew<tfdUserTensorField> f;
    f->SetInputData(image);
    f->SetStrokesData(strokes);
    EXPECT_NE(ErrorOf(f).find("NaN"), std::string::npos);
  }
  {
    // Found by reading the code for the field fuzz target (Testing/Fuzz/regressions/FieldFile):
    // a polyline naming a point the data does not hold was read out of bounds.
    auto strokes = Strokes({ { 11.0, -4.0 }, { 12.0, -5.0 } });
    vtkIdType ids[2] = { 0, 7 };
    vtkNew<vtkCellArray> lines;
    lines->InsertNextCell(2, ids);
    strokes->SetLines(lines);
    vtkNew<tfdUserTensorField> f;
    f->SetInputData(image);
    f->SetStrokesData(strokes);
    EXPECT_NE(ErrorOf(f).find("stroke 0 refers to point 7, which does not exist"),
      std::string::npos)
      << ErrorOf(f);
  }
  {
    auto flat = MakeImage(20, 20, [](int, int) { return 50.0; });
    vtkNew<tfdImageEdgeField> f;
    f->SetInputData(flat);
    EXPECT_NE(ErrorOf(f).find("flat"), std::string::npos);
  }
}
