// tfd-designer while a handle is dragged: how many times a second the view shows the updated
// field, degenerate points and separatrices of a 32-element design at 512^2 (issue: at least 30
// on llvmpipe). Each iteration is one mouse move of the drag, sent to the view as a real mouse
// event, and ends when the view has drawn the field of that move. The peer, "compute-only", is
// the same update without the app: the design sampled and its topology found as tfd render does,
// on the calling thread, so the ratio says what the app adds to the computation; "full-grid" is
// the drag computed on the design's own grid throughout (no coarser grid while dragging).
// Needs an X display (Testing/Benchmarks/run.sh uses Xvfb) with QT_QPA_PLATFORM=xcb.
#include "RatioReporter.h"

#include "DesignView.h"
#include "FieldJob.h"
#include "MainWindow.h"
#include "MouseEvents.h"
#include "Picture.h"
#include "Session.h"

#include "vtkDataSet.h"
#include "vtkPolyData.h"

#include <QApplication>
#include <QMouseEvent>
#include <QSurfaceFormat>
#include <QVTKOpenGLNativeWidget.h>

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

namespace
{
using tfddesigner::Json;

// 32 elements of every kind on a jittered 8 x 4 grid over [-4, 4] x [-2, 2], combined exact.
Json ThirtyTwoElements(int resolution)
{
  Json actions = Json::array();
  actions.push_back({ { "action", "set-design" }, { "key", "domain" },
    { "value",
      { { "bounds", { -4, 4, -2, 2 } }, { "resolution", { resolution, resolution / 2 } } } } });
  actions.push_back({ { "action", "set-design" }, { "key", "decay" }, { "value", 2.0 } });
  static const char* types[] = { "wedge", "trisector", "node", "center", "saddle", "regular" };
  std::mt19937 random(3);
  std::uniform_real_distribution<double> jitter(-0.15, 0.15);
  for (int k = 0; k < 32; ++k)
  {
    const double x = -3.5 + (k % 8) + jitter(random), y = -1.5 + (k / 8) + jitter(random);
    actions.push_back(
      { { "action", "add" }, { "element", { { "type", types[k % 6] }, { "center", { x, y } } } } });
  }
  return actions;
}

using tfddesigner::SendMouse;

bool UpToDate(tfddesigner::MainWindow& w)
{
  return w.IsUpToDate() && w.GetView()->GetShownGeneration() == w.GetWorker()->GetGeneration();
}

void Drag(benchmark::State& state, long long dragGridPoints)
{
  tfddesigner::MainWindow w;
  w.SetDragGridPoints(dragGridPoints);
  w.SetAskBeforeClosing(false);
  w.show();
  w.GetSession()->Replay(ThirtyTwoElements(static_cast<int>(state.range(0))));
  while (!UpToDate(w))
  {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  tfddesigner::DesignView* view = w.GetView();
  const QPointF grab = view->ToWidget(w.GetSession()->GetDesign().elements[9].center);
  SendMouse(view, QEvent::MouseButtonPress, grab, Qt::LeftButton, Qt::LeftButton);
  long long k = 0;
  for (auto _ : state)
  {
    // Back and forth along a circle of 40 pixels.
    const double a = 0.15 * static_cast<double>(++k);
    SendMouse(view, QEvent::MouseMove, grab + 40.0 * QPointF(std::cos(a) - 1.0, std::sin(a)),
      Qt::NoButton, Qt::LeftButton);
    do
    {
      QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
    } while (!UpToDate(w));
  }
  SendMouse(view, QEvent::MouseButtonRelease, grab, Qt::LeftButton, Qt::NoButton);
  state.SetItemsProcessed(state.iterations()); // items per second: updated frames per second
}

void DragUpdate(benchmark::State& state)
{
  Drag(state, tfddesigner::DragGridPoints);
}

void DragOnTheFullGrid(benchmark::State& state)
{
  Drag(state, 0);
}

void ComputeOnly(benchmark::State& state)
{
  tfddesigner::Session session;
  session.Replay(ThirtyTwoElements(static_cast<int>(state.range(0))));
  tfd::Design design = session.GetDesign();
  long long k = 0;
  for (auto _ : state)
  {
    design.elements[9].center[0] += (++k % 2 ? 0.01 : -0.01);
    auto field = tfdcli::SampleDesign(design, nullptr, 0.0);
    auto topology = tfdcli::ComputeTopology(field, true, true);
    benchmark::DoNotOptimize(tfdcli::IBFVSurface(field));
  }
  state.SetItemsProcessed(state.iterations());
}
} // namespace

BENCHMARK(DragUpdate)
  ->Name("DesignerDrag/ours")
  ->Arg(256)
  ->Arg(512)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(DragOnTheFullGrid)
  ->Name("DesignerDrag/full-grid")
  ->Arg(256)
  ->Arg(512)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();
BENCHMARK(ComputeOnly)
  ->Name("DesignerDrag/compute-only")
  ->Arg(256)
  ->Arg(512)
  ->Unit(benchmark::kMillisecond)
  ->UseRealTime();

int main(int argc, char** argv)
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  return RunBenchmarksWithRatios(argc, argv);
}
