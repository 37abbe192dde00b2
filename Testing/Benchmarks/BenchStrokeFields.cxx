// Stroke-design field construction (paper 2, IV-B) on a 1024^2 colour image with three regions,
// against peers on the same input in the same run. Run with run.sh.
//
// - StrokeFields/ours: tfd::StrokeTensorField, the whole construction: line field (distance
//   transform, sub-pixel band, Sobel, eq. 4, weights), user field (5 nearest per pixel from one
//   candidate list per pixel block, eq. 5), colour field (Gaussian derivatives of R, G, B,
//   structure tensor, confidence), eq. 3.
// - StrokeFields/opencv_primitives: only the OpenCV calls such a construction cannot do without,
//   on the same pixels: the precise L2 distanceTransform of the line mask, two Sobel passes on
//   it, and the x and y Gaussian derivative filters of the three channels. A floor, not a field.
// - UserField/ours vs UserField/naive: tfd::UserTensorField (fresh buffers every call) against
//   the same sum over the five nearest stroke points found by scanning every stroke point of the
//   region.
#include "RatioReporter.h"

#include "StrokeFields.h"

#include "CircleArc.h"

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace
{
const double Pi = 3.14159265358979323846;
constexpr int N = 1024;

struct Scene
{
  tfd::Raster<float> image{ N, N, 3 };
  tfd::Raster<int> regions{ N, N, 1, 0 };
  std::vector<tfd::LineSingularitySpline> splines;
  std::vector<tfd::Stroke> strokes;
  std::vector<int> strokeRegions;
};


tfd::LineSingularitySpline Segment(std::array<double, 2> a, std::array<double, 2> b, int region)
{
  tfd::LineSingularitySpline s;
  s.region = region;
  s.coefficients[0] = a;
  s.coefficients[1] = { b[0] - a[0], b[1] - a[1] };
  return s;
}

// Two disks and a rectangle over a wavy background, each with its boundary splines (default
// continuity, the rectangle's top side a separatrix) and one stroke.
const Scene& Input()
{
  static Scene s;
  if (!s.splines.empty())
  {
    return s;
  }
  struct Disk
  {
    double x, y, r;
  };
  const Disk disks[2] = { { 280.0, 300.0, 200.0 }, { 330.0, 770.0, 170.0 } };
  const int rx0 = 600, rx1 = 940, ry0 = 150, ry1 = 900;
  for (int y = 0; y < N; ++y)
  {
    for (int x = 0; x < N; ++x)
    {
      int label = 0;
      for (int k = 0; k < 2; ++k)
      {
        if (std::hypot(x - disks[k].x, y - disks[k].y) <= disks[k].r)
        {
          label = k + 1;
        }
      }
      if (x >= rx0 && x <= rx1 && y >= ry0 && y <= ry1)
      {
        label = 3;
      }
      s.regions(x, y) = label;
      const double t = 14.0 * std::sin((x + 0.6 * y) / 9.0);
      const float base[4][3] = { { 60, 90, 170 }, { 210, 70, 60 }, { 230, 160, 40 },
        { 70, 190, 80 } };
      for (int c = 0; c < 3; ++c)
      {
        s.image(x, y, c) = static_cast<float>(base[label][c] + (label == 0 ? t : 0.3 * t));
      }
    }
  }
  for (int k = 0; k < 2; ++k)
  {
    for (int i = 0; i < 8; ++i)
    {
      s.splines.push_back(tfdtest::CircleArc(disks[k].x, disks[k].y, disks[k].r, i * Pi / 4, (i + 1) * Pi / 4, k + 1));
    }
    tfd::Stroke stroke;
    for (int j = 0; j <= 20; ++j)
    {
      stroke.points.push_back({ disks[k].x - 100.0 + 10.0 * j, disks[k].y + 30.0 * std::sin(j / 4.0) });
    }
    s.strokes.push_back(stroke);
    s.strokeRegions.push_back(k + 1);
  }
  const std::array<double, 2> c[4] = { { double(rx0), double(ry0) }, { double(rx1), double(ry0) },
    { double(rx1), double(ry1) }, { double(rx0), double(ry1) } };
  for (int i = 0; i < 4; ++i)
  {
    s.splines.push_back(Segment(c[i], c[(i + 1) % 4], 3));
  }
  s.splines[16].outwardContinuous = true;
  tfd::Stroke stroke;
  stroke.points = { { 700.0, 300.0 }, { 850.0, 500.0 }, { 700.0, 750.0 } };
  s.strokes.push_back(stroke);
  s.strokeRegions.push_back(3);
  return s;
}

void BM_FieldsOurs(benchmark::State& state)
{
  const Scene& in = Input();
  tfd::CombinedTensorField f;
  tfd::StrokeFieldWorkspace workspace; // as an interactive pipeline keeps it
  // One build before timing: an interactive pipeline has built the field before; the first
  // build pays for first touching its memory, which on this VM costs more than the work.
  tfd::StrokeTensorField(
    in.image, in.regions, in.splines, in.strokes, in.strokeRegions, {}, f, workspace);
  for (auto _ : state)
  {
    tfd::StrokeTensorField(
      in.image, in.regions, in.splines, in.strokes, in.strokeRegions, {}, f, workspace);
    benchmark::DoNotOptimize(f.tensors.data());
  }
}

void BM_FieldsOpenCV(benchmark::State& state)
{
  const Scene& in = Input();
  // The line mask: every pixel a spline passes through.
  cv::Mat mask(N, N, CV_8U, cv::Scalar(255));
  for (const tfd::LineSingularitySpline& s : in.splines)
  {
    for (int k = 0; k <= 4000; ++k)
    {
      const tfd::PixelPoint p = s.Evaluate(k / 4000.0);
      const int x = static_cast<int>(std::lround(p[0])), y = static_cast<int>(std::lround(p[1]));
      if (x >= 0 && y >= 0 && x < N && y < N)
      {
        mask.at<unsigned char>(y, x) = 0;
      }
    }
  }
  const cv::Mat rgb(N, N, CV_32FC3, const_cast<float*>(in.image.data.data()));
  cv::Mat gx1d = cv::getGaussianKernel(7, 1.0, CV_32F);
  cv::Mat dx1d(7, 1, CV_32F);
  for (int i = 0; i < 7; ++i)
  {
    dx1d.at<float>(i) = static_cast<float>((i - 3) * gx1d.at<float>(i));
  }
  cv::Mat distance, sx, sy, channel, dx, dy; // kept between iterations, as ours are
  for (auto _ : state)
  {
    cv::distanceTransform(mask, distance, cv::DIST_L2, cv::DIST_MASK_PRECISE, CV_32F);
    cv::Sobel(distance, sx, CV_32F, 1, 0, 3);
    cv::Sobel(distance, sy, CV_32F, 0, 1, 3);
    for (int c = 0; c < 3; ++c)
    {
      cv::extractChannel(rgb, channel, c);
      cv::sepFilter2D(channel, dx, CV_32F, dx1d, gx1d);
      cv::sepFilter2D(channel, dy, CV_32F, gx1d, dx1d);
      benchmark::DoNotOptimize(dx.data);
      benchmark::DoNotOptimize(dy.data);
    }
    benchmark::DoNotOptimize(sx.data);
    benchmark::DoNotOptimize(sy.data);
  }
}

void BM_UserOurs(benchmark::State& state)
{
  const Scene& in = Input();
  for (auto _ : state)
  {
    tfd::WeightedTensorRaster f = tfd::UserTensorField(in.regions, in.strokes, in.strokeRegions);
    benchmark::DoNotOptimize(f.tensors.data());
  }
}

// The same sum over the five nearest of the region's stroke points (resampled at unit steps
// along each polyline, as the field does), found by scanning all of them for every pixel.
void BM_UserNaive(benchmark::State& state)
{
  const Scene& in = Input();
  std::vector<std::vector<std::array<double, 2>>> points(4);
  std::vector<std::vector<tfd::SymmetricTensor>> tensors(4);
  for (std::size_t i = 0; i < in.strokes.size(); ++i)
  {
    const std::vector<tfd::PixelPoint>& p = in.strokes[i].points;
    std::vector<std::array<double, 2>> q;
    for (std::size_t j = 1; j < p.size(); ++j)
    {
      const double len = std::hypot(p[j][0] - p[j - 1][0], p[j][1] - p[j - 1][1]);
      for (double s = 0.0; s < len; s += 1.0)
      {
        q.push_back({ p[j - 1][0] + (p[j][0] - p[j - 1][0]) * s / len,
          p[j - 1][1] + (p[j][1] - p[j - 1][1]) * s / len });
      }
    }
    const int n = static_cast<int>(q.size()), r = in.strokeRegions[i];
    for (int j = 0; j < n; ++j)
    {
      const auto& a = q[static_cast<std::size_t>(std::min(n - 1, j + 3))];
      const auto& b = q[static_cast<std::size_t>(std::max(0, j - 3))];
      const double vx = -(a[1] - b[1]), vy = a[0] - b[0], m = vx * vx + vy * vy;
      points[static_cast<std::size_t>(r)].push_back(q[static_cast<std::size_t>(j)]);
      tensors[static_cast<std::size_t>(r)].push_back({ vx * vx / m, vx * vy / m, vy * vy / m });
    }
  }
  std::vector<tfd::SymmetricTensor> out(static_cast<std::size_t>(N) * N);
  for (auto _ : state)
  {
    cv::parallel_for_(cv::Range(0, N), [&](const cv::Range& rows) {
      for (int y = rows.start; y < rows.end; ++y)
      {
        for (int x = 0; x < N; ++x)
        {
          const int r = in.regions(x, y);
          const auto& p = points[static_cast<std::size_t>(r)];
          if (r == 0 || p.empty())
          {
            continue;
          }
          std::array<double, 5> d;
          std::array<int, 5> id;
          d.fill(1e300);
          id.fill(0);
          for (std::size_t j = 0; j < p.size(); ++j)
          {
            const double e = std::hypot(p[j][0] - x, p[j][1] - y);
            if (e < d[4])
            {
              int m = 4;
              while (m > 0 && d[static_cast<std::size_t>(m - 1)] > e)
              {
                d[static_cast<std::size_t>(m)] = d[static_cast<std::size_t>(m - 1)];
                id[static_cast<std::size_t>(m)] = id[static_cast<std::size_t>(m - 1)];
                --m;
              }
              d[static_cast<std::size_t>(m)] = e;
              id[static_cast<std::size_t>(m)] = static_cast<int>(j);
            }
          }
          tfd::SymmetricTensor t;
          double w = 0.0;
          for (int m = 0; m < 5; ++m)
          {
            const double b = std::exp(-(d[static_cast<std::size_t>(m)] - d[0]) / 5.0);
            const tfd::SymmetricTensor& tj = tensors[static_cast<std::size_t>(r)][static_cast<std::size_t>(id[static_cast<std::size_t>(m)])];
            t.xx += b * tj.xx;
            t.xy += b * tj.xy;
            t.yy += b * tj.yy;
            w += b;
          }
          out[static_cast<std::size_t>(y) * N + x] = { t.xx / w, t.xy / w, t.yy / w };
        }
      }
    });
    benchmark::DoNotOptimize(out.data());
  }
}

} // namespace

// The CPU column is the whole process's (both threads), not only the main thread's.
BENCHMARK(BM_FieldsOurs)->Name("StrokeFields/ours/image:1024")->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_FieldsOpenCV)->Name("StrokeFields/opencv_primitives/image:1024")->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_UserOurs)->Name("UserField/ours/image:1024")->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime();
BENCHMARK(BM_UserNaive)->Name("UserField/naive/image:1024")->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()->Iterations(2);

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
