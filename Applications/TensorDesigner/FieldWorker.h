// FieldWorker: computes what the view shows of a design (the field by tfdDesignField, its
// degenerate points and separatrices, the surface the IBFV mapper draws) off the GUI thread,
// with the same calls as `tfd render`, so the GUI never waits for it. Only the newest request
// counts: a request made while another computes stops that one at its next progress event, and
// requests that were never started are skipped.
//
// Two threads share the requests: small planar designs (at most QuickGridPoints, drags among
// them) compute on one at the GUI's priority, so that on a loaded machine a drag is not starved
// by the other processes; the others on one below it, with the filters' thread pools (started
// from that thread, so they inherit its priority), so that the window answers first meanwhile.
#ifndef tfd_designer_FieldWorker_h
#define tfd_designer_FieldWorker_h

#include "Design.h"
#include "StrokesMode.h"

#include "vtkImageData.h"
#include "vtkSmartPointer.h"

#include <QObject>

#include <atomic>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

class vtkDataSet;
class vtkPolyData;

namespace tfddesigner
{

/// Why a field is asked for: to show it; to show it while a handle is dragged (separatrices
/// traced with longer steps and over a shorter length, exact at the release); to check an edit
/// (the edited design must sample: where it does not, the result's error says why).
enum class Purpose
{
  Show,
  Drag,
  Check
};

/// What one computation made of one design.
struct FieldResult
{
  long long generation = 0; ///< the request's number
  Purpose purpose = Purpose::Show;
  tfd::Design design;
  vtkSmartPointer<vtkDataSet> field;
  vtkSmartPointer<vtkPolyData> surface;
  vtkSmartPointer<vtkPolyData> points;
  vtkSmartPointer<vtkPolyData> separatrices;
  std::string error; ///< why there is no field (a design the filters refuse), else empty
  double seconds = 0.0;
  /// A strokes scene's result (RequestStrokes): the scene, its image, the segmentation's regions
  /// (RegionId), splines, boundaries and strokes; the field is the combined field.
  StrokesScene scene;
  vtkSmartPointer<vtkImageData> image, regions;
  vtkSmartPointer<vtkPolyData> splines, boundaries, strokes;
};

/// The points of the grid a design is computed on while an element is dragged, by default: few
/// enough that the field, its points and separatrices follow the mouse; the release computes the
/// design's own grid.
constexpr long long DragGridPoints = 128 * 64;

/// design on a grid of at most points points (its own when that is smaller), over the same
/// bounds with the same ratio of points along x and y (each at least 2).
tfd::Design OnCoarserGrid(const tfd::Design& design, long long points);

/// The most grid points of a design computed at the GUI's priority (see above).
constexpr long long QuickGridPoints = 512 * 512;

class FieldWorker : public QObject
{
  Q_OBJECT
public:
  explicit FieldWorker(QObject* parent = nullptr);
  ~FieldWorker() override;

  /// Asks for design's picture; returns the request's number. Finished is emitted (on the GUI
  /// thread) with the result, unless a newer request came first.
  long long Request(const tfd::Design& design, Purpose purpose = Purpose::Show);
  /// The same for a strokes scene: paper 2's pipeline as tfd strokes runs it (ComputeScene), the
  /// degenerate points of the combined field, and its texture's surface over the image.
  long long RequestStrokes(const StrokesScene& scene);

  /// Stops the running computation and drops the pending one, if any.
  void Cancel();

  /// Whether a computation is running or waiting.
  bool IsBusy() const;

  /// The number of the newest request.
  long long GetGeneration() const { return this->Latest.load(); }

  /// How far the running computation is, 0 to 1 (the field's sampling is most of it).
  double GetProgress() const { return this->Progress.load(); }

  /// Computations stopped because a newer request came (or Cancel) since the worker started.
  long long GetStoppedCount() const { return this->Stopped.load(); }

signals:
  void Finished(const tfddesigner::FieldResult& result);
  void Started(long long generation);

private:
  struct Job
  {
    long long generation = 0;
    Purpose purpose = Purpose::Show;
    tfd::Design design;
    std::optional<StrokesScene> scene; // a strokes request instead of the design
  };
  // One thread and its next job: lane 0 computes small designs, lane 1 big ones.
  struct Lane
  {
    std::thread thread;
    std::optional<Job> pending;
    bool running = false;
  };
  void Run(int lane);
  FieldResult Compute(Job job);

  Lane Lanes[2];
  mutable std::mutex Mutex;
  std::condition_variable Wake;
  bool Quit = false;
  bool PoolsStarted = false; // lane 1 has started the filters' thread pools
  std::atomic<long long> Latest{ 0 };
  std::atomic<long long> Wanted{ 0 }; // the generation whose result is wanted (0: none)
  std::atomic<long long> Stopped{ 0 };
  std::atomic<double> Progress{ 0.0 };
};

} // namespace tfddesigner

Q_DECLARE_METATYPE(tfddesigner::FieldResult)

#endif
