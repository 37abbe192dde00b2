#include "detail/GeodesicSweep.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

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

void TileSobel(StepTile& tile)
{
  // Gradient position (i, j) is grey position (i + 1, j + 1): the same sums in the same order as
  // SobelGradient, whose clamped neighbours at the border are the replicated values here.
  constexpr int G = StepTile::GradientStride, S = StepTile::GreyStride;
  for (int j = 0; j < G; ++j)
  {
    const float* up = tile.Grey.data() + j * S;
    const float* mid = up + S;
    const float* dn = mid + S;
    float* gx = tile.Gx.data() + j * G;
    float* gy = tile.Gy.data() + j * G;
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
// Each step's bit in a mask of steps.
constexpr unsigned StepBit[Steps] = { 1, 2, 4, 8, 16, 32, 64, 128 };
// Each step's length, 1 or sqrt 2: the least it can cost.
constexpr float StepLength[Steps] = { 1.41421356f, 1.0f, 1.41421356f, 1.0f, 1.0f, 1.41421356f,
  1.0f, 1.41421356f };

// Paper 2's step cost (GeodesicSteps) for pixels a and b, b = a + (dx, dy):
// sqrt(|d|^2 + gamma^2 a^2), a = max(|g . d|, |grey(b) - grey(a)|), g the mean gradient of a and b.
inline float StepCost(float gxa, float gxb, float gya, float gyb, float greyA, float greyB,
  float dx, float dy, float gamma2)
{
  const float mx = 0.5f * (gxa + gxb), my = 0.5f * (gya + gyb);
  const float along = std::max(std::abs(mx * dx + my * dy), std::abs(greyB - greyA));
  return std::sqrt((dx * dx + dy * dy) + gamma2 * along * along);
}

// The costs of the tile's pixels inside the image, eight per pixel, into costs (8 w h floats).
// Step k is the outer loop so that the loop over a row's pixels is a plain vector loop.
void TileStepCosts(const StepTile& tile, int w, int h, float gamma2, float* costs)
{
  constexpr int G = StepTile::GradientStride, S = StepTile::GreyStride;
  const int nx = std::min(StepTileSize, w - tile.X), ny = std::min(StepTileSize, h - tile.Y);
  const float* Gx = tile.Gx.data();
  const float* Gy = tile.Gy.data();
  const float* Grey = tile.Grey.data();
  float row[Steps][StepTileSize];
  for (int j = 0; j < ny; ++j)
  {
    const int g0 = (j + 1) * G + 1, s0 = (j + 2) * S + 2; // the row's first pixel
    for (int k = 0; k < Steps; ++k)
    {
      const int gb = g0 + StepDy[k] * G + StepDx[k], sb = s0 + StepDy[k] * S + StepDx[k];
      const float dx = static_cast<float>(StepDx[k]), dy = static_cast<float>(StepDy[k]);
      for (int i = 0; i < StepTileSize; ++i)
      {
        row[k][i] = StepCost(Gx[g0 + i], Gx[gb + i], Gy[g0 + i], Gy[gb + i], Grey[s0 + i],
          Grey[sb + i], dx, dy, gamma2);
      }
    }
    float* out = costs + Steps * (static_cast<std::size_t>(tile.Y + j) * w + tile.X);
    for (int i = 0; i < nx; ++i)
    {
      for (int k = 0; k < Steps; ++k)
      {
        out[Steps * i + k] = row[k][i];
      }
    }
  }
}

enum TileState : unsigned char
{
  Empty,
  Ready
};

using Entry = GeodesicQueue::Entry;
using Buckets = GeodesicQueue::Buckets;
constexpr std::size_t Near = Buckets::Near;

// floor(v) for a distance v >= 0; the largest index for +infinity and beyond what an index holds.
inline std::size_t BucketOf(float v)
{
  // Through a signed integer: one instruction, where an unsigned one needs several.
  return v < 1.0e18f ? static_cast<std::size_t>(static_cast<std::int64_t>(v))
                     : static_cast<std::size_t>(-1);
}

// One sweep over the image: the distances, the step costs made tile by tile, the bucket queue.
class Sweep
{
public:
  Sweep(int w, int h, float* D, float* C, float maximum, float gamma2,
    const StepTilePreparer& prepare, Buckets& buckets)
    : W(w)
    , H(h)
    , TilesX(((w - 1) >> StepTileShift) + 1)
    , D(D)
    , C(C)
    , Maximum(maximum)
    , Gamma2(gamma2)
    , Prepare(prepare)
    , Queue(buckets)
    , Tiles(static_cast<std::size_t>(TilesX) * static_cast<std::size_t>(((h - 1) >> StepTileShift) + 1),
        Empty)
  {
    const std::ptrdiff_t W_ = w;
    const std::ptrdiff_t offset[Steps] = { -W_ - 1, -W_, -W_ + 1, -1, 1, W_ - 1, W_, W_ + 1 };
    std::copy(offset, offset + Steps, Offset);
  }

  const int W, H, TilesX;
  float* const D;
  int Settled = 0;

  bool TileMade(std::size_t k) const { return this->Tiles[k] == Ready; }
  std::size_t NumberOfTiles() const { return this->Tiles.size(); }

  // Settles bucket after bucket.
  void Run()
  {
    for (std::size_t b = 0; b <= Top; ++b)
    {
      SetCurrent(b);
      SettleList(NearList(b));
      NearList(b).clear();
      if (b < Queue.far.size() && !Queue.far[b].empty())
      {
        // Out of the array while settled: queueing far ahead may grow the array.
        std::vector<Entry> list = std::move(Queue.far[b]);
        SettleList(list);
        list.clear();
        Queue.far[b] = std::move(list);
      }
    }
  }

private:
  // How many entries ahead the sweep asks for the memory an entry's pixel will read: the
  // pixels of a bucket lie along a wave front, far apart in memory.
  static constexpr std::size_t Ahead = 8;

  void SetCurrent(std::size_t b)
  {
    Current = b;
    CurrentFloor = static_cast<float>(b);
  }

  std::vector<Entry>& NearList(std::size_t b) { return Queue.near[b % Near]; }

  void SettleList(const std::vector<Entry>& list)
  {
    const std::size_t n = list.size();
    for (std::size_t k = 0; k < n; ++k)
    {
      if (k + Ahead < n)
      {
        Prefetch(list[k + Ahead]);
      }
      Settle(list[k]);
    }
  }

  void Prefetch(const Entry& e) const
  {
    const std::size_t x = e.position & 0xffffu, y = e.position >> 16;
    const std::size_t Wz = static_cast<std::size_t>(W);
    const std::size_t i = y * Wz + x;
    const std::size_t u = y > 0 ? i - Wz : i;
    const std::size_t l = y + 1 < static_cast<std::size_t>(H) ? i + Wz : i;
    __builtin_prefetch(D + u);
    __builtin_prefetch(D + i);
    __builtin_prefetch(D + l);
    __builtin_prefetch(C + Steps * i);
  }

  // Queues pixel p, its D lowered from `before` to v, unless it is in v's bucket already.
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
      if (b >= Queue.far.size())
      {
        Queue.far.resize(std::max(b + 1, 2 * Queue.far.size()));
      }
      list = &Queue.far[b];
    }
    list->push_back({ p });
    Top = std::max(Top, b);
  }

  // Makes the step costs of the tile holding pixel (x, y) the first time it is needed.
  inline __attribute__((always_inline)) void EnsureTile(int x, int y)
  {
    unsigned char& state = Tiles[static_cast<std::size_t>(y >> StepTileShift) *
        static_cast<std::size_t>(TilesX) + static_cast<std::size_t>(x >> StepTileShift)];
    if (state != Ready)
    {
      MakeTile(state, x >> StepTileShift, y >> StepTileShift);
    }
  }

  __attribute__((noinline)) void MakeTile(unsigned char& state, int tx, int ty)
  {
    Tile.X = tx << StepTileShift;
    Tile.Y = ty << StepTileShift;
    Prepare(Tile);
    TileStepCosts(Tile, W, H, Gamma2, C);
    state = Ready;
  }

  inline __attribute__((always_inline)) void Settle(Entry e)
  {
    const std::uint32_t p = e.position;
    const int x = static_cast<int>(p & 0xffffu), y = static_cast<int>(p >> 16);
    const std::size_t i =
      static_cast<std::size_t>(y) * static_cast<std::size_t>(W) + static_cast<std::size_t>(x);
    const float d = D[i];
    // An entry lies in a bucket at or above its pixel's: below this one, the pixel was settled.
    // (Bucket numbers are exact floats below 2^24.)
    if (Current < Exact ? d < CurrentFloor : BucketOf(d) < Current)
    {
      return; // queued again since in an earlier bucket, and settled there
    }
    ++Settled;
    // 0 < x < W - 1 and 0 < y < H - 1, two comparisons.
    if (static_cast<unsigned>(x - 1) < static_cast<unsigned>(W - 2) &&
      static_cast<unsigned>(y - 1) < static_cast<unsigned>(H - 2))
    {
      RelaxInterior(x, y, i, p, d);
    }
    else
    {
      RelaxBorder(x, y, i, d);
    }
  }

  // The eight steps from interior pixel i (packed position p, distance d), each test written
  // without a branch per neighbour (whether a step improves is a coin toss for the branch
  // predictor on a wave front), as loops the compiler turns into two vector compares each.
  // Neighbours in the order of the costs stored with i.
  inline __attribute__((always_inline)) void RelaxInterior(
    int x, int y, std::size_t i, std::uint32_t p, float d)
  {
    const float* up = D + (i - static_cast<std::size_t>(W)) - 1;
    const float* down = D + (i + static_cast<std::size_t>(W)) - 1;
    const float old[Steps] = { up[0], up[1], up[2], D[i - 1], D[i + 1], down[0], down[1],
      down[2] };
    // A step costs at least its length: most pixels behind the front are done here.
    int reachable = 0;
#pragma GCC unroll 1 // kept a loop, for the loop vectorizer: unrolled, its OR is not vectorized
    for (int k = 0; k < Steps; ++k)
    {
      reachable |= d + StepLength[k] < old[k];
    }
    if (reachable == 0)
    {
      return;
    }
    EnsureTile(x, y);
    const float* cost = C + Steps * i;
    const float top = Maximum;
    float v[Steps];
    unsigned better = 0;
#pragma GCC unroll 1
    for (int k = 0; k < Steps; ++k)
    {
      v[k] = d + cost[k];
      better |= ((v[k] < old[k]) & (v[k] <= top)) ? StepBit[k] : 0u; // a vector OR
    }
    while (better != 0)
    {
      const int k = __builtin_ctz(better);
      better &= better - 1;
      float& target = D[static_cast<std::ptrdiff_t>(i) + Offset[k]];
      const float before = target;
      target = v[k];
      Push(v[k], before, static_cast<std::uint32_t>(static_cast<std::int32_t>(p) + Packed[k]));
    }
  }

  // The steps from a pixel on the image's border, one at a time.
  __attribute__((noinline)) void RelaxBorder(int x, int y, std::size_t i, float d)
  {
    const std::ptrdiff_t Wd = static_cast<std::ptrdiff_t>(W);
    bool ensured = false;
    for (int k = 0; k < Steps; ++k)
    {
      const int dx = StepDx[k], dy = StepDy[k];
      if (x + dx < 0 || x + dx >= W || y + dy < 0 || y + dy >= H)
      {
        continue;
      }
      const std::size_t j =
        static_cast<std::size_t>(static_cast<std::ptrdiff_t>(i) + dy * Wd + dx);
      const float lower = d + StepLength[k];
      if (lower >= D[j] || lower > Maximum)
      {
        continue;
      }
      if (!ensured)
      {
        EnsureTile(x, y);
        ensured = true;
      }
      const float v = d + C[Steps * i + static_cast<std::size_t>(k)];
      const float before = D[j];
      if (v <= Maximum && v < before)
      {
        D[j] = v;
        Push(v, before,
          static_cast<std::uint32_t>(y + dy) << 16 | static_cast<std::uint32_t>(x + dx));
      }
    }
  }

  float* const C;
  const float Maximum, Gamma2;
  const StepTilePreparer& Prepare;
  Buckets& Queue;
  std::vector<unsigned char> Tiles;
  // The eight neighbours in the order of the costs, as index and packed-position steps.
  std::ptrdiff_t Offset[Steps];
  static constexpr std::int32_t Row = 1 << 16;
  static constexpr std::int32_t Packed[Steps] = { -Row - 1, -Row, -Row + 1, -1, 1, Row - 1, Row,
    Row + 1 };
  std::size_t Top = 0;       // the highest bucket queued in
  std::size_t Current = 0;   // the bucket being settled
  float CurrentFloor = 0.0f; // the same as a float
  static constexpr std::size_t Exact = std::size_t{ 1 } << 24;
  StepTile Tile;
};

// The box of the pixels with a finite D after a sweep, x0, x1, y0, y1 (x0 > x1 when none). Each
// such pixel is a seed or was queued by a pixel whose tile was made, so it lies in the box of
// the seeds or within one pixel of a made tile: D is searched only there, from the edges in.
void ReachedBox(const Sweep& s, const int seeds[4], int box[4])
{
  const int w = s.W, h = s.H;
  int coarse[4] = { seeds[0], seeds[1], seeds[2], seeds[3] };
  const std::size_t tilesY = static_cast<std::size_t>(((h - 1) >> StepTileShift) + 1);
  for (std::size_t k = 0; k < static_cast<std::size_t>(s.TilesX) * tilesY; ++k)
  {
    if (s.TileMade(k))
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

} // namespace

int GeodesicSweep(int w, int h, const std::vector<std::size_t>& seeds, float gamma2,
  float maximum, Raster<float>& distance, GeodesicQueue& q, const StepTilePreparer& prepare)
{
  const std::size_t pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (q.costs.size() < Steps * pixels)
  {
    q.costs.resize(Steps * pixels);
  }
  Buckets& buckets = q.buckets;
  for (auto& list : buckets.near)
  {
    list.clear(); // left over only when a sweep was interrupted
  }
  for (auto& list : buckets.far)
  {
    list.clear();
  }
  if (buckets.far.size() < 64)
  {
    buckets.far.resize(64);
  }
  const int whole[4] = { 0, w - 1, 0, h - 1 };
  std::copy(whole, whole + 4, q.box); // should anything throw, all is cleared next time

  Sweep sweep(w, h, distance.data.data(), q.costs.data(), maximum, gamma2, prepare, buckets);
  int seedBox[4] = { w, -1, h, -1 };
  for (std::size_t i : seeds)
  {
    if (sweep.D[i] != 0.0f)
    {
      const int x = static_cast<int>(i % static_cast<std::size_t>(w));
      const int y = static_cast<int>(i / static_cast<std::size_t>(w));
      seedBox[0] = std::min(seedBox[0], x);
      seedBox[1] = std::max(seedBox[1], x);
      seedBox[2] = std::min(seedBox[2], y);
      seedBox[3] = std::max(seedBox[3], y);
      sweep.D[i] = 0.0f;
      buckets.near[0].push_back(
        { static_cast<std::uint32_t>(y) << 16 | static_cast<std::uint32_t>(x) });
    }
  }
  sweep.Run();
  ReachedBox(sweep, seedBox, q.box);
  return sweep.Settled;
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
