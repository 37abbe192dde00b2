/**
 * tfdLineSingularityPolyData: region boundaries and their splines as VTK polydata in an image's
 * world coordinates (not wrapped), the arrays tfdStrokeSegmentation documents for its outputs 1
 * and 2 (docs/strokes.md).
 */
#ifndef tfdLineSingularityPolyData_h
#define tfdLineSingularityPolyData_h

#include "tfdFiltersLineSingularityModule.h" // for export macro

#include "LineSingularity.h" // for tfd::RegionBoundary

#include <vector> // for std::vector

class vtkImageData;
class vtkPolyData;

namespace tfd
{

/// The splines of every boundary as polylines sampled about once per pixel of length, with cell
/// arrays RegionId, SplineId, InwardContinuous, OutwardContinuous, Type, TypeName,
/// Coefficients (8: a0x a0y .. a3x a3y, pixel frame), NeighbourRegion, NeighbourSpline.
TFDFILTERSLINESINGULARITY_EXPORT void WriteSplinePolyData(
  vtkImageData* image, const std::vector<RegionBoundary>& boundaries, vtkPolyData* out);

/// The boundaries as closed polylines after one vertex cell per key point (cell array RegionId
/// for both), with the point array KeyPoint (1 at key points, else 0).
TFDFILTERSLINESINGULARITY_EXPORT void WriteBoundaryPolyData(
  vtkImageData* image, const std::vector<RegionBoundary>& boundaries, vtkPolyData* out);

} // namespace tfd

#endif
