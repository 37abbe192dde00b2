// IBFV: frames per second of the OpenGL mapper and of the CPU path at 512^2 and 1024^2, each
// against a peer in the same run. Run with run.sh (the mapper needs an X display: run.sh starts
// the programs under xvfb-run when there is none).
//
// - Mapper/ours: a 512^2 (1024^2) offscreen vtkRenderWindow showing the field's surface with
//   tfdIBFVMapper (texture of the window's size), one render per iteration, which advances the
//   animation one frame (one advection step of both images and the textured draw); the render
//   is waited for. Mapper/textured: the same window showing a plain textured square of the same
//   size (vtkTexture on a vtkPlaneSource), what any picture costs to show. Their CPU column is
//   the process's CPU time (llvmpipe's rasterizer threads included), which other jobs on the
//   machine disturb less than the wall time.
//
// - ours: one animation frame of tfdIBFVImage (Frame + 1, Update: one advection step of both
//   images and the blend into an 8-bit picture), the field and parameters unchanged, as an
//   animation asks for it. The counter fps is frames per second.
// - loop: the textbook loop, one thread, double precision: each step finds every pixel's
//   eigenvector afresh from the interpolated deviator (atan2, cos, sin), resolves both signs,
//   samples both images bilinearly, blends in the noise, and composes the picture.
//   (IBFVFrame is the CPU path: tfdIBFVImage.)
#include "tfdDesign.h"
#include "tfdDesignField.h"
#include "tfdIBFVImage.h"

#include "RatioReporter.h"

#include "IBFV.h"

#include "tfdIBFVMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkDataArray.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPlaneSource.h"
#include "vtkPointData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSmartPointer.h"
#include "vtkTexture.h"
#include "vtkTriangleFilter.h"
#include "vtkUnsignedCharArray.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace
{

vtkSmartPointer<vtkImageData> Field()
{
  static vtkSmartPointer<vtkImageData> field;
  if (!field)
  {
    vtkNew<tfdDesign> design;
    design->SetBounds(-1.0, 1.0, -1.0, 1.0);
    design->SetResolution(101, 101);
    design->SetDecay(1.0);
    design->AddElement("wedge", -0.4, 0.1);
    design->AddElement("trisector", 0.45, -0.1);
    design->AddElement("center", 0.0, 0.6);
    vtkNew<tfdDesignField> sample;
    sample->SetDesign(design);
    sample->Update();
    field = vtkImageData::SafeDownCast(sample->GetOutput());
  }
  return field;
}

// One window for both mapper benchmarks, the field's square filling it.
struct Window
{
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  Window()
  {
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(0);
    this->window->AddRenderer(this->renderer);
    vtkCamera* c = this->renderer->GetActiveCamera();
    c->ParallelProjectionOn();
    c->SetFocalPoint(0.0, 0.0, 0.0);
    c->SetPosition(0.0, 0.0, 10.0);
    c->SetParallelScale(1.0);
  }
  double Run(benchmark::State& state, vtkActor* actor)
  {
    const int n = static_cast<int>(state.range(0));
    this->window->SetSize(n, n);
    this->renderer->RemoveAllViewProps();
    this->renderer->AddActor(actor);
    this->renderer->ResetCameraClippingRange();
    this->window->Render(); // set-up (and the mapper's warm-up) outside the timing
    this->window->WaitForCompletion();
    for (auto _ : state)
    {
      this->window->Render();
      this->window->WaitForCompletion();
    }
    state.counters["fps"] = benchmark::Counter(
      static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
    return 0.0;
  }
};

Window& TheWindow()
{
  static Window w;
  return w;
}

void BM_MapperOurs(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  vtkNew<vtkDataSetSurfaceFilter> surface;
  surface->SetInputData(Field());
  vtkNew<vtkTriangleFilter> triangles;
  triangles->SetInputConnection(surface->GetOutputPort());
  triangles->Update();
  vtkNew<tfdIBFVMapper> mapper;
  mapper->SetInputData(triangles->GetOutput());
  mapper->ScalarVisibilityOff();
  mapper->SetSize(n, n);
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  TheWindow().window->Render();
  if (!tfdIBFVMapper::IsSupported(TheWindow().window))
  {
    state.SkipWithError("this OpenGL context cannot run tfdIBFVMapper");
    return;
  }
  TheWindow().Run(state, actor);
}

void BM_MapperTextured(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  vtkNew<vtkImageData> image;
  image->SetDimensions(n, n, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* rgb = static_cast<unsigned char*>(image->GetScalarPointer());
  for (vtkIdType k = 0; k < 3 * static_cast<vtkIdType>(n) * n; ++k)
  {
    rgb[k] = static_cast<unsigned char>((k * 2654435761u) >> 24);
  }
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  texture->InterpolateOn();
  vtkNew<vtkPlaneSource> plane;
  plane->SetOrigin(-1.0, -1.0, 0.0);
  plane->SetPoint1(1.0, -1.0, 0.0);
  plane->SetPoint2(-1.0, 1.0, 0.0);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(plane->GetOutputPort());
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetTexture(texture);
  actor->GetProperty()->LightingOff();
  TheWindow().Run(state, actor);
}

void BM_Ours(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  vtkNew<tfdIBFVImage> ibfv;
  ibfv->SetInputData(Field());
  ibfv->SetSize(n, n);
  ibfv->Update(); // the warm-up, outside the timing
  int frame = 0;
  for (auto _ : state)
  {
    ibfv->SetFrame(++frame);
    ibfv->Update();
    benchmark::DoNotOptimize(ibfv->GetOutput()->GetScalarPointer());
  }
  state.counters["fps"] = benchmark::Counter(
    static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_Loop(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  vtkImageData* field = Field();
  tfd::Grid grid;
  grid.origin[0] = grid.origin[1] = -1.0;
  grid.spacing[0] = grid.spacing[1] = 0.02;
  grid.size[0] = grid.size[1] = 101;
  const tfd::TriangleMesh mesh = tfd::TriangleMesh::FromGrid(grid);
  std::vector<double> u(101 * 101), v(101 * 101);
  vtkDataArray* t = field->GetPointData()->GetTensors();
  for (vtkIdType p = 0; p < 101 * 101; ++p)
  {
    u[p] = 0.5 * (t->GetComponent(p, 0) - t->GetComponent(p, 4));
    v[p] = t->GetComponent(p, 1);
  }
  // Deviators at the pixel centres (what a texture lookup would give the loop).
  std::vector<double> wu(static_cast<std::size_t>(n) * n), wv(wu.size());
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      tfd::TriangleMesh::Id hint = -1;
      tfd::DeviatorAt(mesh, u.data(), v.data(), -1.0 + (i + 0.5) * 2.0 / n,
        -1.0 + (j + 0.5) * 2.0 / n, hint, wu[j * n + i], wv[j * n + i]);
    }
  }
  const tfd::IBFVParameters p;
  const std::vector<float> noise = tfd::MakeIBFVNoise(p.noiseResolution, p.numberOfPatterns, 1);
  std::vector<double> images[2], next[2];
  for (int f = 0; f < 2; ++f)
  {
    images[f].assign(wu.size(), 0.5);
    next[f].assign(wu.size(), 0.5);
  }
  std::vector<unsigned char> picture(wu.size());
  const auto sample = [n](const std::vector<double>& image, double x, double y) {
    x = std::clamp(x, 0.0, n - 1.001);
    y = std::clamp(y, 0.0, n - 1.001);
    const int i = static_cast<int>(x), j = static_cast<int>(y);
    const double fx = x - i, fy = y - j;
    const double* c = image.data() + static_cast<std::size_t>(j) * n + i;
    return (1 - fy) * ((1 - fx) * c[0] + fx * c[1]) + fy * ((1 - fx) * c[n] + fx * c[n + 1]);
  };
  long long step = 0;
  for (auto _ : state)
  {
    const int r = p.noiseResolution;
    const float* pattern = noise.data() + (++step % p.numberOfPatterns) * r * r;
    for (int j = 0; j < n; ++j)
    {
      for (int i = 0; i < n; ++i)
      {
        const std::size_t k = static_cast<std::size_t>(j) * n + i;
        const double half = 0.5 * std::atan2(wv[k], wu[k]);
        const double ex = std::cos(half), ey = std::sin(half);
        const double injected =
          p.blendAlpha * pattern[((j / p.noiseCellSize) % r) * r + (i / p.noiseCellSize) % r];
        const double sx = ex < 0 ? -1.0 : 1.0, sy = ey < 0 ? -1.0 : 1.0;
        next[0][k] = (1 - p.blendAlpha) *
            sample(images[0], i - p.advectionStep * sx * ex, j - p.advectionStep * sx * ey) +
          injected;
        next[1][k] = (1 - p.blendAlpha) *
            sample(images[1], i - p.advectionStep * sy * ex, j - p.advectionStep * sy * ey) +
          injected;
      }
    }
    std::swap(images[0], next[0]);
    std::swap(images[1], next[1]);
    for (std::size_t k = 0; k < picture.size(); ++k)
    {
      const double half = 0.5 * std::atan2(wv[k], wu[k]);
      const double c2 = std::cos(half) * std::cos(half);
      const double value = 0.5 + p.contrast * (images[0][k] * c2 + images[1][k] * (1 - c2) - 0.5);
      picture[k] = static_cast<unsigned char>(std::clamp(value, 0.0, 1.0) * 255.0 + 0.5);
    }
    benchmark::DoNotOptimize(picture.data());
  }
  state.counters["fps"] = benchmark::Counter(
    static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

} // namespace

BENCHMARK(BM_MapperOurs)->Name("Mapper/ours")->Arg(512)->Arg(1024)->ArgName("size")->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()->MinTime(2.0);
BENCHMARK(BM_MapperTextured)->Name("Mapper/textured")->Arg(512)->Arg(1024)->ArgName("size")->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()->MinTime(2.0);
BENCHMARK(BM_Ours)->Name("IBFVFrame/ours")->Arg(512)->Arg(1024)->ArgName("size")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_Loop)->Name("IBFVFrame/loop")->Arg(512)->Arg(1024)->ArgName("size")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
