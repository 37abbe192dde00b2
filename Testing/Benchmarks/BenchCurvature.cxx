// Curvature: tfd's curvature tensor (tfd::CurvatureTensor, Rusinkiewicz's per-triangle fits)
// against CGAL's Monge jet fitting (degree 2 over each vertex's 2-ring, as CGAL's Jet_fitting_3
// example fits), on the same mesh in the same run. Run with run.sh.
//
// - CGAL's scanned bunny (bunny00.off, 37,706 vertices; the build's extracted copy of CGAL's data
//   set, or --bunny=path/to/bunny00.off): ours on the core's thread pool and on one thread, the
//   peer on one thread (as CGAL runs it), its neighbourhoods (vertex adjacency and 2-rings)
//   gathered inside the timing.
// - A triaxial ellipsoid (1, 0.8, 0.6; 10,242 vertices, its mesh turned against its axes): each
//   estimate, then the umbilic search of the tests (Umbilics.h) on it. Counters: how many
//   umbilics were found and the worst distance of one to its analytic position, in edge lengths.
#include "RatioReporter.h"

#include "CurvatureTensor.h"
#include "JetFitting.h"
#include "Meshes.h"
#include "Parallel.h"
#include "Umbilics.h"

#include <benchmark/benchmark.h>

#include <cstring>
#include <optional>
#include <string>

namespace
{

std::string BunnyPath = TFD_BENCH_BUNNY;

const std::optional<tfd::SurfaceMesh>& Bunny()
{
  static std::optional<tfd::SurfaceMesh> mesh;
  static bool read = false;
  if (!read)
  {
    read = true;
    try
    {
      mesh = tfdtest::Build(tfd::ReadOffFile(BunnyPath));
    }
    catch (const std::exception&)
    {
    }
  }
  return mesh;
}

const tfd::SurfaceMesh& Ellipsoid()
{
  static const tfd::SurfaceMesh mesh =
    tfdtest::Build(tfdtest::TurnedEllipsoid(5, 1.0, 0.8, 0.6, tfdtest::Rotation(0.3, 1.1, -0.7)));
  return mesh;
}

// The curvature tensor on one thread: a loop started inside a running ParallelFor body runs on
// its caller's thread (Parallel.h), so the whole estimate runs there.
tfd::CurvatureTensorField OneThread(const tfd::SurfaceMesh& mesh)
{
  tfd::CurvatureTensorField out;
  tfd::ParallelFor(
    0, 2,
    [&](std::int64_t first, std::int64_t) {
      if (first == 0)
      {
        out = tfd::CurvatureTensor(mesh);
      }
    },
    1);
  return out;
}

template <typename Estimate>
void OnBunny(benchmark::State& state, Estimate estimate)
{
  if (!Bunny())
  {
    state.SkipWithError(("cannot read the bunny at " + BunnyPath + " (give --bunny=path)").c_str());
    return;
  }
  for (auto _ : state)
  {
    benchmark::DoNotOptimize(estimate(*Bunny()));
  }
  state.counters["vertices"] = static_cast<double>(Bunny()->NumberOfPoints());
}

void BM_BunnyOurs(benchmark::State& state)
{
  OnBunny(state, [](const tfd::SurfaceMesh& m) { return tfd::CurvatureTensor(m).k1[0]; });
}

void BM_BunnyOursOneThread(benchmark::State& state)
{
  OnBunny(state, [](const tfd::SurfaceMesh& m) { return OneThread(m).k1[0]; });
}

void BM_BunnyJet(benchmark::State& state)
{
  OnBunny(state, [](const tfd::SurfaceMesh& m) { return tfdtest::JetFittingCurvatures(m).k1[0]; });
}

// Estimate and search; the counters say how close the umbilics came.
template <typename Field>
void OnEllipsoid(benchmark::State& state, Field field)
{
  const tfd::SurfaceMesh& m = Ellipsoid();
  const double h = m.TypicalEdgeLength();
  std::vector<tfdtest::Umbilic> found;
  for (auto _ : state)
  {
    found = tfdtest::FindUmbilics(m, field(m), 3.0 * h);
  }
  double worst = 0.0;
  for (const double e : tfdtest::UmbilicErrors(found, tfdtest::EllipsoidUmbilics(1.0, 0.8, 0.6)))
  {
    worst = std::max(worst, e);
  }
  state.counters["umbilics"] = static_cast<double>(found.size());
  state.counters["worst_error_edges"] = worst / h;
}

void BM_EllipsoidOurs(benchmark::State& state)
{
  OnEllipsoid(state, [](const tfd::SurfaceMesh& m) { return tfd::CurvatureTensor(m).tensor; });
}

void BM_EllipsoidJet(benchmark::State& state)
{
  OnEllipsoid(state, [](const tfd::SurfaceMesh& m) {
    return tfdtest::JetField(m, tfdtest::JetFittingCurvatures(m));
  });
}

} // namespace

BENCHMARK(BM_BunnyOurs)->Name("Curvature/ours/bunny00")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BunnyOursOneThread)->Name("Curvature/ours_one_thread/bunny00")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BunnyJet)->Name("Curvature/cgal_jet_2ring/bunny00")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EllipsoidOurs)->Name("Umbilics/ours/ellipsoid")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_EllipsoidJet)->Name("Umbilics/cgal_jet_2ring/ellipsoid")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv)
{
  // --bunny=path is ours; everything else goes to Google Benchmark.
  int kept = 0;
  for (int i = 0; i < argc; ++i)
  {
    if (i > 0 && std::strncmp(argv[i], "--bunny=", 8) == 0)
    {
      BunnyPath = argv[i] + 8;
      continue;
    }
    argv[kept++] = argv[i];
  }
  return RunBenchmarksWithRatios(kept, argv);
}
