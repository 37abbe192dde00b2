// DesignFile: reading and writing design files, JSON documents of the form
//
//   {"format": "tfd-design", "version": 1,
//    "domain": {"bounds": [xmin, xmax, ymin, ymax], "resolution": [nx, ny]},
//    "decay": d, "elements": [ {...}, ... ], "edits": []}
//
// or, on a surface, "domain": {"surface": "mesh.off"} with [x, y, z] centres (and an optional
// "input" field the elements are added to).
//
// docs/design-files.md lists every key, its type and its default. Reading is strict: an error
// names the JSON path (for example elements[2].center) and what was expected there, and a key
// this version does not know, or one that does not apply to an element's type, is an error
// rather than silently dropped, so a design always replays as written.
#ifndef tfd_DesignFile_h
#define tfd_DesignFile_h

#include "Design.h"

#include <string>

namespace tfd
{

/// The largest grid a design file may ask for, in points (8192 x 8192).
constexpr long long MaximumDesignPoints = 8192LL * 8192LL;

/// Parses a design document. Throws tfd::Error with the JSON path on any problem.
Design ParseDesign(const std::string& json);

/// Serializes a design; ParseDesign(WriteDesign(d)) gives d back.
std::string WriteDesign(const Design& design);

/// Parses one element object of a planar design, as an entry of a design file's `elements` is read (the same keys,
/// defaults and checks); errors start with path. Throws tfd::Error.
DesignElement ParseDesignElement(const std::string& json, const std::string& path = "element");

/// Serializes one element as WriteDesign writes it (on one line);
/// ParseDesignElement(WriteDesignElement(e)) gives e back.
std::string WriteDesignElement(const DesignElement& element);

/// ReadFile + ParseDesign; errors are prefixed with the file name.
Design LoadDesign(const std::string& path);

/// WriteDesign + WriteFileAtomically.
void SaveDesign(const Design& design, const std::string& path);

} // namespace tfd

#endif
