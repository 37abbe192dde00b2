// IBFV: frames per second of the CPU path at 512^2 (and 1024^2), against a straightforward IBFV
// loop on the same field in the same run. Run with run.sh.
//
// - ours: one animation frame of tfdIBFVImage (Frame + 1, Update: one advection step of both
//   images and the blend into an 8-bit picture), the field and parameters unchanged, as an
//   animation asks for it. The counter fps is frames per second.
// - loop: the textbook loop, one thread, double precision: each step finds every pixel's
//   eigenvector afresh from the interpolated deviator (atan2, cos, sin), resolves both signs,
//   samples both images bilinearly, blends in the noise, and composes the picture.
#include "tfdDesign.h"
#include "tfdDesignField.h"
#include "tfdIBFVImage.h"

#include "RatioReporter.h"

#include "IBFV.h"

#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkSmartPointer.h"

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

BENCHMARK(BM_Ours)->Name("IBFVFrame/ours")->Arg(512)->Arg(1024)->ArgName("size")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_Loop)->Name("IBFVFrame/loop")->Arg(512)->Arg(1024)->ArgName("size")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
