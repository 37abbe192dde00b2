// tfd-designer's window under a real X server (Xvfb) and OpenGL: a mouse drag on a handle moves
// the element by the drag in world coordinates and is one undo step; the event loop keeps
// answering while a big field computes, a newer edit stops the older computation, and cancel
// stops it; picking two degenerate points and choosing cancel removes them, a cancel the field
// refuses (checked in the worker, not on the GUI thread) changes nothing and says why, dragging
// a degenerate point moves it, a polygon drawn with the smooth tool smooths the pair inside it
// away. Without an OpenGL context that can draw
// the IBFV texture the program exits with 125 (skipped).
#include "DesignView.h"
#include "MainWindow.h"
#include "MouseEvents.h"
#include "Session.h"
#include "WindowTests.h"

#include "DefaultDesign.h"
#include "DesignFile.h"
#include "tfdIBFVMapper.h"

#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkPointData.h"

#include "vtkCamera.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkRenderer.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QMouseEvent>
#include <QAction>
#include <QFile>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QTimer>
#include <QSignalSpy>
#include <QtTest>

#include <QVTKOpenGLNativeWidget.h>

#include <cmath>
#include <iostream>

using tfddesigner::Json;

namespace
{
using tfddesigner::WaitUntilDrawn;

using tfddesigner::SendMouse;

// Lets the view draw what it was last asked to (the widget paints on the event loop, after
// Render; the IBFV texture of a new field is built then, and a software renderer takes a
// while): waits until no frame came for 300 ms (at most ten frames).
void LetTheViewDraw(tfddesigner::DesignView* view)
{
  QSignalSpy swapped(view, &QOpenGLWidget::frameSwapped);
  for (int k = 0; k < 10 && swapped.wait(300); ++k)
  {
  }
}

// A shown window with a wedge and a trisector.
void ShowTwoElements(tfddesigner::MainWindow& w)
{
  w.SetAskBeforeClosing(false);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  w.GetSession()->Replay(Json::parse(R"([
    {"action": "add", "element": {"type": "wedge", "center": [-0.4, 0.1]}},
    {"action": "add", "element": {"type": "trisector", "center": [0.45, -0.2], "rotation": 0.3}}
  ])"));
}
// A shown window with the default design (two centers, two trisectors, a regular element; a
// wedge and a trisector between the centers that the sum puts there) at 160 x 120.
void ShowDefaultDesign(tfddesigner::MainWindow& w, const QTemporaryDir& dir)
{
  w.SetAskBeforeClosing(false);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  const QString path = dir.filePath("default.json");
  QFile file(path);
  QVERIFY(file.open(QIODevice::WriteOnly));
  file.write(tfd::DefaultDesignJSON());
  file.close();
  w.GetSession()->Replay(Json::array({ { { "action", "open" }, { "design", path.toStdString() } },
    { { "action", "set-design" }, { "key", "domain" },
      { "value", { { "bounds", { -4, 4, -3, 3 } }, { "resolution", { 160, 120 } } } } } }));
}

struct ShownPoint
{
  std::array<double, 2> at;
  std::string type;
};

std::vector<ShownPoint> ShownPoints(tfddesigner::DesignView* view)
{
  std::vector<ShownPoint> out;
  vtkPolyData* points = view->GetShownResult().points;
  auto* names = points
    ? vtkStringArray::SafeDownCast(points->GetPointData()->GetAbstractArray("TypeName"))
    : nullptr;
  for (vtkIdType k = 0; names && k < points->GetNumberOfPoints(); ++k)
  {
    double p[3];
    points->GetPoint(k, p);
    out.push_back({ { p[0], p[1] }, names->GetValue(k) });
  }
  return out;
}

// A ctrl-click (a degenerate point even under a handle) at a world position.
void CtrlClick(tfddesigner::DesignView* view, const std::array<double, 2>& at)
{
  const QPointF p = view->ToWidget(at);
  tfddesigner::SendMouse(
    view, QEvent::MouseButtonPress, p, Qt::LeftButton, Qt::LeftButton, Qt::ControlModifier);
  tfddesigner::SendMouse(
    view, QEvent::MouseButtonRelease, p, Qt::LeftButton, Qt::NoButton, Qt::ControlModifier);
}

QAction* ActionNamed(tfddesigner::MainWindow& w, const QString& text)
{
  for (QAction* a : w.findChildren<QAction*>())
  {
    if (a->text().remove('&') == text)
    {
      return a;
    }
  }
  return nullptr;
}

const ShownPoint* Wedge(const std::vector<ShownPoint>& points)
{
  for (const ShownPoint& p : points)
  {
    if (p.type == "wedge")
    {
      return &p;
    }
  }
  return nullptr;
}

double Distance(const std::array<double, 2>& a, const std::array<double, 2>& b)
{
  return std::hypot(a[0] - b[0], a[1] - b[1]);
}
} // namespace

class TestDesignerWindow : public QObject
{
  Q_OBJECT
private slots:
  void dragMovesTheElementByTheDragInWorldCoordinates();
  void rotatingDragIsOneUndoStep();
  void eventLoopAnswersWhileABigFieldComputes();
  void editingByPicking();
};

void TestDesignerWindow::editingByPicking()
{
  QTemporaryDir dir;
  tfddesigner::MainWindow w;
  ShowDefaultDesign(w, dir);
  QVERIFY(WaitUntilDrawn(w));
  tfddesigner::Session& s = *w.GetSession();
  tfddesigner::DesignView* view = w.GetView();

  // Refused: the two centers (their indices sum to 2, not 0), a region of two corners.
  std::vector<std::array<double, 2>> centers;
  for (const ShownPoint& p : ShownPoints(view))
  {
    if (p.type == "center")
    {
      centers.push_back(p.at);
    }
  }
  QCOMPARE(centers.size(), std::size_t(2));
  CtrlClick(view, centers[0]);
  CtrlClick(view, centers[1]);
  const std::string design = tfd::WriteDesign(s.GetDesign());
  const int commands = s.GetUndoStack()->count();
  const std::size_t journal = s.GetJournal().size();
  const long long generation = w.GetWorker()->GetGeneration();
  ActionNamed(w, "Cancel pair")->trigger();
  // The check samples the edited field in the worker: the GUI thread goes on at once, and the
  // status bar says so until the worker refuses the edit.
  QVERIFY2(w.GetMessage().startsWith("checking the cancel"), qPrintable(w.GetMessage()));
  QCOMPARE(w.GetWorker()->GetGeneration(), generation + 1);
  QVERIFY(WaitUntilDrawn(w));
  QVERIFY2(w.GetMessage().startsWith("refused: ") && w.GetMessage().contains("do not cancel"),
    qPrintable(w.GetMessage()));
  QCOMPARE(tfd::WriteDesign(s.GetDesign()), design);
  QCOMPARE(s.GetUndoStack()->count(), commands);
  QCOMPARE(s.GetJournal().size(), journal);
  QCOMPARE(w.GetWorker()->GetGeneration(), generation + 1); // the check; nothing recomputed
  // A region of two corners is refused as well, with the design file's reason.
  ActionNamed(w, "rotate region")->trigger();
  QVERIFY(view->IsDrawingPolygon());
  const QPointF a = view->ToWidget({ -1.0, -1.0 }), b = view->ToWidget({ 1.0, 1.0 });
  QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, a.toPoint());
  QTest::mouseDClick(view, Qt::LeftButton, Qt::NoModifier, b.toPoint());
  QVERIFY(!view->IsDrawingPolygon());
  QVERIFY2(w.GetMessage().startsWith("refused: ") && w.GetMessage().contains("region"),
    qPrintable(w.GetMessage()));
  QCOMPARE(tfd::WriteDesign(s.GetDesign()), design);
  QCOMPARE(s.GetUndoStack()->count(), commands);

  const std::vector<ShownPoint> before = ShownPoints(view);
  // Done: the wedge, and the trisector nearest it: the pair the sum made between the centers.
  const ShownPoint* wedge = Wedge(before);
  QVERIFY2(wedge, "the default design's field has a wedge");
  const ShownPoint* trisector = nullptr;
  for (const ShownPoint& p : before)
  {
    if (p.type == "trisector" &&
      (!trisector || Distance(p.at, wedge->at) < Distance(trisector->at, wedge->at)))
    {
      trisector = &p;
    }
  }
  QVERIFY(trisector);
  QAction* cancel = ActionNamed(w, "Cancel pair");
  QVERIFY(cancel->isEnabled()); // the two centers are still picked: Escape drops them
  QTest::keyClick(view, Qt::Key_Escape);
  QVERIFY(view->GetPickedPoints().empty());
  QVERIFY(!cancel->isEnabled());
  CtrlClick(view, wedge->at);
  QCOMPARE(view->GetPickedPoints().size(), std::size_t(1));
  CtrlClick(view, trisector->at);
  QCOMPARE(view->GetPickedPoints().size(), std::size_t(2));
  QVERIFY(cancel->isEnabled());
  cancel->trigger();
  QCOMPARE(s.GetUndoStack()->count(), commands); // performed once its field sampled
  QVERIFY(WaitUntilDrawn(w));
  QVERIFY2(!w.GetMessage().startsWith("refused"), qPrintable(w.GetMessage()));
  QCOMPARE(s.GetUndoStack()->count(), commands + 1);
  QCOMPARE(s.GetJournal().back()["action"], Json("cancel"));
  QCOMPARE(s.GetDesign().edits.size(), std::size_t(1));
  QVERIFY(view->GetPickedPoints().empty());
  QVERIFY(WaitUntilDrawn(w));
  // Both are gone, the others stay where they were.
  const std::vector<ShownPoint> after = ShownPoints(view);
  QCOMPARE(after.size(), before.size() - 2);
  for (const ShownPoint& p : after)
  {
    QVERIFY(Distance(p.at, wedge->at) > 0.3 && Distance(p.at, trisector->at) > 0.3);
    const bool kept = std::any_of(before.begin(), before.end(), [&](const ShownPoint& q) {
      return q.type == p.type && Distance(p.at, q.at) < 0.05;
    });
    QVERIFY2(kept, qPrintable(QString("a %1 appeared at (%2, %3)")
                                .arg(p.type.c_str()).arg(p.at[0]).arg(p.at[1])));
  }
  // One undo step brings them back.
  s.Perform(Json{ { "action", "undo" } });
  QVERIFY(WaitUntilDrawn(w));
  QCOMPARE(ShownPoints(view).size(), before.size());

  // Dragging the wedge (ctrl: even under a handle) moves it where it is dropped: one action.
  const QPointF from = view->ToWidget(wedge->at);
  const QPointF drag(0.0, -30.0); // pixels: up
  tfddesigner::SendMouse(
    view, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton, Qt::ControlModifier);
  for (int k = 1; k <= 5; ++k)
  {
    tfddesigner::SendMouse(
      view, QEvent::MouseMove, from + drag * (k / 5.0), Qt::NoButton, Qt::LeftButton);
  }
  tfddesigner::SendMouse(
    view, QEvent::MouseButtonRelease, from + drag, Qt::LeftButton, Qt::NoButton);
  QVERIFY(WaitUntilDrawn(w));
  QVERIFY2(!w.GetMessage().startsWith("refused"), qPrintable(w.GetMessage()));
  QCOMPARE(s.GetUndoStack()->count(), commands + 1); // the cancel was undone
  QCOMPARE(s.GetJournal().back()["action"], Json("move-point"));
  const std::array<double, 2> to = view->ToWorld(from + drag);
  QVERIFY(WaitUntilDrawn(w));
  // A wedge where it was dropped (within a cell), none where it was.
  const std::vector<ShownPoint> moved = ShownPoints(view);
  QCOMPARE(moved.size(), before.size());
  const double cell = 8.0 / 159;
  QVERIFY(std::any_of(moved.begin(), moved.end(),
    [&](const ShownPoint& p) { return p.type == "wedge" && Distance(p.at, to) < 1.5 * cell; }));
  QVERIFY(std::none_of(moved.begin(), moved.end(),
    [&](const ShownPoint& p) { return Distance(p.at, wedge->at) < 0.2; }));

  // Smoothing inside a polygon drawn with four clicks and Enter: the square [-1, 1]^2 between the
  // centers holds the wedge and the trisector beside it and nothing else; both go, as in
  // docs/editing.md.
  s.Perform(Json{ { "action", "undo" } });
  QVERIFY(WaitUntilDrawn(w));
  ActionNamed(w, "smooth region")->trigger();
  const std::array<double, 2> square[] = { { -1, -1 }, { 1, -1 }, { 1, 1 }, { -1, 1 } };
  for (const auto& corner : square)
  {
    QTest::mouseClick(view, Qt::LeftButton, Qt::NoModifier, view->ToWidget(corner).toPoint());
  }
  QTest::keyClick(view, Qt::Key_Return);
  QVERIFY(WaitUntilDrawn(w));
  QVERIFY2(!w.GetMessage().startsWith("refused"), qPrintable(w.GetMessage()));
  QCOMPARE(s.GetUndoStack()->count(), commands + 1);
  const Json& smooth = s.GetJournal().back();
  QCOMPARE(smooth["action"], Json("edit"));
  QCOMPARE(smooth["edit"]["type"], Json("smooth"));
  QCOMPARE(smooth["edit"]["region"].size(), std::size_t(4));
  QVERIFY(std::abs(smooth["edit"]["region"][2][0].get<double>() - 1.0) < 0.05);
  QVERIFY(WaitUntilDrawn(w));
  const std::vector<ShownPoint> smoothed = ShownPoints(view);
  QCOMPARE(smoothed.size(), before.size() - 2);
  QVERIFY(!Wedge(smoothed));
}

void TestDesignerWindow::dragMovesTheElementByTheDragInWorldCoordinates()
{
  tfddesigner::MainWindow w;
  ShowTwoElements(w);
  tfddesigner::Session& s = *w.GetSession();
  QVERIFY(WaitUntilDrawn(w));
  tfddesigner::DesignView* view = w.GetView();

  // Where the trisector's handle is on screen, from the camera alone: a parallel projection
  // looking down z, the widget's height spanning twice the parallel scale.
  vtkCamera* camera = view->GetFieldRenderer()->GetActiveCamera();
  QVERIFY(camera->GetParallelProjection());
  const double perPixel = 2.0 * camera->GetParallelScale() / view->height();
  const double* f = camera->GetFocalPoint();
  const auto c = s.GetDesign().elements[1].center;
  const QPointF grab(0.5 * view->width() + (c[0] - f[0]) / perPixel + 2.0,
    0.5 * view->height() - (c[1] - f[1]) / perPixel - 1.0);
  const QPointF drag(-57.0, 23.0); // pixels: left and down
  const int commands = s.GetUndoStack()->count();

  SendMouse(view, QEvent::MouseButtonPress, grab, Qt::LeftButton, Qt::LeftButton);
  for (int k = 1; k <= 10; ++k)
  {
    SendMouse(view, QEvent::MouseMove, grab + drag * (k / 10.0), Qt::NoButton, Qt::LeftButton);
    QCoreApplication::processEvents();
  }
  // While dragging, the view shows the element moving, but nothing is performed yet.
  QCOMPARE(s.GetUndoStack()->count(), commands);
  QVERIFY(std::abs(s.GetShownDesign().elements[1].center[0] - c[0]) > 0.1);
  SendMouse(view, QEvent::MouseButtonRelease, grab + drag, Qt::LeftButton, Qt::NoButton);

  const auto moved = s.GetDesign().elements[1].center;
  QVERIFY2(std::abs(moved[0] - (c[0] + drag.x() * perPixel)) < 1e-9 * (1 + std::abs(moved[0])),
    qPrintable(
      QString("x moved to %1, expected %2").arg(moved[0]).arg(c[0] + drag.x() * perPixel)));
  QVERIFY(std::abs(moved[1] - (c[1] - drag.y() * perPixel)) < 1e-9 * (1 + std::abs(moved[1])));
  // The other element did not move; the drag is one command and one journal action.
  QCOMPARE(s.GetDesign().elements[0].center[0], -0.4);
  QCOMPARE(s.GetUndoStack()->count(), commands + 1);
  QCOMPARE(s.GetJournal().back()["action"], Json("move"));
  QCOMPARE(s.GetJournal().back()["element"], Json(1));
  s.Perform(Json{ { "action", "undo" } });
  QCOMPARE(s.GetDesign().elements[1].center[0], c[0]);
  QCOMPARE(s.GetDesign().elements[1].center[1], c[1]);
  QVERIFY(WaitUntilDrawn(w));
}

void TestDesignerWindow::rotatingDragIsOneUndoStep()
{
  tfddesigner::MainWindow w;
  ShowTwoElements(w);
  tfddesigner::Session& s = *w.GetSession();
  tfddesigner::DesignView* view = w.GetView();
  const auto c = s.GetDesign().elements[0].center;
  const QPointF centre = view->ToWidget(c);
  const QPointF grab = centre + QPointF(6, 0);
  const int commands = s.GetUndoStack()->count();
  // A right-button drag a quarter turn around the centre (counterclockwise on screen).
  SendMouse(view, QEvent::MouseButtonPress, grab, Qt::RightButton, Qt::RightButton);
  for (int k = 1; k <= 8; ++k)
  {
    const double a = (3.14159265358979323846 / 2) * k / 8;
    SendMouse(view, QEvent::MouseMove, centre + 6.0 * QPointF(std::cos(a), -std::sin(a)),
      Qt::NoButton, Qt::RightButton);
  }
  SendMouse(
    view, QEvent::MouseButtonRelease, centre + QPointF(0, -6), Qt::RightButton, Qt::NoButton);
  QCOMPARE(s.GetUndoStack()->count(), commands + 1);
  QCOMPARE(s.GetJournal().back()["action"], Json("rotate"));
  QVERIFY(std::abs(s.GetDesign().elements[0].rotation - 3.14159265358979323846 / 2) < 1e-6);
  QCOMPARE(s.GetDesign().elements[0].center, c);
  s.Perform(Json{ { "action", "undo" } });
  QCOMPARE(s.GetDesign().elements[0].rotation, 0.0);
}

void TestDesignerWindow::eventLoopAnswersWhileABigFieldComputes()
{
  tfddesigner::MainWindow w;
  w.GetView()->SetAnimate(false);
  ShowTwoElements(w);
  tfddesigner::Session& s = *w.GetSession();
  tfddesigner::FieldWorker& worker = *w.GetWorker();
  QVERIFY(WaitUntilDrawn(w));
  for (int k = 0; k < 12; ++k)
  {
    s.Perform(Json{ { "action", "add" },
      { "element",
        { { "type", k % 2 ? "wedge" : "trisector" }, { "center", { -0.9 + 0.15 * k, 0.7 } } } } });
  }
  QVERIFY(WaitUntilDrawn(w));

  // A big field: the event loop must keep answering a 10 ms timer while it computes.
  auto domainOf = [](int nx, int ny) {
    return Json{ { "action", "set-design" }, { "key", "domain" },
      { "value", { { "bounds", { -1, 1, -1, 1 } }, { "resolution", { nx, ny } } } } };
  };
  const Json big = domainOf(2048, 2048);
  auto measure = [&](auto whileBusy) {
    QElapsedTimer clock;
    clock.start();
    qint64 last = 0, worst = 0, ticks = 0;
    QTimer tick;
    tick.setInterval(10);
    connect(&tick, &QTimer::timeout, [&]() {
      const qint64 now = clock.elapsed();
      worst = std::max(worst, now - last - 10);
      last = now;
      ++ticks;
    });
    tick.start();
    whileBusy(clock);
    tick.stop();
    std::cout << "  timer: " << ticks << " ticks in " << clock.elapsed() << " ms, worst lateness "
              << worst << " ms\n";
    return worst;
  };

  // The same timer with nothing computing, just before and just after: what this machine's load
  // costs by itself (CI machines are shared), allowed on top of the 50 ms. (The worker computes
  // a big field below the GUI's priority, its thread pools too: the computation itself adds
  // little.)
  LetTheViewDraw(w.GetView());
  const qint64 idleBefore = measure([&](QElapsedTimer&) { QTest::qWait(400); });

  // 1. Cancel: the computation stops long before it would have finished.
  const long long stoppedBefore = worker.GetStoppedCount();
  s.Perform(big);
  QVERIFY(worker.IsBusy());
  LetTheViewDraw(w.GetView()); // the handles of the change: drawing them is not the computation's
  QVERIFY(worker.IsBusy());
  const qint64 worst = measure([&](QElapsedTimer&) { QTest::qWait(400); });
  QVERIFY2(worker.IsBusy(), "the big field should still be computing after 400 ms");
  QElapsedTimer stopping;
  stopping.start();
  const double progress = worker.GetProgress();
  worker.Cancel();
  // It stops at the running filter's next progress event (tfdDesignField reports often; the
  // topology's filters a few times per run).
  while (worker.IsBusy() && stopping.elapsed() < 30000)
  {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
  }
  QVERIFY(!worker.IsBusy());
  std::cout << "  cancelled at " << progress << " in " << stopping.elapsed() << " ms\n";
  QCOMPARE(worker.GetStoppedCount(), stoppedBefore + 1);
  LetTheViewDraw(w.GetView());
  const qint64 idle = std::max(idleBefore, measure([&](QElapsedTimer&) { QTest::qWait(400); }));
  QVERIFY2(worst < 50 + idle,
    qPrintable(QString("the event loop stalled for %1 ms (%2 ms when idle)").arg(worst).arg(idle)));

  // 2. Newest edit wins: a smaller domain while the big one computes stops it; the view ends
  // with the newest design's field.
  std::vector<long long> finished;
  connect(&worker, &tfddesigner::FieldWorker::Finished,
    [&](const tfddesigner::FieldResult& r) { finished.push_back(r.generation); });
  s.Perform(Json{ { "action", "undo" } }); // back to 256 x 256 ...
  s.Perform(Json{ { "action", "redo" } }); // ... and the big one again
  const long long bigOne = worker.GetGeneration();
  QTest::qWait(150);
  QVERIFY(worker.IsBusy());
  const long long stoppedMid = worker.GetStoppedCount();
  s.Perform(domainOf(200, 150));
  QVERIFY(WaitUntilDrawn(w));
  QVERIFY(worker.GetStoppedCount() >= stoppedMid + 1);
  QVERIFY2(std::find(finished.begin(), finished.end(), bigOne) == finished.end(),
    "the superseded big field was finished anyway");
  QCOMPARE(w.GetView()->GetShownGeneration(), worker.GetGeneration());
  QCOMPARE(finished.back(), worker.GetGeneration());
}

int main(int argc, char** argv)
{
  return tfddesigner::RunWindowTests<TestDesignerWindow>(argc, argv);
}

#include "TestDesignerWindow.moc"
