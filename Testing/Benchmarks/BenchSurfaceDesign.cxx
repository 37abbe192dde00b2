// Surface design: geodesic polar maps against CGAL's heat method, and a 16-element design on
// CGAL's bunny (37,706 vertices, 75,408 triangles), whole and after moving one element. Run
// with run.sh; the bunny is read from CGAL's data set, extracted by the build (TFD_BUNNY).
//
// - PolarMap: one polar map from a vertex over the whole bunny, with its mesh table built
//   (tfd::PolarMapper), against CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3 from the
//   same vertex: its set-up (the cotangent Laplacian and both factorizations) and one solve.
//   PolarMapSolve: the map alone against the heat method's solve alone (factorizations kept).
// - SurfaceDesign: 16 elements of every kind at fixed random vertices, decay 200 (in the
//   bunny's units; its bounding diagonal is 1.6), cut-off tolerance 1e-9, so each element
//   reaches about 0.35 along the surface; the whole field (placing every element: closest
//   point, polar map, contribution; then the sum), on a design made once for the mesh (its
//   polar mapper's table). SurfaceDesignMove: one element moved between two places, then the
//   sum.
#include "RatioReporter.h"

#include "OffFile.h"
#include "PolarMap.h"
#include "SurfaceDesign.h"
#include "SurfaceMesh.h"

#include <benchmark/benchmark.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Surface_mesh.h>

#include <random>

namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
using HeatMethod = CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh>;

constexpr tfd::SurfaceMesh::Id Source = 1234;

const tfd::SurfaceMesh& Bunny()
{
  static const tfd::SurfaceMesh mesh = [] {
    const tfd::TriangleSoup soup = tfd::ReadOffFile(TFD_BUNNY);
    return tfd::SurfaceMesh::FromTriangles(soup.xyz, soup.triangles);
  }();
  return mesh;
}

Mesh& CgalBunny()
{
  static Mesh mesh = [] {
    const tfd::SurfaceMesh& m = Bunny();
    Mesh cgal;
    for (tfd::SurfaceMesh::Id p = 0; p < m.NumberOfPoints(); ++p)
    {
      const auto x = m.Point(p);
      cgal.add_vertex(Kernel::Point_3(x[0], x[1], x[2]));
    }
    for (tfd::SurfaceMesh::Id t = 0; t < m.NumberOfTriangles(); ++t)
    {
      const auto v = m.Triangle(t);
      cgal.add_face(Mesh::Vertex_index(static_cast<Mesh::size_type>(v[0])),
        Mesh::Vertex_index(static_cast<Mesh::size_type>(v[1])),
        Mesh::Vertex_index(static_cast<Mesh::size_type>(v[2])));
    }
    return cgal;
  }();
  return mesh;
}

// Where the heat method writes its distances.
Mesh::Property_map<Mesh::Vertex_index, double> HeatDistances()
{
  static const auto map =
    CgalBunny().add_property_map<Mesh::Vertex_index, double>("v:tfd_distance", 0.0).first;
  return map;
}

void BM_PolarMapOurs(benchmark::State& state)
{
  const tfd::SurfaceMesh& m = Bunny();
  std::size_t reached = 0;
  for (auto _ : state)
  {
    const tfd::PolarMapper mapper(m);
    const tfd::PolarMap map = mapper.Map(tfd::VertexPoint(m, Source), { 1.0, 0.0, 0.0 });
    reached = map.vertices.size();
    benchmark::DoNotOptimize(map.distance.data());
  }
  state.counters["vertices"] = static_cast<double>(reached);
}

void BM_PolarMapHeat(benchmark::State& state)
{
  const Mesh& mesh = CgalBunny();
  const auto map = HeatDistances();
  for (auto _ : state)
  {
    HeatMethod heat(mesh);
    heat.add_source(Mesh::Vertex_index(static_cast<Mesh::size_type>(Source)));
    heat.estimate_geodesic_distances(map);
    benchmark::DoNotOptimize(map[Mesh::Vertex_index(0)]);
  }
}

void BM_PolarMapSolveOurs(benchmark::State& state)
{
  const tfd::SurfaceMesh& m = Bunny();
  const tfd::PolarMapper mapper(m);
  for (auto _ : state)
  {
    const tfd::PolarMap map = mapper.Map(tfd::VertexPoint(m, Source), { 1.0, 0.0, 0.0 });
    benchmark::DoNotOptimize(map.distance.data());
  }
}

void BM_PolarMapSolveHeat(benchmark::State& state)
{
  const auto map = HeatDistances();
  HeatMethod heat(CgalBunny());
  heat.add_source(Mesh::Vertex_index(static_cast<Mesh::size_type>(Source)));
  heat.estimate_geodesic_distances(map); // the first solve may finish the set-up
  for (auto _ : state)
  {
    // A changed source set, or the heat method returns its last distances without solving.
    heat.clear_sources();
    heat.add_source(Mesh::Vertex_index(static_cast<Mesh::size_type>(Source)));
    heat.estimate_geodesic_distances(map);
    benchmark::DoNotOptimize(map[Mesh::Vertex_index(0)]);
  }
}

// 16 elements, two of each planar kind but order (which gets one of each sign of matrix), at
// fixed random vertices.
std::vector<tfd::SurfaceElement> Elements()
{
  const tfd::SurfaceMesh& m = Bunny();
  std::mt19937 random(16);
  std::uniform_int_distribution<tfd::SurfaceMesh::Id> vertex(0, m.NumberOfPoints() - 1);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  const tfd::ElementType kinds[] = { tfd::ElementType::Regular, tfd::ElementType::Wedge,
    tfd::ElementType::Trisector, tfd::ElementType::Node, tfd::ElementType::Center,
    tfd::ElementType::Saddle, tfd::ElementType::Node, tfd::ElementType::Order };
  std::vector<tfd::SurfaceElement> elements;
  for (int i = 0; i < 16; ++i)
  {
    tfd::SurfaceElement e;
    e.pattern.type = kinds[i % 8];
    e.pattern.rotation = angle(random);
    e.pattern.twist = i % 8 == 6 ? 0.5 : 0.0; // a focus
    e.pattern.order = 3;
    e.pattern.matrix = i < 8 ? std::array<double, 4>{ 1.0, 0.5, -0.3, 2.0 }
                             : std::array<double, 4>{ 0.2, 1.0, 1.0, 0.4 };
    e.center = m.Point(vertex(random));
    elements.push_back(e);
  }
  return elements;
}

constexpr double Decay = 200.0;

void BM_SurfaceDesignOurs(benchmark::State& state)
{
  const auto elements = Elements();
  std::size_t reached = 0;
  tfd::SurfaceDesign design(Bunny(), Decay); // the mesh's table, once per mesh
  for (auto _ : state)
  {
    design.SetElements(elements);
    const tfd::SurfaceField field = design.Field();
    benchmark::DoNotOptimize(field.u.data());
    reached = 0;
    for (std::size_t i = 0; i < design.NumberOfElements(); ++i)
    {
      reached += design.Placed(i).map.vertices.size();
    }
  }
  state.counters["mapped_per_element"] = static_cast<double>(reached) / elements.size();
}

void BM_SurfaceDesignMoveOurs(benchmark::State& state)
{
  const tfd::SurfaceMesh& m = Bunny();
  auto elements = Elements();
  tfd::SurfaceDesign design(m, Decay);
  design.SetElements(elements);
  tfd::SurfaceElement moved = elements[5];
  const tfd::SurfaceMesh::Vector places[2] = { elements[5].center, m.Point(777) };
  int step = 0;
  for (auto _ : state)
  {
    moved.center = places[++step % 2];
    design.SetElement(5, moved);
    const tfd::SurfaceField field = design.Field();
    benchmark::DoNotOptimize(field.u.data());
  }
}

} // namespace

BENCHMARK(BM_PolarMapOurs)->Name("PolarMap/ours/bunny")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PolarMapHeat)->Name("PolarMap/cgal_heat_method/bunny")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PolarMapSolveOurs)->Name("PolarMapSolve/ours/bunny")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_PolarMapSolveHeat)->Name("PolarMapSolve/cgal_heat_method/bunny")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SurfaceDesignOurs)->Name("SurfaceDesign/ours/bunny/elements:16")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SurfaceDesignMoveOurs)->Name("SurfaceDesignMove/ours/bunny/elements:16")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
