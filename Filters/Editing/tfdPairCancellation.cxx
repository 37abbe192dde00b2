#include "tfdPairCancellation.h"

#include "SurfaceEditing.h"
#include "TopologicalEditing.h"

#include "vtkObjectFactory.h"

#include <cmath>

vtkStandardNewMacro(tfdPairCancellation);


void tfdPairCancellation::SetPositions(double x1, double y1, double x2, double y2)
{
  this->Positions[0] = x1;
  this->Positions[1] = y1;
  this->Positions[2] = x2;
  this->Positions[3] = y2;
  this->Positions[4] = this->Positions[5] = 0.0;
  this->UsePositions = true;
  this->PointIds[0] = this->PointIds[1] = -1;
  this->Modified();
}

void tfdPairCancellation::SetSurfacePositions(
  double x1, double y1, double z1, double x2, double y2, double z2)
{
  this->SetPositions(x1, y1, x2, y2);
  this->Positions[4] = z1;
  this->Positions[5] = z2;
}

namespace
{
std::string NoPair(int n)
{
  return "no such pair of degenerate points (the field has " + std::to_string(n) +
    "; give two ids from 0 to " + std::to_string(n - 1) + " or two positions)";
}

std::string CannotCancel(int a, int b, const std::string& why)
{
  return "cannot cancel points " + std::to_string(a) + " and " + std::to_string(b) + ": " + why;
}
} // namespace

std::string tfdPairCancellation::EditSurface(const tfd::SurfaceTransport& transport,
  const tfd::PolarMapper& mapper, const std::vector<std::int64_t>&, bool, tfd::SurfaceField& field)
{
  const auto points = tfd::FindSurfaceDegeneratePoints(transport, field);
  int a = this->PointIds[0], b = this->PointIds[1];
  if ((a < 0 || b < 0) && this->UsePositions)
  {
    a = tfd::NearestSurfaceDegeneratePoint(
      points, { this->Positions[0], this->Positions[1], this->Positions[4] });
    b = tfd::NearestSurfaceDegeneratePoint(
      points, { this->Positions[2], this->Positions[3], this->Positions[5] });
  }
  const int n = static_cast<int>(points.size());
  if (a < 0 || b < 0 || a >= n || b >= n)
  {
    return NoPair(n);
  }
  tfd::TopologicalEditOptions options;
  options.minimumRadius = this->MinimumRadius;
  const tfd::SurfaceEditResult result =
    tfd::CancelSurfacePair(transport, mapper, field, points[a], points[b], points, options);
  this->ChangedPoints = static_cast<vtkIdType>(result.regionPoints);
  this->CancelledIds[0] = result.why.empty() ? a : -1;
  this->CancelledIds[1] = result.why.empty() ? b : -1;
  return result.why.empty() ? std::string() : CannotCancel(a, b, result.why);
}

std::string tfdPairCancellation::Edit(const tfd::TriangleMesh& mesh,
  const std::vector<std::int64_t>&, bool, std::vector<double>&, std::vector<double>& u,
  std::vector<double>& v)
{
  if (const std::string why = tfd::CheckMinimumRadius(this->MinimumRadius); !why.empty())
  {
    return why;
  }
  const auto points = tfd::FindDegeneratePoints(mesh, u.data(), v.data());
  int a = this->PointIds[0], b = this->PointIds[1];
  if ((a < 0 || b < 0) && this->UsePositions)
  {
    a = tfd::NearestDegeneratePoint(points, this->Positions[0], this->Positions[1]);
    b = tfd::NearestDegeneratePoint(points, this->Positions[2], this->Positions[3]);
  }
  const int n = static_cast<int>(points.size());
  if (a < 0 || b < 0 || a >= n || b >= n)
  {
    return NoPair(n);
  }
  tfd::TopologicalEditOptions options;
  options.minimumRadius = this->MinimumRadius;
  const tfd::TopologicalEditResult result =
    tfd::CancelPair(mesh, u.data(), v.data(), points[a], points[b], points, options);
  this->ChangedPoints = static_cast<vtkIdType>(result.regionPoints);
  this->CancelledIds[0] = result.why.empty() ? a : -1;
  this->CancelledIds[1] = result.why.empty() ? b : -1;
  return result.why.empty() ? std::string() : CannotCancel(a, b, result.why);
}

void tfdPairCancellation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PointIds: " << this->PointIds[0] << ", " << this->PointIds[1] << "\n";
  os << indent << "MinimumRadius: " << this->MinimumRadius << "\n";
}
