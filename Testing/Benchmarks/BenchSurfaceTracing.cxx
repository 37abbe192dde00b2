// Tracing on surfaces and hatching, on CGAL's bunny (75,408 triangles). Run with run.sh.
//
// - SurfaceTracing: lines from the same 300 seeds (every 125th vertex), forward, 0.25 typical
//   edge lengths a step, at most 20% of the bounding diagonal each, along one consistently
//   oriented field: the tangent part v = c - (c.n) n of a constant vector c. Ours traces the
//   major eigenvector of the tensor v v^T (tfd::TraceSurfaceHyperstreamline, signed along the
//   line: the same curves as v's streamlines); the peer is vtkStreamTracer with
//   SurfaceStreamlinesOn on v as point vectors, midpoint rule (RK2) with the same step length.
//   The figure is points per second (counter `points/s`), each line's points as it writes them.
// - Hatching: the whole `tfd hatch` job from a checked mesh: the curvature tensor, both families
//   of evenly spaced lines at 1% of the diagonal (stopping at the umbilics), the drawing at
//   900 pixels and its PNG (OpenCV's encoder), on the core's threads (two on this machine);
//   `process_cpu_s` is the CPU time of all its threads, the wall time it needs at most on idle
//   cores (the shared machine's wall times are inflated by the others' load).
#include "RatioReporter.h"

#include "CurvatureTensor.h"
#include "Hatching.h"
#include "OffFile.h"
#include "SurfaceTracing.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkMath.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkRungeKutta2.h"
#include "vtkStreamTracer.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>

#include <cmath>
#include <ctime>
#include <memory>

namespace
{
using Vector = tfd::SurfaceMesh::Vector;

struct Bunny
{
  tfd::SurfaceMesh mesh;
  std::unique_ptr<tfd::SurfaceTransport> transport;
  tfd::SurfaceField field;       ///< v v^T in vertex frames
  std::vector<Vector> velocity;  ///< v per vertex
  vtkNew<vtkPolyData> polydata;  ///< the mesh with v as point vectors
  std::vector<tfd::SurfaceMesh::Id> seeds;
  double step = 0.0, length = 0.0;
};

const Bunny& TheBunny()
{
  static const Bunny* in = [] {
    auto* b = new Bunny;
    const tfd::TriangleSoup soup = tfd::ReadOffFile(TFD_BUNNY);
    b->mesh = tfd::SurfaceMesh::FromTriangles(soup.xyz, soup.triangles);
    b->transport = std::make_unique<tfd::SurfaceTransport>(b->mesh);
    const Vector c = { 0.8, 0.5, 0.33 };
    vtkNew<vtkPoints> points;
    vtkNew<vtkDoubleArray> vectors;
    vectors->SetName("v");
    vectors->SetNumberOfComponents(3);
    for (tfd::SurfaceMesh::Id p = 0; p < b->mesh.NumberOfPoints(); ++p)
    {
      const Vector& n = b->mesh.VertexNormal(p);
      const double cn = c[0] * n[0] + c[1] * n[1] + c[2] * n[2];
      const Vector v = { c[0] - cn * n[0], c[1] - cn * n[1], c[2] - cn * n[2] };
      b->velocity.push_back(v);
      double T[9];
      for (int i = 0; i < 3; ++i)
      {
        for (int j = 0; j < 3; ++j)
        {
          T[3 * i + j] = v[i] * v[j];
        }
      }
      const std::complex<double> w = b->mesh.ToFrame(p, T);
      b->field.u.push_back(w.real());
      b->field.v.push_back(w.imag());
      const Vector x = b->mesh.Point(p);
      points->InsertNextPoint(x[0], x[1], x[2]);
      vectors->InsertNextTuple3(v[0], v[1], v[2]);
    }
    vtkNew<vtkCellArray> polys;
    for (tfd::SurfaceMesh::Id t = 0; t < b->mesh.NumberOfTriangles(); ++t)
    {
      const auto v = b->mesh.Triangle(t);
      const vtkIdType ids[3] = { v[0], v[1], v[2] };
      polys->InsertNextCell(3, ids);
    }
    b->polydata->SetPoints(points);
    b->polydata->SetPolys(polys);
    b->polydata->GetPointData()->SetVectors(vectors);
    for (tfd::SurfaceMesh::Id p = 0; p < b->mesh.NumberOfPoints(); p += 125)
    {
      b->seeds.push_back(p);
    }
    b->step = 0.25 * b->mesh.TypicalEdgeLength();
    b->length = 0.2 * b->mesh.BoundingDiagonal();
    return b;
  }();
  return *in;
}

// The same counters for both tracers: points written and length traced, each also per second.
void SetLineCounters(benchmark::State& state, double points, double length)
{
  state.counters["points"] = points;
  state.counters["length"] = length;
  state.counters["length/s"] =
    benchmark::Counter(length * state.iterations(), benchmark::Counter::kIsRate);
  state.counters["points/s"] =
    benchmark::Counter(points * state.iterations(), benchmark::Counter::kIsRate);
}

void BM_TracingOurs(benchmark::State& state)
{
  const Bunny& b = TheBunny();
  const tfd::SurfaceEigenvectors eigen(*b.transport, b.field);
  tfd::TraceOptions o;
  o.stepSize = 0.25;
  o.maximumLength = b.length;
  std::size_t points = 0;
  double length = 0.0;
  for (auto _ : state)
  {
    points = 0;
    length = 0.0;
    for (tfd::SurfaceMesh::Id p : b.seeds)
    {
      const tfd::SurfaceMesh::Id t = b.mesh.VertexTriangle(p);
      std::array<double, 3> corner = { 0.0, 0.0, 0.0 };
      corner[b.mesh.VertexCorner(p)] = 1.0;
      const tfd::SurfaceLocation at = eigen.At(t, corner);
      double initial[2];
      eigen.FromWorld(t, b.velocity[p], initial);
      const tfd::SurfaceTrace line = tfd::TraceSurfaceHyperstreamline(eigen, at, initial, o);
      points += line.triangles.size();
      length += line.length;
    }
    benchmark::DoNotOptimize(points);
  }
  SetLineCounters(state, static_cast<double>(points), length);
}

void BM_TracingVTK(benchmark::State& state)
{
  const Bunny& b = TheBunny();
  vtkNew<vtkPolyData> seeds;
  vtkNew<vtkPoints> seedPoints;
  for (tfd::SurfaceMesh::Id p : b.seeds)
  {
    const Vector x = b.mesh.Point(p);
    seedPoints->InsertNextPoint(x[0], x[1], x[2]);
  }
  seeds->SetPoints(seedPoints);
  vtkNew<vtkRungeKutta2> rk2;
  vtkNew<vtkStreamTracer> tracer;
  tracer->SetInputData(b.polydata);
  tracer->SetSourceData(seeds);
  tracer->SetSurfaceStreamlines(true);
  tracer->SetIntegrator(rk2);
  tracer->SetIntegrationDirectionToForward();
  tracer->SetIntegrationStepUnit(vtkStreamTracer::LENGTH_UNIT);
  tracer->SetInitialIntegrationStep(b.step);
  tracer->SetMaximumPropagation(b.length);
  tracer->SetMaximumNumberOfSteps(200000);
  tracer->SetTerminalSpeed(1e-12);
  tracer->SetComputeVorticity(false);
  vtkIdType points = 0;
  for (auto _ : state)
  {
    tracer->Modified();
    tracer->Update();
    points = tracer->GetOutput()->GetNumberOfPoints();
    benchmark::DoNotOptimize(points);
  }
  // The length of the lines drawn.
  vtkPolyData* out = tracer->GetOutput();
  double length = 0.0;
  for (vtkIdType p = 1; p < out->GetNumberOfPoints(); ++p)
  {
    double a[3], c[3];
    out->GetPoint(p - 1, a);
    out->GetPoint(p, c);
    length += std::sqrt(vtkMath::Distance2BetweenPoints(a, c));
  }
  // Minus the jumps between consecutive lines.
  vtkCellArray* cells = out->GetLines();
  vtkIdType n = 0;
  const vtkIdType* ids = nullptr;
  for (cells->InitTraversal(); cells->GetNextCell(n, ids);)
  {
    if (ids[0] > 0)
    {
      double a[3], c[3];
      out->GetPoint(ids[0] - 1, a);
      out->GetPoint(ids[0], c);
      length -= std::sqrt(vtkMath::Distance2BetweenPoints(a, c));
    }
  }
  SetLineCounters(state, static_cast<double>(points), length);
}

void BM_HatchBunny(benchmark::State& state)
{
  const Bunny& b = TheBunny();
  std::size_t lines = 0, bytes = 0;
  const std::clock_t start = std::clock();
  for (auto _ : state)
  {
    const tfd::CurvatureTensorField curvature = tfd::CurvatureTensor(b.mesh);
    const tfd::SurfaceTransport transport(b.mesh);
    tfd::HatchingOptions options;
    options.spacing = 0.01 * b.mesh.BoundingDiagonal();
    const tfd::HatchingLines hatching = tfd::TraceHatching(transport, curvature.tensor, options);
    const tfd::HatchingDrawing drawing = tfd::DrawHatching(b.mesh, hatching, {});
    tfd::Raster<unsigned char> picture = tfd::RasterizeDrawing(drawing);
    std::vector<unsigned char> png;
    cv::imencode(".png", cv::Mat(picture.height, picture.width, CV_8UC1, picture.data.data()), png);
    lines = hatching.major.size() + hatching.minor.size();
    bytes = png.size();
    benchmark::DoNotOptimize(bytes);
  }
  // The CPU time of every thread of the process: what the job takes on idle cores at worst.
  state.counters["process_cpu_s"] =
    static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC / state.iterations();
  state.counters["lines"] = static_cast<double>(lines);
  state.counters["png_bytes"] = static_cast<double>(bytes);
}
} // namespace

BENCHMARK(BM_TracingOurs)->Name("SurfaceTracing/ours/bunny")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_TracingVTK)->Name("SurfaceTracing/vtkStreamTracer/bunny")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_HatchBunny)->Name("Hatching/ours/bunny_1pct")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
