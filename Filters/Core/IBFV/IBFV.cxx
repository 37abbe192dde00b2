#include "IBFV.h"

#include "Error.h"
#include "Parallel.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace tfd
{

bool IBFVParameters::operator==(const IBFVParameters& o) const
{
  return noiseResolution == o.noiseResolution && noiseCellSize == o.noiseCellSize &&
    numberOfPatterns == o.numberOfPatterns && blendAlpha == o.blendAlpha &&
    advectionStep == o.advectionStep && stepsPerFrame == o.stepsPerFrame &&
    warmUpFrames == o.warmUpFrames && minorField == o.minorField && contrast == o.contrast &&
    brightness == o.brightness && seed == o.seed && margin == o.margin;
}

std::string CheckIBFVParameters(const IBFVParameters& p)
{
  if (p.noiseResolution < 2 || p.noiseResolution > 1024)
  {
    return "the noise resolution must be in [2, 1024] texels, not " +
      std::to_string(p.noiseResolution);
  }
  if (p.noiseCellSize < 1 || p.noiseCellSize > 64)
  {
    return "the noise cell size must be in [1, 64] pixels, not " + std::to_string(p.noiseCellSize);
  }
  if (p.numberOfPatterns < 1 || p.numberOfPatterns > 1024)
  {
    return "the number of noise patterns must be in [1, 1024], not " +
      std::to_string(p.numberOfPatterns);
  }
  if (!(p.blendAlpha > 0.0 && p.blendAlpha < 1.0))
  {
    return "the blend alpha must be in (0, 1), not " + std::to_string(p.blendAlpha);
  }
  if (!(p.advectionStep > 0.0 && p.advectionStep <= 16.0))
  {
    return "the advection step must be in (0, 16] pixels, not " + std::to_string(p.advectionStep);
  }
  if (p.stepsPerFrame < 1 || p.stepsPerFrame > 1000)
  {
    return "the steps per frame must be in [1, 1000], not " + std::to_string(p.stepsPerFrame);
  }
  if (p.warmUpFrames < 0 || p.warmUpFrames > 100000)
  {
    return "the warm-up frames must be in [0, 100000], not " + std::to_string(p.warmUpFrames);
  }
  if (!(p.contrast > 0.0 && p.contrast <= 100.0))
  {
    return "the contrast must be in (0, 100], not " + std::to_string(p.contrast);
  }
  if (!(p.brightness >= 0.0 && p.brightness <= 1.0))
  {
    return "the brightness must be in [0, 1], not " + std::to_string(p.brightness);
  }
  if (p.margin < -1 || p.margin > 4096)
  {
    return "the margin must be -1 (automatic) or 0 to 4096 pixels, not " +
      std::to_string(p.margin);
  }
  return {};
}

namespace
{
constexpr int MaxPictureSide = 16384;
// The automatic margin in streak lengths: what the picture's edge injects has faded to e^-2.
constexpr double MarginStreaks = 2.0;
} // namespace

double IBFVStreakLength(const IBFVParameters& p)
{
  return p.advectionStep / -std::log1p(-p.blendAlpha);
}

int IBFVAutomaticMargin(const IBFVParameters& p)
{
  return static_cast<int>(std::ceil(MarginStreaks * IBFVStreakLength(p)));
}

int IBFVMargin(const IBFVParameters& p, int width, int height)
{
  const int wanted = p.margin >= 0 ? p.margin : IBFVAutomaticMargin(p);
  return std::max(0, std::min(wanted, (MaxPictureSide - std::max(width, height)) / 2));
}

IBFVParameters ScaleIBFVParameters(
  const IBFVParameters& base, int width, int height, double streakLength)
{
  IBFVParameters p = base;
  const double s = std::max(width, height) / 512.0;
  p.noiseCellSize = static_cast<int>(std::clamp<long>(std::lround(base.noiseCellSize * s), 1, 64));
  p.advectionStep = std::clamp(base.advectionStep * s, 0.25, 16.0);
  const double length = streakLength > 0.0 ? streakLength : IBFVStreakLength(base) * s;
  // length = step / -ln(1 - alpha); a long streak first lowers alpha, then lengthens the step.
  constexpr double minAlpha = 0.01, maxAlpha = 0.5;
  if (-std::expm1(-p.advectionStep / length) < minAlpha)
  {
    p.advectionStep = std::min(16.0, -length * std::log1p(-minAlpha));
  }
  p.blendAlpha = std::clamp(-std::expm1(-p.advectionStep / length), minAlpha, maxAlpha);
  // A noise texel blinks once a cycle of patterns: a streak of more steps than base's needs a
  // longer cycle, or its far end would already blink out of step with its near one.
  const double steps = IBFVStreakLength(p) / p.advectionStep;
  const double baseSteps = IBFVStreakLength(base) / base.advectionStep;
  p.numberOfPatterns = static_cast<int>(std::clamp<long>(
    std::lround(base.numberOfPatterns * std::max(1.0, steps / baseSteps)), base.numberOfPatterns, 1024));
  // The spread of an exponential average of independent noise is proportional to
  // sqrt(alpha / (2 - alpha)): the contrast makes up for a lower or higher alpha.
  const auto spread = [](double a) { return std::sqrt(a / (2.0 - a)); };
  p.contrast = std::min(100.0, base.contrast * spread(base.blendAlpha) / spread(p.blendAlpha));
  const double frames = 5.0 * IBFVStreakLength(p) / (p.advectionStep * p.stepsPerFrame);
  p.warmUpFrames = std::min(100000, std::max(base.warmUpFrames, static_cast<int>(std::ceil(frames))));
  return p;
}

namespace
{
// Rows [0, n) in parallel, a few rows a range.
void RunRows(int n, const std::function<void(int, int)>& body)
{
  ParallelFor(0, n, [&body](std::int64_t first, std::int64_t last) {
    body(static_cast<int>(first), static_cast<int>(last));
  }, 8);
}
} // namespace

bool DeviatorAt(const TriangleMesh& mesh, const double* u, const double* v, double x, double y,
  TriangleMesh::Id& hint, double& wu, double& wv)
{
  const TriangleMesh::Id t = mesh.Locate(x, y, hint);
  if (t < 0)
  {
    return false;
  }
  hint = t;
  const auto l = mesh.Barycentric(t, x, y);
  const auto c = mesh.Triangle(t);
  wu = l[0] * u[c[0]] + l[1] * u[c[1]] + l[2] * u[c[2]];
  wv = l[0] * v[c[0]] + l[1] * v[c[1]] + l[2] * v[c[2]];
  return true;
}

IBFVDirections SampleIBFVDirections(const TriangleMesh& mesh, const double* u, const double* v,
  const std::array<double, 4>& bounds, int pictureWidth, int pictureHeight, bool minorField,
  int margin)
{
  if (pictureWidth < 2 || pictureHeight < 2 || margin < 0 ||
    pictureWidth + 2LL * margin > MaxPictureSide || pictureHeight + 2LL * margin > MaxPictureSide)
  {
    throw Error("the picture must be 2 to " + std::to_string(MaxPictureSide) +
      " pixels per side with its margin, not " + std::to_string(pictureWidth) + " x " +
      std::to_string(pictureHeight) + " and " + std::to_string(margin));
  }
  const int width = pictureWidth + 2 * margin, height = pictureHeight + 2 * margin;
  const double dx = (bounds[1] - bounds[0]) / pictureWidth;
  const double dy = (bounds[3] - bounds[2]) / pictureHeight;
  if (!(dx > 0.0 && dy > 0.0) || !std::isfinite(dx) || !std::isfinite(dy))
  {
    throw Error("the field's bounds have no area to draw");
  }
  IBFVDirections d;
  d.width = width;
  d.height = height;
  d.margin = margin;
  // A margin pixel samples the nearest pixel centre of the picture.
  const auto clampTo = [](double value, double lo, double hi) {
    return std::min(std::max(value, lo), hi);
  };
  const double xlo = bounds[0] + 0.5 * dx, xhi = bounds[1] - 0.5 * dx;
  const double ylo = bounds[2] + 0.5 * dy, yhi = bounds[3] - 0.5 * dy;
  const std::size_t n = static_cast<std::size_t>(width) * height;
  d.x.assign(n, 0.0f);
  d.y.assign(n, 0.0f);
  d.inside.assign(n, 0);
  d.anisotropy.assign(n, 0.0f);
  RunRows(height, [&](int begin, int end) {
    TriangleMesh::Id hint = -1;
    for (int j = begin; j < end; ++j)
    {
      const double y = clampTo(bounds[2] + (j - margin + 0.5) * dy, ylo, yhi);
      for (int i = 0; i < width; ++i)
      {
        const double x = clampTo(bounds[0] + (i - margin + 0.5) * dx, xlo, xhi);
        double wu = 0.0, wv = 0.0;
        if (!DeviatorAt(mesh, u, v, x, y, hint, wu, wv))
        {
          continue;
        }
        const std::size_t p = static_cast<std::size_t>(j) * width + i;
        d.inside[p] = 1;
        const double rho = std::hypot(wu, wv);
        d.anisotropy[p] = static_cast<float>(2.0 * rho);
        if (!(rho > 0.0))
        {
          continue; // degenerate: no direction
        }
        // Major eigenvector at half the deviator's angle (SymmetricTensor.h), minor at +90 deg.
        const double half = 0.5 * std::atan2(wv, wu);
        double ex = std::cos(half), ey = std::sin(half);
        if (minorField)
        {
          std::swap(ex, ey);
          ex = -ex;
        }
        // Into pixel units, where the advection happens.
        const double px = ex / dx, py = ey / dy, len = std::hypot(px, py);
        d.x[p] = static_cast<float>(px / len);
        d.y[p] = static_cast<float>(py / len);
      }
    }
  });
  return d;
}

std::vector<std::uint8_t> SampleIBFVColours(const TriangleMesh& mesh, const double* red,
  const double* green, const double* blue, const std::array<double, 4>& bounds, int width,
  int height)
{
  const double dx = (bounds[1] - bounds[0]) / width, dy = (bounds[3] - bounds[2]) / height;
  std::vector<std::uint8_t> rgb(3 * static_cast<std::size_t>(width) * height, 255);
  RunRows(height, [&](int begin, int end) {
    TriangleMesh::Id hint = -1;
    for (int j = begin; j < end; ++j)
    {
      for (int i = 0; i < width; ++i)
      {
        const double x = bounds[0] + (i + 0.5) * dx, y = bounds[2] + (j + 0.5) * dy;
        double c[3] = { 255.0, 255.0, 255.0 }, ignored = 0.0;
        // (DeviatorAt interpolates any two vertex values linearly: here two of the channels.)
        TriangleMesh::Id cell = hint;
        if (!DeviatorAt(mesh, red, green, x, y, cell, c[0], c[1]))
        {
          continue;
        }
        DeviatorAt(mesh, blue, blue, x, y, cell, c[2], ignored);
        hint = cell;
        std::uint8_t* out = rgb.data() + 3 * (static_cast<std::size_t>(j) * width + i);
        for (int k = 0; k < 3; ++k)
        {
          out[k] = static_cast<std::uint8_t>(std::min(std::max(c[k], 0.0), 255.0) + 0.5);
        }
      }
    }
  });
  return rgb;
}

std::vector<float> MakeIBFVNoise(int resolution, int count, std::uint32_t seed)
{
  const std::size_t texels = static_cast<std::size_t>(resolution) * resolution;
  std::vector<float> phase(texels);
  std::mt19937 rng(seed);
  for (float& ph : phase)
  {
    ph = static_cast<float>(rng() / 4294967296.0);
  }
  std::vector<float> noise(texels * count);
  for (int k = 0; k < count; ++k)
  {
    const double t = static_cast<double>(k) / count;
    for (std::size_t s = 0; s < texels; ++s)
    {
      const double f = std::fmod(t + phase[s], 1.0);
      noise[k * texels + s] = f < 0.5 ? 1.0f : 0.0f;
    }
  }
  return noise;
}

IBFVStepField IBFVStepFieldAt(float ex, float ey, float advectionStep)
{
  // Eq. 3-4: V_x = s_x e has a non-negative x component, V_y = s_y e a non-negative y one.
  const float signX = ex < 0.0f ? -1.0f : 1.0f, signY = ey < 0.0f ? -1.0f : 1.0f;
  const float norm2 = ex * ex + ey * ey;
  IBFVStepField f;
  f.dx = advectionStep * signX * ex;
  f.dy = advectionStep * signX * ey;
  f.signY = signX * signY;
  f.weightX = norm2 > 0.0f ? ex * ex / norm2 : 0.5f;
  return f;
}

IBFVSetUp MakeIBFVSetUp(const IBFVParameters& parameters, const IBFVDirections& directions)
{
  const std::string why = CheckIBFVParameters(parameters);
  if (!why.empty())
  {
    throw Error(why);
  }
  const int w = directions.width, h = directions.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  const int m = directions.margin;
  if (m < 0 || w - 2 * m < 2 || h - 2 * m < 2 || w > MaxPictureSide || h > MaxPictureSide ||
    directions.x.size() != n || directions.y.size() != n || directions.inside.size() != n)
  {
    throw Error("IBFV directions of the wrong size");
  }
  IBFVSetUp setUp;
  const int r = parameters.noiseResolution, cell = parameters.noiseCellSize;
  setUp.noise = MakeIBFVNoise(r, parameters.numberOfPatterns, parameters.seed);
  setUp.steps.resize(n);
  setUp.start.resize(n);
  const float step = static_cast<float>(parameters.advectionStep);
  RunRows(h, [&](int begin, int end) {
    for (int j = begin; j < end; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const std::size_t p = static_cast<std::size_t>(j) * w + i;
        setUp.steps[p] = IBFVStepFieldAt(directions.x[p], directions.y[p], step);
        setUp.start[p] = setUp.noise[IBFVNoiseTexel(i, j, cell, r)];
      }
    }
  });
  return setUp;
}

IBFVSimulation::IBFVSimulation(
  const IBFVParameters& parameters, IBFVDirections directions)
  : Params(parameters)
  , Directions(std::move(directions))
{
  IBFVSetUp setUp = MakeIBFVSetUp(parameters, this->Directions);
  const int w = this->Directions.width, h = this->Directions.height;
  const std::size_t n = static_cast<std::size_t>(w) * h;

  // The noise texel of pixel (i, j) is NoiseRow[j] + NoiseColumn[i], looked up per step.
  const int r = parameters.noiseResolution, cell = parameters.noiseCellSize;
  this->Noise = std::move(setUp.noise);
  this->NoiseColumn.resize(w);
  for (int i = 0; i < w; ++i)
  {
    this->NoiseColumn[i] = IBFVNoiseTexel(i, 0, cell, r);
  }
  this->NoiseRow.resize(h);
  for (int j = 0; j < h; ++j)
  {
    this->NoiseRow[j] = IBFVNoiseTexel(0, j, cell, r);
  }

  // Backward bilinear sources of eq. 3-4's two vector fields, clamped to the pixel centres, and
  // the blend weight cos^2 theta.
  for (auto& s : this->Sources)
  {
    s.resize(n);
  }
  this->Weight.resize(n);
  this->ForRows([&](int begin, int end) {
    for (int j = begin; j < end; ++j)
    {
      for (int i = 0; i < w; ++i)
      {
        const std::size_t p = static_cast<std::size_t>(j) * w + i;
        const IBFVStepField& d = setUp.steps[p];
        this->Weight[p] = d.weightX;
        for (int f = 0; f < 2; ++f)
        {
          // f = 0: back along V_x; f = 1: along V_y = signY V_x.
          const float sign = f == 0 ? 1.0f : d.signY;
          float sx = static_cast<float>(i) - sign * d.dx;
          float sy = static_cast<float>(j) - sign * d.dy;
          sx = std::min(std::max(sx, 0.0f), static_cast<float>(w - 1));
          sy = std::min(std::max(sy, 0.0f), static_cast<float>(h - 1));
          const int bx = std::min(static_cast<int>(sx), w - 2);
          const int by = std::min(static_cast<int>(sy), h - 2);
          this->Sources[f][p] = { static_cast<std::int32_t>(by * w + bx), sx - bx, sy - by };
        }
      }
    }
  });

  for (int f = 0; f < 2; ++f)
  {
    this->Current[f] = setUp.start;
    this->Next[f].resize(n);
  }
}

void IBFVSimulation::ForRows(const std::function<void(int, int)>& body) const
{
  RunRows(this->Directions.height, body);
}

void IBFVSimulation::Advance(int frames)
{
  for (int f = 0; f < frames; ++f)
  {
    for (int s = 0; s < this->Params.stepsPerFrame; ++s)
    {
      this->Step();
    }
    ++this->FrameCount;
  }
}

void IBFVSimulation::Step()
{
  const std::size_t texels =
    static_cast<std::size_t>(this->Params.noiseResolution) * this->Params.noiseResolution;
  ++this->StepCount;
  const float* noise = this->Noise.data() +
    texels * IBFVPatternOfStep(this->StepCount, this->Params.numberOfPatterns);
  this->ForRows([&](int begin, int end) { this->StepRows(begin, end, noise); });
  std::swap(this->Current[0], this->Next[0]);
  std::swap(this->Current[1], this->Next[1]);
}

void IBFVSimulation::StepRows(int begin, int end, const float* noise)
{
  const int w = this->Directions.width;
  const float alpha = static_cast<float>(this->Params.blendAlpha), keep = 1.0f - alpha;
  const float* curX = this->Current[0].data();
  const float* curY = this->Current[1].data();
  float* nextX = this->Next[0].data();
  float* nextY = this->Next[1].data();
  const Source* srcX = this->Sources[0].data();
  const Source* srcY = this->Sources[1].data();
  const std::int32_t* column = this->NoiseColumn.data();
  const auto sample = [w](const float* image, const Source& s) {
    const float* c = image + s.base;
    const float bottom = c[0] + s.fx * (c[1] - c[0]);
    const float top = c[w] + s.fx * (c[w + 1] - c[w]);
    return bottom + s.fy * (top - bottom);
  };
  for (int j = begin; j < end; ++j)
  {
    const float* noiseRow = noise + this->NoiseRow[j];
    const std::size_t row = static_cast<std::size_t>(j) * w;
    for (int i = 0; i < w; ++i)
    {
      const std::size_t p = row + i;
      const float injected = alpha * noiseRow[column[i]];
      nextX[p] = keep * sample(curX, srcX[p]) + injected;
      nextY[p] = keep * sample(curY, srcY[p]) + injected;
    }
  }
}

template <typename T, typename Convert>
void IBFVSimulation::ComposeWith(T* picture, Convert convert) const
{
  const int w = this->Directions.width, m = this->Directions.margin;
  const int pw = this->PictureWidth(), ph = this->PictureHeight();
  const float gain = static_cast<float>(this->Params.contrast);
  const float brightness = static_cast<float>(this->Params.brightness);
  RunRows(ph, [&](int begin, int end) {
    for (int j = begin; j < end; ++j)
    {
      const std::size_t row = static_cast<std::size_t>(j + m) * w + m;
      T* out = picture + static_cast<std::size_t>(j) * pw;
      for (int i = 0; i < pw; ++i)
      {
        // Section V: I = I_x cos^2 theta + I_y sin^2 theta, then the contrast stretch.
        const std::size_t p = row + i;
        const float wx = this->Weight[p];
        const float value = this->Current[0][p] * wx + this->Current[1][p] * (1.0f - wx);
        out[i] =
          convert(this->Directions.inside[p] ? IBFVStretch(value, gain, brightness) : 0.0f);
      }
    }
  });
}

void IBFVSimulation::Compose(float* picture) const
{
  this->ComposeWith(picture, [](float value) { return value; });
}

void IBFVSimulation::Compose(std::uint8_t* picture) const
{
  this->ComposeWith(picture, IBFVGrey8);
}

} // namespace tfd
