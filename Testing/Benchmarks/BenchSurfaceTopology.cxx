// Topology on surfaces against the planar code, in the same run. Run with run.sh.
//
// - Degenerate points on a 1M-triangle torus (1000 x 500 cells, two triangles each):
//   tfd::FindSurfaceDegeneratePoints, merged, against the planar detector (FindFirstOrderZeros
//   over the same blocks on both threads, then ClassifyDegeneratePoints, as tfdDegeneratePoints
//   runs it) on a 708 x 708 grid (999,698 triangles), once as a general triangle mesh and once as
//   a grid. Both fields are the same kind: one random ambient tensor field of 3D space (a sum of
//   outer products under plane waves), restricted to the torus's tangent planes and to the plane.
// - The per-mesh set-up the surface detector reuses (tfd::SurfaceTransport), apart.
#include "Meshes.h"
#include "RatioReporter.h"
#include "SurfaceFields.h"

#include "DegeneratePoints.h"
#include "Parallel.h"
#include "SurfaceDegeneratePoints.h"

#include <benchmark/benchmark.h>

#include <memory>
#include <random>

namespace
{
using Id = tfd::TriangleMesh::Id;

tfdtest::AmbientField Field()
{
  std::mt19937 rng(2024);
  return tfdtest::RandomAmbientField(rng, 2.8, 6, 6.0);
}

struct SurfaceInput
{
  tfd::SurfaceMesh mesh;
  std::unique_ptr<tfd::SurfaceTransport> transport;
  tfd::SurfaceField field;
};

const SurfaceInput& Torus()
{
  static const SurfaceInput in = [] {
    SurfaceInput s;
    s.mesh = tfdtest::Build(tfdtest::Torus(1000, 500));
    s.transport = std::make_unique<tfd::SurfaceTransport>(s.mesh);
    s.field = tfdtest::Restrict(s.mesh, Field());
    return s;
  }();
  return in;
}

struct PlanarInput
{
  tfd::TriangleMesh grid, mesh;
  std::vector<double> u, v;
};

const PlanarInput& Plane()
{
  static const PlanarInput in = [] {
    PlanarInput p;
    const int n = 708;
    tfd::Grid g;
    g.size[0] = g.size[1] = n;
    g.origin[0] = g.origin[1] = -1.4;
    g.spacing[0] = g.spacing[1] = 2.8 / (n - 1);
    p.grid = tfd::TriangleMesh::FromGrid(g);
    std::vector<double> xy;
    std::vector<Id> triangles;
    const tfdtest::AmbientField field = Field();
    for (Id q = 0; q < p.grid.NumberOfPoints(); ++q)
    {
      const auto at = p.grid.Point(q);
      xy.insert(xy.end(), { at[0], at[1] });
      double T[9];
      field.Evaluate({ at[0], at[1], 0.0 }, T);
      p.u.push_back(0.5 * (T[0] - T[4]));
      p.v.push_back(T[1]);
    }
    for (Id t = 0; t < p.grid.NumberOfTriangles(); ++t)
    {
      const auto c = p.grid.Triangle(t);
      triangles.insert(triangles.end(), c.begin(), c.end());
    }
    p.mesh = tfd::TriangleMesh::FromTriangles(std::move(xy), std::move(triangles), true);
    return p;
  }();
  return in;
}

// The planar detector as the filter runs it: phase 1 in blocks on every thread, then phase 2.
std::vector<tfd::DegeneratePoint> PlanarPoints(const tfd::TriangleMesh& mesh, const PlanarInput& in)
{
  const Id nt = mesh.NumberOfTriangles(), block = 16384, blocks = (nt + block - 1) / block;
  std::vector<std::vector<tfd::FirstOrderZero>> zeros(static_cast<std::size_t>(blocks));
  std::vector<std::vector<Id>> zeroTriangles(static_cast<std::size_t>(blocks));
  tfd::ParallelForEach(0, blocks, [&](std::int64_t b) {
    tfd::FindFirstOrderZeros(mesh, in.u.data(), in.v.data(), b * block,
      std::min(nt, (b + 1) * block), zeros[b], zeroTriangles[b]);
  });
  std::vector<tfd::FirstOrderZero> all;
  std::vector<Id> allTriangles;
  for (std::size_t b = 0; b < zeros.size(); ++b)
  {
    all.insert(all.end(), zeros[b].begin(), zeros[b].end());
    allTriangles.insert(allTriangles.end(), zeroTriangles[b].begin(), zeroTriangles[b].end());
  }
  return tfd::ClassifyDegeneratePoints(mesh, in.u.data(), in.v.data(), all, allTriangles, {});
}

void BM_SurfaceOurs(benchmark::State& state)
{
  const SurfaceInput& in = Torus();
  std::size_t found = 0;
  for (auto _ : state)
  {
    found = tfd::FindSurfaceDegeneratePoints(*in.transport, in.field).size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["points"] = static_cast<double>(found);
  state.counters["triangles"] = static_cast<double>(in.mesh.NumberOfTriangles());
}

void TimePlanar(benchmark::State& state, bool grid)
{
  const PlanarInput& in = Plane();
  const tfd::TriangleMesh& mesh = grid ? in.grid : in.mesh;
  std::size_t found = 0;
  for (auto _ : state)
  {
    found = PlanarPoints(mesh, in).size();
    benchmark::DoNotOptimize(found);
  }
  state.counters["points"] = static_cast<double>(found);
  state.counters["triangles"] = static_cast<double>(mesh.NumberOfTriangles());
}

void BM_TransportSetUp(benchmark::State& state)
{
  const SurfaceInput& in = Torus();
  for (auto _ : state)
  {
    tfd::SurfaceTransport transport(in.mesh);
    benchmark::DoNotOptimize(transport.Turns(0));
  }
}
} // namespace

BENCHMARK(BM_SurfaceOurs)->Name("DegeneratePoints/ours/triangles:1M")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(TimePlanar, mesh, false)->Name("DegeneratePoints/planar_mesh/triangles:1M")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(TimePlanar, grid, true)->Name("DegeneratePoints/planar_grid/triangles:1M")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TransportSetUp)->Name("SurfaceTransport/ours/triangles:1M")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
