// IBFV on surfaces: frames per second of tfdIBFVMapper drawing CGAL's bunny (bunny00.off) with its
// curvature tensor field in an 800 x 800 offscreen window, against the same mesh drawn with a
// plain static texture (the peer) in the same window and run. Run with run.sh (the mapper needs
// an X display: run.sh starts the programs under xvfb-run when there is none).
//
// - SurfaceIBFV/ours: the lit bunny with tfdIBFVMapper, a still view: one render per iteration,
//   which advances the animation one frame (one advection step of both images in screen space and
//   the shaded mesh times the picture); the render is waited for.
// - SurfaceIBFV/turning: the same while the camera turns by 1 degree per frame, so every frame
//   also projects the field at the vertices (CPU), uploads it and runs the direction pass.
// - SurfaceIBFV/textured: the same lit mesh with vtkPolyDataMapper and an 800 x 800 static
//   texture (spherical texture coordinates): what showing a textured bunny costs at all.
#include "tfdCurvatureTensor.h"
#include "tfdIBFVMapper.h"
#include "tfdOFFReader.h"

#include "RatioReporter.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkFloatArray.h"
#include "vtkPointData.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTexture.h"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>

namespace
{
constexpr int Side = 800;

vtkPolyData* Bunny()
{
  static vtkSmartPointer<vtkPolyData> field;
  if (!field)
  {
    vtkNew<tfdOFFReader> reader;
    reader->SetFileName(TFD_BENCH_BUNNY);
    vtkNew<tfdCurvatureTensor> curvature;
    curvature->SetInputConnection(reader->GetOutputPort());
    curvature->Update();
    field = vtkPolyData::SafeDownCast(curvature->GetOutput());
  }
  return field;
}

struct Window
{
  vtkNew<vtkRenderWindow> window;
  vtkNew<vtkRenderer> renderer;
  Window()
  {
    this->window->SetOffScreenRendering(1);
    this->window->SetMultiSamples(0);
    this->window->SetSize(Side, Side);
    this->window->AddRenderer(this->renderer);
  }
  void Run(benchmark::State& state, vtkActor* actor, double turn)
  {
    this->renderer->RemoveAllViewProps();
    this->renderer->AddActor(actor);
    vtkCamera* c = this->renderer->GetActiveCamera();
    c->SetPosition(0.0, 0.0, 1.0);
    c->SetFocalPoint(0.0, 0.0, 0.0);
    c->SetViewUp(0.0, 1.0, 0.0);
    this->renderer->ResetCamera();
    this->window->Render(); // set-up (and the mapper's warm-up) outside the timing
    this->window->WaitForCompletion();
    for (auto _ : state)
    {
      c->Azimuth(turn);
      this->window->Render();
      this->window->WaitForCompletion();
    }
    state.counters["fps"] = benchmark::Counter(
      static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  }
};

Window& TheWindow()
{
  static Window w;
  return w;
}

void Lit(vtkActor* actor)
{
  actor->GetProperty()->SetColor(0.95, 0.8, 0.55);
  actor->GetProperty()->SetAmbient(0.35);
  actor->GetProperty()->SetDiffuse(0.7);
}

void RunOurs(benchmark::State& state, double turn)
{
  vtkNew<tfdIBFVMapper> mapper;
  mapper->SetInputData(Bunny());
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  Lit(actor);
  TheWindow().window->Render();
  if (!tfdIBFVMapper::IsSupported(TheWindow().window))
  {
    state.SkipWithError("this OpenGL context cannot run tfdIBFVMapper");
    return;
  }
  TheWindow().Run(state, actor, turn);
}

void BM_Ours(benchmark::State& state)
{
  RunOurs(state, 0.0);
}

void BM_Turning(benchmark::State& state)
{
  RunOurs(state, 1.0);
}

void BM_Textured(benchmark::State& state)
{
  vtkNew<vtkImageData> image;
  image->SetDimensions(Side, Side, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* rgb = static_cast<unsigned char*>(image->GetScalarPointer());
  for (vtkIdType k = 0; k < 3 * static_cast<vtkIdType>(Side) * Side; ++k)
  {
    rgb[k] = static_cast<unsigned char>((k * 2654435761u) >> 24);
  }
  vtkNew<vtkTexture> texture;
  texture->SetInputData(image);
  texture->InterpolateOn();
  // Spherical texture coordinates about the bounding box's centre.
  vtkNew<vtkPolyData> mesh;
  mesh->ShallowCopy(Bunny());
  double c[3];
  mesh->GetCenter(c);
  vtkNew<vtkFloatArray> tcoords;
  tcoords->SetNumberOfComponents(2);
  tcoords->SetNumberOfTuples(mesh->GetNumberOfPoints());
  for (vtkIdType p = 0; p < mesh->GetNumberOfPoints(); ++p)
  {
    double x[3];
    mesh->GetPoint(p, x);
    const double dx = x[0] - c[0], dy = x[1] - c[1], dz = x[2] - c[2];
    tcoords->SetTuple2(p, 0.5 + std::atan2(dy, dx) / (2.0 * 3.14159265358979),
      std::acos(dz / std::max(std::sqrt(dx * dx + dy * dy + dz * dz), 1e-12)) / 3.14159265358979);
  }
  mesh->GetPointData()->SetTCoords(tcoords);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(mesh);
  mapper->ScalarVisibilityOff();
  vtkNew<vtkActor> actor;
  actor->SetMapper(mapper);
  actor->SetTexture(texture);
  Lit(actor);
  TheWindow().Run(state, actor, 0.0);
}
} // namespace

BENCHMARK(BM_Ours)->Name("SurfaceIBFV/ours/bunny")->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()->MinTime(2.0);
BENCHMARK(BM_Turning)->Name("SurfaceIBFV/turning/bunny")->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()->MinTime(2.0);
BENCHMARK(BM_Textured)->Name("SurfaceIBFV/textured/bunny")->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()->MinTime(2.0);

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
