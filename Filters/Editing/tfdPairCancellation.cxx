#include "tfdPairCancellation.h"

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
  this->UsePositions = true;
  this->PointIds[0] = this->PointIds[1] = -1;
  this->Modified();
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
    return "no such pair of degenerate points (the field has " + std::to_string(n) +
      "; give two ids from 0 to " + std::to_string(n - 1) + " or two positions)";
  }
  tfd::TopologicalEditOptions options;
  options.minimumRadius = this->MinimumRadius;
  const tfd::TopologicalEditResult result =
    tfd::CancelPair(mesh, u.data(), v.data(), points[a], points[b], points, options);
  this->ChangedPoints = static_cast<vtkIdType>(result.regionPoints);
  this->CancelledIds[0] = result.why.empty() ? a : -1;
  this->CancelledIds[1] = result.why.empty() ? b : -1;
  return result.why.empty() ? std::string() : "cannot cancel points " + std::to_string(a) +
      " and " + std::to_string(b) + ": " + result.why;
}

void tfdPairCancellation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "PointIds: " << this->PointIds[0] << ", " << this->PointIds[1] << "\n";
  os << indent << "MinimumRadius: " << this->MinimumRadius << "\n";
}
