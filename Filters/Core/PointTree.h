// PointTree: a 2D k-d tree over a fixed set of points, answering "the k nearest points to x"
// (paper 2, IV-B: the user field averages the five stroke points nearest to each pixel).
//
// Built once (median splits, alternating axes, stored in place as a permutation, each subtree
// with the bounding box of its points so that a query far from the points prunes whole
// subtrees), queried from any number of threads at once. A query may pass a bound: a distance that the k-th nearest
// point is known not to exceed (the previous pixel's k-th distance plus the step), which prunes
// the search from the start; without one it is infinity.
#ifndef tfd_PointTree_h
#define tfd_PointTree_h

#include <array>
#include <vector>

namespace tfd
{

class PointTree
{
public:
  static constexpr int MaxNeighbours = 16;

  /// The result of a query, nearest first.
  struct Neighbours
  {
    int count = 0;
    std::array<int, MaxNeighbours> index{};       ///< into the points the tree was built from
    std::array<double, MaxNeighbours> distance{}; ///< Euclidean
  };

  explicit PointTree(const std::vector<std::array<double, 2>>& points);

  /// The min(k, size, MaxNeighbours) points nearest to x, nearest first; among points farther
  /// than `bound` none is returned unless fewer than that many lie within it (then the query is
  /// redone without the bound, so the answer is always the exact k nearest).
  void Nearest(const std::array<double, 2>& x, int k, double bound, Neighbours& out) const;

  int Size() const { return static_cast<int>(this->Points.size()); }

private:
  void Build(int begin, int end, int axis);
  void Search(int begin, int end, int axis, const std::array<double, 2>& x, int k,
    double& worst2, Neighbours& out) const;
  double BoxDistance2(int begin, int end, const std::array<double, 2>& x) const;

  std::vector<std::array<double, 2>> Points; // permuted into tree order
  std::vector<int> Original;                 // tree order -> input index
  std::vector<std::array<double, 4>> Boxes;  // per node (its middle index): x0, y0, x1, y1
};

} // namespace tfd

#endif
