// OffFile: the Object File Format of CGAL's data set (Geomview's OFF): a header line "OFF"
// (or COFF, NOFF, CNOFF), the counts of vertices, faces and edges, one line per vertex (x y z,
// and colours or normals after them, ignored), one line per face (its corner count, then the
// vertex ids, then optional colours). Comments start with '#'.
#ifndef tfd_OffFile_h
#define tfd_OffFile_h

#include <cstdint>
#include <string>
#include <vector>

namespace tfd
{

struct TriangleSoup
{
  std::vector<double> xyz;
  std::vector<std::int64_t> triangles;
};

/// Reads an OFF file of triangles. Throws tfd::Error naming the file and the line for a file that
/// cannot be read, a header or count that is missing or absurd, a coordinate that is not a
/// number, a face that is not a triangle, or an id out of range.
TriangleSoup ReadOffFile(const std::string& path);

/// The soup as OFF text (coordinates to 17 significant digits, so they read back exactly).
std::string WriteOff(const TriangleSoup& soup);

/// WriteOff saved atomically (a temporary file renamed over path); throws tfd::Error.
void SaveOffFile(const TriangleSoup& soup, const std::string& path);

/// Parses OFF text (what ReadOffFile does after reading the file; `name` is for the messages).
TriangleSoup ParseOff(const std::string& text, const std::string& name);

} // namespace tfd

#endif
