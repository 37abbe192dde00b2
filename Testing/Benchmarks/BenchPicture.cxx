// Pictures of fields with many degenerate points: tfd render's picture (RenderFieldPicture,
// the GPU texture as tfd render draws it by default) of a 400 x 300 field of smoothed noise
// tensors with 5,825 degenerate points, 900 x 675 pixels, written to a PNG.
//
// - ours: the whole picture with its 5,825 point markers (3-pixel dots), key and colour bar.
// - texture: the same picture without the points (--no-points): what the markers add.
// The topology is computed once, outside the timing (tfd topology's benchmark times it).
#include "FieldJob.h"
#include "Picture.h"

#include "RatioReporter.h"

#include "tfdTensorArrays.h"

#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <vector>

namespace
{

// Two independent noise images blurred by a Gaussian of one cell, as the deviator (u, v).
vtkSmartPointer<vtkImageData> NoiseField(int nx, int ny)
{
  std::mt19937 rng(5);
  std::normal_distribution<double> normal;
  std::vector<double> kernel;
  for (int k = -3; k <= 3; ++k)
  {
    kernel.push_back(std::exp(-0.5 * k * k));
  }
  const auto blur = [&](std::vector<double> a) {
    std::vector<double> b(a.size(), 0.0);
    for (int pass = 0; pass < 2; ++pass)
    {
      for (int j = 0; j < ny; ++j)
      {
        for (int i = 0; i < nx; ++i)
        {
          double s = 0.0;
          for (int k = -3; k <= 3; ++k)
          {
            const int x = pass == 0 ? (i + k + nx) % nx : i, y = pass == 0 ? j : (j + k + ny) % ny;
            s += kernel[k + 3] * a[static_cast<std::size_t>(y) * nx + x];
          }
          b[static_cast<std::size_t>(j) * nx + i] = s;
        }
      }
      std::swap(a, b);
    }
    return a;
  };
  std::vector<double> u(static_cast<std::size_t>(nx) * ny), v(u.size());
  for (std::size_t k = 0; k < u.size(); ++k)
  {
    u[k] = normal(rng);
    v[k] = normal(rng);
  }
  u = blur(u);
  v = blur(v);
  auto field = vtkSmartPointer<vtkImageData>::New();
  field->SetDimensions(nx, ny, 1);
  field->SetSpacing(1.0 / (nx - 1), 1.0 / (nx - 1), 1.0);
  vtkNew<vtkDoubleArray> tensors;
  tensors->SetName("Tensors");
  tensors->SetNumberOfComponents(9);
  tensors->SetNumberOfTuples(static_cast<vtkIdType>(u.size()));
  for (std::size_t k = 0; k < u.size(); ++k)
  {
    const double t[9] = { u[k], v[k], 0.0, v[k], -u[k], 0.0, 0.0, 0.0, 0.0 };
    tensors->SetTuple(static_cast<vtkIdType>(k), t);
  }
  field->GetPointData()->SetTensors(tensors);
  return field;
}

struct Scene
{
  vtkSmartPointer<vtkImageData> field = NoiseField(400, 300);
  tfdcli::FieldTopology topology = tfdcli::ComputeTopology(field, true, false);
  std::string png = (std::filesystem::temp_directory_path() / "tfd-bench-picture.png").string();
};

Scene& TheScene()
{
  static Scene scene;
  return scene;
}

void Picture(benchmark::State& state, bool points)
{
  Scene& scene = TheScene();
  tfdcli::PictureOptions options;
  options.gpuTexture = true;
  options.degeneratePoints = scene.topology.points;
  options.showPoints = points;
  for (auto _ : state)
  {
    tfdcli::RenderFieldPicture(scene.field, nullptr, scene.png, options);
  }
  state.counters["points"] = static_cast<double>(scene.topology.points->GetNumberOfPoints());
  std::filesystem::remove(scene.png);
}

void PictureOurs(benchmark::State& state)
{
  Picture(state, true);
}

void PictureTexture(benchmark::State& state)
{
  Picture(state, false);
}

} // namespace

BENCHMARK(PictureOurs)->Name("Picture/ours/noise400x300")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(PictureTexture)->Name("Picture/texture/noise400x300")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
