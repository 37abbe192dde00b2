// vtkSMPTools.h first: with TBB it declares functions named emit, which Qt defines as a macro.
#include "vtkSMPTools.h"

#include "FieldWorker.h"

#include "FieldJob.h"
#include "Picture.h"
#include "SurfaceMode.h"

#include "Error.h"
#include "Parallel.h"

#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkPolyData.h"
#include "tfdCombinedTensorField.h"
#include "tfdStrokeSegmentation.h"

#include <QMetaObject>

#include <algorithm>
#include <chrono>
#include <cmath>

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace tfddesigner
{

tfd::Design OnCoarserGrid(const tfd::Design& design, long long points)
{
  tfd::Design coarse = design;
  auto& r = coarse.domain.resolution;
  const double n = static_cast<double>(r[0]) * r[1];
  if (tfd::IsSurfaceDesign(design) || n <= static_cast<double>(points))
  {
    return coarse;
  }
  const double shrink = std::sqrt(static_cast<double>(points) / n);
  for (int& k : r)
  {
    k = std::max(2, static_cast<int>(std::floor(k * shrink)));
  }
  return coarse;
}

FieldWorker::FieldWorker(QObject* parent)
  : QObject(parent)
{
  qRegisterMetaType<tfddesigner::FieldResult>();
  for (int lane = 0; lane < 2; ++lane)
  {
    this->Lanes[lane].thread = std::thread([this, lane]() { this->Run(lane); });
  }
  // The pools start from lane 1 before anything else can start them from another thread.
  std::unique_lock<std::mutex> lock(this->Mutex);
  this->Wake.wait(lock, [this]() { return this->PoolsStarted; });
}

FieldWorker::~FieldWorker()
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Quit = true;
    for (Lane& lane : this->Lanes)
    {
      lane.pending.reset();
    }
  }
  this->Wanted = 0;
  this->Wake.notify_all();
  for (Lane& lane : this->Lanes)
  {
    lane.thread.join();
  }
}

long long FieldWorker::Request(const tfd::Design& design, Purpose purpose)
{
  const long long generation = ++this->Latest;
  const auto& r = design.domain.resolution;
  // (A surface design's cost is its mesh's, unknown here: below the GUI, as a big one.)
  const bool small = !tfd::IsSurfaceDesign(design) &&
    static_cast<double>(r[0]) * r[1] <= static_cast<double>(QuickGridPoints);
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    // Only the newest request counts: the other lane's waiting one is dropped.
    this->Lanes[small ? 1 : 0].pending.reset();
    this->Lanes[small ? 0 : 1].pending = Job{ generation, purpose, design };
  }
  this->Wanted = generation; // a running computation of an older one stops at its next check
  this->Wake.notify_all();
  return generation;
}

long long FieldWorker::RequestStrokes(const StrokesScene& scene)
{
  const long long generation = ++this->Latest;
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    // An image's pipeline: below the GUI, as a big design (lane 1).
    this->Lanes[0].pending.reset();
    this->Lanes[1].pending = Job{ generation, Purpose::Show, tfd::Design(), scene };
  }
  this->Wanted = generation;
  this->Wake.notify_all();
  return generation;
}

namespace
{
// A strokes scene's picture: the segmentation and the combined field (most of the work), the
// field's degenerate points, the texture's surface over the image.
void ComputeStrokes(FieldResult& result, const tfdcli::StopRequest& stop)
{
  const tfdcli::StrokeDesign design = ComputeScene(result.scene, stop);
  result.image = vtkImageData::SafeDownCast(design.field->GetInputDataObject(0, 0));
  result.regions = design.segmentation->GetRegionOutput();
  result.splines = design.segmentation->GetSplineOutput();
  result.boundaries = design.segmentation->GetBoundaryOutput();
  result.strokes = design.segmentation->GetStrokeOutput();
  result.field = design.field->GetOutput();
  result.points = tfdcli::ComputeTopology(result.field, true, false, stop).points;
  result.surface = tfdcli::IBFVSurfaceOverImage(result.field, result.image, stop);
}
} // namespace

void FieldWorker::Cancel()
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    for (Lane& lane : this->Lanes)
    {
      lane.pending.reset();
    }
  }
  this->Wanted = 0;
}

bool FieldWorker::IsBusy() const
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  for (const Lane& lane : this->Lanes)
  {
    if (lane.running || lane.pending.has_value())
    {
      return true;
    }
  }
  return false;
}

void FieldWorker::Run(int lane)
{
  if (lane == 1)
  {
    // Below the GUI thread: while a big field computes, the window answers first. The filters'
    // pools (the core's and vtkSMPTools') start their threads here, which inherit this
    // priority, whatever thread uses them later.
    setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), 10);
    tfd::ParallelFor(0, 4 * tfd::ParallelConcurrency(), [](std::int64_t, std::int64_t) {});
    vtkSMPTools::For(0, 1024, 1, [](vtkIdType, vtkIdType) {});
    {
      std::lock_guard<std::mutex> lock(this->Mutex);
      this->PoolsStarted = true;
    }
    this->Wake.notify_all();
  }
  Lane& mine = this->Lanes[lane];
  for (;;)
  {
    Job job;
    {
      std::unique_lock<std::mutex> lock(this->Mutex);
      mine.running = false;
      this->Wake.wait(lock, [this, &mine]() { return this->Quit || mine.pending.has_value(); });
      if (this->Quit)
      {
        return;
      }
      job = std::move(*mine.pending);
      mine.pending.reset();
      mine.running = true;
    }
    QMetaObject::invokeMethod(
      this, [this, g = job.generation]() { emit this->Started(g); }, Qt::QueuedConnection);
    FieldResult result = this->Compute(std::move(job));
    if (result.generation == 0)
    {
      ++this->Stopped;
      continue;
    }
    // Handed to the GUI thread whole; the worker keeps no reference to it.
    QMetaObject::invokeMethod(
      this, [this, result]() { emit this->Finished(result); }, Qt::QueuedConnection);
  }
}

FieldResult FieldWorker::Compute(Job job)
{
  const long long generation = job.generation;
  // Sampling the field is about 80% of the work; the topology's filters share the rest.
  double base = 0.0, share = 0.8;
  this->Progress = 0.0;
  const auto stop = [this, generation, &base, &share](double progress) {
    this->Progress = base + share * progress;
    return this->Wanted.load() != generation;
  };
  FieldResult result;
  result.generation = generation;
  result.purpose = job.purpose;
  result.design = std::move(job.design);
  const auto start = std::chrono::steady_clock::now();
  bool stopped = false;
  try
  {
    if (job.scene)
    {
      result.scene = std::move(*job.scene);
      ComputeStrokes(result, stop);
    }
    else
    {
      // A surface design on its mesh, read once (SurfaceMode.h), as `tfd field` samples it.
      const bool surface = tfd::IsSurfaceDesign(result.design);
      result.field = tfdcli::SampleDesign(
        result.design, surface ? SurfaceOf(result.design).Get() : nullptr, 0.0, stop);
      base = 0.8;
      share = 0.1;
      // A planar drag's separatrices: twice the step over the domain's diagonal (not four times).
      tfdcli::SeparatrixTracing tracing;
      if (result.purpose == Purpose::Drag && !surface)
      {
        const auto& b = result.design.domain.bounds;
        tracing.stepSize = 0.5;
        tracing.maximumLength = std::hypot(b[1] - b[0], b[3] - b[2]);
      }
      const tfdcli::FieldTopology topology =
        tfdcli::ComputeTopology(result.field, true, true, stop, tracing);
      result.points = topology.points;
      result.separatrices = topology.separatrices;
      base = 0.9;
      // A surface field is drawn as it is (in screen space), with no planar surface of its own.
      if (!surface)
      {
        result.surface = tfdcli::IBFVSurface(result.field, stop);
      }
    }
    stopped = stop(1.0);
  }
  catch (const tfd::Error& e)
  {
    stopped = stop(1.0);
    result.error = e.what();
  }
  catch (const std::bad_alloc&)
  {
    stopped = stop(1.0);
    result.error = "out of memory";
  }
  if (stopped)
  {
    return FieldResult(); // generation 0: not wanted any more
  }
  if (!result.error.empty())
  {
    result.field = nullptr;
    result.surface = result.points = result.separatrices = nullptr;
    result.splines = result.boundaries = result.strokes = nullptr;
    result.image = result.regions = nullptr;
  }
  result.seconds =
    std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

} // namespace tfddesigner
