// Editing: tfd's pair cancellation and region smoothing against the baseline the editing issue
// names, Eigen's direct sparse solver (SimplicialLDLT) on the whole domain, on the same 512^2
// field in the same run. Run with run.sh.
//
// - Cancellation, with the default options: a smooth edit's core reaches at least half the
//   pair's distance (at most 40 edge lengths) and its fade band about as far again, so the
//   pair's distance sets the region. pair:56: a wedge and a trisector 56 cells apart (decay 30),
//   a region of about 11k vertices, the size. pair:180: the first design, a pair placed
//   105 cells apart that the sum of the elements puts 180 cells apart: the widest core and a
//   region of 48k vertices. Ours: tfd::CancelPair (region, phase and log-magnitude harmonic
//   fills, blend, check), the field restored between iterations outside the timing. Baseline:
//   the harmonic fill of both deviator components over the whole domain, the boundary fixed.
// - Cancellation on a surface: a wedge and a trisector designed 0.4 apart (about 22 edge lengths)
//   on the equator of a unit icosphere of 40962 vertices (level 6), over the projected constant
//   tensor 0.3 z z^T (a node at each pole). Ours: tfd::CancelSurfacePair (the geodesic polar
//   chart, the planar edit on it, the check on the surface's PL field), the mesh's transport and
//   polar-map table built once outside the timing, as an application keeps them. Peer: the planar
//   tfd::CancelPair on a 512^2 grid with the same pair as far apart in cells, with the same
//   least radius in edge lengths (the argument), which makes both change about 10k vertices.
// - Smoothing: a square region of about 100k vertices of the field with noise added. Ours:
//   tfd::SmoothRegion (harmonic fill of the isotropic part and both deviator components; on a
//   grid, multigrid conjugate gradients), warm (scratch memory reused) and first call (a fresh
//   thread, so fresh memory). Baseline: as above, three components.
#include "RatioReporter.h"

#include "BasisField.h"
#include "Region.h"
#include "RegionSmoothing.h"
#include "SurfaceDesign.h"
#include "SurfaceEditing.h"
#include "SurfaceShapes.h"
#include "TopologicalEditing.h"

#include <benchmark/benchmark.h>

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <random>
#include <thread>

namespace
{

struct Field
{
  tfd::Grid grid;
  tfd::TriangleMesh mesh;
  std::vector<double> mu, u, v;
};

// A 512^2 field of a wedge, a trisector and a regular element (its decay: unset, the design's).
Field MakeField(double decay, std::array<double, 2> wedgeAt, std::array<double, 2> trisectorAt,
  std::array<double, 2> regularAt, double magnitude, std::optional<double> regularDecay)
{
  Field f;
  tfd::Design d;
  d.decay = decay;
  tfd::DesignElement wedge, trisector, regular;
  wedge.type = tfd::ElementType::Wedge;
  wedge.center = wedgeAt;
  trisector.type = tfd::ElementType::Trisector;
  trisector.center = trisectorAt;
  regular.type = tfd::ElementType::Regular;
  regular.center = regularAt;
  regular.magnitude = magnitude;
  regular.decay = regularDecay;
  d.elements = { wedge, trisector, regular };
  tfd::Domain domain;
  domain.bounds = { -1.0, 1.0, -1.0, 1.0 };
  domain.resolution = { 512, 512 };
  f.grid = tfd::DomainGrid(domain);
  f.mesh = tfd::TriangleMesh::FromGrid(f.grid);
  f.u.resize(512 * 512);
  f.v.resize(f.u.size());
  f.mu.assign(f.u.size(), 1.0);
  tfd::BasisField(d).EvaluateGrid(f.grid, f.u.data(), f.v.data());
  return f;
}

const Field& Input()
{
  static const Field f = MakeField(3.0, { -0.2, 0.05 }, { 0.2, -0.05 }, { 0.0, 0.8 }, 0.3, {});
  return f;
}

// The baseline: harmonic fill of `fields` over every interior point of the grid, the outer ring
// fixed, with Eigen's SimplicialLDLT on the 5-point Laplacian (what the cotangent weights give on
// this grid).
void WholeDomainFill(const tfd::Grid& g, std::vector<std::vector<double>*> fields)
{
  const int nx = g.size[0], ny = g.size[1];
  auto index = [&](int i, int j) { return static_cast<Eigen::Index>((j - 1) * (nx - 2) + (i - 1)); };
  const Eigen::Index n = static_cast<Eigen::Index>(nx - 2) * (ny - 2);
  std::vector<Eigen::Triplet<double>> entries;
  entries.reserve(5 * n);
  for (int j = 1; j < ny - 1; ++j)
  {
    for (int i = 1; i < nx - 1; ++i)
    {
      entries.emplace_back(index(i, j), index(i, j), 4.0);
      const int di[4] = { -1, 1, 0, 0 }, dj[4] = { 0, 0, -1, 1 };
      for (int k = 0; k < 4; ++k)
      {
        const int a = i + di[k], b = j + dj[k];
        if (a > 0 && a < nx - 1 && b > 0 && b < ny - 1)
        {
          entries.emplace_back(index(i, j), index(a, b), -1.0);
        }
      }
    }
  }
  Eigen::SparseMatrix<double> A(n, n);
  A.setFromTriplets(entries.begin(), entries.end());
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> solver(A);
  for (std::vector<double>* f : fields)
  {
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    for (int j = 1; j < ny - 1; ++j)
    {
      for (int i = 1; i < nx - 1; ++i)
      {
        const int di[4] = { -1, 1, 0, 0 }, dj[4] = { 0, 0, -1, 1 };
        for (int k = 0; k < 4; ++k)
        {
          const int a = i + di[k], c = j + dj[k];
          if (a == 0 || a == nx - 1 || c == 0 || c == ny - 1)
          {
            b[index(i, j)] += (*f)[static_cast<std::size_t>(c) * nx + a];
          }
        }
      }
    }
    const Eigen::VectorXd x = solver.solve(b);
    for (int j = 1; j < ny - 1; ++j)
    {
      for (int i = 1; i < nx - 1; ++i)
      {
        (*f)[static_cast<std::size_t>(j) * nx + i] = x[index(i, j)];
      }
    }
  }
}

// Times tfd::CancelPair of the field's wedge and trisector, the field restored between
// iterations outside the timing.
void TimeCancellation(
  benchmark::State& state, const Field& in, const tfd::TopologicalEditOptions& options)
{
  const auto points = tfd::FindDegeneratePoints(in.mesh, in.u.data(), in.v.data());
  std::size_t a = points.size(), b = points.size();
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    if (points[k].type == tfd::DegenerateType::Wedge)
    {
      a = k;
    }
    else if (points[k].type == tfd::DegenerateType::Trisector)
    {
      b = k;
    }
  }
  if (a >= points.size() || b >= points.size())
  {
    state.SkipWithError("the benchmark field lacks its wedge-trisector pair");
    return;
  }
  std::vector<double> u = in.u, v = in.v;
  tfd::TopologicalEditResult result;
  for (auto _ : state)
  {
    result = tfd::CancelPair(in.mesh, u.data(), v.data(), points[a], points[b], points, options);
    state.PauseTiming();
    if (!result.why.empty())
    {
      state.SkipWithError(result.why.c_str());
      break;
    }
    u = in.u;
    v = in.v;
    state.ResumeTiming();
  }
  state.counters["region_triangles"] = static_cast<double>(result.regionTriangles);
  state.counters["region_vertices"] = static_cast<double>(result.regionTriangles) / 2.0;
  state.counters["changed_vertices"] = static_cast<double>(result.regionPoints);
}

// The pair 56 cells apart (see the top).
const Field& NearPairInput()
{
  static const Field f = MakeField(30.0, { -0.09, 0.02 }, { 0.09, -0.02 }, { 0.0, 0.7 }, 1.0, {});
  return f;
}

// range(0): 1 for the near pair, 0 for the first design's.
const Field& CancellationInput(const benchmark::State& state)
{
  return state.range(0) ? NearPairInput() : Input();
}

void BM_CancelOurs(benchmark::State& state)
{
  TimeCancellation(state, CancellationInput(state), {});
}

struct SurfaceInput
{
  tfd::SurfaceMesh mesh;
  std::unique_ptr<tfd::SurfaceTransport> transport;
  std::unique_ptr<tfd::PolarMapper> mapper;
  tfd::SurfaceField field;
  std::vector<tfd::SurfaceDegeneratePoint> points;
  int a = -1, b = -1;
};

const SurfaceInput& Surface()
{
  static SurfaceInput s;
  if (s.transport)
  {
    return s;
  }
  const tfd::TriangleSoup soup = tfd::Icosphere(6);
  s.mesh = tfd::SurfaceMesh::FromTriangles(soup.xyz, soup.triangles);
  s.transport = std::make_unique<tfd::SurfaceTransport>(s.mesh);
  s.mapper = std::make_unique<tfd::PolarMapper>(s.mesh);
  tfd::SurfaceField base;
  const double zz[9] = { 0, 0, 0, 0, 0, 0, 0, 0, 1 };
  for (tfd::SurfaceMesh::Id p = 0; p < s.mesh.NumberOfPoints(); ++p)
  {
    const std::complex<double> w = s.mesh.ToFrame(p, zz);
    base.u.push_back(0.3 * w.real());
    base.v.push_back(0.3 * w.imag());
  }
  tfd::SurfaceDesign design(s.mesh, 8.0);
  design.SetInput(base, 1.0);
  tfd::SurfaceElement wedge, trisector;
  wedge.pattern.type = tfd::ElementType::Wedge;
  wedge.center = { 1.0, 0.0, 0.0 };
  trisector.pattern.type = tfd::ElementType::Trisector;
  trisector.center = { std::cos(0.4), std::sin(0.4), 0.0 };
  design.SetElements({ wedge, trisector });
  s.field = design.Field();
  s.points = tfd::FindSurfaceDegeneratePoints(*s.transport, s.field);
  for (int k = 0; k < static_cast<int>(s.points.size()); ++k)
  {
    s.a = s.points[k].type == tfd::DegenerateType::Wedge ? k : s.a;
    s.b = s.points[k].type == tfd::DegenerateType::Trisector ? k : s.b;
  }
  return s;
}

// The planar peer's field: a wedge and a trisector with a constant background, as on the sphere,
// about as far apart in cells as the surface's in edge lengths.
const Field& PlanarPeerInput()
{
  static const Field f = MakeField(100.0, { -0.08, 0.0 }, { 0.08, 0.0 }, { 0.0, 0.0 }, 0.03, 0.0);
  return f;
}

void BM_CancelPlanarPeer(benchmark::State& state)
{
  const Field& in = PlanarPeerInput();
  tfd::TopologicalEditOptions options;
  options.minimumRadius = static_cast<double>(state.range(0)) * in.mesh.TypicalEdgeLength();
  TimeCancellation(state, in, options);
}

void BM_CancelSurface(benchmark::State& state)
{
  const SurfaceInput& in = Surface();
  if (in.a < 0 || in.b < 0 || in.points[in.a].index + in.points[in.b].index != 0.0)
  {
    state.SkipWithError("the benchmark surface field lacks its wedge-trisector pair");
    return;
  }
  tfd::TopologicalEditOptions options;
  options.minimumRadius = static_cast<double>(state.range(0)) * in.mesh.TypicalEdgeLength();
  tfd::SurfaceField field = in.field;
  tfd::SurfaceEditResult result;
  for (auto _ : state)
  {
    result = tfd::CancelSurfacePair(
      *in.transport, *in.mapper, field, in.points[in.a], in.points[in.b], in.points, options);
    state.PauseTiming();
    if (!result.why.empty())
    {
      state.SkipWithError(result.why.c_str());
      break;
    }
    field = in.field;
    state.ResumeTiming();
  }
  state.counters["changed_vertices"] = static_cast<double>(result.regionPoints);
}

void BM_CancelBaseline(benchmark::State& state)
{
  const Field& in = CancellationInput(state);
  std::vector<double> u = in.u, v = in.v;
  for (auto _ : state)
  {
    WholeDomainFill(in.grid, { &u, &v });
    benchmark::DoNotOptimize(u.data());
  }
}

std::vector<tfd::TriangleMesh::Id> SmoothingRegion(const Field& in)
{
  // A square of about 316 x 316 grid points: 100k vertices.
  const double half = 0.5 * 316 * in.grid.spacing[0];
  return tfd::PointsInPolygon(
    in.mesh, { { -half, -half }, { half, -half }, { half, half }, { -half, half } });
}

// What smoothing is for: the field with noise on every component (the same noise every run).
const std::vector<std::vector<double>>& NoisyInput()
{
  static std::vector<std::vector<double>> noisy;
  if (noisy.empty())
  {
    const Field& in = Input();
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 0.2);
    for (const auto* f : { &in.mu, &in.u, &in.v })
    {
      noisy.push_back(*f);
      for (double& value : noisy.back())
      {
        value += noise(rng);
      }
    }
  }
  return noisy;
}

// Ours on the noisy field, restored outside the timing before each fill (a fill of an already
// harmonic region would cost nothing). With `freshThread`, each fill runs on a new thread, so it
// pays for first-touch memory as the first edit of a session does; otherwise the per-thread
// scratch memory of the previous fill is reused, as in interactive editing.
void SmoothOurs(benchmark::State& state, bool freshThread)
{
  const Field& in = Input();
  const auto region = SmoothingRegion(in);
  std::vector<std::vector<double>> fields = NoisyInput();
  for (auto _ : state)
  {
    state.PauseTiming();
    fields = NoisyInput();
    state.ResumeTiming();
    std::string why;
    auto fill = [&]() {
      why = tfd::SmoothRegion(in.mesh, region, { fields[0].data(), fields[1].data(), fields[2].data() });
    };
    if (freshThread)
    {
      std::thread(fill).join();
    }
    else
    {
      fill();
    }
    if (!why.empty())
    {
      state.SkipWithError(why.c_str());
      break;
    }
    benchmark::DoNotOptimize(fields[1].data());
  }
  state.counters["region_vertices"] = static_cast<double>(region.size());
}

void BM_SmoothOurs(benchmark::State& state)
{
  SmoothOurs(state, false);
}

void BM_SmoothOursFirstCall(benchmark::State& state)
{
  SmoothOurs(state, true);
}

void BM_SmoothBaseline(benchmark::State& state)
{
  const Field& in = Input();
  std::vector<std::vector<double>> fields = NoisyInput();
  for (auto _ : state)
  {
    state.PauseTiming();
    fields = NoisyInput();
    state.ResumeTiming();
    WholeDomainFill(in.grid, { &fields[0], &fields[1], &fields[2] });
    benchmark::DoNotOptimize(fields[1].data());
  }
}

} // namespace

BENCHMARK(BM_CancelOurs)->Name("PairCancellation/ours/grid:512/pair:56")->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CancelBaseline)->Name("PairCancellation/eigen_whole_domain/grid:512/pair:56")->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CancelOurs)->Name("PairCancellation/ours/grid:512/pair:180")->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CancelBaseline)->Name("PairCancellation/eigen_whole_domain/grid:512/pair:180")->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CancelSurface)->Name("SurfaceCancellation/ours/least_radius")->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_CancelPlanarPeer)->Name("SurfaceCancellation/planar/least_radius")->Arg(50)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SmoothOurs)->Name("RegionSmoothing/ours/grid:512")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SmoothBaseline)->Name("RegionSmoothing/eigen_whole_domain/grid:512")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SmoothOursFirstCall)->Name("RegionSmoothingFirstCall/ours/grid:512")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SmoothBaseline)->Name("RegionSmoothingFirstCall/eigen_whole_domain/grid:512")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
