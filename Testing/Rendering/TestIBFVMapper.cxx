// tfdIBFVMapper in a render window (under Xvfb here): the frame buffer shows the CPU filter's
// picture (same parameters, same algorithm), its streaks follow the field, it animates one
// frame per render, carries the animated texture on to a new field, stays right after a resize,
// zoom and pan, survives releasing its graphics resources, and draws nothing for a field
// without tensors. A window that cannot run it skips.
#include "tfdIBFVImage.h"
#include "tfdIBFVMapper.h"

#include "tfdDesign.h"
#include "tfdDesignField.h"

#include "IBFV.h"
#include "SampledField.h"
#include "TextureOrientation.h"
#include "RenderTestSupport.h"
#include "WedgeAndTrisector.h"

#include "../Design/ErrorObserver.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkExecutive.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"
#include "vtkWindowToImageFilter.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{

const std::array<double, 4> Square = { -1.0, 1.0, -1.0, 1.0 };

// The field as the mapper takes it: a triangulated surface with the point tensors.
vtkSmartPointer<vtkPolyData> Surface()
{
  vtkNew<tfdDesignField> field;
  field->SetDesign(tfdtest::WedgeAndTrisector());
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputConnection(field->GetOutputPort());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(surface->GetOutputPort());
  triangles->Update();
  return triangles->GetOutput();
}

struct Scene
{
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<tfdIBFVMapper> mapper;
  vtkNew<vtkActor> actor;

  explicit Scene(vtkPolyData* surface, int w = 256, int h = 256)
  {
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(0);
    this->window->SetSize(w, h);
    this->window->AddRenderer(this->renderer);
    this->mapper->SetInputData(surface);
    this->mapper->ScalarVisibilityOff();
    this->mapper->SetSize(256, 256);
    this->actor->SetMapper(this->mapper);
    this->actor->GetProperty()->LightingOff();
    this->actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
    this->renderer->AddActor(this->actor);
    this->renderer->SetBackground(0.0, 0.0, 0.0);
    this->FitCamera(1.0, 0.0, 0.0);
  }

  // A parallel camera showing [-1, 1]^2 / zoom around (cx, cy), its height filling the window.
  void FitCamera(double zoom, double cx, double cy)
  {
    vtkCamera* c = this->renderer->GetActiveCamera();
    c->ParallelProjectionOn();
    c->SetFocalPoint(cx, cy, 0.0);
    c->SetPosition(cx, cy, 10.0);
    c->SetViewUp(0.0, 1.0, 0.0);
    c->SetParallelScale(1.0 / zoom);
    this->renderer->ResetCameraClippingRange();
  }

  // The frame buffer as grey values in [0, 1], rows from the bottom.
  std::vector<double> Grab() { return tfdtest::FrameBufferRed(this->window, 255.0); }
};

bool Supported(Scene& scene)
{
  scene.window->Render();
  return tfdIBFVMapper::IsSupported(scene.window);
}

std::vector<double> CpuPicture(vtkPolyData* surface, int frame)
{
  vtkNew<tfdIBFVImage> cpu;
  cpu->SetInputData(surface);
  cpu->SetSize(256, 256);
  cpu->SetFrame(frame);
  cpu->Update();
  vtkDataArray* s = cpu->GetOutput()->GetPointData()->GetScalars();
  std::vector<double> g(s->GetNumberOfTuples());
  for (vtkIdType k = 0; k < s->GetNumberOfTuples(); ++k)
  {
    g[k] = s->GetComponent(k, 0) / 255.0;
  }
  return g;
}

double MeanAbsoluteDifference(const std::vector<double>& a, const std::vector<double>& b)
{
  double s = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    s += std::abs(a[k] - b[k]);
  }
  return s / a.size();
}


// The deviators of the surface's tensors on the mesh the topology works on.
tfdtest::SampledField FieldOf(vtkPolyData* surface)
{
  std::vector<double> xy;
  std::vector<tfd::TriangleMesh::Id> ids;
  tfdtest::SampledField f;
  vtkDataArray* t = surface->GetPointData()->GetTensors();
  for (vtkIdType p = 0; p < surface->GetNumberOfPoints(); ++p)
  {
    xy.push_back(surface->GetPoint(p)[0]);
    xy.push_back(surface->GetPoint(p)[1]);
    double v[9];
    t->GetTuple(p, v);
    f.u.push_back(0.5 * (v[0] - v[4]));
    f.v.push_back(v[1]);
  }
  for (vtkIdType c = 0; c < surface->GetNumberOfCells(); ++c)
  {
    for (int k = 0; k < 3; ++k)
    {
      ids.push_back(surface->GetCell(c)->GetPointId(k));
    }
  }
  f.mesh = tfd::TriangleMesh::FromTriangles(xy, ids);
  return f;
}

#define SKIP_UNLESS_SUPPORTED(scene)                                                               \
  if (!Supported(scene))                                                                           \
  {                                                                                                \
    GTEST_SKIP() << "this OpenGL context cannot render into floating point textures";              \
  }

TEST(IBFVMapper, FrameBufferIsTheCpuPictureAndFollowsTheField)
{
  vtkSmartPointer<vtkPolyData> surface = Surface();
  Scene scene(surface);
  SKIP_UNLESS_SUPPORTED(scene);
  EXPECT_EQ(scene.mapper->GetFrame(), 0);
  EXPECT_TRUE(scene.mapper->GetDrewProxy()); // unlit and opaque: one rectangle over the bounds
  const std::vector<double> frame0 = scene.Grab();
  // One texel per window pixel, texel centres on pixel centres: the CPU filter's picture. (Mesa's
  // float texture filtering matches the CPU's bilinear weights to a grey level; a GPU whose
  // filtering weights have fewer bits drifts a little, which the mean allows for.)
  const std::vector<double> cpu0 = CpuPicture(surface, 0);
  ASSERT_EQ(frame0.size(), cpu0.size());
  EXPECT_LT(MeanAbsoluteDifference(frame0, cpu0), 0.01);

  const auto f = FieldOf(surface);
  const auto at =
    tfdtest::SampleFieldAtPixels(f.mesh, f.u.data(), f.v.data(), Square, 256, 256, false, 5.0, 12);
  const auto streaks = tfdtest::StreakAngles(frame0, 256, 256);
  EXPECT_GE(tfdtest::AgreementFraction(streaks, at, 10.0, [](double) { return true; }), 0.9);

  // Each render advances one frame, and the frames are the CPU filter's frames.
  scene.window->Render();
  scene.window->Render();
  EXPECT_EQ(scene.mapper->GetFrame(), 2);
  const std::vector<double> frame2 = scene.Grab();
  EXPECT_GT(MeanAbsoluteDifference(frame2, frame0), 0.05);
  EXPECT_LT(MeanAbsoluteDifference(frame2, CpuPicture(surface, 2)), 0.01);
  // Holding the animation holds the frame.
  scene.mapper->AnimateOff();
  scene.window->Render();
  EXPECT_EQ(scene.mapper->GetFrame(), 2);
  EXPECT_EQ(scene.Grab(), frame2);
}

TEST(IBFVMapper, LitSurfaceDrawsItsTrianglesWithTheSamePicture)
{
  // Lighting needs the surface's own triangles; a headlight straight onto the plane (diffuse 1,
  // no ambient or specular) leaves the colour white, so the picture is the CPU filter's again.
  vtkSmartPointer<vtkPolyData> surface = Surface();
  Scene scene(surface);
  scene.actor->GetProperty()->LightingOn();
  SKIP_UNLESS_SUPPORTED(scene);
  EXPECT_FALSE(scene.mapper->GetDrewProxy());
  EXPECT_LT(MeanAbsoluteDifference(scene.Grab(), CpuPicture(surface, 0)), 0.01);
  scene.window->Render();
  EXPECT_LT(MeanAbsoluteDifference(scene.Grab(), CpuPicture(surface, 1)), 0.01);
  // Unlit again, the proxy takes over and shows the next frame.
  scene.actor->GetProperty()->LightingOff();
  scene.window->Render();
  EXPECT_TRUE(scene.mapper->GetDrewProxy());
  EXPECT_LT(MeanAbsoluteDifference(scene.Grab(), CpuPicture(surface, 2)), 0.01);
}

TEST(IBFVMapper, TheProxyDrawsOnlyTheMeshesDomain)
{
  // The square without its upper right corner: the proxy covers the bounds, but only the texels
  // on the mesh are drawn, and the picture is the CPU filter's (black off the mesh) again.
  vtkSmartPointer<vtkPolyData> square = Surface();
  vtkNew<vtkCellArray> kept;
  for (vtkIdType c = 0; c < square->GetNumberOfCells(); ++c)
  {
    double centre[2] = { 0.0, 0.0 };
    vtkIdList* ids = square->GetCell(c)->GetPointIds();
    for (vtkIdType k = 0; k < 3; ++k)
    {
      centre[0] += square->GetPoint(ids->GetId(k))[0] / 3.0;
      centre[1] += square->GetPoint(ids->GetId(k))[1] / 3.0;
    }
    if (centre[0] < 0.5 || centre[1] < 0.5)
    {
      kept->InsertNextCell(ids);
    }
  }
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(square->GetPoints());
  surface->SetPolys(kept);
  surface->GetPointData()->ShallowCopy(square->GetPointData());
  Scene scene(surface);
  SKIP_UNLESS_SUPPORTED(scene);
  EXPECT_TRUE(scene.mapper->GetDrewProxy());
  const std::vector<double> frame = scene.Grab();
  EXPECT_LT(MeanAbsoluteDifference(frame, CpuPicture(surface, 0)), 0.01);
  long drawn = 0;
  for (int j = 196; j < 256; ++j) // y > 0.53
  {
    for (int i = 196; i < 256; ++i)
    {
      drawn += frame[j * 256 + i] > 0.0;
    }
  }
  EXPECT_EQ(drawn, 0);
  double sum = 0.0;
  for (int j = 0; j < 128; ++j)
  {
    for (int i = 0; i < 256; ++i)
    {
      sum += frame[j * 256 + i];
    }
  }
  EXPECT_GT(sum / (128 * 256), 0.2); // the lower half is the texture
}

TEST(IBFVMapper, ResizeZoomAndPanKeepTheTextureOnTheField)
{
  vtkSmartPointer<vtkPolyData> surface = Surface();
  Scene scene(surface);
  SKIP_UNLESS_SUPPORTED(scene);
  scene.mapper->AnimateOff();
  // A wider window, zoomed in twice around (0.3, -0.2): every pixel shows the texture at its
  // world position, so the streaks still follow the field there.
  const int w = 320, h = 200;
  scene.window->SetSize(w, h);
  const double zoom = 2.0, cx = 0.3, cy = -0.2;
  scene.FitCamera(zoom, cx, cy);
  scene.window->Render();
  const std::vector<double> picture = scene.Grab();
  ASSERT_EQ(picture.size(), static_cast<std::size_t>(w) * h);
  // The world rectangle on screen: height 2 / zoom, width by the window's aspect ratio.
  const double halfH = 1.0 / zoom, halfW = halfH * w / h;
  const auto f = FieldOf(surface);
  const auto at = tfdtest::SampleFieldAtPixels(f.mesh, f.u.data(), f.v.data(),
    { cx - halfW, cx + halfW, cy - halfH, cy + halfH }, w, h, false, 5.0, 12);
  // The texture is magnified twice: measure the streaks on the same texel scale.
  const auto streaks = tfdtest::StreakAngles(picture, w, h, 12.0);
  long counted = 0;
  EXPECT_GE(
    tfdtest::AgreementFraction(streaks, at, 10.0, [](double) { return true; }, &counted), 0.9);
  EXPECT_GT(counted, 20000);
}

TEST(IBFVMapper, ReleasingResourcesStartsAgain)
{
  vtkSmartPointer<vtkPolyData> surface = Surface();
  Scene scene(surface);
  SKIP_UNLESS_SUPPORTED(scene);
  const std::vector<double> frame0 = scene.Grab();
  scene.window->Render();
  scene.mapper->ReleaseGraphicsResources(scene.window);
  EXPECT_EQ(scene.mapper->GetFrame(), -1);
  scene.window->Render(); // rebuilds the textures and runs the warm-up again
  EXPECT_EQ(scene.mapper->GetFrame(), 0);
  EXPECT_EQ(scene.Grab(), frame0);
  // Changing a parameter rebuilds too.
  scene.mapper->SetSeed(3);
  scene.window->Render();
  EXPECT_EQ(scene.mapper->GetFrame(), 0);
  EXPECT_GT(MeanAbsoluteDifference(scene.Grab(), frame0), 0.05);
}

// The surface with every tensor turned by r (w -> w e^{2ir}, the trace kept).
vtkSmartPointer<vtkPolyData> Turned(vtkPolyData* surface, double r)
{
  auto turned = vtkSmartPointer<vtkPolyData>::New();
  turned->DeepCopy(surface);
  vtkDataArray* t = turned->GetPointData()->GetTensors();
  const double c = std::cos(2.0 * r), s = std::sin(2.0 * r);
  for (vtkIdType p = 0; p < t->GetNumberOfTuples(); ++p)
  {
    double v[9];
    t->GetTuple(p, v);
    const double mean = 0.5 * (v[0] + v[4]), u = 0.5 * (v[0] - v[4]), w = v[1];
    const double tu = c * u - s * w, tw = s * u + c * w;
    v[0] = mean + tu;
    v[4] = mean - tu;
    v[1] = v[3] = tw;
    t->SetTuple(p, v);
  }
  t->Modified();
  return turned;
}

TEST(IBFVMapper, ANewFieldCarriesTheAnimatedTextureOn)
{
  vtkSmartPointer<vtkPolyData> surface = Surface();
  Scene scene(surface);
  SKIP_UNLESS_SUPPORTED(scene);
  scene.window->Render();
  scene.window->Render();
  ASSERT_EQ(scene.mapper->GetFrame(), 2);

  // Animated, a new field of the same size goes on from the texture shown: no new warm-up, the
  // frame count goes on, and the next frame on a slightly turned field is nearly the one the old
  // field would have shown next, where a texture started anew on it is another picture.
  vtkSmartPointer<vtkPolyData> nudged = Turned(surface, 0.1);
  scene.mapper->SetInputData(nudged);
  scene.window->Render();
  EXPECT_EQ(scene.mapper->GetFrame(), 3);
  const std::vector<double> after = scene.Grab();
  Scene fresh(nudged);
  fresh.window->Render();
  ASSERT_EQ(fresh.mapper->GetFrame(), 0);
  Scene unchanged(surface);
  for (int k = 0; k < 4; ++k)
  {
    unchanged.window->Render();
  }
  ASSERT_EQ(unchanged.mapper->GetFrame(), 3);
  const std::vector<double> next = unchanged.Grab();
  const double carried = MeanAbsoluteDifference(after, next);
  const double restarted = MeanAbsoluteDifference(fresh.Grab(), next);
  EXPECT_LT(carried, 0.5 * restarted) << carried << " vs " << restarted;

  // The streaks turn to a new field: a quarter turn (the old field's minor eigenvectors), and
  // after twice a warm-up's frames they follow it.
  vtkSmartPointer<vtkPolyData> turned = Turned(surface, 0.5 * 3.14159265358979323846);
  scene.mapper->SetInputData(turned);
  for (int k = 0; k < 100; ++k)
  {
    scene.window->Render();
  }
  EXPECT_EQ(scene.mapper->GetFrame(), 103);
  const auto f = FieldOf(turned);
  const auto at =
    tfdtest::SampleFieldAtPixels(f.mesh, f.u.data(), f.v.data(), Square, 256, 256, false, 5.0, 12);
  EXPECT_GE(tfdtest::AgreementFraction(
              tfdtest::StreakAngles(scene.Grab(), 256, 256), at, 10.0, [](double) { return true; }),
    0.9);

  // Held still, a new field starts anew from the noise: the picture is the new field's own,
  // whatever the texture showed before.
  scene.mapper->AnimateOff();
  scene.mapper->SetInputData(surface);
  scene.window->Render();
  EXPECT_EQ(scene.mapper->GetFrame(), 0);
  Scene still(surface);
  still.window->Render();
  EXPECT_EQ(scene.Grab(), still.Grab());
}

TEST(IBFVMapper, AFieldWithoutTensorsIsAnErrorAndDrawsNothing)
{
  vtkSmartPointer<vtkPolyData> surface = Surface();
  vtkNew<vtkPolyData> plain;
  plain->ShallowCopy(surface);
  plain->GetPointData()->Initialize();
  Scene scene(plain);
  vtkNew<tfdtest::ErrorObserver> errors;
  errors.Get()->Watch(scene.mapper);
  scene.window->Render();
  if (!tfdIBFVMapper::IsSupported(scene.window))
  {
    GTEST_SKIP() << "this OpenGL context cannot render into floating point textures";
  }
  EXPECT_NE(errors.Get()->Errors.find("no point tensors"), std::string::npos)
    << errors.Get()->Errors;
  for (double g : scene.Grab())
  {
    ASSERT_EQ(g, 0.0); // the background only
  }
}

} // namespace
