// StrokesView: the strokes mode's view of tfd-designer. It draws what `tfd strokes --render`
// draws, through the same functions (Applications/tfd/Picture.h): the combined field as the IBFV
// texture over the image (the image alone until there is a field), the region boundaries, the
// strokes, the splines by type (dual cyan, single orange, separatrix magenta) and the degenerate
// points. A left drag draws a stroke; a click near a spline picks the side of it that was
// clicked. Like DesignView it never changes the document: it reports gestures, in the pixel
// frame of the strokes file (x right, y down), which the main window performs as actions.
#ifndef tfd_designer_StrokesView_h
#define tfd_designer_StrokesView_h

#include "FieldWorker.h"

#include "vtkNew.h"

#include <QTimer>
#include <QVTKOpenGLNativeWidget.h>

#include <array>
#include <string>
#include <vector>

class tfdIBFVMapper;
class vtkActor;
class vtkImageActor;
class vtkRenderer;

namespace tfddesigner
{

class Session;

class StrokesView : public QVTKOpenGLNativeWidget
{
  Q_OBJECT
public:
  explicit StrokesView(Session* session, QWidget* parent = nullptr);
  ~StrokesView() override;

  /// Shows a computed strokes scene (its field, segmentation and points).
  void ShowResult(const FieldResult& result);
  /// Redraws the image and the strokes from the session's scene.
  void ShowScene();

  /// The texture's animation (on by default) and the frames run before a field is first shown.
  void SetAnimate(bool animate);
  void SetWarmUpFrames(int frames);

  /// Pixel-frame coordinates of a point in the widget (logical pixels, origin top left), and back.
  std::array<double, 2> ToPixel(const QPointF& widgetPoint) const;
  QPointF ToWidget(const std::array<double, 2>& pixel) const;

  /// The spline shown nearest a widget position, within 8 pixels of the view: its RegionId and
  /// SplineId, and the side the position lies on ("inward" inside that region, else
  /// "outward"). False when there is none.
  struct SplineSide
  {
    int region = 0;
    int spline = -1;
    std::string side;
    bool continuous = false; ///< that side's continuity as shown
  };
  bool SplineAt(const QPointF& widgetPoint, SplineSide& found) const;

  const FieldResult& GetShownResult() const { return this->Shown; }
  long long GetShownGeneration() const { return this->ShownGeneration; }

signals:
  /// A finished drag: the stroke's points in the pixel frame, in drawing order.
  void StrokeDrawn(const std::vector<std::array<double, 2>>& points);
  /// A click near a spline: flip that side.
  void SplineClicked(const tfddesigner::StrokesView::SplineSide& side);
  /// A click away from every spline.
  void ClickedAway();

protected:
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void resizeEvent(QResizeEvent* event) override;

private:
  // ToPixel kept within the image (its half-pixel border), where a stroke may go.
  std::array<double, 2> OnImage(const QPointF& widgetPoint) const;
  void FitCamera();
  void ShowOverlays();
  void Render();

  Session* Owner;
  vtkNew<vtkRenderer> Layer;
  vtkNew<vtkRenderer> OverlayLayer;
  vtkNew<vtkImageActor> Image;
  vtkNew<tfdIBFVMapper> Mapper;
  vtkNew<vtkActor> Texture;
  std::string ImagePath; // the image shown
  int Size[2] = { 0, 0 }; // its pixels
  FieldResult Shown;
  long long ShownGeneration = 0;
  QTimer Animation;
  // A stroke being drawn (pixel frame) and where the press was (widget).
  std::vector<std::array<double, 2>> Drawing;
  QPointF PressedAt;
  bool Pressed = false;
};

} // namespace tfddesigner

Q_DECLARE_METATYPE(tfddesigner::StrokesView::SplineSide)

#endif
