// tfd-designer's strokes on an image, in its window under a real X server (Xvfb) and OpenGL: a
// stroke drawn with the mouse is one undo step and one stroke, in the image's pixel frame as the
// camera maps the drag; clicking beside a spline flips that side's continuity (the spline's type
// changes as the table of docs/strokes.md says); a file that is not an image or a design, or an
// image file that cannot be read, is refused with its reason and changes nothing. Runs in the
// source tree (Data/Images/shapes.png). Without an OpenGL context that can draw the IBFV texture
// the program exits with 125 (skipped).
#include "MainWindow.h"
#include "MouseEvents.h"
#include "Session.h"
#include "StrokesView.h"
#include "WindowTests.h"

#include "vtkCamera.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkIdList.h"
#include "vtkImageData.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkRendererCollection.h"

#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using tfddesigner::Json;
using tfddesigner::SendMouse;
using tfddesigner::WaitUntilDrawn;

namespace
{
const char* const Image = "Data/Images/shapes.png"; // 256 x 192

// The window shown, its texture still: the event loop is the test's.
void ShowWindow(tfddesigner::MainWindow& w)
{
  w.SetAskBeforeClosing(false);
  w.GetStrokesView()->SetAnimate(false);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
}

// The widget position of pixel (x, y) of an image h pixels high (y down), from the camera
// alone: a parallel projection looking down z, world y = h - 1 - y, the widget's height spanning
// twice the parallel scale.
QPointF WidgetOf(tfddesigner::StrokesView* view, double x, double y, int h)
{
  vtkRenderer* renderer = view->renderWindow()->GetRenderers()->GetFirstRenderer();
  vtkCamera* camera = renderer->GetActiveCamera();
  const double perPixel = 2.0 * camera->GetParallelScale() / view->height();
  const double* f = camera->GetFocalPoint();
  return { 0.5 * view->width() + (x - f[0]) / perPixel,
    0.5 * view->height() - ((h - 1 - y) - f[1]) / perPixel };
}

void Drag(tfddesigner::StrokesView* view, const QPointF& from, const QPointF& to, int steps)
{
  SendMouse(view, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
  for (int k = 1; k <= steps; ++k)
  {
    SendMouse(view, QEvent::MouseMove, from + (to - from) * (double(k) / steps), Qt::NoButton,
      Qt::LeftButton);
    QCoreApplication::processEvents();
  }
  SendMouse(view, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
}

void Click(tfddesigner::StrokesView* view, const QPointF& at)
{
  SendMouse(view, QEvent::MouseButtonPress, at, Qt::LeftButton, Qt::LeftButton);
  SendMouse(view, QEvent::MouseButtonRelease, at, Qt::LeftButton, Qt::NoButton);
}

// The shown spline cell of region `region` and index `spline`, or -1.
vtkIdType SplineCell(vtkPolyData* splines, int region, int spline)
{
  vtkDataArray* r = splines->GetCellData()->GetArray("RegionId");
  vtkDataArray* s = splines->GetCellData()->GetArray("SplineId");
  for (vtkIdType c = 0; c < splines->GetNumberOfCells(); ++c)
  {
    if (r->GetComponent(c, 0) == region && s->GetComponent(c, 0) == spline)
    {
      return c;
    }
  }
  return -1;
}
} // namespace

class TestStrokesMode : public QObject
{
  Q_OBJECT
private slots:
  void mouseDrawnStrokeIsOneUndoStepInPixels();
  void clickingASplineSideFlipsIt();
  void aFileThatIsNoImageIsRefused();
};

void TestStrokesMode::mouseDrawnStrokeIsOneUndoStepInPixels()
{
  tfddesigner::MainWindow w;
  ShowWindow(w);
  tfddesigner::Session& s = *w.GetSession();
  QVERIFY(w.Open(Image));
  QVERIFY(s.IsStrokesMode());
  QCOMPARE(static_cast<QWidget*>(w.GetShownView()), static_cast<QWidget*>(w.GetStrokesView()));
  QVERIFY(WaitUntilDrawn(w)); // no strokes yet: the image alone
  tfddesigner::StrokesView* view = w.GetStrokesView();
  const int commands = s.GetUndoStack()->count();

  // Across the disk, from pixel (60, 80) to (100, 112).
  const QPointF from = WidgetOf(view, 60, 80, 192), to = WidgetOf(view, 100, 112, 192);
  Drag(view, from, to, 20);
  QCOMPARE(s.GetUndoStack()->count(), commands + 1);
  QCOMPARE(s.GetJournal().back()["action"], Json("stroke"));
  const auto& strokes = s.GetScene().strokes.strokes;
  QCOMPARE(strokes.size(), std::size_t(1));
  const auto& points = strokes[0].points;
  QVERIFY(points.size() >= 3);
  // Where the drag started and ended, in pixels, to a fraction of a view pixel.
  const double tolerance = 1e-6;
  QVERIFY2(std::abs(points.front()[0] - 60) < tolerance && std::abs(points.front()[1] - 80) < tolerance,
    qPrintable(QString("first point (%1, %2)").arg(points.front()[0]).arg(points.front()[1])));
  QVERIFY2(std::abs(points.back()[0] - 100) < tolerance && std::abs(points.back()[1] - 112) < tolerance,
    qPrintable(QString("last point (%1, %2)").arg(points.back()[0]).arg(points.back()[1])));
  // Every point on the segment (y down: both grow together).
  for (const auto& p : points)
  {
    QVERIFY(std::abs((p[0] - 60) * 32 - (p[1] - 80) * 40) < 1e-6 * 64);
  }
  // The field of the stroke is drawn, with a region and its splines.
  QVERIFY(WaitUntilDrawn(w));
  QVERIFY(view->GetShownResult().field != nullptr);
  QVERIFY(view->GetShownResult().splines->GetNumberOfCells() > 3);
  // Undo takes the whole stroke back.
  s.Perform(Json{ { "action", "undo" } });
  QVERIFY(s.GetScene().strokes.strokes.empty());
  QVERIFY(WaitUntilDrawn(w));
}

void TestStrokesMode::clickingASplineSideFlipsIt()
{
  tfddesigner::MainWindow w;
  ShowWindow(w);
  tfddesigner::Session& s = *w.GetSession();
  s.Replay(Json::parse(R"([
    {"action": "open", "image": "Data/Images/shapes.png"},
    {"action": "set-strokes", "key": "tau", "value": 150},
    {"action": "set-strokes", "key": "gamma", "value": 3},
    {"action": "stroke", "points": [[60, 80], [80, 96], [100, 112]]}
  ])"));
  QVERIFY(WaitUntilDrawn(w));
  tfddesigner::StrokesView* view = w.GetStrokesView();
  vtkPolyData* splines = view->GetShownResult().splines;
  vtkImageData* regions = view->GetShownResult().regions;
  const vtkIdType cell = SplineCell(splines, 1, 2);
  QVERIFY(cell >= 0);
  vtkDataArray* type = splines->GetCellData()->GetArray("Type");
  QCOMPARE(type->GetComponent(cell, 0), 1.0); // single: inward continuous, outward not

  // A spline point in the middle, and the places 5 view pixels either side of it along x and y
  // (a click within 8 view pixels picks a spline): one inside region 1 is its inward side, one
  // outside the outward side.
  vtkCamera* camera = view->renderWindow()->GetRenderers()->GetFirstRenderer()->GetActiveCamera();
  const double step = 5.0 * 2.0 * camera->GetParallelScale() / view->height();
  vtkNew<vtkIdList> ids;
  splines->GetCellPoints(cell, ids);
  double mid[3];
  splines->GetPoint(ids->GetId(ids->GetNumberOfIds() / 2), mid);
  vtkDataArray* labels = regions->GetPointData()->GetArray("RegionId");
  auto label = [&](double x, double wy) {
    return static_cast<int>(labels->GetComponent(
      static_cast<vtkIdType>(std::lround(wy)) * 256 + std::lround(x), 0));
  };
  double inside[2] = { 0, 0 }, outside[2] = { 0, 0 };
  bool haveInside = false, haveOutside = false;
  for (const auto& d :
    { std::array<double, 2>{ step, 0 }, { -step, 0 }, { 0, step }, { 0, -step } })
  {
    const double x = mid[0] + d[0], wy = mid[1] + d[1];
    (label(x, wy) == 1 ? haveInside : haveOutside) = true;
    double* p = label(x, wy) == 1 ? inside : outside;
    p[0] = x;
    p[1] = 191 - wy;
  }
  QVERIFY(haveInside && haveOutside);

  // The outward side: made continuous, a separatrix.
  const int commands = s.GetUndoStack()->count();
  Click(view, WidgetOf(view, outside[0], outside[1], 192));
  QCOMPARE(s.GetUndoStack()->count(), commands + 1);
  const Json expected = { { "action", "spline" }, { "region", 1 }, { "spline", 2 },
    { "outward", "continuous" } };
  QCOMPARE(QString::fromStdString(s.GetJournal().back().dump()),
    QString::fromStdString(expected.dump()));
  QVERIFY(WaitUntilDrawn(w));
  splines = view->GetShownResult().splines;
  QCOMPARE(splines->GetCellData()->GetArray("Type")->GetComponent(SplineCell(splines, 1, 2), 0), 2.0);

  // The inward side: made discontinuous, a single spline the other way round.
  Click(view, WidgetOf(view, inside[0], inside[1], 192));
  QCOMPARE(s.GetJournal().back()["inward"], Json("discontinuous"));
  QVERIFY(WaitUntilDrawn(w));
  splines = view->GetShownResult().splines;
  const vtkIdType flipped = SplineCell(splines, 1, 2);
  QCOMPARE(splines->GetCellData()->GetArray("InwardContinuous")->GetComponent(flipped, 0), 0.0);
  QCOMPARE(splines->GetCellData()->GetArray("OutwardContinuous")->GetComponent(flipped, 0), 1.0);
  QCOMPARE(s.GetScene().strokes.splines.size(), std::size_t(2));
  // The other splines kept their type.
  vtkDataArray* types = splines->GetCellData()->GetArray("Type");
  for (vtkIdType c = 0; c < splines->GetNumberOfCells(); ++c)
  {
    if (c != flipped)
    {
      QCOMPARE(types->GetComponent(c, 0), 1.0);
    }
  }
}

void TestStrokesMode::aFileThatIsNoImageIsRefused()
{
  QTemporaryDir dir;
  tfddesigner::MainWindow w;
  ShowWindow(w);
  tfddesigner::Session& s = *w.GetSession();
  QVERIFY(w.Open(Image));
  const std::size_t actions = s.GetJournal().size();
  const int commands = s.GetUndoStack()->count();

  const QString notes = dir.filePath("notes.txt");
  QFile text(notes);
  QVERIFY(text.open(QIODevice::WriteOnly));
  text.write("not a picture\n");
  text.close();
  QVERIFY(!w.Open(notes));
  QVERIFY2(w.GetMessage().contains("notes.txt: not a design file (.json), a mesh"),
    qPrintable(w.GetMessage()));
  // A .png that holds text: the reader's reason, nothing changed.
  const QString fake = dir.filePath("fake.png");
  QVERIFY(QFile::copy(notes, fake));
  QVERIFY(!w.Open(fake));
  QVERIFY2(w.GetMessage().startsWith("refused: ") && w.GetMessage().contains("fake.png"),
    qPrintable(w.GetMessage()));
  QCOMPARE(s.GetJournal().size(), actions);
  QCOMPARE(s.GetUndoStack()->count(), commands);
  QCOMPARE(QString::fromStdString(s.GetScene().image), QString(Image));
  // A strokes action without an image, after "new": refused with what to do.
  QVERIFY(w.Do(Json{ { "action", "new" } }));
  QVERIFY(!s.IsStrokesMode());
  QVERIFY(!w.Do(Json{ { "action", "stroke" }, { "points", { { 1, 2 } } } }));
  QVERIFY2(w.GetMessage().contains("needs an image"), qPrintable(w.GetMessage()));
}

int main(int argc, char** argv)
{
  return tfddesigner::RunWindowTests<TestStrokesMode>(argc, argv);
}

#include "TestStrokesMode.moc"
