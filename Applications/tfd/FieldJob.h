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

/// Prints the design and field summary that both commands show.
void PrintSummary(std::ostream& os, const tfd::Design& design, vtkDataSet* field);

/// A field's degenerate points and separatrices (tfdDegeneratePoints, tfdSeparatrices).
struct FieldTopology
{
  vtkSmartPointer<vtkPolyData> points;
  vtkSmartPointer<vtkPolyData> separatrices;
};

/// Computes the topology (points, merged or not, and, when `separatrices`, their separatrices;
/// otherwise those stay null); throws tfd::Error with the filters' reason.
FieldTopology ComputeTopology(
  vtkDataSet* field, bool merge, bool separatrices = true, const StopRequest& stop = {});

/// One line per point type ("2 center, 3 trisector, ...") with the index sum, and the number of
/// separatrices where they were traced.
void PrintTopologySummary(std::ostream& os, const FieldTopology& topology);

} // namespace tfdcli

#endif
