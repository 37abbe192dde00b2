#include "GeodesicSweep.h"

#include "CpuFeatures.h"

#include <opencv2/core/hal/intrin.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <exception>
#include <limits>
#include <memory>
#include <mutex>
#include <thread>
#include <type_traits>

#if defined(__GNUC__) && defined(__x86_64__)
#include <immintrin.h>
// The sweep's AVX-512 build of a pixel's steps, chosen at run time (CpuFeatures.h).
#define TFD_SWEEP_WIDE 1
#define TFD_SWEEP_TARGET __attribute__((target("avx512f")))
#else
#define TFD_SWEEP_WIDE 0
#endif

namespace tfd
{

namespace
{
// Image columns x0 .. x0 + n - 1 clamped into 0 .. w - 1; true when none needed clamping.
bool ClampedColumns(int x0, int n, int w, int* columns)
{
  for (int i = 0; i < n; ++i)
  {
    columns[i] = std::clamp(x0 + i, 0, w - 1);
  }
  return x0 >= 0 && x0 + n <= w;
}
} // namespace

void FillTileGrey(StepTile& tile, const float* grey, int w, int h)
{
  constexpr int S = StepTile::GreyStride;
  int columns[S];
  const bool inside = ClampedColumns(tile.X - 2, S, w, columns);
  for (int j = 0; j < S; ++j)
  {
    const float* row =
      grey + static_cast<std::size_t>(std::clamp(tile.Y - 2 + j, 0, h - 1)) * w;
    float* out = tile.Grey.data() + j * S;
    if (inside)
    {
      std::copy(row + columns[0], row + columns[0] + S, out);
      continue;
    }
    for (int i = 0; i < S; ++i)
    {
      out[i] = row[columns[i]];
    }
  }
}

void FillTileGradient(StepTile& tile, const float* gradient, int w, int h)
{
  constexpr int S = StepTile::GradientStride;
  int columns[S];
  const bool inside = ClampedColumns(tile.X - 1, S, w, columns);
  for (int j = 0; j < S; ++j)
  {
    const float* row =
      gradient + 2 * static_cast<std::size_t>(std::clamp(tile.Y - 1 + j, 0, h - 1)) * w;
    float* gx = tile.Gx.data() + j * S;
    float* gy = tile.Gy.data() + j * S;
    if (inside)
    {
      const float* in = row + 2 * columns[0];
      for (int i = 0; i < S; ++i)
      {
        gx[i] = in[2 * i];
        gy[i] = in[2 * i + 1];
      }
      continue;
    }
    for (int i = 0; i < S; ++i)
    {
      gx[i] = row[2 * columns[i]];
      gy[i] = row[2 * columns[i] + 1];
    }
  }
}

namespace
{
#if TFD_SWEEP_WIDE
// One row of TileSobel sixteen positions at a time, the same operations in the same order.
TFD_SWEEP_TARGET void TileSobelRowWide(
  const float* up, const float* mid, const float* dn, float* gx, float* gy)
{
  constexpr int G = StepTile::GradientStride;
  const __m512 two = _mm512_set1_ps(2.0f), eighth = _mm512_set1_ps(0.125f);
  for (int i = 0; i < G; i += 16)
  {
    const __mmask16 m = G - i >= 16 ? __mmask16(0xffff) : __mmask16((1u << (G - i)) - 1u);
    const __m512 ul = _mm512_maskz_loadu_ps(m, up + i), ux = _mm512_maskz_loadu_ps(m, up + i + 1),
                 ur = _mm512_maskz_loadu_ps(m, up + i + 2);
    const __m512 ml = _mm512_maskz_loadu_ps(m, mid + i), mr = _mm512_maskz_loadu_ps(m, mid + i + 2);
    const __m512 dl = _mm512_maskz_loadu_ps(m, dn + i), dx = _mm512_maskz_loadu_ps(m, dn + i + 1),
                 dr = _mm512_maskz_loadu_ps(m, dn + i + 2);
    const __m512 vx = _mm512_mul_ps(eighth,
      _mm512_add_ps(
        _mm512_add_ps(_mm512_sub_ps(ur, ul), _mm512_mul_ps(two, _mm512_sub_ps(mr, ml))),
        _mm512_sub_ps(dr, dl)));
    const __m512 vy = _mm512_mul_ps(eighth,
      _mm512_add_ps(
        _mm512_add_ps(_mm512_sub_ps(dl, ul), _mm512_mul_ps(two, _mm512_sub_ps(dx, ux))),
        _mm512_sub_ps(dr, ur)));
    _mm512_mask_storeu_ps(gx + i, m, vx);
    _mm512_mask_storeu_ps(gy + i, m, vy);
  }
}
#endif
} // namespace

void TileSobel(StepTile& tile)
{
  // Gradient position (i, j) is grey position (i + 1, j + 1): the same sums in the same order as
  // SobelGradient, whose clamped neighbours at the border are the replicated values here.
  constexpr int G = StepTile::GradientStride, S = StepTile::GreyStride;
#if TFD_SWEEP_WIDE
  const bool wide = detail::HasAvx512();
#endif
  for (int j = 0; j < G; ++j)
  {
    const float* up = tile.Grey.data() + j * S;
    const float* mid = up + S;
    const float* dn = mid + S;
    float* gx = tile.Gx.data() + j * G;
    float* gy = tile.Gy.data() + j * G;
#if TFD_SWEEP_WIDE
    if (wide)
    {
      TileSobelRowWide(up, mid, dn, gx, gy);
      continue;
    }
#endif
    for (int i = 0; i < G; ++i)
    {
      const int l = i, x = i + 1, r = i + 2;
      gx[i] = 0.125f * ((up[r] - up[l]) + 2.0f * (mid[r] - mid[l]) + (dn[r] - dn[l]));
      gy[i] = 0.125f * ((dn[l] - up[l]) + 2.0f * (dn[x] - up[x]) + (dn[r] - up[r]));
    }
  }
}

namespace
{
// The eight steps stored with a pixel, in the order of its costs: up-left, up, up-right, left,
// right, down-left, down, down-right (the order of the sweep's neighbours).
constexpr int Steps = 8;
constexpr int StepDx[Steps] = { -1, 0, 1, -1, 1, -1, 0, 1 };
constexpr int StepDy[Steps] = { -1, -1, -1, 0, 0, 1, 1, 1 };

// The step cost of GeodesicSteps for pixels a and b, b = a + (dx, dy): sqrt(|d|^2 + gamma^2 a^2),
// a = max(|g . d|, |grey(b) - grey(a)|), g the mean gradient of a and b. Written for floats and
// for SIMD lanes with the same operations in the same order, so both give the same floats.
template <typename V>
V Cost(V gxa, V gxb, V gya, V gyb, V greyA, V greyB, V dx, V dy, V length2, V half, V gamma2)
{
  using std::abs;
  using std::max;
  using std::sqrt;
  using cv::v_abs;
  using cv::v_max;
  using cv::v_sqrt;
  const V mx = half * (gxa + gxb), my = half * (gya + gyb);
  V along;
  if constexpr (std::is_same<V, float>::value)
  {
    along = max(abs(mx * dx + my * dy), abs(greyB - greyA));
    return sqrt(length2 + gamma2 * along * along);
  }
  else
  {
    along = v_max(v_abs(mx * dx + my * dy), v_abs(greyB - greyA));
    return v_sqrt(length2 + gamma2 * along * along);
  }
}

// The costs of row j of the tile from column `first` to nx - 1 (the columns inside the image),
// eight per pixel, into out (the row's first pixel's costs).
void TileRowCosts(const StepTile& tile, int j, int first, int nx, float gamma2, float* out)
{
  constexpr int G = StepTile::GradientStride, S = StepTile::GreyStride;
  const float* Gx = tile.Gx.data();
  const float* Gy = tile.Gy.data();
  const float* Grey = tile.Grey.data();
  const int g0 = (j + 1) * G + 1, s0 = (j + 2) * S + 2; // the row's first pixel
  int i = first;
  using cv::v_float32x4;
  const v_float32x4 half = cv::v_setall_f32(0.5f), g2 = cv::v_setall_f32(gamma2);
  for (; i + 4 <= nx; i += 4)
  {
    const int ga = g0 + i, sa = s0 + i;
    const v_float32x4 gxa = cv::v_load(Gx + ga), gya = cv::v_load(Gy + ga);
    const v_float32x4 greyA = cv::v_load(Grey + sa);
    v_float32x4 c[Steps];
    for (int k = 0; k < Steps; ++k)
    {
      const int gb = ga + StepDy[k] * G + StepDx[k], sb = sa + StepDy[k] * S + StepDx[k];
      const float dx = static_cast<float>(StepDx[k]), dy = static_cast<float>(StepDy[k]);
      c[k] = Cost(gxa, cv::v_load(Gx + gb), gya, cv::v_load(Gy + gb), greyA,
        cv::v_load(Grey + sb), cv::v_setall_f32(dx), cv::v_setall_f32(dy),
        cv::v_setall_f32(dx * dx + dy * dy), half, g2);
    }
    v_float32x4 p[4], q[4];
    cv::v_transpose4x4(c[0], c[1], c[2], c[3], p[0], p[1], p[2], p[3]);
    cv::v_transpose4x4(c[4], c[5], c[6], c[7], q[0], q[1], q[2], q[3]);
    for (int k = 0; k < 4; ++k)
    {
      cv::v_store(out + Steps * (i + k), p[k]);
      cv::v_store(out + Steps * (i + k) + 4, q[k]);
    }
  }
  for (; i < nx; ++i)
  {
    const int ga = g0 + i, sa = s0 + i;
    for (int k = 0; k < Steps; ++k)
    {
      const int gb = ga + StepDy[k] * G + StepDx[k], sb = sa + StepDy[k] * S + StepDx[k];
      const float dx = static_cast<float>(StepDx[k]), dy = static_cast<float>(StepDy[k]);
      out[Steps * i + k] = Cost(Gx[ga], Gx[gb], Gy[ga], Gy[gb], Grey[sa], Grey[sb], dx, dy,
        dx * dx + dy * dy, 0.5f, gamma2);
    }
  }
}

// The costs of the tile's pixels inside the image, eight per pixel, into costs (8 w h floats).
void TileStepCosts(const StepTile& tile, int w, int h, float gamma2, float* costs)
{
  const int nx = std::min(StepTileSize, w - tile.X), ny = std::min(StepTileSize, h - tile.Y);
  for (int j = 0; j < ny; ++j)
  {
    TileRowCosts(tile, j, 0, nx, gamma2,
      costs + Steps * (static_cast<std::size_t>(tile.Y + j) * w + tile.X));
  }
}

#if TFD_SWEEP_WIDE
// Cost() in sixteen lanes, the same operations in the same order.
TFD_SWEEP_TARGET inline __m512 CostWide(__m512 gxa, __m512 gxb, __m512 gya, __m512 gyb,
  __m512 greyA, __m512 greyB, float dx, float dy, float gamma2)
{
  const __m512 half = _mm512_set1_ps(0.5f);
  const __m512 mx = _mm512_mul_ps(half, _mm512_add_ps(gxa, gxb));
  const __m512 my = _mm512_mul_ps(half, _mm512_add_ps(gya, gyb));
  const __m512 along = _mm512_max_ps(
    _mm512_abs_ps(_mm512_add_ps(_mm512_mul_ps(mx, _mm512_set1_ps(dx)),
      _mm512_mul_ps(my, _mm512_set1_ps(dy)))),
    _mm512_abs_ps(_mm512_sub_ps(greyB, greyA)));
  const __m512 g2 = _mm512_set1_ps(gamma2);
  return _mm512_sqrt_ps(_mm512_add_ps(
    _mm512_set1_ps(dx * dx + dy * dy), _mm512_mul_ps(_mm512_mul_ps(g2, along), along)));
}

// Four vectors of sixteen lanes (one step's costs for sixteen pixels each) as sixteen runs of
// four: out[m] holds pixels 4m .. 4m + 3, each pixel's four costs in one 128-bit lane.
TFD_SWEEP_TARGET inline void RunsOfFour(const __m512 (&c)[4], __m512 (&out)[4])
{
  const __m512 t0 = _mm512_unpacklo_ps(c[0], c[1]), t1 = _mm512_unpackhi_ps(c[0], c[1]);
  const __m512 t2 = _mm512_unpacklo_ps(c[2], c[3]), t3 = _mm512_unpackhi_ps(c[2], c[3]);
  const __m512 u0 =
    _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(t0), _mm512_castps_pd(t2)));
  const __m512 u1 =
    _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(t0), _mm512_castps_pd(t2)));
  const __m512 u2 =
    _mm512_castpd_ps(_mm512_unpacklo_pd(_mm512_castps_pd(t1), _mm512_castps_pd(t3)));
  const __m512 u3 =
    _mm512_castpd_ps(_mm512_unpackhi_pd(_mm512_castps_pd(t1), _mm512_castps_pd(t3)));
  // u0 holds pixels 0, 4, 8, 12 (one per 128-bit lane), u1 1, 5, 9, 13, and so on.
  const __m512 v0 = _mm512_shuffle_f32x4(u0, u1, 0x44), v1 = _mm512_shuffle_f32x4(u0, u1, 0xee);
  const __m512 v2 = _mm512_shuffle_f32x4(u2, u3, 0x44), v3 = _mm512_shuffle_f32x4(u2, u3, 0xee);
  out[0] = _mm512_shuffle_f32x4(v0, v2, 0x88);
  out[1] = _mm512_shuffle_f32x4(v0, v2, 0xdd);
  out[2] = _mm512_shuffle_f32x4(v1, v3, 0x88);
  out[3] = _mm512_shuffle_f32x4(v1, v3, 0xdd);
}

// TileStepCosts sixteen pixels at a time where a tile row has them; the rest as there.
TFD_SWEEP_TARGET void TileStepCostsWide(
  const StepTile& tile, int w, int h, float gamma2, float* costs)
{
  constexpr int G = StepTile::GradientStride, S = StepTile::GreyStride;
  const int nx = std::min(StepTileSize, w - tile.X), ny = std::min(StepTileSize, h - tile.Y);
  const float* Gx = tile.Gx.data();
  const float* Gy = tile.Gy.data();
  const float* Grey = tile.Grey.data();
  for (int j = 0; j < ny; ++j)
  {
    const int g0 = (j + 1) * G + 1, s0 = (j + 2) * S + 2; // the row's first pixel
    float* out = costs + Steps * (static_cast<std::size_t>(tile.Y + j) * w + tile.X);
    int i = 0;
    for (; i + 16 <= nx; i += 16)
    {
      const int ga = g0 + i, sa = s0 + i;
      const __m512 gxa = _mm512_loadu_ps(Gx + ga), gya = _mm512_loadu_ps(Gy + ga);
      const __m512 greyA = _mm512_loadu_ps(Grey + sa);
      // Each half of the steps: transpose 4 x 16 lanes into 16 runs of four (a[m], b[m]: pixels
      // 4m .. 4m + 3), then interleave the halves' runs into each pixel's eight.
      __m512 c[4], a[4], b[4];
#pragma GCC unroll 4
      for (int k = 0; k < 4; ++k)
      {
        const int gb = ga + StepDy[k] * G + StepDx[k], sb = sa + StepDy[k] * S + StepDx[k];
        c[k] = CostWide(gxa, _mm512_loadu_ps(Gx + gb), gya, _mm512_loadu_ps(Gy + gb), greyA,
          _mm512_loadu_ps(Grey + sb), static_cast<float>(StepDx[k]),
          static_cast<float>(StepDy[k]), gamma2);
      }
      RunsOfFour(c, a);
#pragma GCC unroll 4
      for (int k = 0; k < 4; ++k)
      {
        const int t = 4 + k;
        const int gb = ga + StepDy[t] * G + StepDx[t], sb = sa + StepDy[t] * S + StepDx[t];
        c[k] = CostWide(gxa, _mm512_loadu_ps(Gx + gb), gya, _mm512_loadu_ps(Gy + gb), greyA,
          _mm512_loadu_ps(Grey + sb), static_cast<float>(StepDx[t]),
          static_cast<float>(StepDy[t]), gamma2);
      }
      RunsOfFour(c, b);
      float* o = out + Steps * i;
#pragma GCC unroll 4
      for (int m = 0; m < 4; ++m)
      {
        // [a0 a1 b0 b1] -> [a0 b0 a1 b1]: pixel 4m and 4m + 1, then 4m + 2 and 4m + 3.
        const __m512 low = _mm512_shuffle_f32x4(a[m], b[m], 0x44);
        const __m512 high = _mm512_shuffle_f32x4(a[m], b[m], 0xee);
        _mm512_storeu_ps(o + 32 * m, _mm512_shuffle_f32x4(low, low, 0xd8));
        _mm512_storeu_ps(o + 32 * m + 16, _mm512_shuffle_f32x4(high, high, 0xd8));
      }
    }
    TileRowCosts(tile, j, i, nx, gamma2, out);
  }
}
#endif

void Pause(int spin)
{
  if (spin < 2048)
  {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
  }
  else
  {
    std::this_thread::yield(); // the other threads may share a core with us
  }
}

enum TileState : unsigned char
{
  Empty,
  Busy,
  Ready,
  Failed
};

// Thrown to unwind a thread once another one has failed.
struct SweepAborted
{
};

using Entry = GeodesicQueue::Entry;
using Buckets = GeodesicQueue::Buckets;
constexpr std::size_t Near = Buckets::Near;

// What the sweep's threads share.
struct SweepShared
{
  int W = 0, H = 0, TilesX = 0, Threads = 1;
  float* D = nullptr;
  float* C = nullptr;
  float Maximum = 0.0f, Gamma2 = 1.0f;
  const StepTilePreparer* Prepare = nullptr;
  std::unique_ptr<std::atomic<unsigned char>[]> Tiles;
  std::atomic<bool> Abort{ false };
  std::mutex ErrorMutex;
  std::exception_ptr Error;
  // The barrier between buckets; the last thread to arrive publishes the highest bucket queued.
  std::atomic<int> Arrived{ 0 };
  std::atomic<unsigned> Generation{ 0 };
  std::size_t Top = 0;
  std::vector<class SweepThread*> All;
};

template <bool Parallel>
inline float LoadD(const float* p)
{
  if constexpr (Parallel)
  {
    float v;
    __atomic_load(const_cast<float*>(p), &v, __ATOMIC_RELAXED);
    return v;
  }
  else
  {
    return *p;
  }
}

// Lowers *p to v when v is smaller; true when it did (the caller then queues the pixel, unless
// `before`, the value it lowered, lay in the same bucket already).
template <bool Parallel>
inline bool Lower(float* p, float v, float& before)
{
  if constexpr (Parallel)
  {
    __atomic_load(p, &before, __ATOMIC_RELAXED);
    while (v < before)
    {
      if (__atomic_compare_exchange(p, &before, &v, true, __ATOMIC_RELAXED, __ATOMIC_RELAXED))
      {
        return true;
      }
    }
    return false;
  }
  else
  {
    before = *p;
    if (v < before)
    {
      *p = v;
      return true;
    }
    return false;
  }
}

// floor(v) for a distance v >= 0; the largest index for +infinity and beyond what an index holds.
inline std::size_t BucketOf(float v)
{
  // Through a signed integer: one instruction, where an unsigned one needs several.
  return v < 1.0e18f ? static_cast<std::size_t>(static_cast<std::int64_t>(v))
                     : static_cast<std::size_t>(-1);
}

class SweepThread
{
public:
  SweepThread(SweepShared& shared, Buckets& buckets)
    : Shared(shared)
    , Queue(buckets)
  {
    const std::ptrdiff_t w = shared.W;
    const std::ptrdiff_t offset[8] = { -w - 1, -w, -w + 1, -1, 1, w - 1, w, w + 1 };
    std::copy(offset, offset + 8, Offset);
  }

  int Settled = 0;
  std::size_t Top = 0; // the highest bucket this thread queued in

  // Settles the pixels of every bucket, sharing each with the other threads.
  void RunParallel(int t)
  {
    SweepShared& s = Shared;
    for (std::size_t b = 0; b <= s.Top; ++b)
    {
      SetCurrent(b);
      std::size_t total = 0;
      for (const SweepThread* other : s.All)
      {
        total += other->NearList(b).size() + other->Queue.far[b].size();
      }
      constexpr std::size_t MinimumShare = 64; // fewer are not worth splitting
      const std::size_t parts =
        total >= MinimumShare * static_cast<std::size_t>(s.Threads) ? s.Threads : 1;
      const std::size_t part = static_cast<std::size_t>(t);
      if (part < parts)
      {
        std::size_t first = total * part / parts, last = total * (part + 1) / parts;
        for (const SweepThread* other : s.All)
        {
          const std::vector<Entry>* lists[2] = { &other->NearList(b), &other->Queue.far[b] };
          for (const std::vector<Entry>* list : lists)
          {
            const std::size_t n = list->size();
            SettleList<true>(*list, first, std::min(last, n));
            first = first > n ? first - n : 0;
            last = last > n ? last - n : 0;
          }
        }
      }
      Barrier();
      NearList(b).clear();
      Queue.far[b].clear();
    }
  }

  // The same on the calling thread alone, the queue growing as needed.
  void RunSequential()
  {
    RunBuckets([this](const std::vector<Entry>& list) { SettleList<false>(list, 0, list.size()); });
  }

#if TFD_SWEEP_WIDE
  // RunSequential with the eight steps of an interior pixel in one set of AVX-512 lanes: the same
  // sums, minima and queue entries as RelaxInterior, with a mask where it branches per
  // neighbour.
  void RunSequentialWide()
  {
    RunBuckets([this](const std::vector<Entry>& list) { SettleListWide(list); });
  }
#endif

private:
  // Settles bucket after bucket on the calling thread, settle(list) taking each list.
  template <typename Settle>
  void RunBuckets(Settle settle)
  {
    for (std::size_t b = 0; b <= Top; ++b)
    {
      SetCurrent(b);
      settle(NearList(b));
      NearList(b).clear();
      if (b < Queue.far.size() && !Queue.far[b].empty())
      {
        // Out of the array while settled: queueing far ahead may grow the array.
        std::vector<Entry> list = std::move(Queue.far[b]);
        settle(list);
        list.clear();
        Queue.far[b] = std::move(list);
      }
    }
  }

#if TFD_SWEEP_WIDE
  TFD_SWEEP_TARGET void SettleListWide(const std::vector<Entry>& list)
  {
    const Entry* entries = list.data();
    const std::size_t n = list.size();
    for (std::size_t k = 0; k < n; ++k)
    {
      if (k + Ahead < n)
      {
        PrefetchWide(entries[k + Ahead]);
      }
      SettleWide(entries[k]);
    }
  }

  // Prefetch without clamping at the image's edges: a prefetch never faults, and the addresses
  // are made as integers.
  inline __attribute__((always_inline)) void PrefetchWide(const Entry& e) const
  {
    const std::uintptr_t W = static_cast<std::uintptr_t>(Shared.W);
    const std::uintptr_t i = (e.position >> 16) * W + (e.position & 0xffffu);
    const std::uintptr_t d = reinterpret_cast<std::uintptr_t>(Shared.D);
    const std::uintptr_t c = reinterpret_cast<std::uintptr_t>(Shared.C);
    __builtin_prefetch(reinterpret_cast<const void*>(d + 4 * (i - W)));
    __builtin_prefetch(reinterpret_cast<const void*>(d + 4 * i));
    __builtin_prefetch(reinterpret_cast<const void*>(d + 4 * (i + W)));
    __builtin_prefetch(reinterpret_cast<const void*>(c + 4 * Steps * i));
  }

  TFD_SWEEP_TARGET inline __attribute__((always_inline)) void SettleWide(Entry e)
  {
    const std::uint32_t p = e.position;
    const int x = static_cast<int>(p & 0xffffu), y = static_cast<int>(p >> 16);
    const std::size_t i =
      static_cast<std::size_t>(y) * static_cast<std::size_t>(Shared.W) +
      static_cast<std::size_t>(x);
    const float d = Shared.D[i];
    if (Current < Exact ? d < CurrentFloor : BucketOf(d) < Current)
    {
      return; // as in Settle
    }
    ++Settled;
    if (static_cast<unsigned>(x - 1) < static_cast<unsigned>(Shared.W - 2) &&
      static_cast<unsigned>(y - 1) < static_cast<unsigned>(Shared.H - 2))
    {
      RelaxInteriorWide(x, y, i, p, d);
    }
    else
    {
      RelaxBorder<false>(x, y, i, d);
    }
  }

  // Lanes 0-2 hold the row above (up-left, up, up-right), lanes 4 and 6 the left and right
  // neighbours, lanes 8-10 the row below; the other lanes are masked off. Masked loads and
  // stores reach each row's three pixels from one address.
  TFD_SWEEP_TARGET inline __attribute__((always_inline)) void RelaxInteriorWide(
    int x, int y, std::size_t i, std::uint32_t p, float d)
  {
    constexpr __mmask16 Up = 0x0007, Side = 0x0050, Down = 0x0700;
    float* D = Shared.D;
    const std::size_t W = static_cast<std::size_t>(Shared.W);
    float* up = D + (i - W - 1);
    float* side = D + (i - 5);
    float* down = D + (i + W - 9);
    __m512 old = _mm512_maskz_loadu_ps(Up, up);
    old = _mm512_mask_loadu_ps(old, Side, side);
    old = _mm512_mask_loadu_ps(old, Down, down);
    EnsureTile(x, y);
    // The pixel's eight costs, spread over the lanes of its neighbours.
    const __m512 eight = _mm512_maskz_loadu_ps(0x00ff, Shared.C + Steps * i);
    const __m512i lanes = _mm512_setr_epi32(0, 1, 2, 0, 3, 0, 4, 0, 5, 6, 7, 0, 0, 0, 0, 0);
    const __m512 v = _mm512_add_ps(_mm512_set1_ps(d), _mm512_permutexvar_ps(lanes, eight));
    __mmask16 better = _mm512_mask_cmp_ps_mask(Up | Side | Down, v, old, _CMP_LT_OQ);
    better = _mm512_mask_cmp_ps_mask(better, v, _mm512_set1_ps(Shared.Maximum), _CMP_LE_OQ);
    if (better == 0)
    {
      return;
    }
    if (_mm512_mask_cmp_ps_mask(better, v, _mm512_set1_ps(Lanes), _CMP_GE_OQ) != 0)
    {
      RelaxInterior<false>(x, y, i, p, d); // a bucket number beyond a lane's integers
      return;
    }
    _mm512_mask_storeu_ps(up, better & Up, v);
    _mm512_mask_storeu_ps(side, better & Side, v);
    _mm512_mask_storeu_ps(down, better & Down, v);
    // Push's test in lanes: queued unless the value lowered lay in v's bucket already, that is
    // unless before < floor(v) + 1.
    const __m512i bucket = _mm512_cvttps_epi32(v);
    const unsigned queued = _mm512_mask_cmp_ps_mask(better,
      _mm512_add_ps(_mm512_cvtepi32_ps(bucket), _mm512_set1_ps(1.0f)), old, _CMP_LE_OQ);
    if (queued == 0)
    {
      return;
    }
    const __m512i steps = _mm512_setr_epi32(Packed[0], Packed[1], Packed[2], 0, Packed[3], 0,
      Packed[4], 0, Packed[5], Packed[6], Packed[7], 0, 0, 0, 0, 0);
    __m512i where = _mm512_maskz_compress_epi32(
      queued, _mm512_add_epi32(_mm512_set1_epi32(static_cast<int>(p)), steps));
    __m512i which = _mm512_maskz_compress_epi32(queued, bucket);
    for (int n = __builtin_popcount(queued);;)
    {
      Queue1(static_cast<std::size_t>(static_cast<unsigned>(_mm512_cvtsi512_si32(which))),
        static_cast<std::uint32_t>(_mm512_cvtsi512_si32(where)));
      if (--n == 0)
      {
        break;
      }
      where = _mm512_alignr_epi32(where, where, 1);
      which = _mm512_alignr_epi32(which, which, 1);
    }
  }

  // Push's queueing, for an entry known to be needed in bucket b (sequential sweeps).
  inline __attribute__((always_inline)) void Queue1(std::size_t b, std::uint32_t p)
  {
    std::vector<Entry>* list;
    if (b < Current + Near)
    {
      list = &NearList(b);
    }
    else
    {
      if (b >= Queue.far.size())
      {
        Queue.far.resize(std::max(b + 1, 2 * Queue.far.size()));
      }
      list = &Queue.far[b];
    }
    list->push_back({ p });
    Top = std::max(Top, b);
  }

  static constexpr float Lanes = 8388608.0f; // 2^23: bucket numbers below it fit a lane
#endif

  // How many entries ahead the sweep asks for the memory an entry's pixel will read: the
  // pixels of a bucket lie along a wave front, far apart in memory.
  static constexpr std::size_t Ahead = 8;

  void SetCurrent(std::size_t b)
  {
    Current = b;
    CurrentFloor = static_cast<float>(b);
  }

  std::vector<Entry>& NearList(std::size_t b) { return Queue.near[b % Near]; }
  const std::vector<Entry>& NearList(std::size_t b) const { return Queue.near[b % Near]; }

  // Settles entries first .. last - 1 of the list, asking ahead for the memory they read.
  template <bool Parallel>
  void SettleList(const std::vector<Entry>& list, std::size_t first, std::size_t last)
  {
    for (std::size_t k = first; k < last; ++k)
    {
      if (k + Ahead < last)
      {
        Prefetch(list[k + Ahead]);
      }
      Settle<Parallel>(list[k]);
    }
  }

  void Prefetch(const Entry& e) const
  {
    const std::size_t x = e.position & 0xffffu, y = e.position >> 16;
    const std::size_t W = static_cast<std::size_t>(Shared.W);
    const std::size_t i = y * W + x;
    const std::size_t u = y > 0 ? i - W : i;
    const std::size_t l = y + 1 < static_cast<std::size_t>(Shared.H) ? i + W : i;
    __builtin_prefetch(Shared.D + u);
    __builtin_prefetch(Shared.D + i);
    __builtin_prefetch(Shared.D + l);
    __builtin_prefetch(Shared.C + Steps * i);
  }

  void Barrier()
  {
    SweepShared& s = Shared;
    const unsigned generation = s.Generation.load(std::memory_order_acquire);
    if (s.Arrived.fetch_add(1, std::memory_order_acq_rel) == s.Threads - 1)
    {
      std::size_t top = 0;
      for (const SweepThread* other : s.All)
      {
        top = std::max(top, other->Top);
      }
      s.Top = top;
      s.Arrived.store(0, std::memory_order_relaxed);
      s.Generation.fetch_add(1, std::memory_order_acq_rel);
      return;
    }
    for (int spin = 0; s.Generation.load(std::memory_order_acquire) == generation; ++spin)
    {
      if (s.Abort.load(std::memory_order_relaxed))
      {
        throw SweepAborted();
      }
      Pause(spin);
    }
  }

  // Queues pixel p, its D lowered from `before` to v, unless it is in v's bucket already.
  template <bool Parallel>
  void Push(float v, float before, std::uint32_t p)
  {
    const std::size_t b = BucketOf(v);
    if (b + 1 < Exact ? before < static_cast<float>(b + 1) : BucketOf(before) == b)
    {
      return; // v < before < b + 1
    }
    std::vector<Entry>* list;
    if (b < Current + Near)
    {
      list = &NearList(b);
    }
    else
    {
      if constexpr (!Parallel)
      {
        if (b >= Queue.far.size())
        {
          Queue.far.resize(std::max(b + 1, 2 * Queue.far.size()));
        }
      }
      list = &Queue.far[b];
    }
    list->push_back({ p });
    Top = std::max(Top, b);
  }

  inline __attribute__((always_inline)) void Ensure(int tx, int ty)
  {
    std::atomic<unsigned char>& state = Shared.Tiles[static_cast<std::size_t>(ty) *
        static_cast<std::size_t>(Shared.TilesX) + static_cast<std::size_t>(tx)];
    if (state.load(std::memory_order_acquire) != Ready)
    {
      Make(state, tx, ty);
    }
  }

  __attribute__((noinline)) void Make(std::atomic<unsigned char>& state, int tx, int ty)
  {
    unsigned char expected = Empty;
    if (state.compare_exchange_strong(expected, Busy, std::memory_order_acq_rel))
    {
      try
      {
        Tile.X = tx << StepTileShift;
        Tile.Y = ty << StepTileShift;
        (*Shared.Prepare)(Tile);
#if TFD_SWEEP_WIDE
        if (detail::HasAvx512())
        {
          TileStepCostsWide(Tile, Shared.W, Shared.H, Shared.Gamma2, Shared.C);
        }
        else
#endif
        {
          TileStepCosts(Tile, Shared.W, Shared.H, Shared.Gamma2, Shared.C);
        }
      }
      catch (...)
      {
        state.store(Failed, std::memory_order_release);
        throw;
      }
      state.store(Ready, std::memory_order_release);
      return;
    }
    for (int spin = 0;; ++spin)
    {
      const unsigned char now = state.load(std::memory_order_acquire);
      if (now == Ready)
      {
        return;
      }
      if (now == Failed || Shared.Abort.load(std::memory_order_relaxed))
      {
        throw SweepAborted();
      }
      Pause(spin);
    }
  }

  // The tile holding pixel (x, y) and its costs.
  inline __attribute__((always_inline)) void EnsureTile(int x, int y)
  {
    Ensure(x >> StepTileShift, y >> StepTileShift);
  }

  template <bool Parallel>
  inline __attribute__((always_inline)) void Settle(Entry e)
  {
    const std::uint32_t p = e.position;
    const int x = static_cast<int>(p & 0xffffu), y = static_cast<int>(p >> 16);
    const std::size_t i =
      static_cast<std::size_t>(y) * static_cast<std::size_t>(Shared.W) +
      static_cast<std::size_t>(x);
    const float d = LoadD<Parallel>(Shared.D + i);
    // An entry lies in a bucket at or above its pixel's: below this one, the pixel was settled.
    // (Bucket numbers are exact floats below 2^24.)
    if (Current < Exact ? d < CurrentFloor : BucketOf(d) < Current)
    {
      return; // queued again since in an earlier bucket, and settled there
    }
    ++Settled;
    // 0 < x < W - 1 and 0 < y < H - 1, two comparisons.
    if (static_cast<unsigned>(x - 1) < static_cast<unsigned>(Shared.W - 2) &&
      static_cast<unsigned>(y - 1) < static_cast<unsigned>(Shared.H - 2))
    {
      RelaxInterior<Parallel>(x, y, i, p, d);
    }
    else
    {
      RelaxBorder<Parallel>(x, y, i, d);
    }
  }

  // The eight steps from interior pixel i (packed position p, distance d) at once, four lanes at
  // a time, without a branch per neighbour (whether a step improves is a coin toss for the
  // branch predictor on a wave front). Neighbours in the order up-left, up, up-right, left |
  // right, down-left, down, down-right, the order of the costs stored with i.
  template <bool Parallel>
  inline __attribute__((always_inline)) void RelaxInterior(
    int x, int y, std::size_t i, std::uint32_t p, float d)
  {
    using cv::v_float32x4;
    float* D = Shared.D;
    const std::size_t W = static_cast<std::size_t>(Shared.W);
    const std::size_t u = i - W, l = i + W;
    const v_float32x4 d0(LoadD<Parallel>(D + u - 1), LoadD<Parallel>(D + u),
      LoadD<Parallel>(D + u + 1), LoadD<Parallel>(D + i - 1));
    const v_float32x4 d1(LoadD<Parallel>(D + i + 1), LoadD<Parallel>(D + l - 1),
      LoadD<Parallel>(D + l), LoadD<Parallel>(D + l + 1));
    const v_float32x4 vd = cv::v_setall_f32(d);
    const v_float32x4 root0(1.41421356f, 1.0f, 1.41421356f, 1.0f);
    const v_float32x4 root1(1.0f, 1.41421356f, 1.0f, 1.41421356f);
    // A step costs at least its length: most pixels behind the front are done here.
    if (!cv::v_check_any((vd + root0 < d0) | (vd + root1 < d1)))
    {
      return;
    }
    EnsureTile(x, y);
    const float* C = Shared.C + Steps * i;
    const v_float32x4 v0 = vd + cv::v_load(C);
    const v_float32x4 v1 = vd + cv::v_load(C + 4);
    const v_float32x4 top = cv::v_setall_f32(Shared.Maximum);
    int better = cv::v_signmask((v0 < d0) & (v0 <= top)) |
      cv::v_signmask((v1 < d1) & (v1 <= top)) << 4;
    if (better == 0)
    {
      return;
    }
    alignas(16) float v[8];
    cv::v_store_aligned(v, v0);
    cv::v_store_aligned(v + 4, v1);
    while (better != 0)
    {
      const int k = __builtin_ctz(static_cast<unsigned>(better));
      better &= better - 1;
      float before;
      if (Lower<Parallel>(D + static_cast<std::ptrdiff_t>(i) + Offset[k], v[k], before))
      {
        Push<Parallel>(
          v[k], before, static_cast<std::uint32_t>(static_cast<std::int32_t>(p) + Packed[k]));
      }
    }
  }

  // The steps from a pixel on the image's border, one at a time.
  template <bool Parallel>
  __attribute__((noinline)) void RelaxBorder(int x, int y, std::size_t i, float d)
  {
    float* D = Shared.D;
    const float* C = Shared.C;
    const int w = Shared.W, h = Shared.H;
    const std::ptrdiff_t W = static_cast<std::ptrdiff_t>(w);
    bool ensured = false;
    for (int dy = -1; dy <= 1; ++dy)
    {
      for (int dx = -1; dx <= 1; ++dx)
      {
        if ((dx == 0 && dy == 0) || x + dx < 0 || x + dx >= w || y + dy < 0 || y + dy >= h)
        {
          continue;
        }
        const std::size_t j =
          static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + dy * W + dx);
        const float lower = d + (dx != 0 && dy != 0 ? 1.41421356f : 1.0f);
        if (lower >= LoadD<Parallel>(D + j) || lower > Shared.Maximum)
        {
          continue;
        }
        if (!ensured)
        {
          EnsureTile(x, y);
          ensured = true;
        }
        const int k = 3 * (dy + 1) + dx + 1 - (dy > 0 || (dy == 0 && dx > 0)); // StepDx order
        const float v = d + C[Steps * i + static_cast<std::size_t>(k)];
        float before;
        if (v <= Shared.Maximum && Lower<Parallel>(D + j, v, before))
        {
          Push<Parallel>(v, before,
            static_cast<std::uint32_t>(y + dy) << 16 | static_cast<std::uint32_t>(x + dx));
        }
      }
    }
  }

  // The eight neighbours in the order of RelaxInterior, as index and packed-position steps.
  std::ptrdiff_t Offset[8];
  static constexpr std::int32_t Row = 1 << 16;
  static constexpr std::int32_t Packed[8] = { -Row - 1, -Row, -Row + 1, -1, 1, Row - 1, Row,
    Row + 1 };
  SweepShared& Shared;
  Buckets& Queue;
  std::size_t Current = 0; // the bucket being settled
  float CurrentFloor = 0.0f; // the same as a float
  static constexpr std::size_t Exact = std::size_t{ 1 } << 24;
  StepTile Tile;
};

// The box of the pixels with a finite D after a sweep, x0, x1, y0, y1 (x0 > x1 when none). Each
// such pixel is a seed or was queued by a pixel whose tile was made, so it lies in the box of
// the seeds or within one pixel of a made tile: D is searched only there, from the edges in.
void ReachedBox(const SweepShared& s, const int seeds[4], int box[4])
{
  const int w = s.W, h = s.H;
  int coarse[4] = { seeds[0], seeds[1], seeds[2], seeds[3] };
  const std::size_t tilesY = static_cast<std::size_t>(((h - 1) >> StepTileShift) + 1);
  for (std::size_t k = 0; k < static_cast<std::size_t>(s.TilesX) * tilesY; ++k)
  {
    if (s.Tiles[k].load(std::memory_order_relaxed) == Ready)
    {
      const int tx = static_cast<int>(k % static_cast<std::size_t>(s.TilesX));
      const int ty = static_cast<int>(k / static_cast<std::size_t>(s.TilesX));
      coarse[0] = std::min(coarse[0], std::max((tx << StepTileShift) - 1, 0));
      coarse[1] = std::max(coarse[1], std::min(((tx + 1) << StepTileShift), w - 1));
      coarse[2] = std::min(coarse[2], std::max((ty << StepTileShift) - 1, 0));
      coarse[3] = std::max(coarse[3], std::min(((ty + 1) << StepTileShift), h - 1));
    }
  }
  box[0] = w, box[1] = -1, box[2] = h, box[3] = -1;
  const float inf = std::numeric_limits<float>::infinity();
  auto row = [&](int y) { return s.D + static_cast<std::size_t>(y) * static_cast<std::size_t>(w); };
  auto reached = [&](int y)
  {
    const float* r = row(y);
    return std::any_of(r + coarse[0], r + coarse[1] + 1, [&](float d) { return d < inf; });
  };
  int y0 = coarse[2], y1 = coarse[3];
  while (y0 <= y1 && !reached(y0))
  {
    ++y0;
  }
  while (y1 >= y0 && !reached(y1))
  {
    --y1;
  }
  if (y0 > y1)
  {
    return;
  }
  int x0 = coarse[1] + 1, x1 = coarse[0] - 1;
  for (int y = y0; y <= y1; ++y)
  {
    const float* r = row(y);
    for (int x = coarse[0]; x < x0; ++x)
    {
      if (r[x] < inf)
      {
        x0 = x;
        break;
      }
    }
    for (int x = coarse[1]; x > x1; --x)
    {
      if (r[x] < inf)
      {
        x1 = x;
        break;
      }
    }
  }
  box[0] = x0, box[1] = x1, box[2] = y0, box[3] = y1;
}

int SweepThreads(const GeodesicQueue& q, int w, int h, float maximum)
{
  // Buckets are laid out before a parallel sweep: only for a bounded maximum.
  if (!(maximum <= 65536.0f))
  {
    return 1;
  }
  if (q.threads == 1 || static_cast<std::size_t>(w) * static_cast<std::size_t>(h) < 65536)
  {
    return 1;
  }
  const int threads = q.threads > 0
    ? q.threads
    : std::min(static_cast<int>(std::thread::hardware_concurrency()), 4);
  return std::clamp(threads, 1, 64);
}
} // namespace

int GeodesicSweep(int w, int h, const std::vector<std::size_t>& seeds, float gamma2,
  float maximum, Raster<float>& distance, GeodesicQueue& q, const StepTilePreparer& prepare)
{
  const int threads = SweepThreads(q, w, h, maximum);
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (q.costs.size() < Steps * pixels)
  {
    q.costs.resize(Steps * pixels);
  }
  q.buckets.resize(std::max(q.buckets.size(), static_cast<std::size_t>(threads)));
  const std::size_t bucketCount =
    threads > 1 ? static_cast<std::size_t>(maximum) + 2 : std::size_t{ 64 };
  for (Buckets& b : q.buckets)
  {
    for (auto& list : b.near)
    {
      list.clear(); // left over only when a sweep was interrupted
    }
    for (auto& list : b.far)
    {
      list.clear();
    }
  }
  for (int t = 0; t < threads; ++t)
  {
    std::vector<std::vector<Entry>>& far = q.buckets[static_cast<std::size_t>(t)].far;
    if (far.size() < bucketCount)
    {
      far.resize(bucketCount);
    }
  }
  const int whole[4] = { 0, w - 1, 0, h - 1 };
  std::copy(whole, whole + 4, q.box); // should anything throw, all is cleared next time

  SweepShared shared;
  shared.W = w;
  shared.H = h;
  shared.TilesX = ((w - 1) >> StepTileShift) + 1;
  shared.Threads = threads;
  shared.D = distance.data.data();
  shared.C = q.costs.data();
  shared.Maximum = maximum;
  shared.Gamma2 = gamma2;
  shared.Prepare = &prepare;
  const std::size_t tiles =
    static_cast<std::size_t>(shared.TilesX) *
    static_cast<std::size_t>(((h - 1) >> StepTileShift) + 1);
  shared.Tiles.reset(new std::atomic<unsigned char>[tiles]);
  for (std::size_t k = 0; k < tiles; ++k)
  {
    shared.Tiles[k].store(Empty, std::memory_order_relaxed);
  }
  std::vector<std::unique_ptr<SweepThread>> workers;
  for (int t = 0; t < threads; ++t)
  {
    workers.push_back(
      std::make_unique<SweepThread>(shared, q.buckets[static_cast<std::size_t>(t)]));
    shared.All.push_back(workers.back().get());
  }
  int seedBox[4] = { w, -1, h, -1 };
  for (std::size_t i : seeds)
  {
    if (shared.D[i] != 0.0f)
    {
      const int x = static_cast<int>(i % static_cast<std::size_t>(w));
      const int y = static_cast<int>(i / static_cast<std::size_t>(w));
      seedBox[0] = std::min(seedBox[0], x);
      seedBox[1] = std::max(seedBox[1], x);
      seedBox[2] = std::min(seedBox[2], y);
      seedBox[3] = std::max(seedBox[3], y);
      shared.D[i] = 0.0f;
      q.buckets[0].near[0].push_back({ static_cast<std::uint32_t>(i / static_cast<std::size_t>(w))
          << 16 |
        static_cast<std::uint32_t>(i % static_cast<std::size_t>(w)) });
    }
  }

  if (threads == 1)
  {
#if TFD_SWEEP_WIDE
    // The AVX-512 build addresses a row's pixels from 8 floats before it: images 8 or more wide.
    if (w >= 8 && detail::HasAvx512())
    {
      workers[0]->RunSequentialWide();
    }
    else
#endif
    {
      workers[0]->RunSequential();
    }
  }
  else
  {
    auto run = [&](int t)
    {
      try
      {
        workers[static_cast<std::size_t>(t)]->RunParallel(t);
      }
      catch (const SweepAborted&)
      {
      }
      catch (...)
      {
        {
          std::lock_guard<std::mutex> lock(shared.ErrorMutex);
          if (!shared.Error)
          {
            shared.Error = std::current_exception();
          }
        }
        shared.Abort.store(true);
      }
    };
    std::vector<std::thread> started;
    try
    {
      for (int t = 1; t < threads; ++t)
      {
        started.emplace_back(run, t);
      }
    }
    catch (...)
    {
      shared.Abort.store(true);
      for (std::thread& s : started)
      {
        s.join();
      }
      throw;
    }
    run(0);
    for (std::thread& s : started)
    {
      s.join();
    }
    if (shared.Error)
    {
      std::rethrow_exception(shared.Error);
    }
  }

  int settled = 0;
  for (const auto& worker : workers)
  {
    settled += worker->Settled;
  }
  ReachedBox(shared, seedBox, q.box);
  return settled;
}

void ResetGeodesicDistance(
  int w, int h, Raster<float>& distance, const GeodesicQueue& q, bool onlyReached)
{
  const float inf = std::numeric_limits<float>::infinity();
  if (distance.width != w || distance.height != h || distance.channels != 1 ||
    distance.data.size() != static_cast<std::size_t>(w) * static_cast<std::size_t>(h))
  {
    distance = Raster<float>(w, h, 1, inf);
    return;
  }
  if (!onlyReached)
  {
    std::fill(distance.data.begin(), distance.data.end(), inf);
    return;
  }
  for (int y = std::max(q.box[2], 0); y <= std::min(q.box[3], h - 1); ++y)
  {
    const std::ptrdiff_t row = static_cast<std::ptrdiff_t>(y) * w;
    std::fill(distance.data.begin() + row + std::max(q.box[0], 0),
      distance.data.begin() + row + std::min(q.box[1], w - 1) + 1, inf);
  }
}

} // namespace tfd
