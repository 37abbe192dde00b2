// SurfaceIBFV: IBFV of a line field on a surface in 3D, in screen space (paper 1, section V, after
// van Wijk's IBFVS for vector fields on curved surfaces).
//
// Every frame, the chosen eigenvector field of the surface is projected onto the image plane and
// the planar scheme runs there: the two images I_x and I_y of eq. 3-4 are advected in screen
// space along the sign-resolved projected field and blended with noise, and the picture
// I = I_x cos^2 theta + I_y sin^2 theta (theta: the projected direction's screen angle) is laid
// over the shaded mesh. The images live on the screen, not on the surface: when the view changes,
// each pixel first fetches its value from where its surface point was in the previous view (the
// images follow the surface as it rotates and zooms), then advects.
//
// Projection without a sign: a vertex's unit eigenvector e (sign arbitrary) becomes the screen
// vector k = J e / s, J the Jacobian of the vertex's pixel position, s = det(J J^T)^(1/4) the
// view's pixels per world unit there (so k has length 1 for a direction in the image plane and
// shortens as the surface turns away), and the vertex carries the line tensor M = k k^T, which
// has no sign. Inside a triangle M is interpolated (perspective-correctly, as a GPU interpolates
// varyings), so the field is continuous across triangle edges and has no seams; the pixel's
// direction is M's major eigenvector (IBFVScreenVector), and the planar step field
// (IBFVStepFieldAt) of that vector drives the advection.
//
// IBFVSurfaceSimulation is the CPU path: it rasterizes the mesh itself (pixel centres, nearest
// depth wins) and gives the same picture as the OpenGL mapper (tfdIBFVMapper on a surface) within
// rasterization and float rounding; docs/ibfv.md states the tolerance the tests hold.
#ifndef tfd_SurfaceIBFV_h
#define tfd_SurfaceIBFV_h

#include "IBFV.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace tfd
{

/// A view of the surface: world to clip coordinates (row-major 4x4 acting on column vectors
/// (x, y, z, 1), OpenGL's clip space) and the picture's size in pixels. Pixel (i, j) (j up) has
/// its centre at the window position (i + 1/2, j + 1/2).
struct IBFVView
{
  std::array<double, 16> worldToClip{};
  int width = 0, height = 0;

  bool operator==(const IBFVView& o) const
  {
    return worldToClip == o.worldToClip && width == o.width && height == o.height;
  }
};

/// The window position (pixels) and clip w of a world point under view.
std::array<double, 3> IBFVWindowPosition(const IBFVView& view, const double point[3]);

/// Per vertex, the screen line tensor M = k k^T (a, b, c: [[a, b], [b, c]]) of its unit tangent
/// eigenvector (directions: 3 per vertex, zero at a degenerate vertex), see above. A vertex
/// behind the camera gets M = 0.
std::vector<float> ProjectLineField(const IBFVView& view, const double* xyz,
  const double* directions, std::int64_t points);

/// The pixel's screen vector from an interpolated line tensor M = [[a, b], [b, c]]: M's major
/// eigenvector, its sign with a non-negative x component, times M's coherence
/// (lambda_1 - lambda_2) / (lambda_1 + lambda_2): unit length where M = k k^T, however short k
/// is (a line field has no speed, so foreshortening turns the streaks but does not shorten
/// them), fading to zero where the interpolated directions disagree, as around degenerate
/// points. The direction pass does the same in GLSL
/// (Rendering/IBFV/glsl/tfdIBFVSurfaceDirectionsFS.glsl).
inline void IBFVScreenVector(float a, float b, float c, float& ex, float& ey)
{
  const float r = std::sqrt((a - c) * (a - c) + 4.0f * b * b), trace = a + c;
  if (!(trace > 1e-12f))
  {
    ex = ey = 0.0f;
    return;
  }
  // The unit eigenvector (sqrt((r + a - c) / 2r), sign(b) sqrt((r - a + c) / 2r)) times r / trace.
  ex = std::sqrt(std::max(0.5f * r * (r + a - c), 0.0f)) / trace;
  ey = std::sqrt(std::max(0.5f * r * (r - a + c), 0.0f)) / trace;
  ey = b < 0.0f ? -ey : ey;
}

/// The box a step advects: the pixels within `margin` pixels of the window box of the points'
/// bounding box (xmin, xmax, ymin, ymax, zmin, zmax) under view, clamped to the picture, as
/// { first column, first row, last column + 1, last row + 1 }; the whole picture if a corner is
/// behind the camera. Inside it only the pixels the surface covers are stepped (nothing is drawn
/// elsewhere; they keep their values, and linear lookups at the silhouette read them), by the
/// CPU path as by the mapper, which masks its step with the direction pass's depth.
std::array<int, 4> IBFVScreenBox(
  const IBFVView& view, const std::array<double, 6>& bounds, int margin = 8);

/// The bounding box (xmin, xmax, ymin, ymax, zmin, zmax) of points (x, y, z interleaved).
std::array<double, 6> IBFVBounds(const std::vector<double>& xyz);

/// A surface for IBFV: points (x, y, z interleaved), triangles (three ids each) and, per point,
/// the unit tangent eigenvector of the chosen family (zero at degenerate points).
struct IBFVSurface
{
  std::vector<double> xyz;
  std::vector<std::int64_t> triangles;
  std::vector<double> directions;
};

/// "" if the surface can be used, otherwise what is wrong (sizes, ids, non-finite values).
std::string CheckIBFVSurface(const IBFVSurface& surface);

/// The CPU IBFV of a surface in screen space.
class IBFVSurfaceSimulation
{
public:
  /// Throws tfd::Error if parameters fail CheckIBFVParameters or the surface CheckIBFVSurface.
  IBFVSurfaceSimulation(const IBFVParameters& parameters, IBFVSurface surface);

  /// Sets the view the next frames are drawn in (throws tfd::Error for a size outside 2 to
  /// 16384 per side). A change of size starts the images again from noise; a change of camera
  /// carries them along with the surface.
  void SetView(const IBFVView& view);

  /// Runs frames frames (stepsPerFrame steps each) in the current view; the first frame after
  /// a change of camera fetches the images from the previous view first.
  void Advance(int frames);
  long long Frame() const { return this->FrameCount; }

  /// The picture, width x height 8-bit grey values, rows from the bottom (0 off the surface).
  void Compose(std::uint8_t* picture) const;
  int Width() const { return this->View.width; }
  int Height() const { return this->View.height; }

  /// Per pixel of the current view, the triangle seen there (-1: background), and the screen
  /// vector the advection follows (pixels, as IBFVScreenVector gives it).
  const std::vector<std::int32_t>& TriangleAt() const { return this->Triangle; }
  const std::vector<float>& ScreenX() const { return this->ScreenDirX; }
  const std::vector<float>& ScreenY() const { return this->ScreenDirY; }

private:
  void Rasterize(const IBFVView* previous);
  void Step(bool carry);

  IBFVParameters Params;
  IBFVSurface Surface;
  IBFVView View;
  bool HaveView = false;
  bool Carry = false; // the next step fetches from Previous first
  std::vector<std::int32_t> Triangle;
  std::vector<float> ScreenDirX, ScreenDirY;
  std::vector<IBFVStepField> Steps;
  std::vector<float> FromX, FromY; // where each pixel was in the previous view (pixel index units)
  std::vector<float> Current[2], Next[2];
  std::vector<float> Noise;
  std::array<double, 6> Bounds{};
  std::array<int, 4> Box{}; // the pixels a step advects (IBFVScreenBox)
  long long FrameCount = 0, StepCount = 0;
};

} // namespace tfd

#endif
