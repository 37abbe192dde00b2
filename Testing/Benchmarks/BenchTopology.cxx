// Topology: tfd's filters against VTK's own on the same input, in the same run. Run with run.sh.
//
// - Degenerate points on a 512^2 grid (522k triangles) and on a 1M-triangle mesh: tfdDegeneratePoints
//   on the tensor field against vtkVectorFieldTopology on alpha(T) given as a vtkUnstructuredGrid
//   of the same triangles (so the peer skips its own triangulation, and both find the same
//   points: the benchmark checks the count before timing).
// - Hyperstreamline tracing: tfdHyperstreamlines from 2000 seeds (seeds traced in parallel with
//   vtkSMPTools, both threads) against vtkStreamTracer (one thread) on the
//   major eigenvector field of a field without degenerate points (regular elements whose
//   directions stay within 45 degrees of x, so the eigenvector with x >= 0 is a continuous vector
//   field), both RK4, same step (a quarter cell), same maximum length, both directions.
// - Degenerate points of lightly smoothed random tensors on a 600 x 400 grid (about 19,000
//   first-order points, 11,000 once merged): tfdDegeneratePoints merged (what tfd topology
//   reports) and unmerged, against vtkVectorFieldTopology on alpha(T) over the same triangles;
//   and the separatrices of its merged points.
// - The interactive loop: move one element of a 32-element design at 512^2, then update the
//   field, its degenerate points and its separatrices.
#include "tfdDegeneratePoints.h"
#include "tfdDesign.h"
#include "tfdDesignField.h"
#include "tfdHyperstreamlines.h"
#include "tfdSeparatrices.h"

#include "AlphaOnTriangles.h"
#include "RatioReporter.h"
#include "SampledField.h"
#include "TopologyPipeline.h"

#include "Design.h"

#include "vtkCellArray.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkSmartPointer.h"
#include "vtkStreamTracer.h"
#include "vtkUnstructuredGrid.h"
#include "vtkVectorFieldTopology.h"

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

namespace
{

tfd::Design SingularDesign(int count, int n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const tfd::ElementType cycle[] = { tfd::ElementType::Wedge, tfd::ElementType::Trisector,
    tfd::ElementType::Center, tfd::ElementType::Trisector, tfd::ElementType::Node,
    tfd::ElementType::Saddle, tfd::ElementType::Regular };
  tfd::Design d;
  d.decay = 6.0;
  d.domain.bounds = { -1.0, 1.0, -1.0, 1.0 };
  d.domain.resolution = { n, n };
  for (int k = 0; k < count; ++k)
  {
    tfd::DesignElement e;
    e.type = cycle[k % 7];
    e.center = { 0.9 * unit(rng), 0.9 * unit(rng) };
    e.rotation = 3.0 * unit(rng);
    d.elements.push_back(e);
  }
  return d;
}

vtkSmartPointer<vtkImageData> Sample(const tfd::Design& d)
{
  vtkNew<tfdDesign> design;
  design->SetDesign(d);
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  field->Update();
  return vtkImageData::SafeDownCast(field->GetOutput());
}

// A mesh of about 1M triangles: a jittered 708 x 708 grid, triangulated, sampled with the design.
vtkSmartPointer<vtkPolyData> JitteredMesh(const tfd::Design& d)
{
  const int n = 708;
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15); // small enough never to fold a triangle
  const double h = 2.0 / (n - 1);
  vtkNew<vtkPoints> pts;
  pts->SetDataTypeToDouble();
  for (int j = 0; j < n; ++j)
  {
    for (int i = 0; i < n; ++i)
    {
      const bool border = i == 0 || j == 0 || i == n - 1 || j == n - 1;
      pts->InsertNextPoint(-1.0 + h * (i + (border ? 0.0 : jitter(rng))),
        -1.0 + h * (j + (border ? 0.0 : jitter(rng))), 0.0);
    }
  }
  vtkNew<vtkCellArray> tris;
  for (int j = 0; j + 1 < n; ++j)
  {
    for (int i = 0; i + 1 < n; ++i)
    {
      const vtkIdType a = j * n + i, b = a + 1, c = a + n + 1, e = a + n;
      const vtkIdType t1[3] = { a, b, c }, t2[3] = { a, c, e };
      tris->InsertNextCell(3, t1);
      tris->InsertNextCell(3, t2);
    }
  }
  vtkNew<vtkPolyData> mesh;
  mesh->SetPoints(pts);
  mesh->SetPolys(tris);
  vtkNew<tfdDesign> design;
  design->SetDesign(d);
  vtkNew<tfdDesignField> field;
  field->SetDesign(design);
  field->SetInputData(mesh);
  field->Update();
  return vtkPolyData::SafeDownCast(field->GetOutput());
}

struct TopologyInput
{
  vtkSmartPointer<vtkDataSet> field;
  vtkSmartPointer<vtkUnstructuredGrid> alpha;
};

const TopologyInput& Input(int which)
{
  static TopologyInput inputs[2];
  TopologyInput& in = inputs[which];
  if (!in.field)
  {
    const tfd::Design d = SingularDesign(16, 512, 77);
    in.field = which == 0 ? vtkSmartPointer<vtkDataSet>(Sample(d))
                          : vtkSmartPointer<vtkDataSet>(JitteredMesh(d));
    in.alpha = tfdtest::AlphaOnTriangles(in.field);
  }
  return in;
}

vtkIdType PeerCount(vtkUnstructuredGrid* alpha)
{
  vtkNew<vtkVectorFieldTopology> peer;
  peer->SetInputData(alpha);
  peer->SetMaxNumSteps(0);
  peer->Update();
  return vtkPolyData::SafeDownCast(peer->GetOutputDataObject(0))->GetNumberOfPoints();
}

void BM_PointsOurs(benchmark::State& state)
{
  const TopologyInput& in = Input(static_cast<int>(state.range(0)));
  vtkNew<tfdDegeneratePoints> ours;
  ours->SetInputData(in.field);
  ours->MergeClustersOff();
  ours->Update();
  const vtkIdType found = ours->GetOutput()->GetNumberOfPoints();
  if (found != PeerCount(in.alpha))
  {
    state.SkipWithError("tfd and vtkVectorFieldTopology found different numbers of points");
    return;
  }
  for (auto _ : state)
  {
    ours->Modified();
    ours->Update();
  }
  state.counters["points"] = static_cast<double>(found);
  state.counters["triangles"] = static_cast<double>(in.alpha->GetNumberOfCells());
}

// vtkVectorFieldTopology's critical points (no separatrices) on alpha, timed; returns how many.
vtkIdType TimePeer(benchmark::State& state, vtkUnstructuredGrid* alpha)
{
  vtkNew<vtkVectorFieldTopology> peer;
  peer->SetInputData(alpha);
  peer->SetMaxNumSteps(0);
  for (auto _ : state)
  {
    peer->Modified();
    peer->Update();
  }
  return vtkPolyData::SafeDownCast(peer->GetOutputDataObject(0))->GetNumberOfPoints();
}

void BM_PointsPeer(benchmark::State& state)
{
  TimePeer(state, Input(static_cast<int>(state.range(0))).alpha);
}

// --- many points -------------------------------------------------------------------------

// Lightly smoothed noise as a tensor image (T = [[u, v], [v, -u]]) and alpha(T) on its triangles.
const TopologyInput& NoiseInput()
{
  static TopologyInput in;
  if (!in.field)
  {
    const int nx = 600, ny = 400;
    const tfdtest::SampledField f = tfdtest::SmoothedNoise(nx, ny, 1.0, 1);
    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(nx, ny, 1);
    vtkNew<vtkDoubleArray> tensors;
    tensors->SetName("Tensors");
    tensors->SetNumberOfComponents(9);
    tensors->SetNumberOfTuples(static_cast<vtkIdType>(nx) * ny);
    for (vtkIdType k = 0; k < tensors->GetNumberOfTuples(); ++k)
    {
      const double u = f.u[k], v = f.v[k];
      const double t[9] = { u, v, 0.0, v, -u, 0.0, 0.0, 0.0, 0.0 };
      tensors->SetTuple(k, t);
    }
    image->GetPointData()->SetTensors(tensors);
    in.field = image;
    in.alpha = tfdtest::AlphaOnTriangles(in.field);
  }
  return in;
}

vtkIdType FirstOrderCount(vtkDataSet* field)
{
  vtkNew<tfdDegeneratePoints> unmerged;
  unmerged->SetInputData(field);
  unmerged->MergeClustersOff();
  unmerged->Update();
  return unmerged->GetOutput()->GetNumberOfPoints();
}

void NoisePoints(benchmark::State& state, bool merge)
{
  const TopologyInput& in = NoiseInput();
  vtkNew<tfdDegeneratePoints> ours;
  ours->SetInputData(in.field);
  ours->SetMergeClusters(merge);
  for (auto _ : state)
  {
    ours->Modified();
    ours->Update();
  }
  state.counters["points"] = static_cast<double>(ours->GetOutput()->GetNumberOfPoints());
  state.counters["first_order"] = static_cast<double>(FirstOrderCount(in.field));
}

// One iteration: the peer takes over a minute on this field. It must find the same first-order
// points as ours.
void BM_NoisePeer(benchmark::State& state)
{
  const TopologyInput& in = NoiseInput();
  const vtkIdType found = TimePeer(state, in.alpha);
  if (found != FirstOrderCount(in.field))
  {
    state.SkipWithError("tfd and vtkVectorFieldTopology found different numbers of points");
  }
  state.counters["points"] = static_cast<double>(found);
}

// Separatrices of every merged point of the noise field (what tfd topology --separatrices
// traces), both families.
void BM_NoiseSeparatrices(benchmark::State& state)
{
  const TopologyInput& in = NoiseInput();
  vtkNew<tfdSeparatrices> ours;
  ours->SetInputData(in.field);
  for (auto _ : state)
  {
    ours->Modified();
    ours->Update();
  }
  state.counters["separatrices"] = static_cast<double>(ours->GetOutput()->GetNumberOfLines());
}

// --- tracing -------------------------------------------------------------------------------

struct TracingInput
{
  vtkSmartPointer<vtkImageData> field;
  vtkSmartPointer<vtkPolyData> seeds;
};

const TracingInput& Tracing()
{
  static TracingInput in;
  if (!in.field)
  {
    std::mt19937 rng(9);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    tfd::Design d;
    d.decay = 2.0;
    d.domain.resolution = { 512, 512 };
    for (int k = 0; k < 12; ++k)
    {
      tfd::DesignElement e;
      e.type = tfd::ElementType::Regular;
      e.center = { unit(rng), unit(rng) };
      const double a = 0.7 * unit(rng); // within 40 degrees of x
      e.direction = { std::cos(a), std::sin(a) };
      e.magnitude = 1.0 + 0.5 * unit(rng);
      d.elements.push_back(e);
    }
    in.field = Sample(d);
    // The peer's vector field: the major eigenvector, oriented with x >= 0 (continuous here).
    vtkDataArray* major = in.field->GetPointData()->GetArray("MajorEigenvector");
    vtkNew<vtkDoubleArray> oriented;
    oriented->SetName("Oriented");
    oriented->SetNumberOfComponents(3);
    oriented->SetNumberOfTuples(major->GetNumberOfTuples());
    for (vtkIdType k = 0; k < major->GetNumberOfTuples(); ++k)
    {
      double e[3];
      major->GetTuple(k, e);
      const double s = e[0] < 0.0 ? -1.0 : 1.0;
      oriented->SetTuple3(k, s * e[0], s * e[1], 0.0);
    }
    in.field->GetPointData()->AddArray(oriented);
    in.seeds = vtkSmartPointer<vtkPolyData>::New();
    vtkNew<vtkPoints> pts;
    for (int k = 0; k < 2000; ++k)
    {
      pts->InsertNextPoint(0.95 * unit(rng), 0.95 * unit(rng), 0.0);
    }
    in.seeds->SetPoints(pts);
  }
  return in;
}

constexpr double MaxLength = 1.0;

void BM_TraceOurs(benchmark::State& state)
{
  const TracingInput& in = Tracing();
  vtkNew<tfdHyperstreamlines> ours;
  ours->SetInputData(in.field);
  ours->SetInputData(1, in.seeds);
  ours->SetStepSize(0.25);
  ours->SetMaximumLength(MaxLength);
  ours->StopAtDegeneratePointsOff();
  vtkIdType points = 0;
  for (auto _ : state)
  {
    ours->Modified();
    ours->Update();
    points = ours->GetOutput()->GetNumberOfPoints();
  }
  state.counters["points/s"] = benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_TracePeer(benchmark::State& state)
{
  const TracingInput& in = Tracing();
  vtkNew<vtkStreamTracer> peer;
  peer->SetInputData(in.field);
  peer->SetSourceData(in.seeds);
  peer->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Oriented");
  peer->SetIntegratorTypeToRungeKutta4();
  peer->SetIntegrationStepUnit(vtkStreamTracer::CELL_LENGTH_UNIT);
  peer->SetInitialIntegrationStep(0.25);
  peer->SetMaximumPropagation(MaxLength);
  peer->SetMaximumNumberOfSteps(100000);
  peer->SetIntegrationDirectionToBoth();
  peer->SetComputeVorticity(false);
  vtkIdType points = 0;
  for (auto _ : state)
  {
    peer->Modified();
    peer->Update();
    points = peer->GetOutput()->GetNumberOfPoints();
  }
  state.counters["points/s"] = benchmark::Counter(static_cast<double>(points), benchmark::Counter::kIsIterationInvariantRate);
}

// --- the interactive loop ------------------------------------------------------------------

void BM_InteractiveLoop(benchmark::State& state)
{
  vtkNew<tfdDesign> design;
  design->SetDesign(SingularDesign(32, 512, 123));
  const auto separatrices = tfdtest::SeparatricesOfDesign(design);
  vtkAlgorithm* points = separatrices->GetInputAlgorithm(1, 0);
  double c[2];
  design->GetElementCenter(0, c);
  int step = 0;
  for (auto _ : state)
  {
    // The user drags element 0 a little each frame.
    design->SetElementCenter(0, c[0] + 0.002 * (step % 20), c[1]);
    ++step;
    separatrices->Update();
  }
  state.counters["points"] =
    vtkPolyData::SafeDownCast(points->GetOutputDataObject(0))->GetNumberOfPoints();
  state.counters["separatrices"] = separatrices->GetOutput()->GetNumberOfLines();
}

} // namespace

BENCHMARK(BM_PointsOurs)->Name("DegeneratePoints/ours")->Arg(0)->Arg(1)->ArgName("mesh")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);
BENCHMARK(BM_PointsPeer)->Name("DegeneratePoints/vtkVectorFieldTopology")->Arg(0)->Arg(1)->ArgName("mesh")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(NoisePoints, merged, true)->Name("NoisePoints/ours/600x400")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(NoisePoints, unmerged, false)->Name("NoisePoints/ours-unmerged/600x400")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_NoisePeer)->Name("NoisePoints/vtkVectorFieldTopology/600x400")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_NoiseSeparatrices)->Name("NoiseSeparatrices/ours/600x400")->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_TraceOurs)->Name("Hyperstreamlines/ours")->Arg(2000)->ArgName("seeds")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_TracePeer)->Name("Hyperstreamlines/vtkStreamTracer")->Arg(2000)->ArgName("seeds")->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(3.0);
BENCHMARK(BM_InteractiveLoop)->Name("InteractiveLoop/ours/grid:512/elements:32")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
