// DistanceTransform: the exact Euclidean distance transform of a binary raster (paper 2, IV-B:
// d_L, the distance to the line singularities, is one of these per region).
//
// Felzenszwalb and Huttenlocher's separable transform ("Distance transforms of sampled
// functions", 2012): the distance to the nearest source in each column first, then per row the
// lower envelope of the parabolas (x - q)^2 + g(q)^2 of those column distances. The envelope's
// breakpoints are kept as exact fractions of integers, so every squared distance is the exact
// integer and the result is its square root, rounded once to float. Column strips and rows are
// split over the threads.
#ifndef tfd_DistanceTransform_h
#define tfd_DistanceTransform_h

#include <vector>

namespace tfd
{

/// For each pixel of a width x height raster in row order, the Euclidean distance in pixels to
/// the nearest pixel whose `sources` byte is nonzero, written to `distances` (width * height
/// floats; it may not alias `sources`). Every distance is +infinity when there is no source.
/// width and height must be positive and width * height must fit the buffers (not checked).
void EuclideanDistanceTransform(
  const unsigned char* sources, int width, int height, float* distances);

namespace detail
{
/// The transform's two passes apart, for a caller that works on each band of rows while it is
/// in cache. ColumnDistances: each pixel's distance to the nearest source in its column, or
/// 1e30 where the column has none (columns split over the threads).
void ColumnDistances(const unsigned char* sources, int width, int height, float* distances);

/// Scratch for RowDistances, which the caller may keep between calls.
struct RowBuffers
{
  std::vector<int> v;
  std::vector<long long> F, num, den;
};

/// RowDistances: rows [y0, y1) of ColumnDistances' output turned into the transform, in place,
/// on the calling thread.
void RowDistances(float* distances, int width, int y0, int y1, RowBuffers& buffers);
} // namespace detail

} // namespace tfd

#endif
