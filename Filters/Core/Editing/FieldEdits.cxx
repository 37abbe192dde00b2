#include "FieldEdits.h"

#include "MatrixAction.h"
#include "Region.h"
#include "RegionSmoothing.h"
#include "TopologicalEditing.h"

#include <cmath>

namespace tfd
{

namespace
{
std::string Apply(
  const FieldEdit& e, const TriangleMesh& mesh, double* mu, double* u, double* v)
{
  switch (e.type)
  {
    case EditType::Rotate:
    case EditType::Reflect:
    {
      std::vector<TriangleMesh::Id> region;
      if (!e.region.empty())
      {
        region = PointsInPolygon(mesh, e.region);
        if (region.empty())
        {
          return "the region holds no point of the field";
        }
      }
      ApplyMatrixAction(e.type == EditType::Rotate ? MatrixActionKind::Rotate
                                                   : MatrixActionKind::Reflect,
        e.angle, u, v, static_cast<std::size_t>(mesh.NumberOfPoints()), region);
      return {};
    }
    case EditType::Smooth:
    {
      SmoothingOptions options;
      options.iterations = e.iterations;
      options.weights = e.uniform ? LaplacianWeights::Uniform : LaplacianWeights::Cotangent;
      return SmoothRegion(
        mesh, PointsInPolygon(mesh, e.region), { mu, u, v }, options);
    }
    case EditType::Cancel:
    case EditType::Move:
    {
      const std::vector<DegeneratePoint> points = FindDegeneratePoints(mesh, u, v);
      if (points.empty())
      {
        return "the field has no degenerate points";
      }
      const DegeneratePoint& a = points[NearestDegeneratePoint(points, e.first[0], e.first[1])];
      TopologicalEditOptions options;
      options.minimumRadius = e.radius;
      const TopologicalEditResult r = e.type == EditType::Cancel
        ? CancelPair(mesh, u, v, a,
            points[NearestDegeneratePoint(points, e.second[0], e.second[1])], points, options)
        : MovePoint(mesh, u, v, a, e.second[0], e.second[1], points, options);
      return r.why;
    }
  }
  return "unknown edit";
}
} // namespace

std::string ApplyEdits(const std::vector<FieldEdit>& edits, const TriangleMesh& mesh,
  double* mu, double* u, double* v)
{
  for (std::size_t k = 0; k < edits.size(); ++k)
  {
    const std::string why = Apply(edits[k], mesh, mu, u, v);
    if (!why.empty())
    {
      return "edits[" + std::to_string(k) + "]: " + why;
    }
  }
  return {};
}

} // namespace tfd
