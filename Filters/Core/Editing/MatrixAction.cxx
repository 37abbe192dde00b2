#include "MatrixAction.h"

#include <cmath>

namespace tfd
{

namespace
{
inline void Act(MatrixActionKind kind, double c, double s, double& u, double& v)
{
  // (c, s) = e^{2 i theta}; rotation multiplies w by it, reflection multiplies conj(w).
  const double vv = kind == MatrixActionKind::Rotate ? v : -v;
  const double nu = c * u - s * vv;
  const double nv = s * u + c * vv;
  u = nu;
  v = nv;
}
} // namespace

void ApplyMatrixAction(MatrixActionKind kind, double theta, double* u, double* v, std::size_t n,
  const std::vector<std::int64_t>& points)
{
  const double c = std::cos(2.0 * theta), s = std::sin(2.0 * theta);
  if (points.empty())
  {
    for (std::size_t k = 0; k < n; ++k)
    {
      Act(kind, c, s, u[k], v[k]);
    }
    return;
  }
  for (std::int64_t k : points)
  {
    Act(kind, c, s, u[k], v[k]);
  }
}

} // namespace tfd
