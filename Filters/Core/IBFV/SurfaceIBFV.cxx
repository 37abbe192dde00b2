#include "SurfaceIBFV.h"

#include "Error.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace tfd
{

namespace
{
constexpr int MaxPictureSide = 16384;

std::array<double, 4> ToClip(const IBFVView& view, const double p[3])
{
  std::array<double, 4> c{};
  for (int r = 0; r < 4; ++r)
  {
    const double* m = view.worldToClip.data() + 4 * r;
    c[r] = m[0] * p[0] + m[1] * p[1] + m[2] * p[2] + m[3];
  }
  return c;
}
} // namespace

std::array<double, 3> IBFVWindowPosition(const IBFVView& view, const double point[3])
{
  const std::array<double, 4> c = ToClip(view, point);
  return { 0.5 * (c[0] / c[3] + 1.0) * view.width, 0.5 * (c[1] / c[3] + 1.0) * view.height, c[3] };
}

std::vector<float> ProjectLineField(const IBFVView& view, const double* xyz,
  const double* directions, std::int64_t points)
{
  std::vector<float> m(3 * static_cast<std::size_t>(points), 0.0f);
  const double* P = view.worldToClip.data();
  ParallelFor(0, points, [&](std::int64_t first, std::int64_t last) {
    for (std::int64_t v = first; v < last; ++v)
    {
      const double* p = xyz + 3 * v;
      const std::array<double, 4> c = ToClip(view, p);
      if (!(c[3] > 0.0))
      {
        continue; // behind the camera
      }
      // J: the derivative of the window position (w/2 (c_x / c_w + 1), h/2 (...)) by the point.
      double J[2][3];
      for (int j = 0; j < 3; ++j)
      {
        J[0][j] = 0.5 * view.width * (P[j] * c[3] - c[0] * P[12 + j]) / (c[3] * c[3]);
        J[1][j] = 0.5 * view.height * (P[4 + j] * c[3] - c[1] * P[12 + j]) / (c[3] * c[3]);
      }
      double g[3] = { 0.0, 0.0, 0.0 }; // J J^T: xx, xy, yy
      for (int j = 0; j < 3; ++j)
      {
        g[0] += J[0][j] * J[0][j];
        g[1] += J[0][j] * J[1][j];
        g[2] += J[1][j] * J[1][j];
      }
      const double det = g[0] * g[2] - g[1] * g[1];
      if (!(det > 0.0))
      {
        continue;
      }
      const double s = std::sqrt(std::sqrt(det));
      const double* e = directions + 3 * v;
      const double kx = (J[0][0] * e[0] + J[0][1] * e[1] + J[0][2] * e[2]) / s;
      const double ky = (J[1][0] * e[0] + J[1][1] * e[1] + J[1][2] * e[2]) / s;
      m[3 * v] = static_cast<float>(kx * kx);
      m[3 * v + 1] = static_cast<float>(kx * ky);
      m[3 * v + 2] = static_cast<float>(ky * ky);
    }
  }, 1024);
  return m;
}

std::array<double, 6> IBFVBounds(const std::vector<double>& xyz)
{
  std::array<double, 6> b = { 0.0, -1.0, 0.0, -1.0, 0.0, -1.0 };
  for (std::size_t k = 0; k + 2 < xyz.size(); k += 3)
  {
    for (int c = 0; c < 3; ++c)
    {
      b[2 * c] = k == 0 ? xyz[k + c] : std::min(b[2 * c], xyz[k + c]);
      b[2 * c + 1] = k == 0 ? xyz[k + c] : std::max(b[2 * c + 1], xyz[k + c]);
    }
  }
  return b;
}

std::array<int, 4> IBFVScreenBox(
  const IBFVView& view, const std::array<double, 6>& bounds, int margin)
{
  const std::array<int, 4> all = { 0, 0, view.width, view.height };
  double lo[2] = { 1e300, 1e300 }, hi[2] = { -1e300, -1e300 };
  for (int corner = 0; corner < 8; ++corner)
  {
    const double p[3] = { bounds[(corner & 1) ? 1 : 0], bounds[(corner & 2) ? 3 : 2],
      bounds[(corner & 4) ? 5 : 4] };
    const std::array<double, 3> w = IBFVWindowPosition(view, p);
    if (!(w[2] > 0.0) || !std::isfinite(w[0]) || !std::isfinite(w[1]))
    {
      return all;
    }
    for (int c = 0; c < 2; ++c)
    {
      lo[c] = std::min(lo[c], w[c]);
      hi[c] = std::max(hi[c], w[c]);
    }
  }
  const auto clamp = [](double x, int n) {
    return static_cast<int>(std::min(std::max(x, 0.0), static_cast<double>(n)));
  };
  std::array<int, 4> box = { clamp(std::floor(lo[0]) - margin, view.width),
    clamp(std::floor(lo[1]) - margin, view.height), clamp(std::ceil(hi[0]) + margin, view.width),
    clamp(std::ceil(hi[1]) + margin, view.height) };
  return box;
}

std::string CheckIBFVSurface(const IBFVSurface& s)
{
  if (s.xyz.empty() || s.xyz.size() % 3 != 0)
  {
    return "the surface has no points";
  }
  const std::int64_t n = static_cast<std::int64_t>(s.xyz.size() / 3);
  if (s.triangles.empty() || s.triangles.size() % 3 != 0)
  {
    return "the surface has no triangles";
  }
  if (s.directions.size() != s.xyz.size())
  {
    return "the surface needs one direction per point, not " +
      std::to_string(s.directions.size() / 3) + " for " + std::to_string(n) + " points";
  }
  for (std::size_t k = 0; k < s.triangles.size(); ++k)
  {
    if (s.triangles[k] < 0 || s.triangles[k] >= n)
    {
      return "triangle " + std::to_string(k / 3) + " refers to point " +
        std::to_string(s.triangles[k]) + ", which does not exist";
    }
  }
  for (std::size_t k = 0; k < s.xyz.size(); ++k)
  {
    if (!std::isfinite(s.xyz[k]) || !std::isfinite(s.directions[k]))
    {
      return "point " + std::to_string(k / 3) + " has a non-finite coordinate or direction";
    }
  }
  return {};
}

IBFVSurfaceSimulation::IBFVSurfaceSimulation(
  const IBFVParameters& parameters, IBFVSurface surface)
  : Params(parameters)
  , Surface(std::move(surface))
{
  std::string why = CheckIBFVParameters(parameters);
  if (why.empty())
  {
    why = CheckIBFVSurface(this->Surface);
  }
  if (!why.empty())
  {
    throw Error(why);
  }
  this->Noise = MakeIBFVNoise(parameters.noiseResolution, parameters.numberOfPatterns,
    parameters.seed);
  this->Bounds = IBFVBounds(this->Surface.xyz);
}

void IBFVSurfaceSimulation::SetView(const IBFVView& view)
{
  if (view.width < 2 || view.height < 2 || view.width > MaxPictureSide ||
    view.height > MaxPictureSide)
  {
    throw Error("the picture must be 2 to " + std::to_string(MaxPictureSide) +
      " pixels per side, not " + std::to_string(view.width) + " x " + std::to_string(view.height));
  }
  for (double m : view.worldToClip)
  {
    if (!std::isfinite(m))
    {
      throw Error("the view's matrix is not finite");
    }
  }
  if (this->HaveView && view == this->View)
  {
    return;
  }
  const bool resized =
    !this->HaveView || view.width != this->View.width || view.height != this->View.height;
  const IBFVView previous = this->View;
  this->View = view;
  this->Rasterize(resized ? nullptr : &previous);
  this->Box = IBFVScreenBox(view, this->Bounds);
  this->Carry = !resized;
  if (resized)
  {
    // Both images start from the first noise pattern tiled over the picture, as in the plane.
    const int w = view.width, h = view.height, r = this->Params.noiseResolution;
    const std::size_t n = static_cast<std::size_t>(w) * h;
    for (int f = 0; f < 2; ++f)
    {
      this->Current[f].resize(n);
      this->Next[f].resize(n);
    }
    for (int j = 0; j < h; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const float start = this->Noise[IBFVNoiseTexel(i, j, this->Params.noiseCellSize, r)];
        for (int f = 0; f < 2; ++f)
        {
          this->Current[f][static_cast<std::size_t>(j) * w + i] = start;
          this->Next[f][static_cast<std::size_t>(j) * w + i] = start;
        }
      }
    }
  }
  this->HaveView = true;
}

void IBFVSurfaceSimulation::Rasterize(const IBFVView* previous)
{
  const int w = this->View.width, h = this->View.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  const std::int64_t points = static_cast<std::int64_t>(this->Surface.xyz.size() / 3);
  const std::vector<float> m =
    ProjectLineField(this->View, this->Surface.xyz.data(), this->Surface.directions.data(), points);
  // Per vertex: window position, clip w and depth now, and the clip x, y, w in the previous view.
  std::vector<double> now(4 * points), before(3 * points);
  ParallelFor(0, points, [&](std::int64_t first, std::int64_t last) {
    for (std::int64_t v = first; v < last; ++v)
    {
      const double* p = this->Surface.xyz.data() + 3 * v;
      const std::array<double, 4> c = ToClip(this->View, p);
      now[4 * v] = 0.5 * (c[0] / c[3] + 1.0) * w;
      now[4 * v + 1] = 0.5 * (c[1] / c[3] + 1.0) * h;
      now[4 * v + 2] = c[3];
      now[4 * v + 3] = c[2] / c[3];
      if (previous)
      {
        const std::array<double, 4> b = ToClip(*previous, p);
        before[3 * v] = b[0];
        before[3 * v + 1] = b[1];
        before[3 * v + 2] = b[3];
      }
    }
  }, 1024);

  this->Triangle.assign(n, -1);
  this->ScreenDirX.assign(n, 0.0f);
  this->ScreenDirY.assign(n, 0.0f);
  this->Steps.assign(n, IBFVStepFieldAt(0.0f, 0.0f, 0.0f));
  this->FromX.resize(n);
  this->FromY.resize(n);
  std::vector<float> depth(n, std::numeric_limits<float>::infinity());
  std::vector<float> weights(3 * n, 0.0f); // perspective-correct barycentrics of the visible point
  const std::int64_t triangles = static_cast<std::int64_t>(this->Surface.triangles.size() / 3);
  const std::int64_t* tri = this->Surface.triangles.data();
  // Rows in bands; each band draws every triangle that reaches it, in order, with a depth test
  // (nearest wins, the first of equals), at pixel centres.
  ParallelFor(0, h, [&](std::int64_t rowFirst, std::int64_t rowLast) {
    for (std::int64_t t = 0; t < triangles; ++t)
    {
      const std::int64_t a = tri[3 * t], b = tri[3 * t + 1], c = tri[3 * t + 2];
      const double* A = &now[4 * a];
      const double* B = &now[4 * b];
      const double* C = &now[4 * c];
      if (!(A[2] > 0.0 && B[2] > 0.0 && C[2] > 0.0))
      {
        continue; // not wholly in front of the camera
      }
      const double area = (B[0] - A[0]) * (C[1] - A[1]) - (B[1] - A[1]) * (C[0] - A[0]);
      if (!(std::abs(area) > 0.0))
      {
        continue;
      }
      const double ymin = std::min({ A[1], B[1], C[1] }), ymax = std::max({ A[1], B[1], C[1] });
      const int j0 = std::max(static_cast<int>(std::ceil(ymin - 0.5)), static_cast<int>(rowFirst));
      const int j1 = std::min(static_cast<int>(std::floor(ymax - 0.5)), static_cast<int>(rowLast) - 1);
      if (j0 > j1)
      {
        continue;
      }
      const double xmin = std::min({ A[0], B[0], C[0] }), xmax = std::max({ A[0], B[0], C[0] });
      const int i0 = std::max(static_cast<int>(std::ceil(xmin - 0.5)), 0);
      const int i1 = std::min(static_cast<int>(std::floor(xmax - 0.5)), w - 1);
      for (int j = j0; j <= j1; ++j)
      {
        const double y = j + 0.5;
        for (int i = i0; i <= i1; ++i)
        {
          const double x = i + 0.5;
          // Screen-space barycentrics.
          const double la = ((B[0] - x) * (C[1] - y) - (B[1] - y) * (C[0] - x)) / area;
          const double lb = ((C[0] - x) * (A[1] - y) - (C[1] - y) * (A[0] - x)) / area;
          const double lc = 1.0 - la - lb;
          if (la < 0.0 || lb < 0.0 || lc < 0.0)
          {
            continue;
          }
          const std::size_t p = static_cast<std::size_t>(j) * w + i;
          const float z = static_cast<float>(la * A[3] + lb * B[3] + lc * C[3]);
          if (!(z < depth[p]) || z < -1.0f || z > 1.0f)
          {
            continue;
          }
          depth[p] = z;
          this->Triangle[p] = static_cast<std::int32_t>(t);
          // Perspective-correct weights: screen barycentrics over clip w, normalized.
          const double qa = la / A[2], qb = lb / B[2], qc = lc / C[2], q = qa + qb + qc;
          weights[3 * p] = static_cast<float>(qa / q);
          weights[3 * p + 1] = static_cast<float>(qb / q);
          weights[3 * p + 2] = static_cast<float>(qc / q);
        }
      }
    }
  }, 16);

  const float step = static_cast<float>(this->Params.advectionStep);
  ParallelFor(0, h, [&](std::int64_t rowFirst, std::int64_t rowLast) {
    for (std::int64_t j = rowFirst; j < rowLast; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const std::size_t p = static_cast<std::size_t>(j) * w + i;
        this->FromX[p] = static_cast<float>(i);
        this->FromY[p] = static_cast<float>(j);
        const std::int32_t t = this->Triangle[p];
        if (t < 0)
        {
          continue;
        }
        const float* q = &weights[3 * p];
        float M[3] = { 0.0f, 0.0f, 0.0f };
        double from[3] = { 0.0, 0.0, 0.0 }; // previous clip x, y, w
        for (int k = 0; k < 3; ++k)
        {
          const std::int64_t v = tri[3 * t + k];
          for (int c = 0; c < 3; ++c)
          {
            M[c] += q[k] * m[3 * v + c];
            from[c] += q[k] * before[3 * v + c];
          }
        }
        float ex = 0.0f, ey = 0.0f;
        IBFVScreenVector(M[0], M[1], M[2], ex, ey);
        this->ScreenDirX[p] = ex;
        this->ScreenDirY[p] = ey;
        this->Steps[p] = IBFVStepFieldAt(ex, ey, step);
        if (previous && from[2] > 0.0)
        {
          // The pixel the point was in: a whole-pixel move keeps the images' sharpness (a
          // fractional one would blur them across the streaks once more).
          this->FromX[p] = static_cast<float>(std::floor(0.5 * (from[0] / from[2] + 1.0) * w));
          this->FromY[p] = static_cast<float>(std::floor(0.5 * (from[1] / from[2] + 1.0) * h));
        }
      }
    }
  }, 8);
}

void IBFVSurfaceSimulation::Advance(int frames)
{
  if (!this->HaveView)
  {
    throw Error("set a view before advancing the surface IBFV");
  }
  for (int f = 0; f < frames; ++f)
  {
    for (int s = 0; s < this->Params.stepsPerFrame; ++s)
    {
      this->Step(this->Carry);
      this->Carry = false;
    }
    ++this->FrameCount;
  }
}

void IBFVSurfaceSimulation::Step(bool carry)
{
  const int w = this->View.width, h = this->View.height;
  const int r = this->Params.noiseResolution, cell = this->Params.noiseCellSize;
  const std::size_t texels = static_cast<std::size_t>(r) * r;
  ++this->StepCount;
  const float* noise =
    this->Noise.data() + texels * IBFVPatternOfStep(this->StepCount, this->Params.numberOfPatterns);
  const float alpha = static_cast<float>(this->Params.blendAlpha), keep = 1.0f - alpha;
  // The images' bilinear lookup, clamped to the pixel centres (a GPU's clamp-to-edge).
  const auto sample = [w, h](const std::vector<float>& image, float sx, float sy) {
    sx = std::min(std::max(sx, 0.0f), static_cast<float>(w - 1));
    sy = std::min(std::max(sy, 0.0f), static_cast<float>(h - 1));
    const int bx = std::min(static_cast<int>(sx), w - 2), by = std::min(static_cast<int>(sy), h - 2);
    const float fx = sx - bx, fy = sy - by;
    const float* c = image.data() + static_cast<std::size_t>(by) * w + bx;
    const float bottom = c[0] + fx * (c[1] - c[0]);
    const float top = c[w] + fx * (c[w + 1] - c[w]);
    return bottom + fy * (top - bottom);
  };
  const int i0 = this->Box[0], i1 = this->Box[2];
  ParallelFor(this->Box[1], this->Box[3], [&](std::int64_t rowFirst, std::int64_t rowLast) {
    for (int j = static_cast<int>(rowFirst); j < rowLast; ++j)
    {
      for (int i = i0; i < i1; ++i)
      {
        const std::size_t p = static_cast<std::size_t>(j) * w + i;
        if (this->Triangle[p] < 0)
        {
          continue; // off the surface: nothing is drawn there, nothing is stepped
        }
        const IBFVStepField& d = this->Steps[p];
        const float bx = carry ? this->FromX[p] : static_cast<float>(i);
        const float by = carry ? this->FromY[p] : static_cast<float>(j);
        const float injected = alpha * noise[IBFVNoiseTexel(i, j, cell, r)];
        this->Next[0][p] = keep * sample(this->Current[0], bx - d.dx, by - d.dy) + injected;
        this->Next[1][p] =
          keep * sample(this->Current[1], bx - d.signY * d.dx, by - d.signY * d.dy) + injected;
      }
    }
  }, 8);
  // Off the surface nothing is written: each of the two buffers keeps what it held, as the
  // mapper's two targets do.
  std::swap(this->Current[0], this->Next[0]);
  std::swap(this->Current[1], this->Next[1]);
}

void IBFVSurfaceSimulation::Compose(std::uint8_t* picture) const
{
  const std::size_t n = static_cast<std::size_t>(this->View.width) * this->View.height;
  const float gain = static_cast<float>(this->Params.contrast);
  for (std::size_t p = 0; p < n; ++p)
  {
    const float wx = this->Steps[p].weightX;
    const float value = this->Current[0][p] * wx + this->Current[1][p] * (1.0f - wx);
    picture[p] = this->Triangle[p] >= 0 ? IBFVGrey8(IBFVStretch(value, gain)) : 0;
  }
}

} // namespace tfd
