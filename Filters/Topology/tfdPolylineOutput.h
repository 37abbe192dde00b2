// tfdPolylineOutput: writes traced curves as the contract's polylines (docs/arrays.md): cell
// arrays SeedPointId, Family, Termination and TerminationName.
#ifndef tfdPolylineOutput_h
#define tfdPolylineOutput_h

#include "Hyperstreamlines.h"

#include "vtkType.h"

#include <vector>

class vtkPolyData;

namespace tfd
{
struct PolylineRecord
{
  const Trace* trace;
  vtkIdType seed;      ///< -1 for free seeds
  EigenFamily family;
  Termination end;     ///< forward end (the only end of a separatrix)
  Termination backEnd; ///< backward end of a two-way hyperstreamline; same as end otherwise
};

/// Replaces output's contents with the records' polylines (z = 0) and their cell arrays;
/// withBackward adds TerminationBackward.
void WritePolylines(const std::vector<PolylineRecord>& records, bool withBackward, vtkPolyData* output);
}

#endif
