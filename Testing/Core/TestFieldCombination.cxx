// Eq. 3 of paper 2 (FieldCombination.h): the pixel-by-pixel combination against the equation
// written out here.
#include "detail/FieldCombination.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <vector>

namespace
{
// The fields of one run, filled at random with the cases eq. 3 treats apart mixed in: a zero
// direction, a structure tensor of zero trace, e_1 below the floor, d_L on a line, and pixels at
// d_L^max and d_U^max with no gradient, where no weight is positive.
struct RunFields
{
  std::vector<float> lineDistance, lineDirection, user, structure;
  std::vector<tfd::SymmetricTensor> tensors;
  std::vector<double> lineWeights, userWeights, colorWeights;

  RunFields(std::mt19937& rng, int n, float lineMax)
  {
    std::uniform_real_distribution<float> u(-1.0f, 1.0f), d(0.0f, 1.0f);
    std::uniform_int_distribution<int> pick(0, 9);
    for (int i = 0; i < n; ++i)
    {
      const int c = pick(rng);
      lineDistance.push_back(c == 0 ? lineMax : c == 1 ? 0.0f : d(rng) * lineMax);
      lineDirection.push_back(c == 2 ? 0.0f : u(rng));
      lineDirection.push_back(c == 2 ? 0.0f : u(rng));
      const double a = u(rng), b = u(rng);
      const double n2 = a * a + b * b + 1e-3;
      user.push_back(static_cast<float>(a * a / n2));
      user.push_back(static_cast<float>(a * b / n2));
      user.push_back(static_cast<float>(1.0 - a * a / n2));
      user.push_back(c == 0 ? 50.0f : d(rng) * 50.0f);
      const float gx = c == 3 ? 0.0f : u(rng), gy = c == 3 ? 0.0f : u(rng);
      structure.push_back(gx * gx);
      structure.push_back(gx * gy);
      structure.push_back(gy * gy);
      structure.push_back(c == 0 || c == 4 ? 1e-12f : gx * gx + gy * gy);
    }
    tensors.assign(static_cast<std::size_t>(n), { 7.0, 7.0, 7.0 });
    lineWeights.assign(static_cast<std::size_t>(n), 7.0);
    userWeights = lineWeights;
    colorWeights = lineWeights;
  }

  tfd::detail::CombineRun Run(bool line, bool user, float lineMax, double band)
  {
    tfd::detail::CombineRun r;
    if (line)
    {
      r.lineDistance = lineDistance.data();
      r.lineDirection = lineDirection.data();
      r.lineMax = lineMax;
      r.lineScale = tfd::detail::FallingScale(lineMax);
    }
    if (user)
    {
      r.user = this->user.data();
      r.userMax = 50.0f;
      r.userScale = tfd::detail::FallingScale(50.0f);
    }
    r.structure = structure.data();
    r.colorFloor = 1e-10;
    r.colorScale = 0.5;
    r.band = band;
    r.tensors = tensors.data();
    r.lineWeights = lineWeights.data();
    r.userWeights = userWeights.data();
    r.colorWeights = colorWeights.data();
    return r;
  }
};

bool SameBits(double a, double b)
{
  return std::memcmp(&a, &b, sizeof a) == 0;
}
} // namespace

TEST(FieldCombination, PixelsFollowEquationThree)
{
  // w = (w_L T_L + w_U T_U + w_C T_C) / (w_L + w_U + w_C), turned by 90 degrees, with the
  // weights of the header written out independently.
  std::mt19937 rng(3);
  const float lineMax = 20.0f;
  const double band = 6.0;
  RunFields f(rng, 400, lineMax);
  tfd::detail::CombinePixels(f.Run(true, true, lineMax, band), 0, 400);
  int mixed = 0, none = 0;
  for (std::size_t i = 0; i < 400; ++i)
  {
    const double dl = f.lineDistance[i];
    const double fade = dl < band ? (dl / band) * (dl / band) : 1.0;
    const double wl = 1.0 - dl / lineMax;
    const float* u = f.user.data() + 4 * i;
    const double wu = fade * (1.0 - u[3] / 50.0);
    const double e1 = f.structure[4 * i + 3];
    const double confidence = e1 > 1e-10 ? std::min(1.0, 0.5 * e1) : 0.0;
    const double wc = fade * std::max(confidence - wl, 0.0);
    EXPECT_NEAR(f.lineWeights[i], wl, 1e-12);
    EXPECT_NEAR(f.userWeights[i], wu, 1e-12);
    EXPECT_NEAR(f.colorWeights[i], wc, 1e-12);
    const double vx = f.lineDirection[2 * i], vy = f.lineDirection[2 * i + 1];
    const double n2 = vx * vx + vy * vy;
    const double lxx = n2 > 0.0 ? vx * vx / n2 : 0.0, lxy = n2 > 0.0 ? vx * vy / n2 : 0.0;
    const double lyy = n2 > 0.0 ? vy * vy / n2 : 0.0;
    const double trace = double(f.structure[4 * i]) + f.structure[4 * i + 2];
    const double cxx = trace > 0.0 ? f.structure[4 * i] / trace : 0.0;
    const double cxy = trace > 0.0 ? f.structure[4 * i + 1] / trace : 0.0;
    const double cyy = trace > 0.0 ? f.structure[4 * i + 2] / trace : 0.0;
    const double sum = wl + wu + wc;
    const tfd::SymmetricTensor& t = f.tensors[i];
    if (!(sum > 0.0))
    {
      EXPECT_EQ(t.xx, 0.0);
      EXPECT_EQ(t.xy, 0.0);
      EXPECT_EQ(t.yy, 0.0);
      ++none;
      continue;
    }
    EXPECT_NEAR(t.yy, (wl * lxx + wu * u[0] + wc * cxx) / sum, 1e-12);
    EXPECT_NEAR(t.xy, -(wl * lxy + wu * u[1] + wc * cxy) / sum, 1e-12);
    EXPECT_NEAR(t.xx, (wl * lyy + wu * u[2] + wc * cyy) / sum, 1e-12);
    mixed += wl > 0.0 && wu > 0.0 && wc > 0.0;
  }
  EXPECT_GT(mixed, 20); // all three fields in the sum
  EXPECT_GT(none, 0);   // at d_L^max and d_U^max with no gradient
}
