// PointTree: a 2D k-d tree over a fixed set of points, answering "the k nearest points to x"
// (paper 2, IV-B: the user field averages the five stroke points nearest to each pixel).
//
// Built once (median splits, alternating axes, stored in place as a permutation, each subtree
// with the bounding box of its points so that a query far from the points prunes whole
// subtrees), queried from any number of threads at once. Besides single queries it gives, for a
// block of query points at once, a short list of candidates that holds every point's k nearest. A query may pass a bound: a distance that the k-th nearest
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

  /// Candidates for a whole box {x0, y0, x1, y1} of query points: a subset of the points (input
  /// indices, into `out`, which is cleared first) that holds, for EVERY point of the box, its
  /// min(k, size, MaxNeighbours) nearest points, whichever way ties are broken. So the k nearest
  /// of any point of the box are the k nearest among the candidates, found by a short scan. A
  /// point is left out only when it is provably not among them anywhere in the box: farther, at
  /// all four corners and so (by convexity) everywhere in the box, than k other points. The
  /// tree's subtrees are rejected whole when all their points are farther from each corner
  /// than one corner's k nearest are from it.
  void BoxCandidates(const std::array<double, 4>& box, int k, std::vector<int>& out) const;

  /// The k nearest of a box corner, as BoxCandidates below takes them (an opaque answer: its
  /// indices are the tree's own). A grid of boxes shares each corner between up to four boxes.
  void CornerQuery(const std::array<double, 2>& corner, int k, Neighbours& out) const;

  /// BoxCandidates with the CornerQuery answers of the box's corners (x0 y0, x1 y0, x0 y1,
  /// x1 y1, the same k) already made.
  void BoxCandidates(const std::array<double, 4>& box, int k, const Neighbours* const corners[4],
    std::vector<int>& out) const;

  int Size() const { return static_cast<int>(this->Points.size()); }

private:
  void Build(int begin, int end, int axis);
  void Search(int begin, int end, int axis, const std::array<double, 2>& x, int k,
    double& worst2, Neighbours& out) const;
  // The k nearest as squared distances and tree-order indices.
  void NearestInTreeOrder(const std::array<double, 2>& x, int k, double bound, Neighbours& out) const;

  std::vector<std::array<double, 2>> Points; // permuted into tree order
  std::vector<int> Original;                 // tree order -> input index
  std::vector<std::array<double, 4>> Boxes;  // per node (its middle index): x0, y0, x1, y1
};

} // namespace tfd

#endif
