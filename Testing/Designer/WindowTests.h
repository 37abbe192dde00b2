// What the window tests of tfd-designer share: waiting for the field of the newest design to be
// drawn, and running a QTest object only where the display can draw the IBFV texture (exit
// status 125, skipped, otherwise).
#ifndef tfd_designer_WindowTests_h
#define tfd_designer_WindowTests_h

#include "DesignView.h"
#include "MainWindow.h"

#include "tfdIBFVMapper.h"

#include "vtkGenericOpenGLRenderWindow.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSurfaceFormat>
#include <QtTest>

#include <QVTKOpenGLNativeWidget.h>

#include <iostream>

namespace tfddesigner
{

/// Runs the event loop until the window shows the field of the newest design (false after ms).
inline bool WaitUntilDrawn(MainWindow& w, int ms = 20000)
{
  QElapsedTimer clock;
  clock.start();
  while (clock.elapsed() < ms)
  {
    QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    if (w.IsUpToDate() && w.GetShownGeneration() > 0)
    {
      return true;
    }
  }
  return false;
}

/// main() of a window test: the QTest object Tests run under a QApplication, or 125.
template <typename Tests>
int RunWindowTests(int argc, char** argv)
{
  QSurfaceFormat::setDefaultFormat(QVTKOpenGLNativeWidget::defaultFormat());
  QApplication app(argc, argv);
  {
    // Can this display draw the IBFV texture at all?
    MainWindow probe;
    probe.SetAskBeforeClosing(false);
    probe.show();
    if (!QTest::qWaitForWindowExposed(&probe))
    {
      std::cout << "no window could be shown: skipped\n";
      return 125;
    }
    probe.GetView()->renderWindow()->Render();
    if (!tfdIBFVMapper::IsSupported(probe.GetView()->renderWindow()))
    {
      std::cout << "this OpenGL context cannot draw the IBFV texture: skipped\n";
      return 125;
    }
  }
  Tests tests;
  return QTest::qExec(&tests, argc, argv);
}

} // namespace tfddesigner

#endif
