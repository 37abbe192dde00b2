// The user field's five-nearest kernel (NearestLanes.h): its plain C++ twin against a
// brute-force ranking and eq. 5 in double precision, and its vector build (simd/VectorLanes.h,
// and its x86-64-v3 build where that runs) bit for bit against the twin.
#include "detail/NearestLanes.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

namespace
{
struct Candidates
{
  std::vector<float> ex, ey2;
  int stride = 0;
  std::vector<float> tensors; // three rows of `stride` (xx, xy, yy), unit trace
};

// Candidates on a coarse grid (many equal distances) or anywhere, each with the tensor of a
// random direction.
Candidates RandomCandidates(std::mt19937& rng, int n, bool grid)
{
  std::uniform_real_distribution<float> u(-20.0f, 20.0f), angle(0.0f, 3.14159265f);
  Candidates c;
  c.stride = tfd::NearestTensorStride(n);
  c.tensors.assign(3 * static_cast<std::size_t>(c.stride), 0.0f);
  for (int i = 0; i < n; ++i)
  {
    const float x = grid ? std::round(u(rng) / 4.0f) * 4.0f : u(rng);
    const float y = grid ? std::round(u(rng) / 4.0f) * 4.0f : u(rng);
    c.ex.push_back(x);
    c.ey2.push_back(y * y);
    const float a = angle(rng);
    c.tensors[static_cast<std::size_t>(i)] = std::cos(a) * std::cos(a);
    c.tensors[static_cast<std::size_t>(c.stride + i)] = std::cos(a) * std::sin(a);
    c.tensors[static_cast<std::size_t>(2 * c.stride + i)] = std::sin(a) * std::sin(a);
  }
  return c;
}

struct Result
{
  int rank[5 * tfd::NearestLanes];
  float nearest[tfd::NearestLanes];
  float basis[4 * tfd::NearestLanes];
  float mean[3 * tfd::NearestLanes];
};

Result RunKernel(const Candidates& c, float first, float invLength, bool portable)
{
  Result r{};
  tfd::FiveNearestBasis(c.ex.data(), c.ey2.data(), static_cast<int>(c.ex.size()), first,
    invLength, c.tensors.data(), c.stride, r.rank, r.nearest, r.basis, r.mean, portable);
  return r;
}
} // namespace

TEST(NearestLanes, TwinRanksLikeAStableSortAndGivesTheBasis)
{
  std::mt19937 rng(7);
  const float invLength = 0.2f;
  for (int trial = 0; trial < 400; ++trial)
  {
    const int n = 5 + trial % 76;
    const Candidates c = RandomCandidates(rng, n, trial % 2 == 0);
    const float first = static_cast<float>(trial % 9) - 4.0f;
    const Result r = RunKernel(c, first, invLength, true);
    for (int lane = 0; lane < tfd::NearestLanes; ++lane)
    {
      const float px = first + static_cast<float>(lane);
      std::vector<float> d(c.ex.size());
      for (std::size_t i = 0; i < d.size(); ++i)
      {
        const float dx = c.ex[i] - px;
        d[i] = dx * dx + c.ey2[i];
      }
      std::vector<int> order(d.size());
      std::iota(order.begin(), order.end(), 0);
      std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return d[a] < d[b]; });
      // The five smallest distances in order (of equal ones any may be kept), no candidate
      // twice.
      std::vector<int> kept;
      for (int s = 0; s < 5; ++s)
      {
        const int id = r.rank[s * tfd::NearestLanes + lane];
        ASSERT_GE(id, 0);
        ASSERT_LT(id, n);
        ASSERT_EQ(d[id], d[order[s]]) << "trial " << trial << ", lane " << lane << ", rank " << s;
        kept.push_back(id);
      }
      std::sort(kept.begin(), kept.end());
      EXPECT_TRUE(std::adjacent_find(kept.begin(), kept.end()) == kept.end()) << trial;
      const double d0 = std::sqrt(static_cast<double>(d[order[0]]));
      EXPECT_NEAR(r.nearest[lane], d0, 1e-6 * (1.0 + d0));
      for (int s = 1; s < 5; ++s)
      {
        const double expected =
          std::exp(-(std::sqrt(static_cast<double>(d[order[s]])) - d0) * invLength);
        EXPECT_NEAR(r.basis[(s - 1) * tfd::NearestLanes + lane], expected, 1e-6 * expected);
      }
      // Eq. 5 over the ranks kept, in double precision.
      double sum[3] = { 0.0, 0.0, 0.0 }, weights = 0.0;
      for (int s = 0; s < 5; ++s)
      {
        const int id = r.rank[s * tfd::NearestLanes + lane];
        const double b = std::exp(-(std::sqrt(static_cast<double>(d[id])) - d0) * invLength);
        for (int k = 0; k < 3; ++k)
        {
          sum[k] += b * c.tensors[static_cast<std::size_t>(k * c.stride + id)];
        }
        weights += b;
      }
      for (int k = 0; k < 3; ++k)
      {
        EXPECT_NEAR(r.mean[k * tfd::NearestLanes + lane], sum[k] / weights, 1e-6)
          << "trial " << trial << ", lane " << lane << ", component " << k;
      }
    }
  }
}

// The vector build gives the twin's bits (where TFD_SIMD is off both calls run the twin, and the
// test still checks that the call is deterministic).
TEST(NearestLanes, BuildsGiveTheSameBits)
{
  std::mt19937 rng(11);
  int compared = 0;
  for (int trial = 0; trial < 400; ++trial)
  {
    const Candidates c = RandomCandidates(rng, 5 + trial % 76, trial % 3 == 0);
    const float first = static_cast<float>(trial % 13) - 6.0f;
    const Result base = RunKernel(c, first, 0.2f, true);
    const Result r = RunKernel(c, first, 0.2f, false);
    for (int lane = 0; lane < tfd::NearestLanes; ++lane)
    {
      EXPECT_EQ(r.nearest[lane], base.nearest[lane]) << "trial " << trial;
      for (int s = 0; s < 5; ++s)
      {
        const int at = s * tfd::NearestLanes + lane;
        EXPECT_EQ(r.rank[at], base.rank[at]) << "trial " << trial;
      }
      for (int s = 0; s < 4; ++s)
      {
        const int at = s * tfd::NearestLanes + lane;
        EXPECT_EQ(r.basis[at], base.basis[at]) << "trial " << trial;
      }
      for (int s = 0; s < 3; ++s)
      {
        const int at = s * tfd::NearestLanes + lane;
        EXPECT_EQ(r.mean[at], base.mean[at]) << "trial " << trial;
      }
      ++compared;
    }
  }
  EXPECT_GT(compared, 3000);
}

TEST(NearestLanes, ExponentialMatchesTheLibraryDownToItsFloor)
{
  for (float x = 0.0f; x > -100.0f; x -= 0.37f)
  {
    const float in[4] = { x, x / 2.0f, x / 3.0f, x / 5.0f };
    float out[4];
    tfd::ExpLanes4(in, out);
    for (int i = 0; i < 4; ++i)
    {
      const double expected = std::exp(static_cast<double>(std::max(in[i], -87.0f)));
      EXPECT_NEAR(out[i], expected, 3e-7 * expected) << in[i];
    }
  }
}
