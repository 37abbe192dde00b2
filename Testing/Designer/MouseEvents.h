// What the tests and the benchmark of tfd-designer's window send it: real Qt mouse events, with
// the buttons held, delivered as the window system would (QTest::mouseMove carries no buttons).
#ifndef tfd_designer_MouseEvents_h
#define tfd_designer_MouseEvents_h

#include <QApplication>
#include <QMouseEvent>

namespace tfddesigner
{

inline void SendMouse(QWidget* to, QEvent::Type type, QPointF at, Qt::MouseButton button,
  Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier)
{
  QMouseEvent e(type, at, to->mapToGlobal(at.toPoint()), button, buttons, modifiers);
  QApplication::sendEvent(to, &e);
}

} // namespace tfddesigner

#endif
