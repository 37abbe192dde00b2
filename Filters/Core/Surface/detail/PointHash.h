// PointHash: points in 3D added one by one and asked whether any lies within a radius of a query,
// the separation test of evenly spaced lines (Jobard and Lefer). Internal to tfdCoreSurface.
//
// The points sit in cubic cells of side `cell`, found through an open-addressing table keyed by
// the cell's three integer coordinates; each cell keeps its points as a chain, newest first. A
// query of radius r visits only the cells its ball touches: with r at most half a cell, at most
// two per axis (eight in all), which is why the tracer makes the cell twice its test distance.
// Adding is O(1) amortized, unlike a sorted array that must be merged as it grows.
#ifndef tfd_SurfacePointHash_h
#define tfd_SurfacePointHash_h

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace tfd
{
namespace detail
{

class PointHash
{
public:
  using Vector = std::array<double, 3>;

  explicit PointHash(double cell)
    : Cell(cell > 0.0 ? cell : 1.0)
    , Inverse(1.0 / (cell > 0.0 ? cell : 1.0))
  {
    this->Slots.assign(1024, Slot{});
  }

  std::size_t Size() const { return this->Entries.size(); }

  void Add(const Vector& q)
  {
    if (this->Entries.empty())
    {
      this->Origin = q;
    }
    if (2 * (this->Used + 1) > this->Slots.size())
    {
      this->Grow();
    }
    const std::uint64_t key = this->Key(this->Index(q[0]), this->Index(q[1]), this->Index(q[2]));
    Slot& s = this->Slots[this->SlotOf(key)];
    if (s.key == Empty)
    {
      s.key = key;
      ++this->Used;
    }
    this->Entries.push_back({ static_cast<float>(q[0] - this->Origin[0]),
      static_cast<float>(q[1] - this->Origin[1]), static_cast<float>(q[2] - this->Origin[2]),
      s.head });
    s.head = static_cast<std::int32_t>(this->Entries.size()) - 1;
  }

  /// Whether a point lies closer than radius to q.
  bool Near(const Vector& q, double radius) const
  {
    const double r2 = radius * radius;
    const double x = q[0] - this->Origin[0], y = q[1] - this->Origin[1], z = q[2] - this->Origin[2];
    std::int64_t lo[3], hi[3];
    for (int a = 0; a < 3; ++a)
    {
      lo[a] = this->Index(q[a] - radius);
      hi[a] = this->Index(q[a] + radius);
    }
    auto near = [&](std::int64_t i, std::int64_t j, std::int64_t k)
    {
      const Slot& s = this->Slots[this->SlotOf(this->Key(i, j, k))];
      for (std::int32_t p = s.head; p >= 0; p = this->Entries[p].next)
      {
        const Entry& e = this->Entries[p];
        const double dx = e.x - x, dy = e.y - y, dz = e.z - z;
        if (dx * dx + dy * dy + dz * dz < r2)
        {
          return true;
        }
      }
      return false;
    };
    // q's own cell first: where a point is near, it is most often there.
    const std::int64_t ci = this->Index(q[0]), cj = this->Index(q[1]), ck = this->Index(q[2]);
    if (near(ci, cj, ck))
    {
      return true;
    }
    for (std::int64_t k = lo[2]; k <= hi[2]; ++k)
    {
      for (std::int64_t j = lo[1]; j <= hi[1]; ++j)
      {
        for (std::int64_t i = lo[0]; i <= hi[0]; ++i)
        {
          if ((i != ci || j != cj || k != ck) && near(i, j, k))
          {
            return true;
          }
        }
      }
    }
    return false;
  }

private:
  static constexpr std::uint64_t Empty = ~std::uint64_t(0);
  struct Slot
  {
    std::uint64_t key = Empty;
    std::int32_t head = -1;
  };
  // A point as floats relative to the first one (16 bytes, one cache line holds four): the
  // distances it answers are off by about 1e-7 of the surface's size.
  struct Entry
  {
    float x, y, z;
    std::int32_t next;
  };

  std::int64_t Index(double v) const
  {
    return static_cast<std::int64_t>(std::floor(v * this->Inverse));
  }
  // 21 bits per axis (cells wrap beyond +-2^20: a collision costs distance tests, never a
  // wrong answer, since every candidate's distance is measured).
  static std::uint64_t Key(std::int64_t i, std::int64_t j, std::int64_t k)
  {
    const std::uint64_t m = (std::uint64_t(1) << 21) - 1;
    return (static_cast<std::uint64_t>(i) & m) | (static_cast<std::uint64_t>(j) & m) << 21 |
      (static_cast<std::uint64_t>(k) & m) << 42;
  }
  std::size_t SlotOf(std::uint64_t key) const
  {
    const std::size_t mask = this->Slots.size() - 1;
    std::size_t h = static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ULL) >> 17) & mask;
    while (this->Slots[h].key != key && this->Slots[h].key != Empty)
    {
      h = (h + 1) & mask;
    }
    return h;
  }
  void Grow()
  {
    std::vector<Slot> old(2 * this->Slots.size(), Slot{});
    old.swap(this->Slots);
    for (const Slot& s : old)
    {
      if (s.key != Empty)
      {
        this->Slots[this->SlotOf(s.key)] = s;
      }
    }
  }

  double Cell, Inverse;
  std::vector<Slot> Slots;
  std::size_t Used = 0;
  std::vector<Entry> Entries;
  Vector Origin = { 0.0, 0.0, 0.0 };
};

} // namespace detail
} // namespace tfd

#endif
