// Rotations: random proper rotations of 3D space for the surface tests (row major).
#ifndef tfd_Testing_Rotations_h
#define tfd_Testing_Rotations_h

#include <array>
#include <cmath>
#include <random>

namespace tfdtest
{

/// A uniformly random rotation: the unit quaternion of four normal deviates.
inline std::array<double, 9> RandomRotation(std::mt19937& random)
{
  std::normal_distribution<double> normal;
  double w = normal(random), x = normal(random), y = normal(random), z = normal(random);
  const double n = std::sqrt(w * w + x * x + y * y + z * z);
  w /= n;
  x /= n;
  y /= n;
  z /= n;
  return { 1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y), 2 * (x * y + w * z),
    1 - 2 * (x * x + z * z), 2 * (y * z - w * x), 2 * (x * z - w * y), 2 * (y * z + w * x),
    1 - 2 * (x * x + y * y) };
}

} // namespace tfdtest

#endif
