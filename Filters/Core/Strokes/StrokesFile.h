// StrokesFile: reading the strokes a user drew over a reference image, JSON documents of the form
//
//   {"strokes": [{"points": [[x, y], ...]}, ...],
//    "splines": [{"region": k, "spline": i, "inward": "continuous", "outward": "discontinuous"}]}
//
// in pixel coordinates (x to the right, y down, (0, 0) the centre of the top-left pixel; see
// LineSingularity.h). "splines" is optional: each entry changes the continuity of one or both
// sides of spline i (0-based, in boundary order) of region k (1-based, the label in the region
// image). docs/strokes.md describes the format. Reading is strict, like design files: an error
// names the JSON path (for example strokes[1].points[4][0]) and what was expected there, and
// unknown keys are errors.
#ifndef tfd_StrokesFile_h
#define tfd_StrokesFile_h

#include "LineSingularity.h"

#include <string>
#include <vector>

namespace tfd
{

/// A user's change to one spline's side continuity. A side not given keeps its default.
struct SplineContinuityChange
{
  int region = 1;
  int spline = 0;
  bool setInward = false;
  bool inwardContinuous = true;
  bool setOutward = false;
  bool outwardContinuous = false;
};

/// What a strokes file holds: the strokes in drawing order and the spline changes.
struct StrokesDocument
{
  std::vector<Stroke> strokes;
  std::vector<SplineContinuityChange> splines;
};

/// The most strokes, and points per stroke, a document may hold.
constexpr std::size_t MaximumStrokes = 4096;
constexpr std::size_t MaximumStrokePoints = 1u << 20;

/// Parses a strokes document. Throws tfd::Error with the JSON path on any problem; a document
/// with no strokes, or a stroke with no points, is an error.
StrokesDocument ParseStrokes(const std::string& json);

/// ReadFile + ParseStrokes; errors are prefixed with the file name.
StrokesDocument ReadStrokesFile(const std::string& path);

/// The document as a strokes file (one stroke, one change a line), which ParseStrokes reads
/// back to the same document: coordinates are written with as many digits as they need to
/// round-trip, and a change writes only the sides it sets.
std::string WriteStrokes(const StrokesDocument& document);

/// Applies the changes to a segmentation's splines. Throws tfd::Error naming the entry
/// (splines[j]) when its region or spline does not exist.
void ApplySplineChanges(const std::vector<SplineContinuityChange>& changes, Segmentation& result);

} // namespace tfd

#endif
