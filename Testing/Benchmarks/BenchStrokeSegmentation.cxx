// Stroke segmentation and line singularities (paper 2, IV-A) on a 1024^2 colour image, against
// OpenCV in the same run. Run with run.sh.
//
// The image: a large disk, a rectangle and a smaller disk of different colours on a background,
// with +-6 grey levels of noise, clamped to 0..255 as an image file gives them; one stroke across
// the large disk (tau 400: its region is the whole disk, some 296k pixels).
// - GeodesicSegmentation: ours is the whole segmentation of one stroke (SegmentImage: grey,
//   bilateral filter and Sobel gradient in the tiles the distance reaches, the bucket-queue
//   geodesic distance cut at tau, the region {D <= tau} with its holes filled), with the
//   workspace an interactive pipeline keeps; the peer is OpenCV's precise L2 distanceTransform of
//   the stroke mask, the Euclidean distance alone (the yardstick: at most 3x, and at most
//   15 ms). Each benchmark runs its code once before timing, so that first touching fresh buffers is not
//   counted.
// - GeodesicDistance: only the geodesic distance on ready step costs, same peer.
// - LineSingularities: ours traces the region's boundary, finds its key points and fits its
//   splines; the peer is OpenCV's findContours (CHAIN_APPROX_NONE) of the same region, the
//   boundary alone.
#include "RatioReporter.h"

#include "BoundarySplines.h"
#include "StrokeSegmentation.h"

#include <benchmark/benchmark.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace
{
constexpr int Size = 1024;

struct Input
{
  tfd::Raster<float> image;
  tfd::Stroke stroke;
  tfd::SegmentationOptions options;
  tfd::Raster<int> regions;
};

const Input& TheInput()
{
  static Input in;
  if (in.image.data.empty())
  {
    in.image = tfd::Raster<float>(Size, Size, 3);
    std::uint32_t state = 7u;
    for (int y = 0; y < Size; ++y)
    {
      for (int x = 0; x < Size; ++x)
      {
        float rgb[3] = { 40.0f, 60.0f, 90.0f };
        if (std::hypot(x - 420.0, y - 460.0) <= 300.0)
        {
          rgb[0] = 230.0f, rgb[1] = 180.0f, rgb[2] = 40.0f;
        }
        else if (x >= 760 && x <= 980 && y >= 100 && y <= 900)
        {
          rgb[0] = 30.0f, rgb[1] = 200.0f, rgb[2] = 120.0f;
        }
        else if (std::hypot(x - 200.0, y - 900.0) <= 90.0)
        {
          rgb[0] = 250.0f, rgb[1] = 250.0f, rgb[2] = 250.0f;
        }
        for (float& c : rgb)
        {
          state = state * 1664525u + 1013904223u;
          c += 12.0f * (static_cast<float>(state >> 8) / static_cast<float>(1u << 24) - 0.5f);
          c = std::clamp(c, 0.0f, 255.0f); // 8-bit levels, as an image file gives them
        }
        for (int c = 0; c < 3; ++c)
        {
          in.image(x, y, c) = rgb[c];
        }
      }
    }
    for (int k = 0; k <= 200; ++k)
    {
      in.stroke.points.push_back({ 320.0 + k, 460.0 + 40.0 * std::sin(k / 30.0) });
    }
    in.options.tau = 400.0;
    in.regions = tfd::SegmentStrokes(in.image, { in.stroke }, in.options).regions;
  }
  return in;
}

cv::Mat StrokeComplement(const Input& in)
{
  const tfd::Raster<unsigned char> mask = tfd::StrokeMask(in.stroke, Size, Size);
  cv::Mat m(Size, Size, CV_8U);
  for (int i = 0; i < Size * Size; ++i)
  {
    m.data[i] = mask.data[static_cast<std::size_t>(i)] ? 0 : 255; // distance to the zeros
  }
  return m;
}

void BM_SegmentationOurs(benchmark::State& state)
{
  const Input& in = TheInput();
  tfd::Raster<int> regions;
  std::vector<int> strokeRegions;
  tfd::SegmentationWorkspace ws; // what an interactive pipeline keeps between strokes
  // One segmentation before timing: an interactive pipeline has segmented before; the first one
  // pays for first touching its buffers, which on this VM costs several times the work (50-65
  // against 10-13 ms), and would otherwise be spread over however many iterations the run takes.
  tfd::SegmentImage(in.image, { in.stroke }, in.options, regions, strokeRegions, {}, &ws);
  for (auto _ : state)
  {
    tfd::SegmentImage(in.image, { in.stroke }, in.options, regions, strokeRegions, {}, &ws);
    benchmark::DoNotOptimize(regions.data.data());
  }
  long long area = 0;
  for (int v : regions.data)
  {
    area += v == 1;
  }
  state.counters["region_pixels"] = static_cast<double>(area);
}

void BM_DistanceOurs(benchmark::State& state)
{
  const Input& in = TheInput();
  const tfd::Raster<float> grey = tfd::SmoothGrey(tfd::GreyImage(in.image), in.options);
  const tfd::Raster<float> gradient = tfd::SobelGradient(grey);
  const tfd::GeodesicSteps steps = tfd::MakeGeodesicSteps(grey, gradient, in.options.gamma);
  const tfd::Raster<unsigned char> mask = tfd::StrokeMask(in.stroke, Size, Size);
  tfd::Raster<float> distance;
  tfd::GeodesicQueue queue;
  int reached = // one call before timing, as above
    tfd::GeodesicDistance(mask, steps, distance, static_cast<float>(in.options.tau), &queue);
  for (auto _ : state)
  {
    reached =
      tfd::GeodesicDistance(mask, steps, distance, static_cast<float>(in.options.tau), &queue);
    benchmark::DoNotOptimize(distance.data.data());
  }
  state.counters["pixels_reached"] = reached;
}

void BM_DistanceTransformOpenCV(benchmark::State& state)
{
  const cv::Mat source = StrokeComplement(TheInput());
  cv::Mat distance;
  for (auto _ : state)
  {
    cv::distanceTransform(source, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    benchmark::DoNotOptimize(distance.data);
  }
}

void BM_LineSingularitiesOurs(benchmark::State& state)
{
  const Input& in = TheInput();
  std::vector<tfd::RegionBoundary> boundaries;
  for (auto _ : state)
  {
    boundaries = tfd::ExtractLineSingularities(in.regions);
    benchmark::DoNotOptimize(boundaries.data());
  }
  state.counters["boundary_points"] =
    boundaries.empty() ? 0.0 : static_cast<double>(boundaries[0].points.size());
  state.counters["splines"] =
    boundaries.empty() ? 0.0 : static_cast<double>(boundaries[0].splines.size());
}

void BM_ContoursOpenCV(benchmark::State& state)
{
  const Input& in = TheInput();
  cv::Mat region(Size, Size, CV_8U);
  for (int i = 0; i < Size * Size; ++i)
  {
    region.data[i] = in.regions.data[static_cast<std::size_t>(i)] == 1 ? 255 : 0;
  }
  std::vector<std::vector<cv::Point>> contours;
  for (auto _ : state)
  {
    cv::findContours(region, contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
    benchmark::DoNotOptimize(contours.data());
  }
}

} // namespace

BENCHMARK(BM_SegmentationOurs)
  ->Name("GeodesicSegmentation/ours/image:1024")
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(BM_DistanceTransformOpenCV)
  ->Name("GeodesicSegmentation/opencv_distance_transform/image:1024")
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(BM_DistanceOurs)
  ->Name("GeodesicDistance/ours/image:1024")
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(BM_DistanceTransformOpenCV)
  ->Name("GeodesicDistance/opencv_distance_transform/image:1024")
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(BM_LineSingularitiesOurs)
  ->Name("LineSingularities/ours/image:1024")
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(BM_ContoursOpenCV)
  ->Name("LineSingularities/opencv_find_contours/image:1024")
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
