#include "PointTree.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace tfd
{

namespace
{
// Squared distance from x to the box {x0, y0, x1, y1} (0 inside).
inline double BoxDistance2(const std::array<double, 4>& b, const std::array<double, 2>& x)
{
  const double dx = std::max({ b[0] - x[0], 0.0, x[0] - b[2] });
  const double dy = std::max({ b[1] - x[1], 0.0, x[1] - b[3] });
  return dx * dx + dy * dy;
}

// Squared distance between two boxes.
inline double BoxBoxDistance2(const std::array<double, 4>& a, const std::array<double, 4>& b)
{
  const double dx = std::max({ a[0] - b[2], 0.0, b[0] - a[2] });
  const double dy = std::max({ a[1] - b[3], 0.0, b[1] - a[3] });
  return dx * dx + dy * dy;
}

inline double Distance2(const std::array<double, 2>& a, const std::array<double, 2>& b)
{
  const double dx = a[0] - b[0], dy = a[1] - b[1];
  return dx * dx + dy * dy;
}
} // namespace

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
  while (end > begin && BoxDistance2(this->Boxes[begin + (end - begin) / 2], x) <= worst2)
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

void PointTree::NearestInTreeOrder(
  const std::array<double, 2>& x, int k, double bound, Neighbours& out) const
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
}

void PointTree::Nearest(const std::array<double, 2>& x, int k, double bound, Neighbours& out) const
{
  this->NearestInTreeOrder(x, k, bound, out);
  for (int i = 0; i < out.count; ++i)
  {
    out.distance[i] = std::sqrt(out.distance[i]);
    out.index[i] = this->Original[out.index[i]];
  }
}

void PointTree::CornerQuery(const std::array<double, 2>& corner, int k, Neighbours& out) const
{
  this->NearestInTreeOrder(corner, k, std::numeric_limits<double>::infinity(), out);
}

void PointTree::BoxCandidates(const std::array<double, 4>& box, int k, std::vector<int>& out) const
{
  Neighbours n[4];
  const Neighbours* const corners[4] = { &n[0], &n[1], &n[2], &n[3] };
  this->CornerQuery({ box[0], box[1] }, k, n[0]);
  this->CornerQuery({ box[2], box[1] }, k, n[1]);
  this->CornerQuery({ box[0], box[3] }, k, n[2]);
  this->CornerQuery({ box[2], box[3] }, k, n[3]);
  this->BoxCandidates(box, k, corners, out);
}

void PointTree::BoxCandidates(const std::array<double, 4>& box, int k,
  const Neighbours* const cornerNeighbours[4], std::vector<int>& out) const
{
  out.clear();
  k = std::min({ k, this->Size(), MaxNeighbours });
  if (k <= 0)
  {
    return;
  }
  const std::array<double, 2> corners[4] = { { box[0], box[1] }, { box[2], box[1] },
    { box[0], box[3] }, { box[2], box[3] } };
  // Q: the k nearest of each corner (tree order, no repeats); q2[c][i] = |corner c - Q_i|^2.
  // far2[c][e]: the largest squared distance from corner e to corner c's k nearest. Whatever
  // lies farther than far2[c][e] from every corner e has those k points strictly nearer at all
  // four corners, and so (the points nearer to q than to p forming a half-plane) everywhere in
  // the box: it is none of the box's k nearest. That rejects whole subtrees of the tree.
  int q[4 * MaxNeighbours];
  double q2[4][4 * MaxNeighbours];
  double far2[4][4];
  int nq = 0;
  for (int c = 0; c < 4; ++c)
  {
    const Neighbours& n = *cornerNeighbours[c];
    for (int e = 0; e < 4; ++e)
    {
      far2[c][e] = 0.0;
    }
    for (int m = 0; m < n.count; ++m)
    {
      const std::array<double, 2>& p = this->Points[n.index[m]];
      for (int e = 0; e < 4; ++e)
      {
        far2[c][e] = std::max(far2[c][e], Distance2(p, corners[e]));
      }
      if (std::find(q, q + nq, n.index[m]) == q + nq)
      {
        q[nq++] = n.index[m];
      }
    }
    for (int e = 0; e < 4; ++e)
    {
      // The slack keeps rounding from rejecting a point at exactly that distance.
      far2[c][e] = far2[c][e] * (1.0 + 1e-12) + 1e-9;
    }
  }
  for (int i = 0; i < nq; ++i)
  {
    for (int c = 0; c < 4; ++c)
    {
      q2[c][i] = Distance2(this->Points[q[i]], corners[c]);
    }
  }
  // Is all of `b` farther from every corner than some corner's k nearest are?
  const auto beyond = [&](const std::array<double, 4>& b) {
    double d2[4];
    for (int e = 0; e < 4; ++e)
    {
      d2[e] = BoxDistance2(b, corners[e]);
    }
    for (int c = 0; c < 4; ++c)
    {
      if (d2[0] > far2[c][0] && d2[1] > far2[c][1] && d2[2] > far2[c][2] && d2[3] > far2[c][3])
      {
        return true;
      }
    }
    return false;
  };
  struct Range
  {
    int begin, end;
  };
  Range stack[64];
  int top = 0;
  stack[top++] = { 0, this->Size() };
  while (top > 0)
  {
    const Range r = stack[--top];
    if (r.end <= r.begin)
    {
      continue;
    }
    const int mid = r.begin + (r.end - r.begin) / 2;
    if (beyond(this->Boxes[mid]))
    {
      continue;
    }
    // Median splits: depth <= log2(size) + 1, so the stack never holds more than 64 ranges.
    stack[top++] = { r.begin, mid };
    stack[top++] = { mid + 1, r.end };
    const std::array<double, 2>& point = this->Points[mid];
    if (beyond({ point[0], point[1], point[0], point[1] }))
    {
      continue;
    }
    double p2[4];
    for (int c = 0; c < 4; ++c)
    {
      // A point of Q beats p at a corner only by more than the rounding of these squares.
      const double d2 = Distance2(point, corners[c]);
      p2[c] = d2 - 1e-12 * (1.0 + d2);
    }
    // p is out when k other points are strictly nearer at all four corners: the points nearer
    // to q than to p form a half-plane, so then they are nearer everywhere in the box.
    int beaten = 0;
    for (int i = 0; i < nq && beaten < k; ++i)
    {
      beaten += q[i] != mid && q2[0][i] < p2[0] && q2[1][i] < p2[1] && q2[2][i] < p2[2] &&
        q2[3][i] < p2[3];
    }
    if (beaten < k)
    {
      out.push_back(this->Original[mid]);
    }
  }
}

} // namespace tfd
