// tfdIBFVMapper on a surface (IBFV in screen space, Filters/Core/IBFV/SurfaceIBFV.h): the frame
// buffer shows the CPU path's picture within the stated tolerance, before and while the view
// turns; its streaks follow the projected field (found by casting each pixel's ray at the
// sphere); baselines of the lit, coloured mapper and of the CPU picture; bad input.
#include "tfdIBFVMapper.h"
#include "tfdIBFVSurfacePass.h"

#include "IBFVSphere.h"
#include "RenderTestSupport.h"
#include "SurfaceIBFV.h"
#include "TextureOrientation.h"

#include "../Design/ErrorObserver.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTrivialProducer.h"
#include "vtkUnsignedCharArray.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

// The latitude sphere as a surface field: tensors e e^T (major eigenvalue 1 along the latitude
// circles, minor 0; zero at the poles).
vtkSmartPointer<vtkPolyData> SphereField()
{
  const tfd::IBFVSurface s = tfdtest::LatitudeSphere();
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> tensors;
  tensors->SetName("Tensors");
  tensors->SetNumberOfComponents(9);
  for (std::size_t v = 0; v < s.xyz.size() / 3; ++v)
  {
    points->InsertNextPoint(&s.xyz[3 * v]);
    const double* e = &s.directions[3 * v];
    double t[9];
    for (int r = 0; r < 3; ++r)
    {
      for (int c = 0; c < 3; ++c)
      {
        t[3 * r + c] = e[r] * e[c];
      }
    }
    tensors->InsertNextTuple(t);
  }
  vtkNew<vtkCellArray> cells;
  for (std::size_t k = 0; k < s.triangles.size(); k += 3)
  {
    const vtkIdType ids[3] = { s.triangles[k], s.triangles[k + 1], s.triangles[k + 2] };
    cells->InsertNextCell(3, ids);
  }
  poly->SetPoints(points);
  poly->SetPolys(cells);
  poly->GetPointData()->SetTensors(tensors);
  return poly;
}

constexpr int Size = 256;

struct Scene
{
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  vtkNew<tfdIBFVMapper> mapper;
  vtkNew<vtkActor> actor;

  explicit Scene(vtkPolyData* surface)
  {
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(0);
    this->window->SetSize(Size, Size);
    this->window->AddRenderer(this->renderer);
    this->mapper->SetInputData(surface);
    this->mapper->ScalarVisibilityOff();
    this->actor->SetMapper(this->mapper);
    this->actor->GetProperty()->LightingOff();
    this->actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
    this->renderer->AddActor(this->actor);
    this->renderer->SetBackground(0.0, 0.0, 0.0);
    this->Look(tfdtest::OrthoCamera(20.0, 35.0, 1.15, Size));
  }

  // The VTK camera of an orthographic test camera.
  void Look(const tfdtest::OrthoCamera& c)
  {
    vtkCamera* camera = this->renderer->GetActiveCamera();
    camera->ParallelProjectionOn();
    camera->SetFocalPoint(0.0, 0.0, 0.0);
    camera->SetPosition(4.0 * c.toViewer[0], 4.0 * c.toViewer[1], 4.0 * c.toViewer[2]);
    camera->SetViewUp(c.up[0], c.up[1], c.up[2]);
    camera->SetParallelScale(c.half);
    camera->SetClippingRange(2.0, 6.0);
  }

  std::vector<double> Grab() { return tfdtest::FrameBufferRed(this->window, 1.0); }
};

bool Supported(Scene& scene)
{
  scene.window->Render();
  return tfdIBFVMapper::IsSupported(scene.window);
}

// The CPU path's simulation of the scene's surface in its current view.
std::vector<double> CpuPicture(tfd::IBFVSurfaceSimulation& sim, Scene& scene, int frames)
{
  sim.SetView(tfdIBFVViewOf(scene.renderer, scene.actor));
  sim.Advance(frames);
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(sim.Width()) * sim.Height());
  sim.Compose(bytes.data());
  return std::vector<double>(bytes.begin(), bytes.end());
}

// The tolerance the docs state: on the surface, 97% of the pixels within 8 grey levels (of 255)
// of the CPU picture, and a mean difference below 2 levels.
void ExpectSamePicture(const std::vector<double>& gpu, const std::vector<double>& cpu,
  const tfd::IBFVSurfaceSimulation& sim, long atLeast = 20000)
{
  ASSERT_EQ(gpu.size(), cpu.size());
  long n = 0, close = 0;
  double sum = 0.0;
  for (std::size_t p = 0; p < gpu.size(); ++p)
  {
    if (sim.TriangleAt()[p] < 0)
    {
      continue;
    }
    const double d = std::abs(gpu[p] - cpu[p]);
    ++n;
    close += d <= 8.0;
    sum += d;
  }
  ASSERT_GT(n, atLeast);
  EXPECT_GE(static_cast<double>(close) / n, 0.97);
  EXPECT_LT(sum / n, 2.0);
}

} // namespace

TEST(SurfaceIBFVMapper, FrameBufferIsTheCpuPicture)
{
  vtkSmartPointer<vtkPolyData> field = SphereField();
  Scene scene(field);
  if (!Supported(scene))
  {
    GTEST_SKIP() << "this OpenGL context cannot render into floating point textures";
  }
  ASSERT_EQ(scene.mapper->GetFrame(), 0); // the warm-up
  scene.window->Render();
  scene.window->Render();
  ASSERT_EQ(scene.mapper->GetFrame(), 2);
  tfd::IBFVSurface surface;
  ASSERT_EQ(tfdIBFVSurfaceOf(field, field->GetPointData()->GetTensors(), false, surface), "");
  tfd::IBFVSurfaceSimulation sim(tfd::IBFVParameters(), surface);
  const std::vector<double> gpu = scene.Grab();
  ExpectSamePicture(gpu, CpuPicture(sim, scene, tfd::IBFVParameters().warmUpFrames + 2), sim);

  // The streaks follow the projected latitude circles.
  const tfdtest::OrthoCamera camera(20.0, 35.0, 1.15, Size);
  const std::vector<double> streaks = tfdtest::StreakAngles(gpu, Size, Size);
  long n = 0, good = 0;
  for (int j = 8; j < Size - 8; ++j)
  {
    for (int i = 8; i < Size - 8; ++i)
    {
      std::array<double, 3> x{};
      double facing = 0.0;
      if (camera.Hit(i, j, x, facing) && facing > 0.5 && std::hypot(x[0], x[1]) > 0.45)
      {
        ++n;
        good += tfdtest::LineAngleDegrees(streaks[static_cast<std::size_t>(j) * Size + i],
                  camera.ProjectedLatitudeAngle(x)) <= 10.0;
      }
    }
  }
  ASSERT_GT(n, 15000);
  EXPECT_GE(static_cast<double>(good) / n, 0.9);

  // Turning the view: every frame carries the images along, on the GPU as on the CPU.
  for (int k = 1; k <= 4; ++k)
  {
    scene.Look(tfdtest::OrthoCamera(20.0 + 3.0 * k, 35.0 + k, 1.15, Size));
    scene.window->Render();
    CpuPicture(sim, scene, 1);
  }
  ASSERT_EQ(scene.mapper->GetFrame(), 6);
  ExpectSamePicture(scene.Grab(), CpuPicture(sim, scene, 0), sim);

  // Zoomed out, only the box around the sphere is advected, on the GPU as on the CPU.
  scene.Look(tfdtest::OrthoCamera(32.0, 39.0, 2.5, Size));
  for (int k = 0; k < 3; ++k)
  {
    scene.window->Render();
  }
  const std::vector<double> cpu = CpuPicture(sim, scene, 3);
  const tfd::IBFVView view = tfdIBFVViewOf(scene.renderer, scene.actor);
  const std::array<int, 4> box = tfd::IBFVScreenBox(view, tfd::IBFVBounds(surface.xyz));
  EXPECT_LT((box[2] - box[0]) * (box[3] - box[1]), Size * Size * 3 / 4);
  ExpectSamePicture(scene.Grab(), cpu, sim, 5000);
}

TEST(SurfaceIBFVMapper, ComputeOnCPUDrawsTheCpuPicture)
{
  // No floating point render targets needed: this test runs (not skips) in any context.
  vtkSmartPointer<vtkPolyData> field = SphereField();
  Scene scene(field);
  scene.mapper->ComputeOnCPUOn();
  scene.window->Render();
  ASSERT_EQ(scene.mapper->GetFrame(), 0); // the warm-up
  scene.window->Render();
  tfd::IBFVSurface surface;
  ASSERT_EQ(tfdIBFVSurfaceOf(field, field->GetPointData()->GetTensors(), false, surface), "");
  tfd::IBFVSurfaceSimulation sim(tfd::IBFVParameters(), surface);
  // The frame buffer is the CPU picture itself, pixel for pixel, but where the two rasterizers
  // disagree on the silhouette; then again after the view turned twice.
  auto expectExact = [&](const std::vector<double>& drawn, const std::vector<double>& cpu) {
    long n = 0, same = 0;
    for (std::size_t p = 0; p < cpu.size(); ++p)
    {
      if (sim.TriangleAt()[p] >= 0)
      {
        ++n;
        same += std::abs(drawn[p] - cpu[p]) <= 1.0;
      }
    }
    ASSERT_GT(n, 20000);
    EXPECT_GE(static_cast<double>(same) / n, 0.995);
  };
  expectExact(scene.Grab(), CpuPicture(sim, scene, tfd::IBFVParameters().warmUpFrames + 1));
  for (int k = 1; k <= 2; ++k)
  {
    scene.Look(tfdtest::OrthoCamera(20.0 + 3.0 * k, 35.0 + k, 1.15, Size));
    scene.window->Render();
    CpuPicture(sim, scene, 1);
  }
  EXPECT_EQ(scene.mapper->GetFrame(), 3);
  const std::vector<double> cpuDrawn = scene.Grab();
  expectExact(cpuDrawn, CpuPicture(sim, scene, 0));

  // Where the context can run the GPU passes, their frame buffer agrees within the tolerance.
  if (tfdIBFVMapper::IsSupported(scene.window))
  {
    Scene gpu(field);
    gpu.window->Render();
    for (int k = 1; k <= 3; ++k)
    {
      if (k > 1)
      {
        gpu.Look(tfdtest::OrthoCamera(20.0 + 3.0 * (k - 1), 35.0 + (k - 1), 1.15, Size));
      }
      gpu.window->Render();
    }
    ASSERT_EQ(gpu.mapper->GetFrame(), 3);
    ExpectSamePicture(gpu.Grab(), cpuDrawn, sim);
  }
}

TEST(SurfaceIBFVMapper, Baselines)
{
  vtkSmartPointer<vtkPolyData> field = SphereField();
  Scene scene(field);
  // The mapper lit and coloured, as tfd render draws surfaces.
  scene.actor->GetProperty()->LightingOn();
  scene.actor->GetProperty()->SetColor(0.95, 0.8, 0.55);
  scene.actor->GetProperty()->SetAmbient(0.35);
  scene.actor->GetProperty()->SetDiffuse(0.7);
  scene.renderer->SetBackground(0.2, 0.2, 0.2);
  if (!Supported(scene))
  {
    GTEST_SKIP() << "this OpenGL context cannot render into floating point textures";
  }
  scene.window->Render();
  tfdtest::ExpectBaseline("SurfaceIBFVMapper", [&](vtkTesting* t, std::ostream& log) {
    t->SetRenderWindow(scene.window);
    return t->RegressionTest(10.0, log);
  });
  // The CPU path's picture of the same view.
  tfd::IBFVSurface surface;
  ASSERT_EQ(tfdIBFVSurfaceOf(field, field->GetPointData()->GetTensors(), false, surface), "");
  tfd::IBFVSurfaceSimulation sim(tfd::IBFVParameters(), surface);
  const std::vector<double> grey = CpuPicture(sim, scene, tfd::IBFVParameters().warmUpFrames + 1);
  vtkNew<vtkImageData> image;
  image->SetDimensions(Size, Size, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3); // vtkTesting compares RGB
  auto* bytes = static_cast<unsigned char*>(image->GetScalarPointer());
  for (std::size_t p = 0; p < grey.size(); ++p)
  {
    bytes[3 * p] = bytes[3 * p + 1] = bytes[3 * p + 2] = static_cast<unsigned char>(grey[p]);
  }
  vtkNew<vtkTrivialProducer> producer;
  producer->SetOutput(image);
  tfdtest::ExpectBaseline("SurfaceIBFVCpu", [&](vtkTesting* t, std::ostream& log) {
    return t->RegressionTest(producer, 10.0, log);
  });
}

TEST(SurfaceIBFVMapper, BadInputDrawsNothing)
{
  // No tensors; then a non-manifold surface (three triangles on one edge).
  vtkSmartPointer<vtkPolyData> field = SphereField();
  vtkNew<vtkPolyData> bare;
  bare->SetPoints(field->GetPoints());
  bare->SetPolys(field->GetPolys());
  Scene scene(bare);
  vtkNew<tfdtest::ErrorObserver> errors;
  scene.mapper->AddObserver(vtkCommand::ErrorEvent, errors);
  if (!Supported(scene))
  {
    GTEST_SKIP() << "this OpenGL context cannot render into floating point textures";
  }
  EXPECT_NE(errors->Errors.find("no point tensors"), std::string::npos) << errors->Errors;
  EXPECT_EQ(scene.mapper->GetFrame(), -1);

  vtkNew<vtkPolyData> fin;
  vtkNew<vtkPoints> points;
  for (const auto& p : { std::array<double, 3>{ 0, 0, 0 }, { 1, 0, 0 }, { 0, 1, 0.5 },
         { 0, -1, 0.5 }, { 0.5, 0.5, -1 } })
  {
    points->InsertNextPoint(p.data());
  }
  vtkNew<vtkCellArray> cells;
  for (const auto& t : { std::array<vtkIdType, 3>{ 0, 1, 2 }, { 1, 0, 3 }, { 0, 1, 4 } })
  {
    cells->InsertNextCell(3, t.data());
  }
  fin->SetPoints(points);
  fin->SetPolys(cells);
  vtkNew<vtkDoubleArray> tensors;
  tensors->SetNumberOfComponents(9);
  tensors->SetNumberOfTuples(5);
  tensors->Fill(0.0);
  fin->GetPointData()->SetTensors(tensors);
  errors->Errors.clear();
  scene.mapper->SetInputData(fin);
  scene.window->Render();
  EXPECT_FALSE(errors->Errors.empty());
  EXPECT_EQ(scene.mapper->GetFrame(), -1);
}
