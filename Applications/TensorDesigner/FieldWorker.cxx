#include "FieldWorker.h"

#include "FieldJob.h"
#include "Picture.h"
#include "SurfaceMode.h"

#include "Error.h"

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
  this->Thread = std::thread([this]() { this->Run(); });
}

FieldWorker::~FieldWorker()
{
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Quit = true;
    this->Pending.reset();
  }
  this->Wanted = 0;
  this->Wake.notify_all();
  this->Thread.join();
}

long long FieldWorker::Request(const tfd::Design& design)
{
  const long long generation = ++this->Latest;
  {
    std::lock_guard<std::mutex> lock(this->Mutex);
    this->Pending.emplace(generation, design);
    this->PendingScene.reset();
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
    this->Pending.emplace(generation, tfd::Design());
    this->PendingScene = scene;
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
    this->Pending.reset();
  }
  this->Wanted = 0;
}

bool FieldWorker::IsBusy() const
{
  std::lock_guard<std::mutex> lock(this->Mutex);
  return this->Running || this->Pending.has_value();
}

void FieldWorker::Run()
{
  // Below the GUI thread: on a loaded machine the window answers first. The filters' own threads
  // (vtkSMPTools) are started from this one and inherit its priority.
  setpriority(PRIO_PROCESS, static_cast<id_t>(::syscall(SYS_gettid)), 10);
  for (;;)
  {
    std::pair<long long, tfd::Design> job;
    std::optional<StrokesScene> scene;
    {
      std::unique_lock<std::mutex> lock(this->Mutex);
      this->Running = false;
      this->Wake.wait(lock, [this]() { return this->Quit || this->Pending.has_value(); });
      if (this->Quit)
      {
        return;
      }
      job = std::move(*this->Pending);
      this->Pending.reset();
      scene.swap(this->PendingScene);
      this->Running = true;
    }
    QMetaObject::invokeMethod(
      this, [this, g = job.first]() { emit this->Started(g); }, Qt::QueuedConnection);
    const long long generation = job.first;
    // Sampling the field is about 80% of the work; the topology's filters share the rest.
    double base = 0.0, share = 0.8;
    this->Progress = 0.0;
    const auto stop = [this, generation, &base, &share](double progress) {
      this->Progress = base + share * progress;
      return this->Wanted.load() != generation;
    };
    FieldResult result;
    result.generation = generation;
    result.design = std::move(job.second);
    const auto start = std::chrono::steady_clock::now();
    bool stopped = false;
    try
    {
      if (scene)
      {
        result.scene = std::move(*scene);
        ComputeStrokes(result, stop);
      }
      else
      {
        // A surface design on its mesh, read once (SurfaceMode.h), as `tfd field` samples it.
        result.field = tfdcli::SampleDesign(result.design,
          tfd::IsSurfaceDesign(result.design) ? SurfaceOf(result.design).Get() : nullptr, 0.0,
          stop);
        base = 0.8;
        share = 0.1;
        const tfdcli::FieldTopology topology =
          tfdcli::ComputeTopology(result.field, true, true, stop);
        result.points = topology.points;
        result.separatrices = topology.separatrices;
        base = 0.9;
        // A surface field is drawn as it is (in screen space), with no planar surface of its own.
        if (!tfd::IsSurfaceDesign(result.design))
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
      ++this->Stopped;
      continue;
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
    // Handed to the GUI thread whole; the worker keeps no reference to it.
    QMetaObject::invokeMethod(
      this, [this, result]() { emit this->Finished(result); }, Qt::QueuedConnection);
  }
}

} // namespace tfddesigner
