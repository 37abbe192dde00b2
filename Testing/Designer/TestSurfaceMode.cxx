// tfd-designer's surfaces mode under a real X server (Xvfb) and OpenGL: a click on the drawn
// surface places the armed element at the surface point under the cursor (on the mesh, on its
// side facing the camera); a drag of a handle follows the surface and is one undo step, a drag
// elsewhere turns the camera, a handle behind the surface cannot be grabbed; a mesh
// that is not a manifold triangle mesh, or not a mesh at all, is refused with its reason and
// changes nothing; the design a surface journal builds, saved, is the one `tfd field` samples to
// the field the window shows. Without an OpenGL context that can draw the IBFV texture the
// program exits with 125 (skipped).
#include "DesignView.h"
#include "MainWindow.h"
#include "MouseEvents.h"
#include "Session.h"
#include "WindowTests.h"
#include "SurfaceView.h"

#include "DesignFile.h"
#include "OffFile.h"
#include "SurfaceShapes.h"
#include "tfdIBFVMapper.h"

#include "vtkCamera.h"
#include "vtkCellLocator.h"
#include "vtkDataArray.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "vtkXMLPolyDataReader.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QSurfaceFormat>
#include <QTemporaryDir>
#include <QtTest>

#include <QVTKOpenGLNativeWidget.h>

#include <cmath>
#include <iostream>

using tfddesigner::Json;

namespace
{
using tfddesigner::WaitUntilDrawn;

// An icosphere of 642 vertices, written where the test's files go.
std::string WriteIcosphere(const QTemporaryDir& dir)
{
  const std::string path = dir.filePath("sphere.off").toStdString();
  tfd::SaveOffFile(tfd::Icosphere(3), path);
  return path;
}

// A shown window with the mesh open and its first field drawn.
void OpenMesh(tfddesigner::MainWindow& w, const std::string& mesh)
{
  w.SetAskBeforeClosing(false);
  // A still texture: no frames drawn but those the test's events ask for.
  w.GetView()->SetAnimate(false);
  w.GetSurfaceView()->SetAnimate(false);
  w.resize(800, 600);
  w.show();
  QVERIFY(QTest::qWaitForWindowExposed(&w));
  w.GetSession()->Perform(Json{ { "action", "open" }, { "mesh", mesh } });
  QVERIFY(WaitUntilDrawn(w));
  QCOMPARE(w.GetShownView(), static_cast<QVTKOpenGLNativeWidget*>(w.GetSurfaceView()));
}

// The distance from p to the shown surface (VTK's cell locator, not the picker), over the
// surface's bounding box diagonal.
double RelativeDistanceToSurface(tfddesigner::SurfaceView* view, const std::array<double, 3>& p)
{
  vtkPolyData* surface = vtkPolyData::SafeDownCast(view->GetShownResult().field);
  vtkNew<vtkCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  double closest[3], d2 = 0.0;
  vtkIdType cell = -1;
  int sub = 0;
  locator->FindClosestPoint(p.data(), closest, cell, sub, d2);
  return std::sqrt(d2) / surface->GetLength();
}

// Whether p is on the half of the unit sphere that faces the camera.
bool FacesTheCamera(tfddesigner::SurfaceView* view, const std::array<double, 3>& p)
{
  const double* eye = view->GetRenderer()->GetActiveCamera()->GetPosition();
  return p[0] * eye[0] + p[1] * eye[1] + p[2] * eye[2] > 0.0;
}

double Pixels(const QPointF& a, const QPointF& b)
{
  return std::hypot(a.x() - b.x(), a.y() - b.y());
}
} // namespace

class TestSurfaceMode : public QObject
{
  Q_OBJECT
private slots:
  void clickPlacesTheElementOnTheSurfaceUnderTheCursor();
  void dragFollowsTheSurfaceAndIsOneUndoStep();
  void badMeshesAreRefusedAndChangeNothing();
  void savedDesignIsWhatTfdFieldSamples();
};

void TestSurfaceMode::clickPlacesTheElementOnTheSurfaceUnderTheCursor()
{
  QTemporaryDir dir;
  tfddesigner::MainWindow w;
  OpenMesh(w, WriteIcosphere(dir));
  tfddesigner::SurfaceView* view = w.GetSurfaceView();
  tfddesigner::Session& s = *w.GetSession();
  const int commands = s.GetUndoStack()->count();
  // Off the centre of the view, inside the sphere's outline.
  const QPointF click(0.5 * view->width() + 37.0, 0.5 * view->height() - 23.0);
  w.ArmPlacement("trisector");
  tfddesigner::SendMouse(view, QEvent::MouseButtonPress, click, Qt::LeftButton, Qt::LeftButton);
  tfddesigner::SendMouse(view, QEvent::MouseButtonRelease, click, Qt::LeftButton, Qt::NoButton);
  QCOMPARE(s.GetDesign().elements.size(), std::size_t(1));
  QCOMPARE(s.GetUndoStack()->count(), commands + 1);
  const Json& action = s.GetJournal().back();
  QCOMPARE(action["action"], Json("add"));
  QCOMPARE(action["element"]["center"].size(), std::size_t(3));
  const std::array<double, 3> c = s.GetDesign().elements[0].worldCenter;
  QCOMPARE(s.GetDesign().elements[0].type, tfd::ElementType::Trisector);
  QVERIFY2(RelativeDistanceToSurface(view, c) < 1e-6,
    qPrintable(QString("the centre is %1 diagonals off the mesh")
                 .arg(RelativeDistanceToSurface(view, c))));
  QVERIFY2(Pixels(view->ToWidget(c), click) < 0.5,
    qPrintable(QString("the centre is drawn %1 pixels from the click")
                 .arg(Pixels(view->ToWidget(c), click))));
  QVERIFY(FacesTheCamera(view, c));
  QVERIFY(WaitUntilDrawn(w));
  // A click with nothing armed places nothing.
  tfddesigner::SendMouse(view, QEvent::MouseButtonPress, click, Qt::LeftButton, Qt::LeftButton);
  tfddesigner::SendMouse(view, QEvent::MouseButtonRelease, click, Qt::LeftButton, Qt::NoButton);
  QCOMPARE(s.GetDesign().elements.size(), std::size_t(1));
}

void TestSurfaceMode::dragFollowsTheSurfaceAndIsOneUndoStep()
{
  QTemporaryDir dir;
  tfddesigner::MainWindow w;
  OpenMesh(w, WriteIcosphere(dir));
  tfddesigner::SurfaceView* view = w.GetSurfaceView();
  tfddesigner::Session& s = *w.GetSession();
  s.Replay(Json::parse(R"([
    {"action": "add", "element": {"type": "wedge", "center": [0.0, 0.0, 1.0]}},
    {"action": "add", "element": {"type": "center", "center": [1.0, 0.0, 0.0]}}
  ])"));
  QVERIFY(WaitUntilDrawn(w));
  const std::array<double, 3> c = s.GetDesign().elements[0].worldCenter;
  const QPointF grab = view->ToWidget(c) + QPointF(2.0, -1.0);
  const QPointF drag(-45.0, 30.0);
  const int commands = s.GetUndoStack()->count();
  const std::size_t actions = s.GetJournal().size();
  tfddesigner::SendMouse(view, QEvent::MouseButtonPress, grab, Qt::LeftButton, Qt::LeftButton);
  for (int k = 1; k <= 10; ++k)
  {
    tfddesigner::SendMouse(
      view, QEvent::MouseMove, grab + drag * (k / 10.0), Qt::NoButton, Qt::LeftButton);
    QCoreApplication::processEvents();
  }
  // While dragging the design shown moves, the document does not.
  QCOMPARE(s.GetUndoStack()->count(), commands);
  QCOMPARE(s.GetDesign().elements[0].worldCenter, c);
  QVERIFY(s.GetShownDesign().elements[0].worldCenter != c);
  tfddesigner::SendMouse(view, QEvent::MouseButtonRelease, grab + drag, Qt::LeftButton, Qt::NoButton);
  QCOMPARE(s.GetUndoStack()->count(), commands + 1);
  QCOMPARE(s.GetJournal().size(), actions + 1);
  QCOMPARE(s.GetJournal().back()["action"], Json("move"));
  QCOMPARE(s.GetJournal().back()["to"].size(), std::size_t(3));
  const std::array<double, 3> moved = s.GetDesign().elements[0].worldCenter;
  // The centre is the surface point under the last mouse position (the camera did not turn).
  QVERIFY(RelativeDistanceToSurface(view, moved) < 1e-6);
  QVERIFY2(Pixels(view->ToWidget(moved), grab + drag) < 0.5,
    qPrintable(QString("dropped %1 pixels from the cursor")
                 .arg(Pixels(view->ToWidget(moved), grab + drag))));
  QVERIFY(FacesTheCamera(view, moved));
  QCOMPARE(s.GetDesign().elements[1].worldCenter, (std::array<double, 3>{ 1.0, 0.0, 0.0 }));
  s.Perform(Json{ { "action", "undo" } });
  QCOMPARE(s.GetDesign().elements[0].worldCenter, c);
  QVERIFY(WaitUntilDrawn(w));

  // A press away from the handles turns the camera (VTK's trackball) and changes no design.
  const double before[3] = { view->GetRenderer()->GetActiveCamera()->GetPosition()[0],
    view->GetRenderer()->GetActiveCamera()->GetPosition()[1],
    view->GetRenderer()->GetActiveCamera()->GetPosition()[2] };
  const QPointF away(20.0, 20.0);
  tfddesigner::SendMouse(view, QEvent::MouseButtonPress, away, Qt::LeftButton, Qt::LeftButton);
  for (int k = 1; k <= 5; ++k)
  {
    tfddesigner::SendMouse(
      view, QEvent::MouseMove, away + QPointF(10.0 * k, 0.0), Qt::NoButton, Qt::LeftButton);
  }
  tfddesigner::SendMouse(
    view, QEvent::MouseButtonRelease, away + QPointF(50.0, 0.0), Qt::LeftButton, Qt::NoButton);
  const double* after = view->GetRenderer()->GetActiveCamera()->GetPosition();
  QVERIFY(std::hypot(after[0] - before[0], after[1] - before[1], after[2] - before[2]) > 1e-3);
  QCOMPARE(s.GetUndoStack()->count(), commands + 1);

  // A handle behind the surface is not grabbed: a click where it is drawn is on the front.
  const std::array<double, 3> back = { 0.0, 0.0, -1.0 };
  QVERIFY(!FacesTheCamera(view, back));
  s.Perform(Json{ { "action", "add" }, { "element", { { "type", "node" }, { "center", back } } } });
  QVERIFY(WaitUntilDrawn(w));
  const QPointF behind = view->ToWidget(back);
  w.ArmPlacement("saddle");
  tfddesigner::SendMouse(view, QEvent::MouseButtonPress, behind, Qt::LeftButton, Qt::LeftButton);
  tfddesigner::SendMouse(view, QEvent::MouseButtonRelease, behind, Qt::LeftButton, Qt::NoButton);
  QCOMPARE(s.GetDesign().elements.size(), std::size_t(4));
  QCOMPARE(s.GetDesign().elements[2].worldCenter, back);
  QCOMPARE(s.GetDesign().elements[3].type, tfd::ElementType::Saddle);
  QVERIFY(FacesTheCamera(view, s.GetDesign().elements[3].worldCenter));
}

void TestSurfaceMode::badMeshesAreRefusedAndChangeNothing()
{
  QTemporaryDir dir;
  tfddesigner::MainWindow w;
  OpenMesh(w, WriteIcosphere(dir));
  tfddesigner::Session& s = *w.GetSession();
  s.Perform(Json::parse(R"({"action": "add", "element": {"type": "wedge", "center": [0, 0, 1]}})"));
  const std::string text = dir.filePath("not-a-mesh.off").toStdString();
  {
    QFile f(QString::fromStdString(text));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("this is not an OFF file\n");
  }
  const std::string nonManifold = TFD_SOURCE_DIR "/Testing/Data/Meshes/nonmanifold_edge.off";
  // A design file on that mesh, beside it: refused when opened, as the mesh is.
  const std::string design = dir.filePath("on-nonmanifold.json").toStdString();
  {
    QFile f(QString::fromStdString(design));
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(("{\"format\": \"tfd-design\", \"version\": 1, \"domain\": {\"surface\": \"" +
      nonManifold + "\"}, \"elements\": []}")
              .c_str());
  }
  const struct
  {
    Json action;
    std::string why;
  } cases[] = {
    { { { "action", "open" }, { "mesh", nonManifold } }, "shared by" },
    { { { "action", "open" }, { "mesh", text } }, "not-a-mesh.off" },
    { { { "action", "open" }, { "mesh", dir.filePath("missing.ply").toStdString() } },
      "cannot open mesh" },
    { { { "action", "open" }, { "design", design } }, "shared by" },
    { { { "action", "open" }, { "mesh", 3 } }, "mesh: expected the path of a mesh file" },
    { { { "action", "open" }, { "mesh", text }, { "design", design } }, "one of the three" },
    { { { "action", "move" }, { "element", 0 }, { "to", { 1, 0 } } }, "to: expected [x, y, z]" },
    { { { "action", "add" }, { "element", { { "type", "wedge" }, { "center", { 0, 0 } } } } },
      "elements[1].center" },
  };
  const std::string before = tfd::WriteDesign(s.GetDesign());
  const int commands = s.GetUndoStack()->count();
  const std::size_t actions = s.GetJournal().size();
  for (const auto& c : cases)
  {
    QVERIFY2(!w.Do(c.action), c.action.dump().c_str());
    QVERIFY2(w.GetMessage().startsWith("refused: ") &&
        w.GetMessage().contains(QString::fromStdString(c.why)),
      qPrintable(QString::fromStdString(c.action.dump()) + " -> " + w.GetMessage()));
    QCOMPARE(tfd::WriteDesign(s.GetDesign()), before);
    QCOMPARE(s.GetUndoStack()->count(), commands);
    QCOMPARE(s.GetJournal().size(), actions);
  }
  std::cout << "  e.g. " << w.GetMessage().toStdString() << "\n";
}

void TestSurfaceMode::savedDesignIsWhatTfdFieldSamples()
{
  QTemporaryDir dir;
  tfddesigner::MainWindow w;
  OpenMesh(w, WriteIcosphere(dir));
  tfddesigner::Session& s = *w.GetSession();
  s.Replay(Json::parse(R"([
    {"action": "add", "element": {"type": "center", "center": [0.0, 0.0, 1.0]}},
    {"action": "add", "element": {"type": "trisector", "center": [0.6, 0.0, 0.8], "rotation": 0.3}},
    {"action": "add", "element": {"type": "regular", "center": [1.0, 0.0, 0.0], "direction": [0, 0, 1]}},
    {"action": "move", "element": 1, "to": [0.0, 0.6, 0.8]},
    {"action": "set-design", "key": "decay", "value": 2}
  ])"));
  QVERIFY(WaitUntilDrawn(w));
  // Saved in a folder of its own: the mesh is named relative to it.
  QVERIFY(QDir(dir.path()).mkdir("saved"));
  const QString saved = dir.filePath("saved/design.json");
  QVERIFY(w.SaveTo(saved));
  QCOMPARE(tfd::LoadDesign(saved.toStdString()).domain.surface, std::string("../sphere.off"));
  const QString out = dir.filePath("field.vtp");
  QProcess tfd;
  tfd.start(TFD_EXECUTABLE, { "field", saved, "-o", out });
  QVERIFY(tfd.waitForFinished(120000));
  QVERIFY2(tfd.exitCode() == 0, tfd.readAllStandardError().constData());
  vtkNew<vtkXMLPolyDataReader> reader;
  reader->SetFileName(out.toUtf8().constData());
  reader->Update();
  vtkDataArray* theirs = reader->GetOutput()->GetPointData()->GetTensors();
  vtkDataArray* ours = w.GetSurfaceView()->GetShownResult().field->GetPointData()->GetTensors();
  QVERIFY(theirs && ours);
  QCOMPARE(theirs->GetNumberOfTuples(), ours->GetNumberOfTuples());
  QCOMPARE(theirs->GetNumberOfComponents(), ours->GetNumberOfComponents());
  double worst = 0.0, largest = 0.0;
  for (vtkIdType k = 0; k < ours->GetNumberOfTuples(); ++k)
  {
    for (int c = 0; c < ours->GetNumberOfComponents(); ++c)
    {
      worst = std::max(worst, std::abs(ours->GetComponent(k, c) - theirs->GetComponent(k, c)));
      largest = std::max(largest, std::abs(ours->GetComponent(k, c)));
    }
  }
  std::cout << "  largest tensor component " << largest << ", largest difference " << worst << "\n";
  QVERIFY(largest > 0.1);
  QVERIFY2(worst <= 1e-12, qPrintable(QString("tensors differ by %1").arg(worst)));
}

int main(int argc, char** argv)
{
  return tfddesigner::RunWindowTests<TestSurfaceMode>(argc, argv);
}

#include "TestSurfaceMode.moc"
