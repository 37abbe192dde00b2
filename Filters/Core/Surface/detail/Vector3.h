// Vector3: the few 3D vector operations the surface sources share (SurfaceMesh::Vector).
// Internal to tfdCoreSurface and its tests.
#ifndef tfd_SurfaceVector3_h
#define tfd_SurfaceVector3_h

#include <array>
#include <cmath>

namespace tfd
{
namespace detail
{
using Vector3 = std::array<double, 3>;

inline Vector3 Sub(const Vector3& a, const Vector3& b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
inline double Dot(const Vector3& a, const Vector3& b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
inline Vector3 Cross(const Vector3& a, const Vector3& b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
inline double Distance(const Vector3& a, const Vector3& b)
{
  const Vector3 d = Sub(a, b);
  return std::sqrt(Dot(d, d));
}

} // namespace detail
} // namespace tfd

#endif
