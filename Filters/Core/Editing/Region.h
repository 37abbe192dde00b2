// Region: where an edit applies: the mesh points inside a polygon in the plane, or a given set of
// points. (Paper 1, section VI-B: smoothing and matrix actions act inside a user-drawn region.)
#ifndef tfd_Region_h
#define tfd_Region_h

#include "TriangleMesh.h"

#include <array>
#include <string>
#include <vector>

namespace tfd
{

/// Is (x, y) inside the polygon (vertices in order, closed implicitly)? Even-odd rule; points
/// exactly on an edge count as inside.
bool InsidePolygon(const std::vector<std::array<double, 2>>& polygon, double x, double y);

/// The ids of the mesh points inside the polygon, ascending.
std::vector<TriangleMesh::Id> PointsInPolygon(
  const TriangleMesh& mesh, const std::vector<std::array<double, 2>>& polygon);

/// Parses a polygon document: a JSON array of [x, y] points, or {"polygon": [[x, y], ...]}, at
/// least three points, all finite. Throws tfd::Error naming the JSON path.
std::vector<std::array<double, 2>> ParsePolygon(const std::string& json);

/// ReadFile + ParsePolygon; errors are prefixed with the file name.
std::vector<std::array<double, 2>> LoadPolygon(const std::string& path);

/// The same document with [x, y, z] points: a closed polyline on a surface (SurfaceRegion.h).
std::vector<std::array<double, 3>> ParseSurfacePolygon(const std::string& json);
std::vector<std::array<double, 3>> LoadSurfacePolygon(const std::string& path);

} // namespace tfd

#endif
