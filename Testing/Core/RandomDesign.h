// RandomDesign: reproducible random designs for property tests.
#ifndef tfd_Testing_RandomDesign_h
#define tfd_Testing_RandomDesign_h

#include "Design.h"

#include <random>

namespace tfdtest
{

/// A design of `count` elements of every type in [-1, 1]^2 with random rotation, scale, decay,
/// twist, regular directions and order-N matrices (full rank).
inline tfd::Design RandomDesign(std::mt19937& rng, int count)
{
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> angle(-3.14159, 3.14159);
  std::uniform_int_distribution<int> type(0, 6);
  std::uniform_int_distribution<int> order(1, 6);
  tfd::Design d;
  d.decay = 1.5;
  for (int k = 0; k < count; ++k)
  {
    tfd::DesignElement e;
    e.type = static_cast<tfd::ElementType>(type(rng));
    e.center = { unit(rng), unit(rng) };
    e.rotation = angle(rng);
    e.scale = 0.5 + 0.5 * (unit(rng) + 1.0);
    if (k % 2)
    {
      e.decay = 1.0 + unit(rng) * 0.5;
    }
    if (e.type != tfd::ElementType::Regular)
    {
      e.twist = k % 3 == 0 ? angle(rng) : 0.0;
    }
    e.direction = { unit(rng), unit(rng) + 1.5 };
    e.magnitude = 0.5 + 0.5 * (unit(rng) + 1.0);
    e.order = order(rng);
    do
    {
      e.matrix = { unit(rng), unit(rng), unit(rng), unit(rng) };
    } while (std::abs(e.matrix[0] * e.matrix[3] - e.matrix[1] * e.matrix[2]) < 0.1);
    d.elements.push_back(e);
  }
  return d;
}

} // namespace tfdtest

#endif
