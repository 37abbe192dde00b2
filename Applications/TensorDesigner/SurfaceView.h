// SurfaceView: tfd-designer's view of a surface design (docs/designer.md, "Surfaces"). It draws
// what `tfd render FIELD.vtp` draws of a surface field, through the same functions
// (Applications/tfd/Picture.h): the mesh shaded and multiplied by the IBFV texture of the field
// in screen space (tfdIBFVMapper), the degenerate points and separatrices on the surface, and the
// elements' handles as balls at their centres. The mouse turns and zooms the camera (VTK's
// trackball) where no handle is hit; a handle dragged follows the surface point under the cursor
// (vtkCellPicker), a right or shift drag turns it, and a click on the surface is where a new
// element goes. Like DesignView it never changes the design: it reports gestures, which the main
// window performs as actions.
#ifndef tfd_designer_SurfaceView_h
#define tfd_designer_SurfaceView_h

#include "FieldWorker.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <QPointF>
#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <array>

class tfdIBFVMapper;
class vtkActor;
class vtkCellPicker;
class vtkRenderer;

namespace tfddesigner
{

class Session;

class SurfaceView : public QVTKOpenGLNativeWidget
{
  Q_OBJECT
public:
  explicit SurfaceView(Session* session, QWidget* parent = nullptr);
  ~SurfaceView() override;

  /// Shows a computed surface field and its topology; a new mesh fits the camera to it.
  void ShowResult(const FieldResult& result);
  /// Redraws the handles from the session's shown design.
  void ShowDesign();

  void SetSelected(int element);
  int GetSelected() const { return this->Selected; }
  void SetAnimate(bool animate);
  /// Texture frames run before a new field is first shown (default 12).
  void SetWarmUpFrames(int frames);

  /// The surface point under a widget position (logical pixels, origin top left): false where
  /// the shown surface is not there.
  bool PickSurface(const QPointF& widgetPoint, std::array<double, 3>& at);
  /// Where a world point is drawn in the widget (logical pixels, origin top left).
  QPointF ToWidget(const std::array<double, 3>& world) const;
  /// The handles' size: 4% of the shown surface's bounding box diagonal.
  double HandleSize() const;

  vtkRenderer* GetRenderer() const { return this->Renderer; }
  const FieldResult& GetShownResult() const { return this->Shown; }
  long long GetShownGeneration() const { return this->ShownGeneration; }

signals:
  void ElementPicked(int element);
  /// A click on the surface away from the handles, at that surface point.
  void ClickedAt(double x, double y, double z);
  /// A finished drag of a handle: move element to that surface point.
  void MoveRequested(int element, double x, double y, double z);
  /// A finished turning drag (right button, or shift and left), and R / shift-R: turn element.
  void RotateRequested(int element, double radians);
  /// Keys on the selection: Delete removes, +/- scale.
  void RemoveRequested(int element);
  void ScaleRequested(int element, double factor);

protected:
  bool event(QEvent* event) override;

private:
  // Mouse events this view handles itself (true) rather than the camera.
  bool Mouse(QMouseEvent* event);
  bool Key(QKeyEvent* event);
  // The handle drawn within GrabPixels of point and not hidden behind the surface (-1: none).
  int HandleAt(const QPointF& point);
  bool IsHidden(const std::array<double, 3>& world);
  double ScreenAngle(const QPointF& point, const std::array<double, 3>& centre) const;
  void Render();

  Session* Owner;
  vtkNew<vtkRenderer> Renderer;
  vtkNew<tfdIBFVMapper> Mapper;
  vtkNew<vtkCellPicker> Picker;
  vtkSmartPointer<vtkActor> Surface;
  std::vector<vtkSmartPointer<vtkActor>> HandleActors;
  FieldResult Shown;
  long long ShownGeneration = 0;
  std::string ShownMesh; // the mesh the camera was fit to
  int Selected = -1;
  int WarmUpFrames = 12;
  QTimer Animation;

  // A drag of a handle in progress, or a press that may be a click on the surface.
  int Dragged = -1;
  bool Turning = false;
  bool Moved = false;
  double GrabAngle = 0.0;
  double StartRotation = 0.0;
  bool Pressed = false;
  QPointF PressedAt;
};

} // namespace tfddesigner

#endif
