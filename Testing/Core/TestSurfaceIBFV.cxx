// IBFV on surfaces (paper 1, section V, van Wijk's IBFVS): the streaks of the screen-space picture
// follow the projection of the field, found independently by casting each pixel's ray at the
// sphere; no seam across triangle edges though every vertex's direction has a random sign; the
// images follow the surface when the view turns; bad input.
#include "SurfaceIBFV.h"

#include "Error.h"
#include "IBFVSphere.h"
#include "TextureOrientation.h"

#include <gtest/gtest.h>

#include <cmath>

namespace
{

struct SpherePicture
{
  std::vector<double> grey;
  std::vector<double> theta; // the projected field's angle per pixel (NaN: not usable)
  std::vector<std::int32_t> triangle;
};

// The picture of the latitude sphere after the warm-up, and the usable pixels: on the sphere,
// away from the poles (sin of the colatitude above 0.45), the silhouette (normal towards the viewer
// above 0.5) and the picture's border.
SpherePicture Draw(tfd::IBFVSurfaceSimulation& sim, const tfdtest::OrthoCamera& camera, int frames,
  bool meridians = false)
{
  sim.SetView(camera.View());
  sim.Advance(frames);
  const int n = camera.size;
  std::vector<std::uint8_t> bytes(static_cast<std::size_t>(n) * n);
  sim.Compose(bytes.data());
  SpherePicture pic;
  pic.grey.assign(bytes.begin(), bytes.end());
  pic.triangle = sim.TriangleAt();
  pic.theta.assign(bytes.size(), std::nan(""));
  for (int j = 8; j < n - 8; ++j)
  {
    for (int i = 8; i < n - 8; ++i)
    {
      std::array<double, 3> p{};
      double facing = 0.0;
      if (camera.Hit(i, j, p, facing) && facing > 0.5 && std::hypot(p[0], p[1]) > 0.45)
      {
        pic.theta[static_cast<std::size_t>(j) * n + i] = camera.ProjectedLatitudeAngle(p, meridians);
      }
    }
  }
  return pic;
}

// The fraction of usable pixels (those select accepts) whose streaks follow theta within 10 deg.
template <typename Select>
double Agreement(const SpherePicture& pic, int n, Select select, long& counted)
{
  const std::vector<double> streaks = tfdtest::StreakAngles(pic.grey, n, n);
  long good = 0;
  counted = 0;
  for (std::size_t p = 0; p < streaks.size(); ++p)
  {
    if (std::isnan(pic.theta[p]) || !select(p))
    {
      continue;
    }
    ++counted;
    good += tfdtest::LineAngleDegrees(streaks[p], pic.theta[p]) <= 10.0;
  }
  return counted ? static_cast<double>(good) / counted : 0.0;
}

bool OnTriangleEdge(const SpherePicture& pic, int n, std::size_t p)
{
  const int i = static_cast<int>(p % n), j = static_cast<int>(p / n);
  const std::int32_t t = pic.triangle[p];
  return (i + 1 < n && pic.triangle[p + 1] != t) || (j + 1 < n && pic.triangle[p + n] != t);
}

constexpr int Size = 256;

} // namespace

TEST(SurfaceIBFV, StreaksFollowTheProjectedField)
{
  for (const auto& view : { std::array<double, 2>{ 20.0, 35.0 }, { -70.0, 10.0 }, { 45.0, 70.0 } })
  {
    tfd::IBFVSurfaceSimulation sim(tfd::IBFVParameters(), tfdtest::LatitudeSphere());
    const tfdtest::OrthoCamera camera(view[0], view[1], 1.15, Size);
    const SpherePicture pic = Draw(sim, camera, tfd::IBFVParameters().warmUpFrames);
    long counted = 0;
    const double all = Agreement(pic, Size, [](std::size_t) { return true; }, counted);
    EXPECT_GT(counted, 15000) << "azimuth " << view[0];
    EXPECT_GE(all, 0.9) << "azimuth " << view[0] << ", elevation " << view[1];
  }
}

TEST(SurfaceIBFV, MinorFieldRunsAcross)
{
  tfd::IBFVParameters p;
  p.minorField = true;
  // The minor eigenvector of the latitude field runs along the meridians: give it directly.
  tfd::IBFVSurface s = tfdtest::LatitudeSphere();
  for (std::size_t v = 0; v < s.xyz.size() / 3; ++v)
  {
    const double* x = &s.xyz[3 * v];
    const double rho = std::hypot(x[0], x[1]);
    double* e = &s.directions[3 * v];
    if (rho > 0.0)
    {
      e[0] = x[2] * x[0] / rho;
      e[1] = x[2] * x[1] / rho;
      e[2] = -rho;
    }
  }
  tfd::IBFVSurfaceSimulation sim(p, s);
  const tfdtest::OrthoCamera camera(20.0, 35.0, 1.15, Size);
  const SpherePicture pic = Draw(sim, camera, p.warmUpFrames, true);
  long counted = 0;
  EXPECT_GE(Agreement(pic, Size, [](std::size_t) { return true; }, counted), 0.9);
}

TEST(SurfaceIBFV, NoSeamAcrossTriangleEdges)
{
  tfd::IBFVSurfaceSimulation sim(tfd::IBFVParameters(), tfdtest::LatitudeSphere());
  const tfdtest::OrthoCamera camera(20.0, 35.0, 1.15, Size);
  const SpherePicture pic = Draw(sim, camera, tfd::IBFVParameters().warmUpFrames);
  // The streaks follow the field as well on the pixels where triangles meet as inside them.
  long onEdges = 0, inside = 0;
  const double edges = Agreement(pic, Size,
    [&](std::size_t p) { return OnTriangleEdge(pic, Size, p); }, onEdges);
  const double interior = Agreement(pic, Size,
    [&](std::size_t p) { return !OnTriangleEdge(pic, Size, p); }, inside);
  EXPECT_GT(onEdges, 3000);
  EXPECT_GT(inside, 3000);
  EXPECT_GE(edges, interior - 0.03);
  // And the grey values do not jump there: neighbours in different triangles differ no more
  // than neighbours in the same one, in the same direction along the same streaks.
  double across = 0.0, within = 0.0;
  long nAcross = 0, nWithin = 0;
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i + 1 < Size; ++i)
    {
      const std::size_t p = static_cast<std::size_t>(j) * Size + i;
      if (std::isnan(pic.theta[p]) || std::isnan(pic.theta[p + 1]))
      {
        continue;
      }
      const double d = std::abs(pic.grey[p + 1] - pic.grey[p]);
      if (pic.triangle[p] != pic.triangle[p + 1])
      {
        across += d;
        ++nAcross;
      }
      else
      {
        within += d;
        ++nWithin;
      }
    }
  }
  ASSERT_GT(nAcross, 1000);
  ASSERT_GT(nWithin, 1000);
  EXPECT_LE(across / nAcross, 1.1 * within / nWithin);
}

TEST(SurfaceIBFV, ImagesFollowTheSurfaceWhenTheViewTurns)
{
  tfd::IBFVSurfaceSimulation sim(tfd::IBFVParameters(), tfdtest::LatitudeSphere());
  tfdtest::OrthoCamera camera(20.0, 35.0, 1.15, Size);
  const SpherePicture before = Draw(sim, camera, tfd::IBFVParameters().warmUpFrames);
  // Tilt by 3 degrees (the points move across the latitude streaks) and run one frame: each
  // surface point keeps much of its grey value, so the new picture matches the old one where
  // the surface point was better than pixel by pixel.
  const tfdtest::OrthoCamera turned(20.0, 38.0, 1.15, Size);
  const SpherePicture after = Draw(sim, turned, 1);
  double followed = 0.0, still = 0.0;
  long n = 0;
  for (int j = 0; j < Size; ++j)
  {
    for (int i = 0; i < Size; ++i)
    {
      const std::size_t p = static_cast<std::size_t>(j) * Size + i;
      std::array<double, 3> x{};
      double facing = 0.0;
      if (std::isnan(after.theta[p]) || !turned.Hit(i, j, x, facing))
      {
        continue;
      }
      // The same surface point in the first view (orthographic: its coordinates along the axes).
      double sx = 0.0, sy = 0.0;
      for (int c = 0; c < 3; ++c)
      {
        sx += x[c] * camera.right[c];
        sy += x[c] * camera.up[c];
      }
      const int bi = static_cast<int>(std::floor((sx / camera.half + 1.0) * 0.5 * Size));
      const int bj = static_cast<int>(std::floor((sy / camera.half + 1.0) * 0.5 * Size));
      if (bi < 0 || bj < 0 || bi >= Size || bj >= Size)
      {
        continue;
      }
      followed += std::abs(after.grey[p] - before.grey[static_cast<std::size_t>(bj) * Size + bi]);
      still += std::abs(after.grey[p] - before.grey[p]);
      ++n;
    }
  }
  ASSERT_GT(n, 15000);
  EXPECT_LT(followed / n, 0.8 * still / n);
  // Turning smears the streaks along the motion (the noise stays on the screen); 2 / alpha frames after
  // the view stops they follow the field again.
  for (int k = 1; k <= 10; ++k)
  {
    Draw(sim, tfdtest::OrthoCamera(20.0 + 3.0 * k, 38.0, 1.15, Size), 1);
  }
  const SpherePicture last = Draw(sim, tfdtest::OrthoCamera(50.0, 38.0, 1.15, Size), 20);
  long counted = 0;
  EXPECT_GE(Agreement(last, Size, [](std::size_t) { return true; }, counted), 0.9);
}

TEST(SurfaceIBFV, SameInputSamePicture)
{
  const tfdtest::OrthoCamera camera(20.0, 35.0, 1.15, 96);
  tfd::IBFVSurfaceSimulation a(tfd::IBFVParameters(), tfdtest::LatitudeSphere());
  tfd::IBFVSurfaceSimulation b(tfd::IBFVParameters(), tfdtest::LatitudeSphere());
  const SpherePicture pa = Draw(a, camera, 20), pb = Draw(b, camera, 20);
  EXPECT_EQ(pa.grey, pb.grey);
  tfd::IBFVParameters other;
  other.seed = 2;
  tfd::IBFVSurfaceSimulation c(other, tfdtest::LatitudeSphere());
  EXPECT_NE(Draw(c, camera, 20).grey, pa.grey);
  // Off the sphere nothing is drawn.
  std::array<double, 3> x{};
  double facing = 0.0;
  for (std::size_t p = 0; p < pa.grey.size(); ++p)
  {
    if (!camera.Hit(static_cast<int>(p % 96), static_cast<int>(p / 96), x, facing))
    {
      EXPECT_EQ(pa.triangle[p], -1);
      EXPECT_EQ(pa.grey[p], 0.0);
    }
  }
}

TEST(SurfaceIBFV, TheStepBoxHoldsTheSurface)
{
  // Zoomed out, the box a step advects is a part of the picture and holds every surface pixel.
  const tfdtest::OrthoCamera camera(20.0, 35.0, 2.5, 128);
  tfd::IBFVSurface s = tfdtest::LatitudeSphere();
  const std::array<int, 4> box = tfd::IBFVScreenBox(camera.View(), tfd::IBFVBounds(s.xyz));
  EXPECT_LT((box[2] - box[0]) * (box[3] - box[1]), 128 * 128 / 2);
  tfd::IBFVSurfaceSimulation sim(tfd::IBFVParameters(), s);
  sim.SetView(camera.View());
  long n = 0;
  for (int j = 0; j < 128; ++j)
  {
    for (int i = 0; i < 128; ++i)
    {
      if (sim.TriangleAt()[static_cast<std::size_t>(j) * 128 + i] >= 0)
      {
        ++n;
        EXPECT_TRUE(i >= box[0] + 2 && i < box[2] - 2 && j >= box[1] + 2 && j < box[3] - 2);
      }
    }
  }
  EXPECT_GT(n, 1000);
}

TEST(SurfaceIBFV, ProjectionFacts)
{
  // In the image plane a unit direction keeps its length; along the view direction it has none.
  const tfdtest::OrthoCamera camera(0.0, 0.0, 2.0, 100);
  const double xyz[6] = { 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
  const double e[6] = { 0.0, 0.6, 0.8, 1.0, 0.0, 0.0 }; // camera looks along -x, right = +y
  const std::vector<float> m = tfd::ProjectLineField(camera.View(), xyz, e, 2);
  EXPECT_NEAR(m[0], 0.36, 1e-6);
  EXPECT_NEAR(m[1], 0.48, 1e-6);
  EXPECT_NEAR(m[2], 0.64, 1e-6);
  EXPECT_NEAR(m[3] + m[4] + m[5], 0.0, 1e-9);
  float ex = 0.0f, ey = 0.0f;
  tfd::IBFVScreenVector(m[0], m[1], m[2], ex, ey);
  EXPECT_NEAR(ex, 0.6f, 1e-6f);
  EXPECT_NEAR(ey, 0.8f, 1e-6f);
  // A line tensor is the same for e and -e; two perpendicular ones average to no direction.
  tfd::IBFVScreenVector(0.5f, 0.0f, 0.5f, ex, ey);
  EXPECT_NEAR(std::hypot(ex, ey), 0.0f, 1e-6f);
  tfd::IBFVScreenVector(0.0036f, 0.0048f, 0.0064f, ex, ey); // foreshortened: still unit length
  EXPECT_NEAR(ex, 0.6f, 1e-5f);
  EXPECT_NEAR(ey, 0.8f, 1e-5f);
  tfd::IBFVScreenVector(0.36f, -0.48f, 0.64f, ex, ey);
  EXPECT_NEAR(ex, 0.6f, 1e-6f);
  EXPECT_NEAR(ey, -0.8f, 1e-6f);
}

TEST(SurfaceIBFV, BadInput)
{
  const auto message = [](const tfd::IBFVParameters& p, const tfd::IBFVSurface& s) {
    try
    {
      tfd::IBFVSurfaceSimulation sim(p, s);
    }
    catch (const tfd::Error& e)
    {
      return std::string(e.what());
    }
    return std::string();
  };
  tfd::IBFVSurface s = tfdtest::LatitudeSphere(8, 16);
  EXPECT_EQ(message(tfd::IBFVParameters(), s), "");
  tfd::IBFVParameters p;
  p.blendAlpha = 1.5;
  EXPECT_NE(message(p, s).find("blend alpha"), std::string::npos);
  tfd::IBFVSurface bad = s;
  bad.directions.pop_back();
  EXPECT_NE(message(tfd::IBFVParameters(), bad).find("one direction per point"), std::string::npos);
  bad = s;
  bad.triangles[4] = 100000;
  EXPECT_NE(message(tfd::IBFVParameters(), bad).find("does not exist"), std::string::npos);
  bad = s;
  bad.xyz[5] = std::nan("");
  EXPECT_NE(message(tfd::IBFVParameters(), bad).find("non-finite"), std::string::npos);
  bad = s;
  bad.triangles.clear();
  EXPECT_NE(message(tfd::IBFVParameters(), bad).find("no triangles"), std::string::npos);

  tfd::IBFVSurfaceSimulation sim(tfd::IBFVParameters(), s);
  EXPECT_THROW(sim.Advance(1), tfd::Error); // no view yet
  tfd::IBFVView view = tfdtest::OrthoCamera(0.0, 0.0, 1.2, 64).View();
  view.width = 1;
  EXPECT_THROW(sim.SetView(view), tfd::Error);
  view.width = 64;
  view.worldToClip[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(sim.SetView(view), tfd::Error);
}
