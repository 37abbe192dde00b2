#include "tfdMatrixAction.h"

#include "MatrixAction.h"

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

void tfdMatrixAction::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Action: " << (this->Action == ROTATE ? "rotate" : "reflect") << "\n";
  os << indent << "Angle: " << this->Angle << "\n";
}
