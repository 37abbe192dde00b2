// TFD's own building blocks against the library that does the same job, on the same 1024^2
// inputs in the same run (docs/benchmarks.md, "Own code or a library"). Run with run.sh.
//
// - BilateralFilter: the segmentation's grey-level bilateral filter (diameter 5, sigmas 20 and
//   3, replicated border) of a noisy 1024^2 image of shapes, against cv::bilateralFilter on the
//   same 8-bit levels. The segmentation smooths only the tiles its sweep reaches, so it also
//   needs the filter to give a tile the whole image's values, which OpenCV's filter does too.
// - DistanceTransform: the exact Euclidean distance transform of the field construction's line
//   mask (two disks' and a rectangle's outlines), against cv::distanceTransform (DIST_L2,
//   DIST_MASK_PRECISE).
// - FiveNearest: the five nearest of 3,000 stroke points for each pixel of a 256^2 block, one
//   query per pixel, with PointTree against a nanoflann k-d tree (libnanoflann-dev). The user
//   field itself does not query per pixel: it takes one candidate list per block of pixels
//   (PointTree::BoxCandidates), which nanoflann has no equivalent of.
#include "RatioReporter.h"

#include "DistanceTransform.h"
#include "PointTree.h"
#include "detail/BilateralFilter.h"

#include <benchmark/benchmark.h>
#include <nanoflann.hpp>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace
{
constexpr int N = 1024;

// A grey image of a disk and a rectangle with +-6 levels of noise, levels 0..255.
const std::vector<float>& Grey()
{
  static std::vector<float> g;
  if (g.empty())
  {
    g.resize(static_cast<std::size_t>(N) * N);
    std::uint32_t state = 7u;
    for (int y = 0; y < N; ++y)
    {
      for (int x = 0; x < N; ++x)
      {
        float v = 60.0f;
        if (std::hypot(x - 420.0, y - 460.0) <= 300.0)
        {
          v = 180.0f;
        }
        else if (x >= 760 && x <= 980 && y >= 100 && y <= 900)
        {
          v = 120.0f;
        }
        state = state * 1664525u + 1013904223u;
        v += 12.0f * (static_cast<float>(state >> 8) / static_cast<float>(1u << 24) - 0.5f);
        g[static_cast<std::size_t>(y) * N + x] = std::round(std::min(255.0f, std::max(0.0f, v)));
      }
    }
  }
  return g;
}

void BM_BilateralOurs(benchmark::State& state)
{
  const tfd::detail::BilateralWeights w = tfd::detail::MakeBilateralWeights(5, 20.0, 3.0);
  std::vector<std::uint8_t> levels;
  std::vector<float> out(Grey().size());
  for (auto _ : state)
  {
    tfd::detail::ClampedGreyLevels(Grey().data(), N, N, 0, 0, N, N, w.radius, levels);
    tfd::detail::BilateralBlock(w, levels.data(), N, N, out.data(), N);
    benchmark::DoNotOptimize(out.data());
  }
}

void BM_BilateralOpenCV(benchmark::State& state)
{
  cv::Mat in(N, N, CV_8U), out;
  for (std::size_t i = 0; i < Grey().size(); ++i)
  {
    in.data[i] = static_cast<unsigned char>(Grey()[i]);
  }
  for (auto _ : state)
  {
    cv::bilateralFilter(in, out, 5, 20.0, 3.0, cv::BORDER_REPLICATE);
    benchmark::DoNotOptimize(out.data);
  }
  // What the segmentation needs besides speed: each 32 x 32 tile (grown by the two pixels its
  // costs read) filtered alone has the whole image's values. OpenCV's filter of a view reads
  // the pixels around it, but its vector loop and its scalar tail round differently, so a few
  // pixels differ by a level: counted here (ours: none, TestBilateralFilter).
  long long differ = 0;
  for (int ty = 0; ty < N; ty += 32)
  {
    for (int tx = 0; tx < N; tx += 32)
    {
      const int x0 = std::max(tx - 2, 0), y0 = std::max(ty - 2, 0);
      const int x1 = std::min(tx + 34, N), y1 = std::min(ty + 34, N);
      cv::Mat tile;
      cv::bilateralFilter(in(cv::Rect(x0, y0, x1 - x0, y1 - y0)), tile, 5, 20.0, 3.0,
        cv::BORDER_REPLICATE);
      for (int y = 0; y < tile.rows; ++y)
      {
        for (int x = 0; x < tile.cols; ++x)
        {
          differ += tile.at<unsigned char>(y, x) != out.at<unsigned char>(y0 + y, x0 + x);
        }
      }
    }
  }
  state.counters["tile_pixels_unlike_whole"] = static_cast<double>(differ);
}

// The outlines of two disks and a rectangle, one pixel wide (nonzero: a source).
const std::vector<unsigned char>& LineMask()
{
  static std::vector<unsigned char> m;
  if (m.empty())
  {
    m.assign(static_cast<std::size_t>(N) * N, 0);
    auto set = [](double x, double y)
    {
      const int i = static_cast<int>(std::lround(x)), j = static_cast<int>(std::lround(y));
      if (i >= 0 && j >= 0 && i < N && j < N)
      {
        m[static_cast<std::size_t>(j) * N + i] = 1;
      }
    };
    for (int k = 0; k < 8000; ++k)
    {
      const double t = 2.0 * 3.14159265358979 * k / 8000.0;
      set(280.0 + 200.0 * std::cos(t), 300.0 + 200.0 * std::sin(t));
      set(330.0 + 170.0 * std::cos(t), 770.0 + 170.0 * std::sin(t));
    }
    for (int k = 600; k <= 940; ++k)
    {
      set(k, 150.0);
      set(k, 900.0);
    }
    for (int k = 150; k <= 900; ++k)
    {
      set(600.0, k);
      set(940.0, k);
    }
  }
  return m;
}

void BM_DistanceOurs(benchmark::State& state)
{
  std::vector<float> d(LineMask().size());
  for (auto _ : state)
  {
    tfd::EuclideanDistanceTransform(LineMask().data(), N, N, d.data());
    benchmark::DoNotOptimize(d.data());
  }
}

void BM_DistanceOpenCV(benchmark::State& state)
{
  cv::Mat in(N, N, CV_8U), out;
  for (std::size_t i = 0; i < LineMask().size(); ++i)
  {
    in.data[i] = LineMask()[i] ? 0 : 255; // OpenCV measures the distance to the zeros
  }
  for (auto _ : state)
  {
    cv::distanceTransform(in, out, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    benchmark::DoNotOptimize(out.data);
  }
}

// 3,000 points along three wavy strokes across a 256^2 block.
const std::vector<std::array<double, 2>>& StrokePoints()
{
  static std::vector<std::array<double, 2>> p;
  if (p.empty())
  {
    for (int s = 0; s < 3; ++s)
    {
      for (int k = 0; k < 1000; ++k)
      {
        const double x = 0.256 * k;
        p.push_back({ x, 40.0 + 80.0 * s + 25.0 * std::sin(x / 17.0 + s) });
      }
    }
  }
  return p;
}

void BM_FiveNearestOurs(benchmark::State& state)
{
  const tfd::PointTree tree(StrokePoints());
  tfd::PointTree::Neighbours nb;
  double sum = 0.0;
  for (auto _ : state)
  {
    for (int y = 0; y < 256; ++y)
    {
      for (int x = 0; x < 256; ++x)
      {
        tree.Nearest({ double(x), double(y) }, 5, std::numeric_limits<double>::infinity(), nb);
        sum += nb.distance[4];
      }
    }
  }
  benchmark::DoNotOptimize(sum);
}

struct Cloud
{
  const std::vector<std::array<double, 2>>& p;
  std::size_t kdtree_get_point_count() const { return p.size(); }
  double kdtree_get_pt(std::size_t i, std::size_t d) const { return p[i][d]; }
  template <typename Box>
  bool kdtree_get_bbox(Box&) const
  {
    return false;
  }
};

void BM_FiveNearestNanoflann(benchmark::State& state)
{
  using Tree = nanoflann::KDTreeSingleIndexAdaptor<
    nanoflann::L2_Simple_Adaptor<double, Cloud>, Cloud, 2>;
  const Cloud cloud{ StrokePoints() };
  Tree tree(2, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(10));
  tree.buildIndex();
  unsigned index[5]; // nanoflann 1.4's index type
  double d2[5];
  double sum = 0.0;
  for (auto _ : state)
  {
    for (int y = 0; y < 256; ++y)
    {
      for (int x = 0; x < 256; ++x)
      {
        const double q[2] = { double(x), double(y) };
        tree.knnSearch(q, 5, index, d2);
        sum += std::sqrt(d2[4]);
      }
    }
  }
  benchmark::DoNotOptimize(sum);
}

} // namespace

BENCHMARK(BM_BilateralOurs)->Name("BilateralFilter/ours/image:1024")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_BilateralOpenCV)->Name("BilateralFilter/opencv/image:1024")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DistanceOurs)->Name("DistanceTransform/ours/image:1024")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DistanceOpenCV)->Name("DistanceTransform/opencv/image:1024")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FiveNearestOurs)->Name("FiveNearest/ours/queries:65536")->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FiveNearestNanoflann)->Name("FiveNearest/nanoflann/queries:65536")->Unit(benchmark::kMillisecond)->UseRealTime();

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
