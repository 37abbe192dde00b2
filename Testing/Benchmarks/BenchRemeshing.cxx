// Remeshing: tfd's anisotropic remeshing (tfd::AnisotropicRemeshing along the curvature tensor:
// evenly spaced major and minor lines, their crossings, the faces) of CGAL's elephant
// (elephant.off, 2,775 vertices) at spacing 0.02 (1.5% of its bounding-box diagonal), against
// CGAL's isotropic remeshing (CGAL::Polygon_mesh_processing::isotropic_remeshing, 3 iterations)
// of the same mesh to a target edge length that gives about as many vertices (1.36 x the
// spacing: CGAL's edges come out between 4/5 and 4/3 of the target). Both run on one
// thread (ours' curvature and degenerate points, which use the core's pool, are computed before
// the timing). Counters: the output's vertices and faces, and ours' quad fraction. Run with
// run.sh.
#include "RatioReporter.h"

#include "CurvatureTensor.h"
#include "OffFile.h"
#include "Remeshing.h"

#include <benchmark/benchmark.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <optional>

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

constexpr double Spacing = 0.02;
constexpr double EdgeOverSpacing = 1.36;

const std::optional<tfd::TriangleSoup>& Elephant()
{
  static std::optional<tfd::TriangleSoup> soup;
  static bool read = false;
  if (!read)
  {
    read = true;
    try
    {
      soup = tfd::ReadOffFile(TFD_BENCH_ELEPHANT);
    }
    catch (const std::exception&)
    {
    }
  }
  return soup;
}

void BM_Ours(benchmark::State& state)
{
  if (!Elephant())
  {
    state.SkipWithError("cannot read " TFD_BENCH_ELEPHANT);
    return;
  }
  const tfd::SurfaceMesh mesh = tfd::SurfaceMesh::FromTriangles(Elephant()->xyz, Elephant()->triangles);
  const tfd::SurfaceTransport transport(mesh);
  const tfd::SurfaceField field = tfd::CurvatureTensor(mesh).tensor;
  const tfd::SurfaceEigenvectors eigenvectors(transport, field);
  const auto points = tfd::FindSurfaceDegeneratePoints(transport, field);
  tfd::RemeshingOptions options;
  options.spacing = Spacing;
  tfd::PolygonMesh out;
  for (auto _ : state)
  {
    out = tfd::AnisotropicRemeshing(eigenvectors, points, options);
    benchmark::DoNotOptimize(out.xyz.data());
  }
  state.counters["vertices"] = static_cast<double>(out.NumberOfPoints());
  state.counters["faces"] = static_cast<double>(out.NumberOfFaces());
  state.counters["quads"] = tfd::QuadFraction(out);
}

void BM_CgalIsotropic(benchmark::State& state)
{
  if (!Elephant())
  {
    state.SkipWithError("cannot read " TFD_BENCH_ELEPHANT);
    return;
  }
  Mesh input;
  const auto& soup = *Elephant();
  for (std::size_t k = 0; k < soup.xyz.size(); k += 3)
  {
    input.add_vertex(Kernel::Point_3(soup.xyz[k], soup.xyz[k + 1], soup.xyz[k + 2]));
  }
  for (std::size_t k = 0; k < soup.triangles.size(); k += 3)
  {
    input.add_face(Mesh::Vertex_index(static_cast<Mesh::size_type>(soup.triangles[k])),
      Mesh::Vertex_index(static_cast<Mesh::size_type>(soup.triangles[k + 1])),
      Mesh::Vertex_index(static_cast<Mesh::size_type>(soup.triangles[k + 2])));
  }
  const double edge = EdgeOverSpacing * Spacing;
  Mesh out;
  for (auto _ : state)
  {
    state.PauseTiming();
    out = input;
    state.ResumeTiming();
    CGAL::Polygon_mesh_processing::isotropic_remeshing(faces(out), edge, out,
      CGAL::parameters::number_of_iterations(3));
    benchmark::DoNotOptimize(out.number_of_vertices());
  }
  state.counters["vertices"] = static_cast<double>(out.number_of_vertices());
  state.counters["faces"] = static_cast<double>(out.number_of_faces());
}

} // namespace

BENCHMARK(BM_Ours)->Name("Remeshing/ours/elephant")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);
BENCHMARK(BM_CgalIsotropic)->Name("Remeshing/cgal_isotropic/elephant")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(2);

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
