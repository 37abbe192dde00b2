// What the tests of tfd-designer's window share: waiting for the newest field to be drawn, and
// skipping (ctest's return code 125) where the display cannot draw the IBFV texture.
#ifndef tfd_designer_WindowTests_h
#define tfd_designer_WindowTests_h

#include "DesignView.h"
#include "MainWindow.h"

#include "tfdIBFVMapper.h"

#include "vtkGenericOpenGLRenderWindow.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QtTest>

#include <iostream>

namespace tfddesigner
{

/// Runs the event loop until the window shows the field of the newest request, at most ms.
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

/// 0 where a window can be shown and its OpenGL context draws the IBFV texture; otherwise says
/// why and returns 125, the tests' skip code.
inline int SkipUnlessTheTextureDraws()
{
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
  return 0;
}

} // namespace tfddesigner

#endif
