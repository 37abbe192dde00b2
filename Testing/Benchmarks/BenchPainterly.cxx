// Painterly rendering (Filters/Core/Painterly) on a photograph, against peers in the same run.
// Run with run.sh. The photograph is scikit-image's coffee.png (600 x 400) when installed,
// found at configure time, else a synthetic image of that size; the 1024 x 1024 input is the
// same image resized. The field is the image's edge field (TIEF, as tfd paint --edge-field),
// made once outside the timing.
//
// - Paint/ours: tfd::Paint with the defaults (three layers, bent strokes, emboss): blurs, stroke
//   placement, strokes, drawing, emboss.
// - Paint/traced: the same with strokes traced along the field step by step (paper 1's kind of
//   painting, Hertzmann's spline strokes), for what bending by the curvature saves.
// - Paint/opencv_stylization: OpenCV's own painterly filter, cv::stylization (edge-preserving
//   smoothing and edge enhancement, no strokes), on the same image: what a library call costs.
// - Draw/ours: tfd::RenderStrokes of the painting's own stroke list, flat (no emboss).
// - Draw/opencv_fillpoly: the same strokes one by one as the peer: each stroke's
//   outline (both sides of its centre line, round caps) filled anti-aliased by cv::fillPoly
//   into a mask over its box, the colour alpha-blended through the mask onto a float canvas.
#include "RatioReporter.h"

#include "Error.h"
#include "ImageEdgeField.h"
#include "ImageFile.h"
#include "PainterlyRendering.h"
#include "StrokeRendering.h"

#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/photo.hpp>

#include <algorithm>
#include <cmath>
#include <map>

namespace
{
constexpr double Pi = 3.14159265358979323846;

struct Input
{
  tfd::Raster<float> image;
  std::vector<tfd::SymmetricTensor> field;
  std::vector<tfd::BrushStroke> strokes;
};

tfd::Raster<float> Photograph()
{
#ifdef TFD_PHOTO
  try
  {
    return tfd::ReadImageFile(TFD_PHOTO);
  }
  catch (const tfd::Error&)
  {
  }
#endif
  // Colour ramps, rings and stripes where scikit-image is not installed.
  tfd::Raster<float> image(600, 400, 3);
  for (int y = 0; y < 400; ++y)
  {
    for (int x = 0; x < 600; ++x)
    {
      const double r = std::hypot(x - 300.0, y - 200.0);
      image(x, y, 0) = static_cast<float>(127.5 + 127.5 * std::sin(r / 9.0));
      image(x, y, 1) = static_cast<float>(255.0 * x / 600.0);
      image(x, y, 2) = static_cast<float>((y / 20) % 2 ? 200.0 : 60.0);
    }
  }
  return image;
}

const Input& InputOfWidth(int width)
{
  static std::map<int, Input> inputs;
  Input& in = inputs[width];
  if (in.image.data.empty())
  {
    tfd::Raster<float> photo = Photograph();
    if (width != photo.width)
    {
      cv::Mat source(photo.height, photo.width, CV_32FC(photo.channels), photo.data.data());
      cv::Mat resized;
      cv::resize(source, resized, cv::Size(width, width), 0.0, 0.0, cv::INTER_CUBIC);
      tfd::Raster<float> r(width, width, photo.channels);
      std::copy(resized.ptr<float>(), resized.ptr<float>() + r.data.size(), r.data.begin());
      for (float& v : r.data)
      {
        v = std::min(255.0f, std::max(0.0f, v));
      }
      photo = std::move(r);
    }
    in.image = std::move(photo);
    in.field = tfd::ComputeImageEdgeField(in.image).tensors;
    in.strokes = tfd::Paint(in.image, in.field).strokes;
  }
  return in;
}

void BM_PaintOurs(benchmark::State& state, bool traced)
{
  const Input& in = InputOfWidth(static_cast<int>(state.range(0)));
  tfd::PainterlyOptions options;
  options.shape = traced ? tfd::PainterlyOptions::Shape::Traced : tfd::PainterlyOptions::Shape::Bent;
  std::size_t strokes = 0;
  for (auto _ : state)
  {
    const tfd::Painting p = tfd::Paint(in.image, in.field, options);
    strokes = p.strokes.size();
    benchmark::DoNotOptimize(p.image.data.data());
  }
  state.counters["strokes"] = static_cast<double>(strokes);
}

void BM_PaintBent(benchmark::State& state)
{
  BM_PaintOurs(state, false);
}

void BM_PaintTraced(benchmark::State& state)
{
  BM_PaintOurs(state, true);
}

void BM_Stylization(benchmark::State& state)
{
  const Input& in = InputOfWidth(static_cast<int>(state.range(0)));
  cv::Mat rgb(in.image.height, in.image.width, CV_32FC3, const_cast<float*>(in.image.data.data()));
  cv::Mat bytes, out;
  rgb.convertTo(bytes, CV_8UC3);
  for (auto _ : state)
  {
    cv::stylization(bytes, out);
    benchmark::DoNotOptimize(out.data);
  }
}

void BM_DrawOurs(benchmark::State& state)
{
  const Input& in = InputOfWidth(static_cast<int>(state.range(0)));
  tfd::StrokeRenderOptions flat;
  flat.emboss = false;
  for (auto _ : state)
  {
    const tfd::Raster<unsigned char> out =
      tfd::RenderStrokes(in.strokes, in.image.width, in.image.height, flat);
    benchmark::DoNotOptimize(out.data.data());
  }
  state.counters["strokes"] = static_cast<double>(in.strokes.size());
}

// A stroke's outline in 1/16 pixels: one side of the centre line, the round cap at its end, the
// other side back and the cap at its start (a dab is a circle).
void Outline(const tfd::BrushStroke& s, std::vector<cv::Point>& outline)
{
  outline.clear();
  const double r = s.radius, scale = 16.0;
  const auto add = [&](double x, double y) {
    outline.emplace_back(static_cast<int>(std::lround(x * scale)), static_cast<int>(std::lround(y * scale)));
  };
  const std::size_t n = s.points.size();
  if (n < 2)
  {
    for (int k = 0; k < 16; ++k)
    {
      add(s.points[0][0] + r * std::cos(2.0 * Pi * k / 16), s.points[0][1] + r * std::sin(2.0 * Pi * k / 16));
    }
    return;
  }
  std::vector<double> nx(n), ny(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    const auto& a = s.points[i == 0 ? 0 : i - 1];
    const auto& b = s.points[i + 1 < n ? i + 1 : n - 1];
    const double tx = b[0] - a[0], ty = b[1] - a[1], l = std::max(1e-12, std::hypot(tx, ty));
    nx[i] = -ty / l;
    ny[i] = tx / l;
  }
  for (std::size_t i = 0; i < n; ++i)
  {
    add(s.points[i][0] + r * nx[i], s.points[i][1] + r * ny[i]);
  }
  const double end = std::atan2(ny[n - 1], nx[n - 1]);
  for (int k = 1; k < 8; ++k)
  {
    add(s.points[n - 1][0] + r * std::cos(end - Pi * k / 8), s.points[n - 1][1] + r * std::sin(end - Pi * k / 8));
  }
  for (std::size_t i = n; i-- > 0;)
  {
    add(s.points[i][0] - r * nx[i], s.points[i][1] - r * ny[i]);
  }
  const double start = std::atan2(-ny[0], -nx[0]);
  for (int k = 1; k < 8; ++k)
  {
    add(s.points[0][0] + r * std::cos(start - Pi * k / 8), s.points[0][1] + r * std::sin(start - Pi * k / 8));
  }
}

void BM_DrawFillPoly(benchmark::State& state)
{
  const Input& in = InputOfWidth(static_cast<int>(state.range(0)));
  const int w = in.image.width, h = in.image.height;
  cv::Mat canvas(h, w, CV_32FC3), mask;
  std::vector<cv::Point> outline;
  for (auto _ : state)
  {
    canvas.setTo(cv::Scalar::all(0.0));
    for (const tfd::BrushStroke& s : in.strokes)
    {
      Outline(s, outline);
      const cv::Rect box = cv::boundingRect(outline);
      const cv::Rect pixels = cv::Rect(box.x / 16 - 1, box.y / 16 - 1, box.width / 16 + 3, box.height / 16 + 3) &
        cv::Rect(0, 0, w, h);
      if (pixels.empty())
      {
        continue;
      }
      mask.create(pixels.height, pixels.width, CV_8U);
      mask.setTo(0);
      const cv::Point* polygon = outline.data();
      const int count = static_cast<int>(outline.size());
      cv::fillPoly(mask, &polygon, &count, 1, cv::Scalar(255), cv::LINE_AA, 4,
        cv::Point(-pixels.x * 16, -pixels.y * 16));
      for (int y = 0; y < pixels.height; ++y)
      {
        const unsigned char* m = mask.ptr<unsigned char>(y);
        float* c = canvas.ptr<float>(pixels.y + y) + 3 * pixels.x;
        for (int x = 0; x < pixels.width; ++x)
        {
          const float a = m[x] / 255.0f;
          for (int k = 0; k < 3; ++k)
          {
            c[3 * x + k] += a * (static_cast<float>(s.color[k]) - c[3 * x + k]);
          }
        }
      }
    }
    benchmark::DoNotOptimize(canvas.data);
  }
}

} // namespace

// The CPU column is the whole process's (both threads), not only the main thread's.
#define TFD_PAINT_BENCH(function, name)                                                           \
  BENCHMARK(function)->Name(name)->Arg(600)->Arg(1024)->Unit(benchmark::kMillisecond)->UseRealTime()->MeasureProcessCPUTime()
TFD_PAINT_BENCH(BM_PaintBent, "Paint/ours/width");
TFD_PAINT_BENCH(BM_PaintTraced, "Paint/traced/width");
TFD_PAINT_BENCH(BM_Stylization, "Paint/opencv_stylization/width");
TFD_PAINT_BENCH(BM_DrawOurs, "Draw/ours/width");
TFD_PAINT_BENCH(BM_DrawFillPoly, "Draw/opencv_fillpoly/width");

int main(int argc, char** argv)
{
  return RunBenchmarksWithRatios(argc, argv);
}
