// ClosedForm: the paper's basis matrices written out directly (paper 1, eq. 5, eq. 6 and the
// matrices after it, the N-th order formula), independent of tfd's complex-number evaluator,
// so the tests compare two implementations.
#ifndef tfd_Testing_ClosedForm_h
#define tfd_Testing_ClosedForm_h

#include "DesignElement.h"

#include <Eigen/Core>

#include <cmath>

namespace tfdtest
{

inline Eigen::Matrix2d Rotation(double a)
{
  Eigen::Matrix2d r;
  r << std::cos(a), -std::sin(a), std::sin(a), std::cos(a);
  return r;
}

/// The unrotated, undecayed basis tensor at local coordinates (x, y).
inline Eigen::Matrix2d Basis(const tfd::DesignElement& e, double x, double y)
{
  Eigen::Matrix2d t;
  switch (e.type)
  {
    case tfd::ElementType::Wedge:
      t << x, y, y, -x;
      break;
    case tfd::ElementType::Trisector:
      t << x, -y, -y, -x;
      break;
    case tfd::ElementType::Node:
      t << x * x - y * y, 2 * x * y, 2 * x * y, -(x * x - y * y);
      break;
    case tfd::ElementType::Center:
      t << y * y - x * x, -2 * x * y, -2 * x * y, -(y * y - x * x);
      break;
    case tfd::ElementType::Saddle:
      t << x * x - y * y, -2 * x * y, -2 * x * y, -(x * x - y * y);
      break;
    case tfd::ElementType::Order:
    {
      const int n = e.order;
      const double d = std::hypot(x, y);
      const double th = std::atan2(y, x);
      const double dn = std::pow(d, n);
      const auto& m = e.matrix;
      const double p = m[0] * std::cos(n * th) + m[1] * std::sin(n * th);
      const double q = m[2] * std::cos(n * th) + m[3] * std::sin(n * th);
      t << dn * p, dn * q, dn * q, -dn * p;
      break;
    }
    case tfd::ElementType::Regular:
    {
      const double th0 = 2.0 * std::atan2(e.direction[1], e.direction[0]);
      t << std::cos(th0), std::sin(th0), std::sin(th0), -std::cos(th0);
      t *= e.magnitude;
      break;
    }
  }
  return t;
}

/// The element's full contribution at (px, py): s exp(-d |p - p0|^2) R T(R^-1 (p - p0)) R^T,
/// with the twist turning the values.
inline Eigen::Matrix2d Contribution(const tfd::DesignElement& e, double decay, double px, double py)
{
  const Eigen::Vector2d z(px - e.center[0], py - e.center[1]);
  const Eigen::Matrix2d r = Rotation(e.rotation);
  const Eigen::Vector2d q = r.transpose() * z;
  const double twist = e.type == tfd::ElementType::Regular ? 0.0 : e.twist;
  const Eigen::Matrix2d rt = r * Rotation(twist);
  return e.scale * std::exp(-decay * z.squaredNorm()) * rt * Basis(e, q.x(), q.y()) *
    rt.transpose();
}

/// Angle between two lines given by direction vectors, in [0, pi/2].
inline double LineAngle(const Eigen::Vector2d& a, const Eigen::Vector2d& b)
{
  return std::atan2(std::abs(a.x() * b.y() - a.y() * b.x()), std::abs(a.dot(b)));
}

} // namespace tfdtest

#endif
