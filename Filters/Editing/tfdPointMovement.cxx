#include "tfdPointMovement.h"

#include "SurfaceEditing.h"
#include "TopologicalEditing.h"

#include "vtkObjectFactory.h"

#include <cmath>

vtkStandardNewMacro(tfdPointMovement);

void tfdPointMovement::SetPosition(double x, double y)
{
  this->Position[0] = x;
  this->Position[1] = y;
  this->PositionZ = 0.0;
  this->UsePosition = true;
  this->PointId = -1;
  this->Modified();
}

void tfdPointMovement::SetSurfacePosition(double x, double y, double z)
{
  this->SetPosition(x, y);
  this->PositionZ = z;
}

std::string tfdPointMovement::EditSurface(const tfd::SurfaceTransport& transport,
  const tfd::PolarMapper& mapper, const std::vector<std::int64_t>&, bool, tfd::SurfaceField& field)
{
  const auto points = tfd::FindSurfaceDegeneratePoints(transport, field);
  int id = this->PointId;
  if (id < 0 && this->UsePosition)
  {
    id = tfd::NearestSurfaceDegeneratePoint(
      points, { this->Position[0], this->Position[1], this->PositionZ });
  }
  const int n = static_cast<int>(points.size());
  if (id < 0 || id >= n)
  {
    return "no such degenerate point (the field has " + std::to_string(n) + ")";
  }
  tfd::TopologicalEditOptions options;
  options.minimumRadius = this->MinimumRadius;
  const tfd::SurfaceEditResult result = tfd::MoveSurfacePoint(transport, mapper, field,
    points[id], { this->SurfaceTarget[0], this->SurfaceTarget[1], this->SurfaceTarget[2] }, points,
    options);
  this->ChangedPoints = static_cast<vtkIdType>(result.regionPoints);
  return result.why.empty() ? std::string()
                            : "cannot move point " + std::to_string(id) + ": " + result.why;
}

std::string tfdPointMovement::Edit(const tfd::TriangleMesh& mesh, const std::vector<std::int64_t>&,
  bool, std::vector<double>&, std::vector<double>& u, std::vector<double>& v)
{
  if (const std::string why = tfd::CheckMinimumRadius(this->MinimumRadius); !why.empty())
  {
    return why;
  }
  const auto points = tfd::FindDegeneratePoints(mesh, u.data(), v.data());
  int id = this->PointId;
  if (id < 0 && this->UsePosition)
  {
    id = tfd::NearestDegeneratePoint(points, this->Position[0], this->Position[1]);
  }
  const int n = static_cast<int>(points.size());
  if (id < 0 || id >= n)
  {
    return "no such degenerate point (the field has " + std::to_string(n) + ")";
  }
  if (!std::isfinite(this->Target[0]) || !std::isfinite(this->Target[1]))
  {
    return "the target must be finite";
  }
  tfd::TopologicalEditOptions options;
  options.minimumRadius = this->MinimumRadius;
  const tfd::TopologicalEditResult result = tfd::MovePoint(
    mesh, u.data(), v.data(), points[id], this->Target[0], this->Target[1], points, options);
  this->ChangedPoints = static_cast<vtkIdType>(result.regionPoints);
  return result.why.empty() ? std::string()
                            : "cannot move point " + std::to_string(id) + ": " + result.why;
}

void tfdPointMovement::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PointId: " << this->PointId << "\n";
  os << indent << "Target: (" << this->Target[0] << ", " << this->Target[1] << ")\n";
  os << indent << "MinimumRadius: " << this->MinimumRadius << "\n";
}
