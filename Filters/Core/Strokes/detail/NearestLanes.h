// NearestLanes: the user field's inner step (paper 2, eq. 5) for several neighbouring pixels of
// a row at once, in float lanes: the five nearest of a short list of candidate stroke points,
// their radial basis b = exp(-|x - p_j| / L) relative to the nearest one's, and the b-weighted
// mean of their tensors T_j.
//
// A sorting network of five stages keeps each lane's five smallest squared distances and their
// candidates; a candidate beyond every lane's fifth is skipped. The kernel is written once over a
// type of lanes: compiler vector lanes (simd/VectorLanes.h, also built for x86-64-v3) where
// TFD_SIMD is on, plain arrays (its scalar twin) otherwise; both do the same float operations in
// the same order, so each lane's result is the same bits.
// Internal to tfdCoreStrokes (StrokeFields.cxx uses it).
#ifndef tfd_NearestLanes_h
#define tfd_NearestLanes_h

namespace tfd
{

/// The number of pixels FiveNearestBasis fills; its arrays are laid out with this stride.
constexpr int NearestLanes = 8;

/// The row length of FiveNearestBasis's candidate tensors: nc rounded up to a multiple of 32.
constexpr int NearestTensorStride(int nc)
{
  return (nc + 31) / 32 * 32;
}

/// The five nearest, their distances and basis functions for NearestLanes pixels of a row.
///
/// Input: nc >= 5 candidates, candidate i at column ex[i] of the pixels' frame and at the
/// squared row offset ey2[i]; the pixels at columns first, first + 1, ..., first + NearestLanes - 1
/// of that frame; invLength = 1 / L.
/// Output, for s = 0..4 and each lane: rank[s * NearestLanes + lane] the index of the candidate
/// of rank s (ascending squared distance; of candidates at exactly the same distance the network
/// may keep any), nearest[lane] the distance to rank 0, and basis[(s - 1) * NearestLanes + lane]
/// = exp(-(d_s - d_0) / L) for s = 1..4 (to about two units in the last place), and
/// mean[c * NearestLanes + lane] for c = 0, 1, 2 the component c of
/// (T_0 + sum_s b_s T_s) / (1 + sum_s b_s) over the five ranks (eq. 5), where `tensors` holds
/// each candidate's T (xx, xy, yy) in three rows of `stride` floats: component c of candidate i
/// at tensors[c * stride + i], stride = NearestTensorStride(nc). `portable` runs the scalar twin
/// even where the vector build would run (for the tests that hold the two together).
void FiveNearestBasis(const float* ex, const float* ey2, int nc, float first, float invLength,
  const float* tensors, int stride, int* rank, float* nearest, float* basis, float* mean,
  bool portable = false);

/// exp(x[i]) for four x[i] <= 0, the same polynomial as FiveNearestBasis (about two units in the
/// last place; below -87 about 1.6e-38 instead of a denormal or zero).
void ExpLanes4(const float x[4], float out[4]);

} // namespace tfd

#endif
