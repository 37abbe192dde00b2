// tfdPainterlyRendering: an image and a field on its grid in, the painting and its strokes out;
// the strokes read back and drawn again give the painting; bad input is an error.
#include "../Design/ErrorObserver.h"

#include "tfdBrushStrokePolyData.h"
#include "tfdImageEdgeField.h"
#include "tfdPainterlyRendering.h"

#include "StrokeRendering.h"

#include "vtkCell.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

namespace
{
// An RGB image whose colours change along x and in stripes along y (VTK rows, y up).
vtkSmartPointer<vtkImageData> Picture(int w, int h)
{
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(w, h, 1);
  image->SetSpacing(0.5, 0.5, 1.0);
  image->SetOrigin(3.0, -2.0, 0.0);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* p = static_cast<unsigned char*>(image->GetScalarPointer());
  for (int j = 0; j < h; ++j)
  {
    for (int i = 0; i < w; ++i)
    {
      unsigned char* q = p + 3 * (j * w + i);
      q[0] = static_cast<unsigned char>(255 * i / w);
      q[1] = static_cast<unsigned char>((j / 8) % 2 ? 200 : 40);
      q[2] = static_cast<unsigned char>((i * j) % 251);
    }
  }
  return image;
}

// A field on the image's grid whose tensors are all `t` (9 components).
vtkSmartPointer<vtkImageData> Uniform(vtkImageData* image, double xx, double xy, double yy)
{
  auto field = vtkSmartPointer<vtkImageData>::New();
  field->CopyStructure(image);
  vtkNew<vtkDoubleArray> tensors;
  tensors->SetName("Tensors");
  tensors->SetNumberOfComponents(9);
  tensors->SetNumberOfTuples(image->GetNumberOfPoints());
  const double t[9] = { xx, xy, 0.0, xy, yy, 0.0, 0.0, 0.0, 0.0 };
  for (vtkIdType k = 0; k < tensors->GetNumberOfTuples(); ++k)
  {
    tensors->SetTypedTuple(k, t);
  }
  field->GetPointData()->SetTensors(tensors);
  return field;
}

std::string ErrorOf(tfdPainterlyRendering* filter)
{
  vtkNew<tfdtest::ErrorObserver> errors;
  errors->Watch(filter);
  errors->Watch(filter->GetExecutive());
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfPoints(), 0);
  EXPECT_EQ(filter->GetStrokeOutput()->GetNumberOfCells(), 0);
  return errors->Errors;
}
} // namespace

TEST(PainterlyFilter, StrokesRunAlongTheFieldAndDrawThePaintingAgain)
{
  const int w = 96, h = 64;
  auto image = Picture(w, h);
  vtkNew<tfdPainterlyRendering> paint;
  paint->SetInputData(image);
  // The world frame is y up: a tensor along (1, 1) in VTK runs along (1, -1) in pixels.
  paint->SetFieldData(Uniform(image, 0.5, 0.5, 0.5));
  paint->Update();
  vtkImageData* painting = paint->GetOutput();
  int dims[3];
  painting->GetDimensions(dims);
  EXPECT_EQ(dims[0], w);
  EXPECT_EQ(dims[1], h);
  EXPECT_EQ(painting->GetSpacing()[0], 0.5);
  vtkDataArray* rgb = painting->GetPointData()->GetScalars();
  ASSERT_NE(rgb, nullptr);
  EXPECT_EQ(rgb->GetNumberOfComponents(), 3);
  EXPECT_TRUE(vtkUnsignedCharArray::SafeDownCast(rgb) != nullptr);

  vtkPolyData* strokes = paint->GetStrokeOutput();
  ASSERT_GT(strokes->GetNumberOfLines(), 20);
  for (const char* name : { "Width", "Color", "Layer" })
  {
    EXPECT_NE(strokes->GetCellData()->GetArray(name), nullptr) << name;
  }
  // Long strokes run along the field's (1, 1) in world coordinates.
  int along = 0, long_ = 0;
  for (vtkIdType c = 0; c < strokes->GetNumberOfCells(); ++c)
  {
    vtkCell* cell = strokes->GetCell(c);
    double a[3], b[3];
    strokes->GetPoint(cell->GetPointId(0), a);
    strokes->GetPoint(cell->GetPointId(cell->GetNumberOfPoints() - 1), b);
    const double dx = b[0] - a[0], dy = b[1] - a[1];
    if (std::hypot(dx, dy) < 3.0) // world units: 6 pixels
    {
      continue;
    }
    ++long_;
    along += std::abs(dx - dy) < 1e-6 * (std::abs(dx) + std::abs(dy)) + 1e-9;
  }
  EXPECT_GT(long_, 10);
  EXPECT_EQ(along, long_);

  // Read back and drawn again: the same painting (rows flip between VTK and the pixel frame).
  std::vector<tfd::BrushStroke> list;
  ASSERT_EQ(tfd::PolyDataToBrushStrokes(strokes, image, list), "");
  ASSERT_EQ(static_cast<vtkIdType>(list.size()), strokes->GetNumberOfCells());
  const tfd::Raster<unsigned char> again = tfd::RenderStrokes(list, w, h);
  int worst = 0;
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      for (int c = 0; c < 3; ++c)
      {
        const int v = static_cast<int>(rgb->GetComponent((h - 1 - y) * w + x, c));
        worst = std::max(worst, std::abs(v - again(x, y, c)));
      }
    }
  }
  EXPECT_LE(worst, 1);

  // Another seed, another painting; the same seed, the same one.
  vtkNew<tfdPainterlyRendering> other;
  other->SetInputData(image);
  other->SetFieldData(Uniform(image, 0.5, 0.5, 0.5));
  other->SetSeed(2);
  other->Update();
  vtkDataArray* otherRgb = other->GetOutput()->GetPointData()->GetScalars();
  int differ = 0;
  for (vtkIdType k = 0; k < otherRgb->GetNumberOfTuples(); ++k)
  {
    differ += otherRgb->GetComponent(k, 0) != rgb->GetComponent(k, 0);
  }
  EXPECT_GT(differ, w * h / 20);
  other->SetSeed(1);
  other->Update();
  otherRgb = other->GetOutput()->GetPointData()->GetScalars();
  differ = 0;
  for (vtkIdType k = 0; k < otherRgb->GetNumberOfTuples(); ++k)
  {
    differ += otherRgb->GetComponent(k, 0) != rgb->GetComponent(k, 0);
  }
  EXPECT_EQ(differ, 0);
}

TEST(PainterlyFilter, PaintsAlongTheImagesOwnEdgeField)
{
  auto image = Picture(80, 60);
  vtkNew<tfdImageEdgeField> edges;
  edges->SetInputData(image);
  vtkNew<tfdPainterlyRendering> paint;
  paint->SetInputData(image);
  paint->SetFieldConnection(edges->GetOutputPort());
  paint->SetLayers(2);
  paint->EmbossOff();
  paint->Update();
  EXPECT_EQ(paint->GetOutput()->GetNumberOfPoints(), 80 * 60);
  vtkDataArray* layer = paint->GetStrokeOutput()->GetCellData()->GetArray("Layer");
  ASSERT_NE(layer, nullptr);
  double range[2];
  layer->GetRange(range);
  EXPECT_EQ(range[0], 0.0);
  EXPECT_LE(range[1], 1.0);
}

TEST(PainterlyFilter, BadInputIsAnErrorWithEmptyOutput)
{
  auto image = Picture(20, 16);
  {
    vtkNew<tfdPainterlyRendering> paint; // a field on another grid
    paint->SetInputData(image);
    paint->SetFieldData(Uniform(Picture(21, 16), 1.0, 0.0, 0.0));
    EXPECT_NE(ErrorOf(paint).find("21 x 16 x 1 grid; the image is 20 x 16"), std::string::npos);
  }
  {
    vtkNew<tfdPainterlyRendering> paint; // NaN tensors
    paint->SetInputData(image);
    paint->SetFieldData(Uniform(image, std::nan(""), 0.0, 0.0));
    EXPECT_NE(ErrorOf(paint).find("NaN"), std::string::npos);
  }
  {
    auto noTensors = vtkSmartPointer<vtkImageData>::New();
    noTensors->CopyStructure(image);
    vtkNew<tfdPainterlyRendering> paint;
    paint->SetInputData(image);
    paint->SetFieldData(noTensors);
    EXPECT_NE(ErrorOf(paint).find("no point tensors"), std::string::npos);
  }
  {
    vtkNew<vtkImageData> volume; // 3D
    volume->SetDimensions(5, 5, 5);
    volume->AllocateScalars(VTK_UNSIGNED_CHAR, 1);
    vtkNew<tfdPainterlyRendering> paint;
    paint->SetInputData(volume);
    paint->SetFieldData(Uniform(volume, 1.0, 0.0, 0.0));
    EXPECT_NE(ErrorOf(paint).find("3D"), std::string::npos);
  }
}
