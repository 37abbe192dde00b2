#include "tfdMatrixAction.h"

#include "MatrixAction.h"
#include "SurfaceEditing.h"

#include "vtkObjectFactory.h"

#include <cmath>

vtkStandardNewMacro(tfdMatrixAction);

std::string tfdMatrixAction::Edit(const tfd::TriangleMesh&, const std::vector<std::int64_t>& region,
  bool whole, std::vector<double>&, std::vector<double>& u, std::vector<double>& v)
{
  if (!std::isfinite(this->Angle))
  {
    return "the angle must be a finite number";
  }
  tfd::ApplyMatrixAction(this->Action == ROTATE ? tfd::MatrixActionKind::Rotate
                                                : tfd::MatrixActionKind::Reflect,
    this->Angle, u.data(), v.data(), u.size(), whole ? std::vector<std::int64_t>() : region);
  return {};
}

void tfdMatrixAction::SetReflectionAxisPoint(double x, double y, double z)
{
  this->AxisPoint[0] = x;
  this->AxisPoint[1] = y;
  this->AxisPoint[2] = z;
  this->HasAxisPoint = true;
  this->Modified();
}

void tfdMatrixAction::SetReflectionAxisDirection(double x, double y, double z)
{
  this->AxisDirection[0] = x;
  this->AxisDirection[1] = y;
  this->AxisDirection[2] = z;
  this->HasAxisDirection = true;
  this->Modified();
}

void tfdMatrixAction::UnsetReflectionAxis()
{
  this->HasAxisPoint = this->HasAxisDirection = false;
  this->Modified();
}

std::string tfdMatrixAction::EditSurface(const tfd::SurfaceTransport&,
  const tfd::PolarMapper& mapper, const std::vector<std::int64_t>& region, bool whole,
  tfd::SurfaceField& field)
{
  tfd::SurfaceReflectionAxis axis;
  if (this->HasAxisPoint)
  {
    axis.point = tfd::SurfaceMesh::Vector{ this->AxisPoint[0], this->AxisPoint[1], this->AxisPoint[2] };
  }
  if (this->HasAxisDirection)
  {
    axis.direction =
      tfd::SurfaceMesh::Vector{ this->AxisDirection[0], this->AxisDirection[1], this->AxisDirection[2] };
  }
  return tfd::ApplySurfaceMatrixAction(mapper,
    this->Action == ROTATE ? tfd::MatrixActionKind::Rotate : tfd::MatrixActionKind::Reflect,
    this->Angle, whole ? std::vector<std::int64_t>() : region, field, axis);
}

void tfdMatrixAction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Action: " << (this->Action == ROTATE ? "rotate" : "reflect") << "\n";
  os << indent << "Angle: " << this->Angle << "\n";
}
