// SurfaceRegion: where an edit applies on a surface (paper 1, section VI-B, on the surfaces of
// section VII): a set of vertices, a set of triangles (each brings its three corners), or the
// patch a closed polyline drawn on the surface encloses.
//
// The polyline: each of its points is snapped to the nearest vertex and consecutive vertices are
// joined by the shortest path along mesh edges (Dijkstra on edge lengths), which closes a loop of
// edges. The loop cuts the triangles into pieces (two triangles are in one piece when they share
// an edge that is not on the loop); the patch is the piece of least area among those the loop
// touches, and its vertices are the region, the loop's own included (as points on a planar
// polygon's edge count as inside it). On a sphere a small loop thus encloses the small cap, not
// the rest of the sphere; a loop that cuts nothing off (around a torus's tube, or one that goes
// back along itself) encloses nothing and is an error.
#ifndef tfd_SurfaceRegion_h
#define tfd_SurfaceRegion_h

#include "SurfaceMesh.h"

#include <array>
#include <string>
#include <vector>

namespace tfd
{

/// The vertex ids, sorted and unique. Returns "" or why not: an id out of range, an empty set.
std::string SurfaceRegionOfVertices(
  const SurfaceMesh& mesh, std::vector<SurfaceMesh::Id> vertices, std::vector<SurfaceMesh::Id>& region);

/// The corners of the triangles, sorted and unique; "" or why not (as above).
std::string SurfaceRegionOfTriangles(const SurfaceMesh& mesh,
  const std::vector<SurfaceMesh::Id>& triangles, std::vector<SurfaceMesh::Id>& region);

/// The vertices of the patch inside the closed polyline (at least 3 points, each within 5% of the
/// bounding-box diagonal of the surface); "" or why not: a point off the surface, points on
/// different components, a loop that encloses no patch.
std::string SurfaceRegionInsidePolygon(const SurfaceMesh& mesh,
  const std::vector<std::array<double, 3>>& polygon, std::vector<SurfaceMesh::Id>& region);

} // namespace tfd

#endif
