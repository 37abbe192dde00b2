#include "PointTree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tfd
{

PointTree::PointTree(const std::vector<std::array<double, 2>>& points)
  : Points(points)
  , Original(points.size())
{
  std::iota(this->Original.begin(), this->Original.end(), 0);
  this->Build(0, this->Size(), 0);
  this->Boxes.resize(this->Points.size());
  // Boxes bottom-up: a node's box is its point's grown by its two subtrees' boxes.
  struct Range
  {
    int begin, end;
  };
  std::vector<Range> order;
  std::vector<Range> stack{ { 0, this->Size() } };
  while (!stack.empty())
  {
    const Range r = stack.back();
    stack.pop_back();
    if (r.end <= r.begin)
    {
      continue;
    }
    order.push_back(r);
    const int mid = r.begin + (r.end - r.begin) / 2;
    stack.push_back({ r.begin, mid });
    stack.push_back({ mid + 1, r.end });
  }
  for (auto it = order.rbegin(); it != order.rend(); ++it)
  {
    const int mid = it->begin + (it->end - it->begin) / 2;
    const std::array<double, 2>& p = this->Points[mid];
    std::array<double, 4> box{ p[0], p[1], p[0], p[1] };
    for (const Range child : { Range{ it->begin, mid }, Range{ mid + 1, it->end } })
    {
      if (child.end > child.begin)
      {
        const std::array<double, 4>& c = this->Boxes[child.begin + (child.end - child.begin) / 2];
        box = { std::min(box[0], c[0]), std::min(box[1], c[1]), std::max(box[2], c[2]),
          std::max(box[3], c[3]) };
      }
    }
    this->Boxes[mid] = box;
  }
}

double PointTree::BoxDistance2(int begin, int end, const std::array<double, 2>& x) const
{
  const std::array<double, 4>& b = this->Boxes[begin + (end - begin) / 2];
  const double dx = std::max({ b[0] - x[0], 0.0, x[0] - b[2] });
  const double dy = std::max({ b[1] - x[1], 0.0, x[1] - b[3] });
  return dx * dx + dy * dy;
}

// The node of [begin, end) is its middle element; the left half is below it on `axis`.
void PointTree::Build(int begin, int end, int axis)
{
  if (end - begin <= 1)
  {
    return;
  }
  const int mid = begin + (end - begin) / 2;
  std::vector<int> order(static_cast<std::size_t>(end - begin));
  std::iota(order.begin(), order.end(), begin);
  std::nth_element(order.begin(), order.begin() + (mid - begin), order.end(),
    [&](int a, int b) { return this->Points[a][axis] < this->Points[b][axis]; });
  std::vector<std::array<double, 2>> points(order.size());
  std::vector<int> original(order.size());
  for (std::size_t i = 0; i < order.size(); ++i)
  {
    points[i] = this->Points[order[i]];
    original[i] = this->Original[order[i]];
  }
  std::copy(points.begin(), points.end(), this->Points.begin() + begin);
  std::copy(original.begin(), original.end(), this->Original.begin() + begin);
  this->Build(begin, mid, 1 - axis);
  this->Build(mid + 1, end, 1 - axis);
}

void PointTree::Search(int begin, int end, int axis, const std::array<double, 2>& x, int k,
  double& worst2, Neighbours& out) const
{
  while (end > begin && this->BoxDistance2(begin, end, x) <= worst2)
  {
    const int mid = begin + (end - begin) / 2;
    const std::array<double, 2>& p = this->Points[mid];
    const double dx = p[0] - x[0], dy = p[1] - x[1];
    const double d2 = dx * dx + dy * dy;
    if (d2 < worst2 || (d2 == worst2 && out.count < k))
    {
      // Insert, keeping the list sorted by distance (squared while searching).
      int i = std::min(out.count, k - 1);
      if (out.count < k)
      {
        ++out.count;
      }
      while (i > 0 && out.distance[i - 1] > d2)
      {
        out.distance[i] = out.distance[i - 1];
        out.index[i] = out.index[i - 1];
        --i;
      }
      out.distance[i] = d2;
      out.index[i] = mid;
      if (out.count == k)
      {
        worst2 = out.distance[k - 1];
      }
    }
    const double delta = x[axis] - p[axis];
    const int nearBegin = delta < 0.0 ? begin : mid + 1, nearEnd = delta < 0.0 ? mid : end;
    const int farBegin = delta < 0.0 ? mid + 1 : begin, farEnd = delta < 0.0 ? end : mid;
    this->Search(nearBegin, nearEnd, 1 - axis, x, k, worst2, out);
    if (delta * delta > worst2)
    {
      return;
    }
    begin = farBegin;
    end = farEnd;
    axis = 1 - axis;
  }
}

void PointTree::Nearest(const std::array<double, 2>& x, int k, double bound, Neighbours& out) const
{
  k = std::min({ k, this->Size(), MaxNeighbours });
  out.count = 0;
  if (k <= 0)
  {
    return;
  }
  double worst2 = std::isfinite(bound) ? bound * bound : std::numeric_limits<double>::infinity();
  this->Search(0, this->Size(), 0, x, k, worst2, out);
  if (out.count < k)
  {
    out.count = 0;
    worst2 = std::numeric_limits<double>::infinity();
    this->Search(0, this->Size(), 0, x, k, worst2, out);
  }
  for (int i = 0; i < out.count; ++i)
  {
    out.distance[i] = std::sqrt(out.distance[i]);
    out.index[i] = this->Original[out.index[i]];
  }
}

} // namespace tfd
