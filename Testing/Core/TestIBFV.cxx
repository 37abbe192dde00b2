// IBFV pictures (paper 1, section V): the streaks follow the chosen eigenvector, with no seam
// where either sign-resolved vector field jumps; the split of eq. 3-4; determinism; parameters.
#include "IBFV.h"

#include "Error.h"
#include "RandomDesign.h"
#include "SampledField.h"
#include "TextureOrientation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>

namespace
{
using tfd::ElementType;

constexpr double Pi = 3.14159265358979323846;
const std::array<double, 4> Square = { -1.0, 1.0, -1.0, 1.0 };

struct Picture
{
  std::vector<double> grey;
  int w = 0, h = 0;
};

Picture Render(const tfdtest::SampledField& f, int size, const tfd::IBFVParameters& p,
  const std::array<double, 4>& bounds = Square)
{
  tfd::IBFVSimulation sim(p,
    tfd::SampleIBFVDirections(f.mesh, f.u.data(), f.v.data(), bounds, size, size, p.minorField));
  sim.Advance(p.warmUpFrames);
  std::vector<float> out(static_cast<std::size_t>(size) * size);
  sim.Compose(out.data());
  return { std::vector<double>(out.begin(), out.end()), size, size };
}

struct Agreement
{
  double all = 0.0, nearCosZero = 0.0, nearSinZero = 0.0;
  long countCos = 0, countSin = 0;
};

bool NearCosZero(double theta)
{
  return std::abs(std::cos(theta)) < 0.1;
}

bool NearSinZero(double theta)
{
  return std::abs(std::sin(theta)) < 0.1;
}


Agreement Measure(const tfdtest::SampledField& f, const tfd::IBFVParameters& p, int size = 256)
{
  const Picture pic = Render(f, size, p);
  const auto streaks = tfdtest::StreakAngles(pic.grey, pic.w, pic.h);
  const auto field = tfdtest::SampleFieldAtPixels(
    f.mesh, f.u.data(), f.v.data(), Square, pic.w, pic.h, p.minorField, 5.0, 12);
  Agreement a;
  a.all = tfdtest::AgreementFraction(streaks, field, 10.0, [](double) { return true; });
  // The seams of V_x and V_y: where cos theta = 0 and where sin theta = 0.
  a.nearCosZero = tfdtest::AgreementFraction(streaks, field, 10.0, NearCosZero, &a.countCos);
  a.nearSinZero = tfdtest::AgreementFraction(streaks, field, 10.0, NearSinZero, &a.countSin);
  return a;
}

struct DesignCase
{
  const char* name;
  tfd::Design design;
};

std::vector<DesignCase> Designs()
{
  std::vector<DesignCase> cases;
  cases.push_back({ "wedge", tfdtest::OneElement(ElementType::Wedge, 0.1, -0.05, 0.3) });
  cases.push_back({ "trisector", tfdtest::OneElement(ElementType::Trisector, -0.1, 0.1, 0.7) });
  cases.push_back({ "center", tfdtest::OneElement(ElementType::Center, 0.0, 0.0, 0.0) });
  tfd::Design pair = tfdtest::OneElement(ElementType::Wedge, -0.45, 0.0, 0.0);
  pair.elements.push_back(tfdtest::OneElement(ElementType::Trisector, 0.45, 0.1, 1.0).elements[0]);
  cases.push_back({ "wedge+trisector", pair });
  // Three regular elements at -20, 45 and 110 degrees, each within 90 degrees of the next:
  // theta sweeps across both 0 and 90 degrees between them without any degenerate point.
  tfd::Design regular;
  regular.decay = 1.0;
  const double angles[3] = { -20.0, 45.0, 110.0 };
  for (int k = 0; k < 3; ++k)
  {
    tfd::DesignElement e;
    e.type = ElementType::Regular;
    e.center = { -0.7 + 0.7 * k, 0.2 * (k - 1) };
    const double angle = angles[k] * Pi / 180.0;
    e.direction = { std::cos(angle), std::sin(angle) };
    regular.elements.push_back(e);
  }
  cases.push_back({ "regular sweep", regular });
  std::mt19937 rng(11);
  cases.push_back({ "random", tfdtest::RandomDesign(rng, 5) });
  return cases;
}

TEST(IBFV, StreaksFollowTheMajorEigenvectorWithoutSeams)
{
  const tfd::IBFVParameters p;
  for (const DesignCase& c : Designs())
  {
    SCOPED_TRACE(c.name);
    const Agreement a = Measure(tfdtest::Sample(c.design), p);
    EXPECT_GE(a.all, 0.90);
    // Both seams are crossed by every design here, so there are pixels to judge them by.
    ASSERT_GT(a.countCos, 50);
    ASSERT_GT(a.countSin, 50);
    EXPECT_GE(a.nearCosZero, 0.90);
    EXPECT_GE(a.nearSinZero, 0.90);
    EXPECT_GE(a.nearCosZero, a.all - 0.05);
    EXPECT_GE(a.nearSinZero, a.all - 0.05);
  }
}

TEST(IBFV, MinorFieldStreaksFollowTheMinorEigenvector)
{
  tfd::IBFVParameters p;
  p.minorField = true;
  const auto f = tfdtest::Sample(tfdtest::OneElement(ElementType::Trisector, 0.0, 0.0, 0.4));
  EXPECT_GE(Measure(f, p).all, 0.90);
  // And the major field's streaks are across the minor ones.
  p.minorField = false;
  const Picture pic = Render(f, 256, p);
  const auto streaks = tfdtest::StreakAngles(pic.grey, pic.w, pic.h);
  const auto minor =
    tfdtest::SampleFieldAtPixels(f.mesh, f.u.data(), f.v.data(), Square, 256, 256, true, 5.0, 12);
  EXPECT_LT(tfdtest::AgreementFraction(streaks, minor, 10.0, [](double) { return true; }), 0.05);
}

TEST(IBFV, SignResolvedFieldsAndWeights)
{
  // Eq. 3-4 on a uniform field at 120 degrees: V_x points along (cos 120, sin 120) reversed
  // (x >= 0), V_y along it as is (y >= 0); the weight of I_x is cos^2 120 = 1/4.
  const double angle = 120.0 * Pi / 180.0;
  tfd::Domain domain;
  domain.bounds = { -1.0, 1.0, -1.0, 1.0 };
  domain.resolution = { 5, 5 };
  tfdtest::SampledField f{ tfd::TriangleMesh::FromGrid(tfd::DomainGrid(domain)), {}, {} };
  f.u.assign(25, std::cos(2.0 * angle));
  f.v.assign(25, std::sin(2.0 * angle));
  const auto d = tfd::SampleIBFVDirections(f.mesh, f.u.data(), f.v.data(), Square, 8, 8, false);
  for (std::size_t p = 0; p < d.x.size(); ++p)
  {
    // Either sign is an eigenvector; it must be the line at 120 degrees.
    EXPECT_NEAR(std::abs(d.x[p] * std::sin(angle) - d.y[p] * std::cos(angle)), 0.0, 1e-6);
    EXPECT_EQ(d.inside[p], 1);
  }
  tfd::IBFVSimulation sim({}, d);
  for (float w : sim.WeightX())
  {
    EXPECT_NEAR(w, 0.25, 1e-6);
  }
}

TEST(IBFV, DeterministicForASeedAndAnimated)
{
  const auto f = tfdtest::Sample(tfdtest::OneElement(ElementType::Wedge, 0.0, 0.0, 0.0), 31);
  tfd::IBFVParameters p;
  p.warmUpFrames = 10;
  const Picture a = Render(f, 64, p), b = Render(f, 64, p);
  EXPECT_EQ(a.grey, b.grey);
  p.seed = 2;
  EXPECT_NE(Render(f, 64, p).grey, a.grey);

  // Frames advance the picture; running 10 then 5 frames equals running 15.
  p.seed = 1;
  const auto dirs =
    tfd::SampleIBFVDirections(f.mesh, f.u.data(), f.v.data(), Square, 64, 64, false);
  tfd::IBFVSimulation split(p, dirs), whole(p, dirs);
  split.Advance(10);
  std::vector<float> at10(64 * 64), at15(64 * 64), whole15(64 * 64);
  split.Compose(at10.data());
  split.Advance(5);
  split.Compose(at15.data());
  whole.Advance(15);
  whole.Compose(whole15.data());
  EXPECT_EQ(split.Frame(), 15);
  EXPECT_EQ(at15, whole15);
  EXPECT_NE(at10, at15);
}

TEST(IBFV, PixelsOutsideAMeshAreBlack)
{
  // A triangle covering the lower-left half of the square: the upper-right pixels are outside.
  const auto mesh =
    tfd::TriangleMesh::FromTriangles({ -1.0, -1.0, 1.0, -1.0, -1.0, 1.0 }, { 0, 1, 2 });
  const std::vector<double> u(3, 1.0), v(3, 0.0);
  const auto d = tfd::SampleIBFVDirections(mesh, u.data(), v.data(), Square, 32, 32, false);
  tfd::IBFVSimulation sim({}, d);
  sim.Advance(5);
  std::vector<float> out(32 * 32);
  sim.Compose(out.data());
  int inside = 0;
  for (int j = 0; j < 32; ++j)
  {
    for (int i = 0; i < 32; ++i)
    {
      if (i + j == 31)
      {
        continue; // centred on the hypotenuse
      }
      const bool in = i + j < 31;
      EXPECT_EQ(d.inside[j * 32 + i], in ? 1 : 0) << i << " " << j;
      if (!in)
      {
        EXPECT_EQ(out[j * 32 + i], 0.0f);
      }
      inside += in;
    }
  }
  EXPECT_EQ(inside, 31 * 32 / 2);
}

TEST(IBFV, BadParametersAndSizesAreErrors)
{
  const auto f = tfdtest::Sample(tfdtest::OneElement(ElementType::Wedge, 0.0, 0.0, 0.0), 11);
  const auto d = tfd::SampleIBFVDirections(f.mesh, f.u.data(), f.v.data(), Square, 16, 16, false);
  const auto bad = [&](auto change) {
    tfd::IBFVParameters p;
    change(p);
    EXPECT_FALSE(tfd::CheckIBFVParameters(p).empty());
    EXPECT_THROW(tfd::IBFVSimulation(p, d), tfd::Error);
  };
  bad([](tfd::IBFVParameters& p) { p.blendAlpha = 0.0; });
  bad([](tfd::IBFVParameters& p) { p.blendAlpha = 1.0; });
  bad([](tfd::IBFVParameters& p) { p.blendAlpha = std::nan(""); });
  bad([](tfd::IBFVParameters& p) { p.advectionStep = -1.0; });
  bad([](tfd::IBFVParameters& p) { p.advectionStep = 100.0; });
  bad([](tfd::IBFVParameters& p) { p.noiseResolution = 1; });
  bad([](tfd::IBFVParameters& p) { p.numberOfPatterns = 0; });
  bad([](tfd::IBFVParameters& p) { p.stepsPerFrame = 0; });
  bad([](tfd::IBFVParameters& p) { p.warmUpFrames = -1; });
  bad([](tfd::IBFVParameters& p) { p.noiseCellSize = 0; });
  bad([](tfd::IBFVParameters& p) { p.contrast = 0.0; });
  EXPECT_TRUE(tfd::CheckIBFVParameters({}).empty());
  EXPECT_THROW(tfd::SampleIBFVDirections(f.mesh, f.u.data(), f.v.data(), Square, 1, 16, false),
    tfd::Error);
  EXPECT_THROW(tfd::SampleIBFVDirections(f.mesh, f.u.data(), f.v.data(), Square, 16, 100000, false),
    tfd::Error);
  EXPECT_THROW(tfd::SampleIBFVDirections(f.mesh, f.u.data(), f.v.data(), { 0.0, 0.0, 0.0, 1.0 },
                 16, 16, false),
    tfd::Error);
  tfd::IBFVDirections wrong = d;
  wrong.x.pop_back();
  EXPECT_THROW(tfd::IBFVSimulation({}, wrong), tfd::Error);
}

} // namespace

namespace
{
// The picture of f (width x height pixels over bounds) with p's margin (IBFVMargin).
Picture RenderWithMargin(const tfdtest::SampledField& f, int width, int height,
  const tfd::IBFVParameters& p, const std::array<double, 4>& bounds)
{
  tfd::IBFVSimulation sim(p, tfd::SampleIBFVDirections(f.mesh, f.u.data(), f.v.data(), bounds,
                               width, height, p.minorField, tfd::IBFVMargin(p, width, height)));
  sim.Advance(p.warmUpFrames);
  std::vector<float> out(static_cast<std::size_t>(width) * height);
  sim.Compose(out.data());
  return { std::vector<double>(out.begin(), out.end()), width, height };
}

// The mean and the standard deviation of the picture over a (2r + 1)^2 window around each
// pixel, moved inside the picture near its edges (so every pixel's window has as many pixels).
struct LocalStatistics
{
  std::vector<double> mean, deviation;
};

LocalStatistics Local(const Picture& pic, int r)
{
  LocalStatistics s;
  s.mean.resize(pic.grey.size());
  s.deviation.resize(pic.grey.size());
  for (int j = 0; j < pic.h; ++j)
  {
    for (int i = 0; i < pic.w; ++i)
    {
      double sum = 0.0, sum2 = 0.0;
      int n = 0;
      const int i0 = std::clamp(i - r, 0, pic.w - 2 * r - 1);
      const int j0 = std::clamp(j - r, 0, pic.h - 2 * r - 1);
      for (int b = j0; b <= j0 + 2 * r; ++b)
      {
        for (int a = i0; a <= i0 + 2 * r; ++a)
        {
          const double g = pic.grey[static_cast<std::size_t>(b) * pic.w + a];
          sum += g;
          sum2 += g * g;
          ++n;
        }
      }
      const std::size_t p = static_cast<std::size_t>(j) * pic.w + i;
      s.mean[p] = sum / n;
      s.deviation[p] = std::sqrt(std::max(0.0, sum2 / n - s.mean[p] * s.mean[p]));
    }
  }
  return s;
}

// How far, in the interior's own spread, the pixels within 3 pixels of the picture's edge are
// from the interior's statistics: the largest |s(p) - mean| / spread over edge pixels p, for s
// their local mean and local deviation, with mean and spread (standard deviation) those of s over
// the interior (the pixels at least `inner` from the edge).
double EdgeDeparture(const Picture& pic, int inner)
{
  const LocalStatistics s = Local(pic, 8);
  double departure = 0.0;
  for (const std::vector<double>* stat : { &s.mean, &s.deviation })
  {
    double sum = 0.0, sum2 = 0.0;
    long n = 0;
    for (int j = inner; j < pic.h - inner; ++j)
    {
      for (int i = inner; i < pic.w - inner; ++i)
      {
        const double v = (*stat)[static_cast<std::size_t>(j) * pic.w + i];
        sum += v;
        sum2 += v * v;
        ++n;
      }
    }
    const double average = sum / n;
    const double spread = std::sqrt(std::max(1e-12, sum2 / n - average * average));
    for (int j = 0; j < pic.h; ++j)
    {
      for (int i = 0; i < pic.w; ++i)
      {
        if (i < 3 || j < 3 || i >= pic.w - 3 || j >= pic.h - 3)
        {
          const double v = (*stat)[static_cast<std::size_t>(j) * pic.w + i];
          departure = std::max(departure, std::abs(v - average) / spread);
        }
      }
    }
  }
  return departure;
}
} // namespace

TEST(IBFV, TheDomainsEdgesLookLikeItsInterior)
{
  // Streaks perpendicular to the left and right edges, to the top and bottom, at 30 degrees to
  // them all, and circling a center: with the automatic margin they cross every edge formed,
  // and no edge pixel's neighbourhood (17 x 17) is further from the interior's than the
  // interior's own neighbourhoods reach (3 to 4.5 spreads at this size). Without a margin the
  // edges where the backward sources leave the picture blot, more than 6 spreads off.
  const std::array<double, 4> bounds = { -1.0, 1.0, -0.75, 0.75 };
  double withoutMargin = 0.0;
  for (const double angle : { 0.0, 90.0, 30.0 })
  {
    SCOPED_TRACE(angle);
    const auto f =
      tfdtest::Sample(tfdtest::OneElement(ElementType::Regular, 0.0, 0.0, angle * Pi / 180.0));
    tfd::IBFVParameters p;
    const double with = EdgeDeparture(RenderWithMargin(f, 160, 120, p, bounds), 30);
    p.margin = 0;
    const double without = EdgeDeparture(RenderWithMargin(f, 160, 120, p, bounds), 30);
    EXPECT_LT(with, 5.0) << without;
    withoutMargin = std::max(withoutMargin, without);
  }
  const auto center = tfdtest::Sample(tfdtest::OneElement(ElementType::Center, 0.1, 0.0, 0.0));
  EXPECT_LT(
    EdgeDeparture(RenderWithMargin(center, 160, 120, tfd::IBFVParameters(), bounds), 30), 5.0);
  EXPECT_GT(withoutMargin, 6.0);
}

namespace
{
// The streaks' length in a picture of straight lines at angle: the distance along them at which
// the picture's autocorrelation falls to 1/4.
// (Its head falls with the bilinear blur of each step, which does not scale with the size.)
constexpr double Level = 0.25;
double MeasuredStreakLength(const Picture& pic, double angle)
{
  double mean = 0.0;
  for (double g : pic.grey)
  {
    mean += g;
  }
  mean /= pic.grey.size();
  const double ex = std::cos(angle), ey = std::sin(angle);
  double previous = 1.0;
  for (int d = 1; d < 1000; ++d)
  {
    const int di = static_cast<int>(std::lround(d * ex)), dj = static_cast<int>(std::lround(d * ey));
    double c = 0.0, v = 0.0;
    for (int j = 0; j + dj < pic.h; j += 2)
    {
      for (int i = 0; i + di < pic.w; i += 2)
      {
        const double a = pic.grey[static_cast<std::size_t>(j) * pic.w + i] - mean;
        const double b = pic.grey[static_cast<std::size_t>(j + dj) * pic.w + i + di] - mean;
        c += a * b;
        v += 0.5 * (a * a + b * b);
      }
    }
    const double correlation = c / v;
    if (correlation < Level)
    {
      return d - 1 + (previous - Level) / (previous - correlation);
    }
    previous = correlation;
  }
  return 1000.0;
}
} // namespace

TEST(IBFV, StreakLengthScalesWithThePictureSize)
{
#ifdef TFD_SANITIZED
  GTEST_SKIP() << "three 2048-pixel pictures take minutes under the sanitizers; the release "
                  "suite measures them";
#endif
  // Lines at 30 degrees on pictures 512 and 2048 pixels wide: the streaks of the parameters
  // scaled to each (ScaleIBFVParameters) are four times as long on the larger one, and a given
  // streak length is what the picture shows.
  const double angle = 30.0 * Pi / 180.0;
  const auto f = tfdtest::Sample(tfdtest::OneElement(ElementType::Regular, 0.0, 0.0, angle));
  const tfd::IBFVParameters base;
  const std::array<double, 4> bounds = { -1.0, 1.0, -0.125, 0.125 };
  const tfd::IBFVParameters small = tfd::ScaleIBFVParameters(base, 512, 64);
  const tfd::IBFVParameters large = tfd::ScaleIBFVParameters(base, 2048, 256);
  EXPECT_EQ(small, tfd::ScaleIBFVParameters(base, 64, 512)); // by the larger side
  const double l512 = MeasuredStreakLength(RenderWithMargin(f, 512, 64, small, bounds), angle);
  const double l2048 = MeasuredStreakLength(RenderWithMargin(f, 2048, 256, large, bounds), angle);
  EXPECT_GT(l512, 3.0);
  EXPECT_NEAR(l2048 / l512, 4.0, 0.8) << l512 << " " << l2048;
  std::cout << "streaks " << l512 << " and " << l2048 << " pixels long\n";
  // The unscaled parameters draw streaks of the same length at both sizes: what the scaling
  // changes.
  const double unscaled = MeasuredStreakLength(RenderWithMargin(f, 2048, 256, base, bounds), angle);
  EXPECT_NEAR(unscaled / l512, 1.0, 0.3);
  // A streak length asked for: twice the length, twice the measured streaks.
  const tfd::IBFVParameters longer = tfd::ScaleIBFVParameters(base, 512, 64, 2.0 * tfd::IBFVStreakLength(small));
  EXPECT_NEAR(tfd::IBFVStreakLength(longer), 2.0 * tfd::IBFVStreakLength(small), 1e-9);
  const double l2 = MeasuredStreakLength(RenderWithMargin(f, 512, 64, longer, bounds), angle);
  EXPECT_NEAR(l2 / l512, 2.0, 0.5);
  EXPECT_GT(longer.contrast, small.contrast); // a lower alpha's smaller spread made up for
}

TEST(IBFV, ScaledParametersAndMarginsStayInRange)
{
  const tfd::IBFVParameters base;
  EXPECT_EQ(tfd::ScaleIBFVParameters(base, 512, 512), base); // the defaults are for 512
  for (const int side : { 64, 300, 1000, 4096, 16384 })
  {
    for (const double length : { 0.0, 1.0, 50.0, 2000.0 })
    {
      const tfd::IBFVParameters p = tfd::ScaleIBFVParameters(base, side, side / 2, length);
      EXPECT_EQ(tfd::CheckIBFVParameters(p), "") << side << " " << length;
      EXPECT_LE(side + 2 * tfd::IBFVMargin(p, side, side / 2), 16384);
    }
  }
  tfd::IBFVParameters p;
  p.margin = -2;
  EXPECT_NE(tfd::CheckIBFVParameters(p).find("margin"), std::string::npos);
  p.margin = 0;
  p.brightness = 1.5;
  EXPECT_NE(tfd::CheckIBFVParameters(p).find("brightness"), std::string::npos);
}
