// tfdPolylineOutput: writes traced curves as the contract's polylines (docs/arrays.md): cell
// arrays SeedPointId, Family, Termination and TerminationName.
#ifndef tfdPolylineOutput_h
#define tfdPolylineOutput_h

#include "Hyperstreamlines.h"

#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkSmartPointer.h"
#include "vtkType.h"

#include <vector>

class vtkPolyData;

namespace tfd
{
struct PolylineRecord
{
  const std::vector<double>* points; ///< x, y interleaved (or x, y, z where dimension is 3)
  vtkIdType seed;      ///< -1 for free seeds
  EigenFamily family;
  Termination end;     ///< forward end (the only end of a separatrix)
  Termination backEnd; ///< backward end of a two-way hyperstreamline; same as end otherwise
  int dimension = 2;   ///< 2: planar (written with z = 0), 3: on a surface
};

/// The big arrays of the output, kept by a filter between executions and reused when nobody
/// else holds them (see tfd::RecycledArray).
struct PolylineArrays
{
  vtkSmartPointer<vtkDoubleArray> points;
  vtkSmartPointer<vtkIdTypeArray> offsets, connectivity;
};

/// Replaces output's contents with the records' polylines and their cell arrays;
/// withBackward adds TerminationBackward.
void WritePolylines(const std::vector<PolylineRecord>& records, bool withBackward,
  vtkPolyData* output, PolylineArrays* recycle = nullptr);
}

#endif
