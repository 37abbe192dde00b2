// Field evaluation: tfd's grid sampler against an Eigen array-expression evaluation of the same
// sum and against numpy, on the same designs, in the same run. Run with run.sh beside this file.
//
// Designs: K elements cycling through wedge, trisector, node, center, saddle and regular, at
// random centers in [-1, 1]^2 with random rotations and scales, decay 4, no cut-off (the
// exact sum). Grids: N x N points over [-1, 1]^2.
#include "BasisField.h"
#include "Design.h"
#include "RatioReporter.h"

#include "tfdDesign.h"
#include "tfdDesignField.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"
#include "vtkSMPTools.h"

#include <Eigen/Core>
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#include <stdexcept>

#include <unistd.h>

namespace
{

tfd::Design BenchDesign(int count)
{
  std::mt19937 rng(20240 + count);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const tfd::ElementType cycle[] = { tfd::ElementType::Wedge, tfd::ElementType::Trisector,
    tfd::ElementType::Node, tfd::ElementType::Center, tfd::ElementType::Saddle,
    tfd::ElementType::Regular };
  tfd::Design d;
  d.decay = 4.0;
  d.domain.bounds = { -1.0, 1.0, -1.0, 1.0 };
  for (int k = 0; k < count; ++k)
  {
    tfd::DesignElement e;
    e.type = cycle[k % 6];
    e.center = { unit(rng), unit(rng) };
    e.rotation = 3.0 * unit(rng);
    e.scale = 1.0 + 0.5 * unit(rng);
    e.direction = { unit(rng), 1.5 + unit(rng) };
    d.elements.push_back(e);
  }
  return d;
}

tfd::Grid BenchGrid(int n)
{
  tfd::Domain domain;
  domain.bounds = { -1.0, 1.0, -1.0, 1.0 };
  domain.resolution = { n, n };
  return tfd::DomainGrid(domain);
}

double Checksum(const std::vector<double>& u, const std::vector<double>& v)
{
  double s = 0.0;
  for (std::size_t k = 0; k < u.size(); ++k)
  {
    s += u[k] + 0.5 * v[k];
  }
  return s;
}

// --- ours ---------------------------------------------------------------------------------

void Ours(benchmark::State& state, bool parallel)
{
  const int n = static_cast<int>(state.range(0));
  const tfd::Design design = BenchDesign(static_cast<int>(state.range(1)));
  const tfd::Grid grid = BenchGrid(n);
  std::vector<double> u(static_cast<std::size_t>(n) * n), v(u.size());
  for (auto _ : state)
  {
    const tfd::BasisField field(design);
    const tfd::GridSampler sampler(field, grid);
    if (parallel)
    {
      vtkSMPTools::For(0, n, [&](int j0, int j1) { sampler.EvaluateRows(j0, j1, u.data(), v.data()); });
    }
    else
    {
      sampler.EvaluateRows(0, n, u.data(), v.data());
    }
    benchmark::DoNotOptimize(u.data());
    benchmark::ClobberMemory();
  }
  state.counters["points*elements/s"] = benchmark::Counter(
    static_cast<double>(n) * n * state.range(1), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_Ours(benchmark::State& state)
{
  Ours(state, true);
}
void BM_OursSerial(benchmark::State& state)
{
  Ours(state, false);
}

// --- Eigen array expressions: the same sum, one whole-grid expression per element -----------

// Buffers are allocated once and every step is a noalias'd array expression, so the peer pays
// for arithmetic and memory traffic, not for allocating temporaries.
struct EigenBuffers
{
  Eigen::ArrayXd zx, zy, g, re, im;
  explicit EigenBuffers(Eigen::Index n)
    : zx(n)
    , zy(n)
    , g(n)
    , re(n)
    , im(n)
  {
  }
};

void EigenSum(const tfd::Design& design, EigenBuffers& b, Eigen::ArrayXd& U, Eigen::ArrayXd& V,
  const Eigen::ArrayXd& X, const Eigen::ArrayXd& Y)
{
  const tfd::BasisField field(design);
  U.setZero();
  V.setZero();
  for (const tfd::BasisTerm& t : field.Terms())
  {
    b.zx = X - t.x0;
    b.zy = Y - t.y0;
    b.g = (-t.decay * (b.zx.square() + b.zy.square())).exp();
    if (t.order == 0)
    {
      U += b.g * t.pr;
      V += b.g * t.pi;
    }
    else if (t.order == 1)
    {
      U += b.g * (t.pr * b.zx + t.qr * b.zy);
      V += b.g * (t.pi * b.zx + t.qi * b.zy);
    }
    else
    {
      b.re = b.zx.square() - b.zy.square();
      b.im = 2.0 * b.zx * b.zy;
      U += b.g * (t.pr * b.re + t.qr * b.im);
      V += b.g * (t.pi * b.re + t.qi * b.im);
    }
  }
}

void GridCoordinates(const tfd::Grid& grid, Eigen::ArrayXd& X, Eigen::ArrayXd& Y)
{
  const int nx = grid.size[0], ny = grid.size[1];
  X.resize(static_cast<Eigen::Index>(nx) * ny);
  Y.resize(X.size());
  for (int j = 0; j < ny; ++j)
  {
    for (int i = 0; i < nx; ++i)
    {
      X[static_cast<Eigen::Index>(j) * nx + i] = grid.origin[0] + i * grid.spacing[0];
      Y[static_cast<Eigen::Index>(j) * nx + i] = grid.origin[1] + j * grid.spacing[1];
    }
  }
}

void BM_EigenArray(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const tfd::Design design = BenchDesign(static_cast<int>(state.range(1)));
  const tfd::Grid grid = BenchGrid(n);
  Eigen::ArrayXd X, Y, U(static_cast<Eigen::Index>(n) * n), V(U.size());
  GridCoordinates(grid, X, Y);
  EigenBuffers buffers(U.size());

  // Same input, same output: compare once with ours before timing.
  std::vector<double> u(U.size()), v(U.size());
  tfd::BasisField(design).EvaluateGrid(grid, u.data(), v.data());
  EigenSum(design, buffers, U, V, X, Y);
  double worst = 0.0;
  for (Eigen::Index k = 0; k < U.size(); ++k)
  {
    worst = std::max({ worst, std::abs(U[k] - u[k]), std::abs(V[k] - v[k]) });
  }
  if (worst > 1e-9)
  {
    state.SkipWithError("Eigen and tfd disagree");
    return;
  }
  for (auto _ : state)
  {
    EigenSum(design, buffers, U, V, X, Y);
    benchmark::DoNotOptimize(U.data());
    benchmark::ClobberMemory();
  }
}

// --- numpy, the Python user's way: a script times it, we report its time ---------------------

void BM_Numpy(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const tfd::Design design = BenchDesign(static_cast<int>(state.range(1)));
  const tfd::Grid grid = BenchGrid(n);
  const tfd::BasisField field(design);
  char name[] = "/tmp/tfd-bench-terms-XXXXXX";
  const int fd = ::mkstemp(name);
  if (fd < 0)
  {
    state.SkipWithError("cannot create a temporary file");
    return;
  }
  ::close(fd);
  {
    std::ofstream out(name);
    out.precision(17);
    out << n << " " << grid.origin[0] << " " << grid.spacing[0] << "\n";
    for (const tfd::BasisTerm& t : field.Terms())
    {
      out << t.x0 << " " << t.y0 << " " << t.decay << " " << t.order << " " << t.pr << " "
          << t.pi << " " << t.qr << " " << t.qi << "\n";
    }
  }
  const std::string command = std::string(TFD_PYTHON) + " " + TFD_NUMPY_PEER + " " + name;
  FILE* pipe = ::popen(command.c_str(), "r");
  double seconds = -1.0, checksum = 0.0;
  if (pipe)
  {
    if (std::fscanf(pipe, "%lf %lf", &seconds, &checksum) != 2)
    {
      seconds = -1.0;
    }
    ::pclose(pipe);
  }
  std::remove(name);
  std::vector<double> u(static_cast<std::size_t>(n) * n), v(u.size());
  field.EvaluateGrid(grid, u.data(), v.data());
  const double ours = Checksum(u, v);
  if (seconds <= 0.0 || std::abs(checksum - ours) > 1e-8 * (1.0 + std::abs(ours)))
  {
    state.SkipWithError("numpy peer failed or disagrees with tfd");
    return;
  }
  for (auto _ : state)
  {
    state.SetIterationTime(seconds);
  }
}

// --- the whole filter: sampling plus the Tensors / eigenvector / anisotropy arrays -------------

vtkSmartPointer<tfdDesign> FilterDesign(const benchmark::State& state)
{
  auto design = vtkSmartPointer<tfdDesign>::New();
  tfd::Design d = BenchDesign(static_cast<int>(state.range(1)));
  const int n = static_cast<int>(state.range(0));
  d.domain.resolution = { n, n };
  design->SetDesign(d);
  return design;
}

void BM_Filter(benchmark::State& state)
{
  vtkSmartPointer<tfdDesign> design = FilterDesign(state);
  vtkNew<tfdDesignField> filter;
  filter->SetDesign(design);
  for (auto _ : state)
  {
    design->Modified();
    filter->Update();
    benchmark::DoNotOptimize(filter->GetOutput());
  }
}

// A first execution: a new filter each time, so the output memory is fresh.
void BM_FilterFirst(benchmark::State& state)
{
  vtkSmartPointer<tfdDesign> design = FilterDesign(state);
  for (auto _ : state)
  {
    vtkNew<tfdDesignField> filter;
    filter->SetDesign(design);
    filter->Update();
    benchmark::DoNotOptimize(filter->GetOutput());
  }
}

// --- the same designs combined exact (isolation factors) beside the plain sum, one thread ------

void Combined(benchmark::State& state, tfd::Combination combine)
{
  const int n = static_cast<int>(state.range(0));
  tfd::Design design = BenchDesign(static_cast<int>(state.range(1)));
  design.combine = combine;
  const tfd::Grid grid = BenchGrid(n);
  std::vector<double> u(static_cast<std::size_t>(n) * n), v(u.size());
  for (auto _ : state)
  {
    const tfd::BasisField field(design);
    tfd::GridSampler(field, grid).EvaluateRows(0, n, u.data(), v.data());
    benchmark::DoNotOptimize(u.data());
    benchmark::ClobberMemory();
  }
}

void BM_Exact(benchmark::State& state)
{
  Combined(state, tfd::Combination::Exact);
}
void BM_PlainSum(benchmark::State& state)
{
  Combined(state, tfd::Combination::Sum);
}

void Sizes(benchmark::internal::Benchmark* b)
{
  for (int n : { 512, 1024 })
  {
    for (int k : { 16, 64, 256 })
    {
      b->Args({ n, k });
    }
  }
  b->ArgNames({ "grid", "elements" })->Unit(benchmark::kMillisecond);
}

} // namespace

BENCHMARK(BM_Ours)->Name("FieldEvaluation/ours")->Apply(Sizes)->UseRealTime()->MinTime(0.5);
BENCHMARK(BM_OursSerial)->Name("FieldEvaluation/ours_1thread")->Apply(Sizes)->MinTime(0.5);
BENCHMARK(BM_EigenArray)->Name("FieldEvaluation/eigen_array")->Apply(Sizes)->MinTime(0.5);
BENCHMARK(BM_Filter)->Name("DesignFieldFilter/ours")->Apply(Sizes)->UseRealTime()->MinTime(0.5);
BENCHMARK(BM_FilterFirst)->Name("DesignFieldFilter/ours_first_run")->Apply(Sizes)->UseRealTime()->MinTime(0.5);
BENCHMARK(BM_Numpy)->Name("FieldEvaluation/numpy")->Apply(Sizes)->UseManualTime()->Iterations(1);
BENCHMARK(BM_Exact)->Name("ExactCombination/ours")->Apply(Sizes)->MinTime(0.5);
BENCHMARK(BM_PlainSum)->Name("ExactCombination/plain_sum")->Apply(Sizes)->MinTime(0.5);

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
