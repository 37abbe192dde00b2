// DesignView: the planar view of tfd-designer. It draws what `tfd render` draws, through the
// same functions (Applications/tfd/Picture.h): the field as the animated IBFV texture
// (tfdIBFVMapper), the degenerate points coloured by type (designed ones, those with an
// ElementId, ringed) and the separatrices, and the design's element handles on top; and it turns
// mouse drags on the handles into moves and rotations. The view never changes the design itself:
// it reports gestures, which the main window performs as actions.
#ifndef tfd_designer_DesignView_h
#define tfd_designer_DesignView_h

#include "FieldWorker.h"

#include "vtkNew.h"
#include "vtkSmartPointer.h"

#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <array>
#include <vector>

class tfdIBFVMapper;
class vtkActor;
class vtkRenderer;

namespace tfddesigner
{

class Session;

class DesignView : public QVTKOpenGLNativeWidget
{
  Q_OBJECT
public:
  explicit DesignView(Session* session, QWidget* parent = nullptr);
  ~DesignView() override;

  /// Shows a computed field and its topology (the handles follow the session's design).
  void ShowResult(const FieldResult& result);
  /// Redraws the handles from the session's shown design.
  void ShowDesign();

  void SetSelected(int element);
  int GetSelected() const { return this->Selected; }

  /// What is drawn (each on by default; minor field off).
  void SetMinorField(bool minor);
  void SetColorByAnisotropy(bool color);
  void SetShowTopology(bool show);
  void SetShowHandles(bool show);
  void SetAnimate(bool animate);
  /// Texture frames run before the first field is shown (and before each field while the
  /// animation is off). Default 12; a still picture wants more (tfdIBFVMapper's 50).
  void SetWarmUpFrames(int frames);

  /// World coordinates of a point in the widget (logical pixels, origin top left), and back.
  std::array<double, 2> ToWorld(const QPointF& widgetPoint) const;
  QPointF ToWidget(const std::array<double, 2>& world) const;

  /// The handles' size in world units: 5% of the domain's width, as tfd render draws them.
  double HandleSize() const;

  vtkRenderer* GetFieldRenderer() const { return this->FieldLayer; }
  /// The field, points and separatrices shown.
  const FieldResult& GetShownResult() const { return this->Shown; }

  /// Editing by picking. A click on a degenerate point (ctrl-click where a handle covers it)
  /// picks it: the two last picked points are kept, ringed, for a cancel; a drag of one asks to
  /// move it. The polygon tool takes clicks as corners until a double click or Enter closes it
  /// (Escape drops it).
  using Polygon = std::vector<std::array<double, 2>>;
  const Polygon& GetPickedPoints() const { return this->Picked; }
  void ClearPickedPoints();
  void BeginPolygon();
  bool IsDrawingPolygon() const { return this->Drawing; }
  /// The degenerate point shown nearest a widget position, within 8 pixels (-1: none).
  int DegeneratePointAt(const QPointF& widgetPoint) const;

  /// Frames drawn so far.
  long long GetFrameCount() const { return this->Frames; }
  /// The generation of the field shown (0: none yet).
  long long GetShownGeneration() const { return this->ShownGeneration; }

signals:
  void ElementPicked(int element);
  /// A finished drag of a handle: move element to `to`.
  void MoveRequested(int element, double x, double y);
  /// A finished rotating drag (right button, or shift and left): turn element by radians.
  void RotateRequested(int element, double radians);
  /// A click away from the handles (where a chosen element type is placed).
  void ClickedAt(double x, double y);
  /// Keys on the selection: Delete removes, R turns, +/- scale.
  void RemoveRequested(int element);
  void ScaleRequested(int element, double factor);
  void FrameDrawn();
  /// The picked degenerate points changed (how many there are now, 0 to 2).
  void PointsPicked(int count);
  /// A finished drag of a degenerate point: from its position to `to`.
  void MovePointRequested(double fromX, double fromY, double toX, double toY);
  /// The polygon tool's polygon, closed (its corners in world coordinates).
  void PolygonDrawn(const tfddesigner::DesignView::Polygon& corners);

protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseDoubleClickEvent(QMouseEvent* event) override;
  void keyPressEvent(QKeyEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

private:
  int HandleAt(const QPointF& point) const;
  void FitCamera();
  void FinishPolygon();
  void Render();

  Session* Owner;
  vtkNew<vtkRenderer> FieldLayer;
  vtkNew<vtkRenderer> TopologyLayer;
  vtkNew<vtkRenderer> HandleLayer;
  vtkNew<tfdIBFVMapper> Mapper;
  vtkNew<vtkActor> Texture;
  FieldResult Shown;
  long long ShownGeneration = 0;
  int Selected = -1;
  bool MinorField = false;
  bool Color = true;
  bool Topology = true;
  bool Handles = true;
  int WarmUpFrames = 12;
  QTimer Animation;
  long long Frames = 0;

  // A drag in progress: the element, how (move or turn), where it started.
  int Dragged = -1;
  bool Turning = false;
  bool Moved = false;
  std::array<double, 2> GrabOffset{};
  double GrabAngle = 0.0;
  double StartRotation = 0.0;
  std::array<double, 2> Bounds{}; // the domain the camera was fit to (width, height)

  // Editing by picking: the picked points, a point being dragged (from, to), the polygon drawn.
  Polygon Picked;
  bool DraggingPoint = false;
  bool PointMoved = false;
  std::array<double, 2> PointFrom{}, PointTo{};
  QPointF PointGrab;
  bool Drawing = false;
  Polygon Corners;
};

} // namespace tfddesigner

#endif
