// IBFV: image-based flow visualization of a tensor field (paper 1, section V, after van Wijk's
// IBFV for vector fields).
//
// A line field has no consistent sign, so it is not advected directly. From the chosen
// eigenvector field (major by default) at angle theta two vector fields are built (eq. 3-4):
// V_x = +-(cos theta, sin theta) with the sign that makes its x component non-negative, and V_y
// with the sign that makes its y component non-negative. V_x jumps where cos theta = 0, V_y where
// sin theta = 0. Noise is advected along each, giving images I_x and I_y, and the picture is
// I = I_x cos^2 theta + I_y sin^2 theta: each image's discontinuity sits where its weight is zero,
// so neither shows.
//
// One step of either image (van Wijk's loop, sampled backwards since the field does not change):
// I'(p) = (1 - alpha) I(p - d V(p)) + alpha N_k(p), with d the advection step in pixels and N_k
// the k-th of a cycle of noise patterns. Each noise texel has a random phase phi in [0, 1) and is
// on (1) in pattern k when (k / count + phi) mod 1 < 1/2, so spots blink in time and the
// streaks move along the field as the animation runs.
//
// The field is static, so where every pixel samples from (its bilinear source) is computed once;
// a step is then a gather and a blend per pixel, split by rows across threads (ParallelFor).
#ifndef tfd_IBFV_h
#define tfd_IBFV_h

#include "TriangleMesh.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tfd
{

/// The parameters shared by the CPU filter and the OpenGL mapper.
struct IBFVParameters
{
  int noiseResolution = 64; ///< texels per side of each noise pattern, tiled over the picture
  int noiseCellSize = 2;    ///< pixels per noise texel
  int numberOfPatterns = 32; ///< noise patterns in one cycle of the animation
  double blendAlpha = 0.1;  ///< weight of the fresh noise in each step, in (0, 1)
  double advectionStep = 2.0; ///< pixels travelled along the field per step, in (0, 16]
  int stepsPerFrame = 1;    ///< steps between two displayed frames
  int warmUpFrames = 50;    ///< frames run before the first one shown, so the streaks form
  bool minorField = false;  ///< follow the minor eigenvector instead of the major one
  double contrast = 2.0;    ///< the picture is brightness + contrast (I - 1/2), clamped to [0, 1]
  double brightness = 0.5;  ///< the picture's grey where I = 1/2 (mid-grey), in [0, 1]
  std::uint32_t seed = 1;   ///< noise seed: the same seed gives the same pictures
  /// Pixels simulated beyond each edge of the picture, so that streaks enter it already formed
  /// instead of starting from the edge (where the backward sources leave the picture): -1
  /// (automatic) takes IBFVAutomaticMargin, 0 none.
  int margin = -1;

  bool operator==(const IBFVParameters& o) const;
  bool operator!=(const IBFVParameters& o) const { return !(*this == o); }
};

/// "" if the parameters can be used, otherwise which one is out of range and why.
std::string CheckIBFVParameters(const IBFVParameters& parameters);

/// The streaks' length in pixels: the distance over which a step's noise fades to 1/e of its
/// weight, advectionStep / -ln(1 - blendAlpha) (about advectionStep / blendAlpha).
double IBFVStreakLength(const IBFVParameters& parameters);

/// The automatic margin: two streak lengths, where what the edge injected has faded below
/// e^-2 of its weight.
int IBFVAutomaticMargin(const IBFVParameters& parameters);

/// The margin a picture of width x height pixels is simulated with: parameters.margin, or the
/// automatic one when it is -1, cut so that the simulated picture stays within 16384 per side.
int IBFVMargin(const IBFVParameters& parameters, int width, int height);

/// The parameters that draw a picture of width x height pixels as base draws one of 512 on its
/// larger side, scaled by s = (larger side) / 512: noise cells s times as large, the advection
/// step s times as long (at most 16 pixels), so that the streaks are s times as long, or
/// streakLength pixels when it is > 0 (the blend alpha then follows, within [0.01, 0.5]); the
/// contrast compensates a lower or higher alpha's lower or higher spread, the cycle of noise
/// patterns lengthens with the steps a streak spans, and the warm-up lasts at least five
/// streak lengths. A picture then looks the same at any size.
IBFVParameters ScaleIBFVParameters(
  const IBFVParameters& base, int width, int height, double streakLength = 0.0);

/// The per-pixel field a picture shows. Pixel (i, j) (i to the right, j up, row-major from the
/// bottom row) has its centre at bounds[0] + (i - margin + 1/2) dx, bounds[2] + (j - margin +
/// 1/2) dy: the picture is the inner (width - 2 margin) x (height - 2 margin) pixels, the margin
/// around it is only simulated.
struct IBFVDirections
{
  int width = 0, height = 0;
  int margin = 0;
  /// The chosen eigenvector in pixel units (unit length; (0, 0) at a degenerate point).
  std::vector<float> x, y;
  /// 1 where the pixel lies on the field's domain, 0 outside a mesh.
  std::vector<std::uint8_t> inside;
  /// The anisotropy 2 rho (major minus minor eigenvalue; 0 outside), for colour overlays.
  std::vector<float> anisotropy;
};

/// The picture's part of per-pixel values of directions' simulated grid (its margin cut away).
template <typename T>
std::vector<T> IBFVPictureOf(const IBFVDirections& directions, const std::vector<T>& values)
{
  const int m = directions.margin, w = directions.width;
  const int pw = w - 2 * m, ph = directions.height - 2 * m;
  std::vector<T> picture(static_cast<std::size_t>(pw) * ph);
  for (int j = 0; j < ph; ++j)
  {
    const auto from = values.begin() + (static_cast<std::ptrdiff_t>(j + m) * w + m);
    std::copy(from, from + pw, picture.begin() + static_cast<std::ptrdiff_t>(j) * pw);
  }
  return picture;
}

/// The piecewise-linear deviator (u, v given at the vertices of mesh) at (x, y): false if the
/// point is outside the mesh. hint is the triangle to start looking from and becomes the one
/// found (start with -1).
bool DeviatorAt(const TriangleMesh& mesh, const double* u, const double* v, double x, double y,
  TriangleMesh::Id& hint, double& wu, double& wv);

/// Samples the piecewise-linear field with deviators (u, v) at the vertices of mesh at the pixel
/// centres of a width x height picture of bounds (xmin, xmax, ymin, ymax) and of a margin of
/// `margin` pixels around it, rows in parallel (ParallelFor). A margin pixel takes the field at
/// the nearest point of the bounds, so the streaks run on straight across the picture's edge.
/// Throws tfd::Error for a picture size below 2 x 2 or, with its margin, above 16384 per side.
IBFVDirections SampleIBFVDirections(const TriangleMesh& mesh, const double* u, const double* v,
  const std::array<double, 4>& bounds, int width, int height, bool minorField, int margin = 0);

/// Colours at the vertices of mesh (red, green, blue per vertex, 0 to 255) interpolated linearly
/// at the pixel centres of a width x height picture of bounds, as 8-bit RGB (3 per pixel, rows
/// from the bottom), rows in parallel; pixels off the mesh are white. What the mapper bakes for
/// its proxy and what the command line's CPU pictures are coloured with.
std::vector<std::uint8_t> SampleIBFVColours(const TriangleMesh& mesh, const double* red,
  const double* green, const double* blue, const std::array<double, 4>& bounds, int width,
  int height);

/// The noise patterns: count patterns of resolution^2 values in {0, 1}, pattern k at
/// [k resolution^2 ...], texel (s, t) at s + t resolution. The same seed gives the same values.
std::vector<float> MakeIBFVNoise(int resolution, int count, std::uint32_t seed);

/// What one advection step needs of the field at one pixel (eq. 3-4), the same for the CPU
/// simulation and the OpenGL mapper. With e the pixel's unit eigenvector (IBFVDirections) and d
/// the advection step, V_x = s_x e with s_x = +-1 making its x component non-negative and
/// V_y = s_y e likewise for y.
struct IBFVStepField
{
  float dx = 0.0f, dy = 0.0f; ///< d V_x: how far, in pixels, one step carries I_x
  float signY = 1.0f;         ///< s_x s_y: V_y = signY V_x, so d V_y = signY (dx, dy)
  float weightX = 0.5f;       ///< cos^2 theta, I_x's weight in the picture (1/2 where e = 0)
};

/// The step field at a pixel whose eigenvector is (ex, ey), for an advection step in pixels.
IBFVStepField IBFVStepFieldAt(float ex, float ey, float advectionStep);

/// Where each image starts: what both the CPU simulation and the mapper advect first.
struct IBFVSetUp
{
  /// The noise patterns, as MakeIBFVNoise makes them from the parameters.
  std::vector<float> noise;
  /// Per pixel (row-major from the bottom row), the step field.
  std::vector<IBFVStepField> steps;
  /// Per pixel, the first pattern tiled over the picture (noiseCellSize pixels a texel): I_x and
  /// I_y both start from it, so that the warm-up begins from noise and not from grey.
  std::vector<float> start;
};

/// The set-up of a picture of directions (its size and eigenvectors) with parameters: throws
/// tfd::Error if parameters fail CheckIBFVParameters or directions is malformed.
IBFVSetUp MakeIBFVSetUp(const IBFVParameters& parameters, const IBFVDirections& directions);

/// Texel (i / cell mod resolution, j / cell mod resolution) of a noise pattern, as an offset
/// into the pattern: the pattern that pixel (i, j) gets when tiled over the picture.
inline int IBFVNoiseTexel(int i, int j, int noiseCellSize, int noiseResolution)
{
  return ((j / noiseCellSize) % noiseResolution) * noiseResolution +
    (i / noiseCellSize) % noiseResolution;
}

/// The pattern (0 to count - 1) blended in at step number step (the first step is 1).
inline int IBFVPatternOfStep(long long step, int numberOfPatterns)
{
  return static_cast<int>(step % numberOfPatterns);
}

/// The picture's grey value of I = I_x cos^2 theta + I_y sin^2 theta (section V), stretched
/// about mid-grey: brightness + contrast (I - 1/2), clamped to [0, 1].
inline float IBFVStretch(float value, float contrast, float brightness = 0.5f)
{
  return std::min(std::max(brightness + contrast * (value - 0.5f), 0.0f), 1.0f);
}

/// A grey value in [0, 1] as 8 bits, rounded to the nearest.
inline std::uint8_t IBFVGrey8(float value)
{
  return static_cast<std::uint8_t>(value * 255.0f + 0.5f);
}

/// The IBFV simulation of one picture: the two images I_x and I_y and their advection.
class IBFVSimulation
{
public:
  /// Throws tfd::Error if parameters fail CheckIBFVParameters or directions is malformed.
  IBFVSimulation(const IBFVParameters& parameters, IBFVDirections directions);

  /// Runs frames frames (stepsPerFrame steps each). The constructor runs no frame: call
  /// Advance(parameters.warmUpFrames) before the first picture.
  void Advance(int frames);

  /// Frames run so far.
  long long Frame() const { return this->FrameCount; }

  /// The picture, PictureWidth() x PictureHeight() grey values in [0, 1] (0 outside the
  /// domain): the simulated images without their margin.
  void Compose(float* picture) const;
  /// The same as 8-bit grey (0..255).
  void Compose(std::uint8_t* picture) const;

  /// I_x cos^2 + I_y sin^2 without the contrast stretch, and the two images alone.
  const std::vector<float>& ImageX() const { return this->Current[0]; }
  const std::vector<float>& ImageY() const { return this->Current[1]; }
  /// cos^2 theta per pixel: the weight of I_x.
  const std::vector<float>& WeightX() const { return this->Weight; }

  /// The simulated images' size (ImageX, ImageY, WeightX), margin included.
  int Width() const { return this->Directions.width; }
  int Height() const { return this->Directions.height; }
  /// The picture's size: the simulated size less the margin on each side.
  int PictureWidth() const { return this->Directions.width - 2 * this->Directions.margin; }
  int PictureHeight() const { return this->Directions.height - 2 * this->Directions.margin; }
  const IBFVParameters& Parameters() const { return this->Params; }

private:
  struct Source
  {
    std::int32_t base; ///< index of the lower-left of the four pixels sampled
    float fx, fy;      ///< bilinear fractions
  };
  void Step();
  void StepRows(int begin, int end, const float* noise);
  template <typename T, typename Convert>
  void ComposeWith(T* picture, Convert convert) const;
  void ForRows(const std::function<void(int, int)>& body) const;

  IBFVParameters Params;
  IBFVDirections Directions;
  std::vector<Source> Sources[2];
  std::vector<float> Current[2], Next[2];
  std::vector<float> Weight;
  std::vector<float> Noise;
  std::vector<std::int32_t> NoiseColumn, NoiseRow;
  long long FrameCount = 0;
  long long StepCount = 0;
};

} // namespace tfd

#endif
