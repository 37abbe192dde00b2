// FieldJob: the shared step of `tfd demo` and `tfd field`: sample a design with tfdDesignField
// onto its own grid or a given mesh, and summarize what came out.
#ifndef tfd_FieldJob_h
#define tfd_FieldJob_h

#include "vtkSmartPointer.h"

#include <functional>
#include <iosfwd>
#include <string>

class vtkAlgorithm;
class vtkDataSet;
class vtkPolyData;

namespace tfd
{
struct Design;
}

namespace tfdcli
{

/// Asked at the filters' progress events, with the running filter's progress (0 to 1): true
/// stops the work (an app whose result is no longer wanted); the job then throws
/// tfd::Error("cancelled").
using StopRequest = std::function<bool(double progress)>;

/// Runs algorithm as UpdateOrThrow does (FieldIO.h), aborting it at a progress event where stop
/// (if given) says so.
void UpdateUnlessStopped(vtkAlgorithm* algorithm, const std::string& what, const StopRequest& stop);

/// Samples design (on mesh when it is not null). Throws tfd::Error with the filter's reason.
vtkSmartPointer<vtkDataSet> SampleDesign(const tfd::Design& design, vtkPolyData* mesh,
  double cutoffTolerance, const StopRequest& stop = {});

/// The surface a surface design lives on: `surface` if given (--surface), else the design's
/// domain.surface, relative to the design file's folder. Where the design names an input field
/// (the curvature tensor), the mesh comes with that field as its tensors. Throws tfd::Error.
vtkSmartPointer<vtkPolyData> DesignSurface(
  const tfd::Design& design, const std::string& designPath, const std::string& surface = "");

/// Prints the design and field summary that both commands show.
void PrintSummary(std::ostream& os, const tfd::Design& design, vtkDataSet* field);

/// A field's degenerate points and separatrices (tfdDegeneratePoints, tfdSeparatrices).
struct FieldTopology
{
  vtkSmartPointer<vtkPolyData> points;
  vtkSmartPointer<vtkPolyData> separatrices;
  /// A surface field's Euler characteristic and boundary loops (surface false for the plane).
  bool surface = false;
  int euler = 0, boundaryLoops = 0;
  /// Set by PictureTopology when it left the separatrices out.
  bool separatricesLeftOut = false;
};

/// How the separatrices are traced: tfdSeparatrices' StepSize and MaximumLength, 0 for its
/// defaults (what `tfd topology` draws); tfd-designer's drag takes cheaper ones.
struct SeparatrixTracing
{
  double stepSize = 0.0;
  double maximumLength = 0.0;
};

/// Computes the topology (points, merged or not, and, when `separatrices`, their separatrices;
/// otherwise those stay null); throws tfd::Error with the filters' reason.
FieldTopology ComputeTopology(vtkDataSet* field, bool merge, bool separatrices = true,
  const StopRequest& stop = {}, const SeparatrixTracing& tracing = {});

/// The topology a surface picture draws: the points, and their separatrices only where there
/// are at most SeparatrixPictureLimit points (a curvature field's hundreds of umbilics would
/// bury the picture in lines).
constexpr long long SeparatrixPictureLimit = 200;
FieldTopology PictureTopology(vtkDataSet* field);

/// Evenly spaced hyperstreamlines of a surface field (tfdHyperstreamlines), about 1/40 of the
/// bounding box diagonal apart: what a surface picture draws the field with.
vtkSmartPointer<vtkPolyData> FieldLines(vtkPolyData* surfaceField, bool minor);

/// One line per point type ("2 center, 3 trisector, ...") with the index sum, and the number of
/// separatrices where they were traced.
void PrintTopologySummary(std::ostream& os, const FieldTopology& topology);

} // namespace tfdcli

#endif
