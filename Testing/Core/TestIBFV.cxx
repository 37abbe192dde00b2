// IBFV pictures (paper 1, section V): the streaks follow the chosen eigenvector, with no seam
// where either sign-resolved vector field jumps; the split of eq. 3-4; determinism; parameters.
#include "IBFV.h"

#include "Error.h"
#include "RandomDesign.h"
#include "SampledField.h"
#include "TextureOrientation.h"

#include <gtest/gtest.h>

#include <cmath>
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
