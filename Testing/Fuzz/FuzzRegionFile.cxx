// Fuzz target: the region (polygon) file of `tfd edit --region/--smooth`
// (Filters/Core/Editing/Region.cxx), and what the edits do with a polygon they accepted: find
// the mesh points inside it, rotate the field there and smooth it there.
#include "FuzzTarget.h"

#include "MatrixAction.h"
#include "Region.h"
#include "RegionSmoothing.h"
#include "TriangleMesh.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

namespace
{
// The grid the polygon is laid on: its bounding box in 16 x 16 points (the harness's bound on
// the work), or [-1, 1]^2 where that box gives no usable grid (flat, or too wide for doubles).
tfd::Grid GridAround(const std::vector<std::array<double, 2>>& polygon)
{
  constexpr int side = 16;
  tfd::Grid grid;
  grid.size[0] = grid.size[1] = side;
  for (int d = 0; d < 2; ++d)
  {
    double lo = polygon[0][d], hi = polygon[0][d];
    for (const auto& p : polygon)
    {
      lo = std::min(lo, p[d]);
      hi = std::max(hi, p[d]);
    }
    const double spacing = (hi - lo) / (side - 1);
    const bool usable = std::isfinite(spacing) && spacing > 0.0 &&
      std::isfinite(lo + (side - 1) * spacing);
    grid.origin[d] = usable ? lo : -1.0;
    grid.spacing[d] = usable ? spacing : 2.0 / (side - 1);
  }
  return grid;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  tfd::fuzz::Run([&] {
    const std::vector<std::array<double, 2>> polygon = tfd::ParsePolygon(text);
    tfd::fuzz::Check(polygon.size() >= 3, "a polygon of fewer than 3 points was accepted");
    const tfd::TriangleMesh mesh = tfd::TriangleMesh::FromGrid(GridAround(polygon));
    const std::vector<tfd::TriangleMesh::Id> region = tfd::PointsInPolygon(mesh, polygon);
    if (region.empty())
    {
      return; // the edit filters reject a region without points in words
    }
    // A field with a wedge at the grid's centre: w = z - z0.
    const std::size_t n = static_cast<std::size_t>(mesh.NumberOfPoints());
    const auto middle = mesh.Point(static_cast<tfd::TriangleMesh::Id>(n / 2));
    std::vector<double> mu(n, 1.0), u(n), v(n);
    for (std::size_t k = 0; k < n; ++k)
    {
      const auto p = mesh.Point(static_cast<tfd::TriangleMesh::Id>(k));
      u[k] = p[0] - middle[0];
      v[k] = p[1] - middle[1];
    }
    tfd::ApplyMatrixAction(tfd::MatrixActionKind::Rotate, 0.5, u.data(), v.data(), n, region);
    for (const tfd::LaplacianWeights weights :
      { tfd::LaplacianWeights::Cotangent, tfd::LaplacianWeights::Uniform })
    {
      tfd::SmoothingOptions options;
      options.weights = weights;
      // A region that covers the whole grid cannot be smoothed: SmoothRegion says so.
      tfd::SmoothRegion(mesh, region, { mu.data(), u.data(), v.data() }, options);
    }
  });
  return 0;
}
