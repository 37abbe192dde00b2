// Regression images of the IBFV pictures against committed baselines (Testing/Data/Baselines,
// rendered with Mesa's llvmpipe under Xvfb): the mapper with its anisotropy colours and the
// degenerate points drawn over it, and the CPU filter's coloured picture. Fixed window size,
// camera and background; vtkTesting compares.
#include "tfdIBFVImage.h"
#include "tfdIBFVMapper.h"

#include "tfdDegeneratePoints.h"
#include "tfdDesign.h"
#include "tfdDesignField.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkGlyph3D.h"
#include "vtkGlyphSource2D.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTesting.h"

#include "RenderTestSupport.h"
#include "vtkTriangleFilter.h"

#include <gtest/gtest.h>

#include <sstream>

namespace
{

vtkSmartPointer<tfdDesignField> Field()
{
  vtkNew<tfdDesign> design;
  design->SetBounds(-1.0, 1.0, -1.0, 1.0);
  design->SetResolution(61, 61);
  design->SetDecay(1.5);
  design->AddElement("wedge", -0.45, 0.2);
  design->AddElement("trisector", 0.4, -0.25);
  design->AddRegularElement(0.0, 0.8, 1.0, 0.3, 0.5);
  auto field = vtkSmartPointer<tfdDesignField>::New();
  field->SetDesign(design);
  return field;
}

vtkSmartPointer<vtkLookupTable> AnisotropyColors()
{
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetHueRange(0.6, 0.0);
  lut->SetSaturationRange(0.5, 0.5);
  lut->SetValueRange(1.0, 1.0);
  lut->SetTableRange(0.0, 2.0);
  lut->Build();
  return lut;
}

TEST(IBFVRegression, MapperWithOverlays)
{
  vtkSmartPointer<tfdDesignField> field = Field();
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputConnection(field->GetOutputPort());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(surface->GetOutputPort());
  vtkNew<tfdIBFVMapper> mapper;
  mapper->SetInputConnection(triangles->GetOutputPort());
  mapper->SetSize(300, 300);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("Anisotropy");
  mapper->SetLookupTable(AnisotropyColors());
  mapper->SetScalarRange(0.0, 2.0);
  vtkNew<vtkActor> texture;
  texture->SetMapper(mapper);
  texture->GetProperty()->LightingOff();

  // Degenerate points as dots: wedges yellow, trisectors blue.
  vtkNew<tfdDegeneratePoints> points;
  points->SetInputConnection(field->GetOutputPort());
  vtkNew<vtkGlyphSource2D> disc;
  disc->SetGlyphTypeToCircle();
  disc->FilledOn();
  disc->SetResolution(16);
  vtkNew<vtkGlyph3D> dots;
  dots->SetInputConnection(points->GetOutputPort());
  dots->SetSourceConnection(disc->GetOutputPort());
  dots->SetScaleModeToDataScalingOff();
  dots->SetScaleFactor(0.08);
  vtkNew<vtkLookupTable> types;
  types->SetNumberOfTableValues(2);
  types->SetTableValue(0, 1.0, 0.85, 0.0);
  types->SetTableValue(1, 0.1, 0.35, 1.0);
  types->SetTableRange(0, 1);
  vtkNew<vtkPolyDataMapper> dotMapper;
  dotMapper->SetInputConnection(dots->GetOutputPort());
  dotMapper->SetLookupTable(types);
  dotMapper->SetScalarRange(0, 1);
  dotMapper->SetScalarModeToUsePointFieldData();
  dotMapper->SelectColorArray("Type");
  vtkNew<vtkActor> dotActor;
  dotActor->SetMapper(dotMapper);
  dotActor->SetPosition(0.0, 0.0, 0.1);

  vtkNew<vtkRenderer> renderer;
  renderer->AddActor(texture);
  renderer->AddActor(dotActor);
  renderer->SetBackground(0.2, 0.2, 0.2);
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetPosition(0.0, 0.0, 10.0);
  camera->SetFocalPoint(0.0, 0.0, 0.0);
  camera->SetParallelScale(1.05);
  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(300, 300);
  window->AddRenderer(renderer);
  window->Render();
  renderer->ResetCameraClippingRange();
  if (!tfdIBFVMapper::IsSupported(window))
  {
    GTEST_SKIP() << "this OpenGL context cannot render into floating point textures";
  }
  window->Render(); // frame 1
  window->Render(); // frame 2
  ASSERT_EQ(mapper->GetFrame(), 2);
  EXPECT_TRUE(mapper->GetDrewProxy()); // the anisotropy's colours baked into the proxy's texture
  tfdtest::ExpectBaseline("IBFVMapperOverlays", [&](vtkTesting* t, std::ostream& log) {
    t->SetRenderWindow(window);
    return t->RegressionTest(10.0, log);
  });
}

TEST(IBFVRegression, CpuFilterColoured)
{
  vtkSmartPointer<tfdDesignField> field = Field();
  vtkNew<tfdIBFVImage> ibfv;
  ibfv->SetInputConnection(field->GetOutputPort());
  ibfv->SetSize(300, 300);
  ibfv->SetFrame(2);
  ibfv->ColorByAnisotropyOn();
  ibfv->SetLookupTable(AnisotropyColors());
  ibfv->Update();
  tfdtest::ExpectBaseline("IBFVImageColoured", [&](vtkTesting* t, std::ostream& log) {
    return t->RegressionTest(ibfv, 10.0, log);
  });
}

} // namespace
