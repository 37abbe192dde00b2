#include "DesignView.h"

#include "Picture.h"
#include "Session.h"

#include "tfdIBFVMapper.h"
#include "tfdTensorArrays.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkGlyph3D.h"
#include "vtkGlyphSource2D.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "vtkThreshold.h"
#include "QVTKInteractor.h"

#include <QKeyEvent>
#include <QMouseEvent>

#include <algorithm>
#include <cmath>

namespace tfddesigner
{

namespace
{
// Degenerate points that are an element's own (ElementId >= 0) get a black ring; induced ones
// have none.
vtkSmartPointer<vtkActor> DesignedRings(vtkPolyData* points, double size)
{
  vtkDataArray* ids = points ? points->GetPointData()->GetArray(tfd::arrays::ElementId) : nullptr;
  if (!ids)
  {
    return nullptr;
  }
  vtkNew<vtkThreshold> designed;
  designed->SetInputData(points);
  designed->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, tfd::arrays::ElementId);
  designed->SetLowerThreshold(-0.5);
  designed->SetUpperThreshold(1e9);
  vtkNew<vtkGlyphSource2D> ring;
  ring->SetGlyphTypeToCircle();
  ring->FilledOff();
  ring->SetResolution(24);
  vtkNew<vtkGlyph3D> rings;
  rings->SetInputConnection(designed->GetOutputPort());
  rings->SetSourceConnection(ring->GetOutputPort());
  rings->SetScaleModeToDataScalingOff();
  rings->SetScaleFactor(0.95 * size);
  rings->OrientOff();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(rings->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(0.0, 0.0, 0.0);
  actor->GetProperty()->SetLineWidth(2.0);
  actor->SetPosition(0.0, 0.0, 0.06 * size);
  return actor;
}

// The selected element: its handle again, larger and black, behind the coloured one.
std::vector<vtkSmartPointer<vtkActor>> SelectionFrame(const tfd::DesignElement& e, double size)
{
  tfd::Design alone;
  alone.elements = { e };
  std::vector<vtkSmartPointer<vtkActor>> frame = tfdcli::ElementHandles(alone, 1.8 * size);
  for (const auto& actor : frame)
  {
    actor->GetProperty()->SetColor(0.0, 0.0, 0.0);
    actor->GetProperty()->SetLineWidth(2.0);
  }
  return frame;
}

// The editing overlay in world coordinates: a polyline through corners and rings around marks,
// in one colour, above the topology.
vtkSmartPointer<vtkActor> EditOverlay(const DesignView::Polygon& corners,
  const DesignView::Polygon& marks, double size, const double colour[3])
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  const double z = 0.1 * size;
  for (const auto& c : corners)
  {
    points->InsertNextPoint(c[0], c[1], z);
  }
  if (corners.size() >= 2)
  {
    lines->InsertNextCell(static_cast<int>(corners.size()));
    for (std::size_t k = 0; k < corners.size(); ++k)
    {
      lines->InsertCellPoint(static_cast<vtkIdType>(k));
    }
  }
  const int segments = 24;
  for (const auto& m : marks)
  {
    const vtkIdType first = points->GetNumberOfPoints();
    for (int k = 0; k < segments; ++k)
    {
      const double a = 2.0 * 3.14159265358979323846 * k / segments;
      points->InsertNextPoint(m[0] + 0.6 * size * std::cos(a), m[1] + 0.6 * size * std::sin(a), z);
    }
    lines->InsertNextCell(segments + 1);
    for (int k = 0; k <= segments; ++k)
    {
      lines->InsertCellPoint(first + k % segments);
    }
  }
  vtkNew<vtkPolyData> overlay;
  overlay->SetPoints(points);
  overlay->SetLines(lines);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(overlay);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(colour[0], colour[1], colour[2]);
  actor->GetProperty()->SetLineWidth(3.0);
  return actor;
}
} // namespace

DesignView::DesignView(Session* session, QWidget* parent)
  : QVTKOpenGLNativeWidget(parent)
  , Owner(session)
{
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  window->SetMultiSamples(0);
  this->setRenderWindow(window);
  window->SetNumberOfLayers(3);
  this->FieldLayer->SetBackground(1.0, 1.0, 1.0);
  this->TopologyLayer->SetLayer(1);
  this->HandleLayer->SetLayer(2);
  for (vtkRenderer* r :
    { this->FieldLayer.Get(), this->TopologyLayer.Get(), this->HandleLayer.Get() })
  {
    window->AddRenderer(r);
  }
  this->TopologyLayer->SetActiveCamera(this->FieldLayer->GetActiveCamera());
  this->HandleLayer->SetActiveCamera(this->FieldLayer->GetActiveCamera());
  this->FieldLayer->GetActiveCamera()->ParallelProjectionOn();
  // The view's own gestures only: no camera interaction from VTK's default style.
  this->interactor()->SetInteractorStyle(nullptr);

  // The warm-up runs once, for the first field: later fields carry the animated texture on.
  this->Mapper->SetWarmUpFrames(this->WarmUpFrames);
  this->Texture->SetMapper(this->Mapper);
  this->Texture->GetProperty()->LightingOff();
  this->Texture->GetProperty()->SetColor(1.0, 1.0, 1.0);
  this->Texture->VisibilityOff();
  this->FieldLayer->AddActor(this->Texture);

  this->setFocusPolicy(Qt::StrongFocus);
  this->setMinimumSize(320, 240);
  this->Animation.setInterval(33);
  connect(&this->Animation, &QTimer::timeout, this, [this]() {
    // While a drag is previewed, the view draws when a new field arrives, not on the timer.
    if (this->Texture->GetVisibility() && this->isVisible() && !this->Owner->IsPreviewing())
    {
      this->Render();
    }
  });
  this->Animation.start();
  this->FitCamera();
  connect(session, &Session::DesignChanged, this, &DesignView::ShowDesign);
}

DesignView::~DesignView() = default;

void DesignView::Render()
{
  this->renderWindow()->Render();
  ++this->Frames;
  emit this->FrameDrawn();
}

double DesignView::HandleSize() const
{
  const auto& b = this->Owner->GetShownDesign().domain.bounds;
  return 0.05 * (b[1] - b[0]);
}

void DesignView::FitCamera()
{
  const auto& b = this->Owner->GetShownDesign().domain.bounds;
  const double width = std::max(b[1] - b[0], 1e-12);
  const double height = std::max(b[3] - b[2], 1e-12);
  const double pw = std::max(1, this->width()), ph = std::max(1, this->height());
  vtkCamera* camera = this->FieldLayer->GetActiveCamera();
  camera->SetFocalPoint(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.0);
  camera->SetPosition(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 10.0 * width);
  camera->SetViewUp(0.0, 1.0, 0.0);
  // The whole domain in view, with a margin, whatever the widget's aspect ratio.
  camera->SetParallelScale(0.52 * std::max(height, width * ph / pw));
  camera->SetClippingRange(width, 20.0 * width);
  this->Bounds = { width, height };
}

void DesignView::resizeEvent(QResizeEvent* event)
{
  QVTKOpenGLNativeWidget::resizeEvent(event);
  this->FitCamera();
}

std::array<double, 2> DesignView::ToWorld(const QPointF& p) const
{
  // A parallel camera looking down z with y up: the view's centre is the focal point, and the
  // height of the widget spans twice the parallel scale.
  vtkCamera* camera = this->FieldLayer->GetActiveCamera();
  const double* f = camera->GetFocalPoint();
  const double perPixel = 2.0 * camera->GetParallelScale() / std::max(1, this->height());
  return { f[0] + (p.x() - 0.5 * this->width()) * perPixel,
    f[1] - (p.y() - 0.5 * this->height()) * perPixel };
}

QPointF DesignView::ToWidget(const std::array<double, 2>& w) const
{
  vtkCamera* camera = this->FieldLayer->GetActiveCamera();
  const double* f = camera->GetFocalPoint();
  const double perPixel = 2.0 * camera->GetParallelScale() / std::max(1, this->height());
  return { 0.5 * this->width() + (w[0] - f[0]) / perPixel,
    0.5 * this->height() - (w[1] - f[1]) / perPixel };
}

int DesignView::HandleAt(const QPointF& point) const
{
  const tfd::Design& design = this->Owner->GetShownDesign();
  const std::array<double, 2> at = this->ToWorld(point);
  const double reach = 0.6 * this->HandleSize();
  int best = -1;
  double bestDistance = reach;
  for (std::size_t i = 0; i < design.elements.size(); ++i)
  {
    const auto& c = design.elements[i].center;
    const double d = std::hypot(c[0] - at[0], c[1] - at[1]);
    if (d <= bestDistance)
    {
      best = static_cast<int>(i);
      bestDistance = d;
    }
  }
  return best;
}

int DesignView::DegeneratePointAt(const QPointF& point) const
{
  vtkPolyData* points = this->Shown.points;
  if (!points)
  {
    return -1;
  }
  int best = -1;
  double bestDistance = 8.0; // pixels
  for (vtkIdType k = 0; k < points->GetNumberOfPoints(); ++k)
  {
    double p[3];
    points->GetPoint(k, p);
    const QPointF at = this->ToWidget({ p[0], p[1] });
    const double d = std::hypot(at.x() - point.x(), at.y() - point.y());
    if (d <= bestDistance)
    {
      best = static_cast<int>(k);
      bestDistance = d;
    }
  }
  return best;
}

void DesignView::ClearPickedPoints()
{
  if (!this->Picked.empty())
  {
    this->Picked.clear();
    emit this->PointsPicked(0);
    this->ShowDesign();
  }
}

void DesignView::BeginPolygon()
{
  this->Drawing = true;
  this->Corners.clear();
  this->ShowDesign();
}

void DesignView::FinishPolygon()
{
  if (!this->Drawing)
  {
    return;
  }
  Polygon corners = std::move(this->Corners);
  this->Drawing = false;
  this->Corners.clear();
  this->ShowDesign();
  emit this->PolygonDrawn(corners);
}

void DesignView::mouseDoubleClickEvent(QMouseEvent* event)
{
  if (this->Drawing && event->button() == Qt::LeftButton)
  {
    this->FinishPolygon();
    return;
  }
  this->mousePressEvent(event);
}

void DesignView::mousePressEvent(QMouseEvent* event)
{
  this->setFocus();
  if (this->Drawing)
  {
    if (event->button() == Qt::LeftButton)
    {
      this->Corners.push_back(this->ToWorld(event->localPos()));
      this->ShowDesign();
    }
    else
    {
      this->FinishPolygon();
    }
    return;
  }
  // A degenerate point: under a handle only with ctrl (the handle comes first otherwise).
  const bool pointFirst = event->modifiers() & Qt::ControlModifier;
  const int point =
    event->button() == Qt::LeftButton ? this->DegeneratePointAt(event->localPos()) : -1;
  const int hit = pointFirst && point >= 0 ? -1 : this->HandleAt(event->localPos());
  if (hit < 0 && point >= 0)
  {
    double p[3];
    this->Shown.points->GetPoint(point, p);
    this->DraggingPoint = true;
    this->PointMoved = false;
    this->PointFrom = this->PointTo = { p[0], p[1] };
    this->PointGrab = event->localPos();
    return;
  }
  if (hit < 0)
  {
    if (event->button() == Qt::LeftButton)
    {
      const auto w = this->ToWorld(event->localPos());
      emit this->ClickedAt(w[0], w[1]);
    }
    return;
  }
  this->SetSelected(hit);
  emit this->ElementPicked(hit);
  const tfd::DesignElement& e = this->Owner->GetShownDesign().elements[hit];
  const auto w = this->ToWorld(event->localPos());
  this->Dragged = hit;
  this->Moved = false;
  this->Turning = event->button() == Qt::RightButton ||
    (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
  this->GrabOffset = { e.center[0] - w[0], e.center[1] - w[1] };
  this->GrabAngle = std::atan2(w[1] - e.center[1], w[0] - e.center[0]);
  this->StartRotation = e.rotation;
}

void DesignView::mouseMoveEvent(QMouseEvent* event)
{
  if (this->DraggingPoint && (event->buttons() & Qt::LeftButton))
  {
    const QPointF d = event->localPos() - this->PointGrab;
    this->PointMoved = this->PointMoved || std::hypot(d.x(), d.y()) > 3.0;
    const auto w = this->ToWorld(event->localPos());
    const auto g = this->ToWorld(this->PointGrab);
    this->PointTo = { this->PointFrom[0] + w[0] - g[0], this->PointFrom[1] + w[1] - g[1] };
    this->ShowDesign();
    return;
  }
  if (this->Dragged < 0 || !(event->buttons() & (Qt::LeftButton | Qt::RightButton)))
  {
    return;
  }
  tfd::Design design = this->Owner->GetDesign();
  if (this->Dragged >= static_cast<int>(design.elements.size()))
  {
    this->Dragged = -1;
    return;
  }
  tfd::DesignElement& e = design.elements[this->Dragged];
  const auto w = this->ToWorld(event->localPos());
  if (this->Turning)
  {
    e.rotation =
      this->StartRotation + std::atan2(w[1] - e.center[1], w[0] - e.center[0]) - this->GrabAngle;
  }
  else
  {
    e.center = { w[0] + this->GrabOffset[0], w[1] + this->GrabOffset[1] };
  }
  this->Moved = true;
  this->Owner->Preview(design); // the field follows live; the action comes at the release
}

void DesignView::mouseReleaseEvent(QMouseEvent* event)
{
  if (this->DraggingPoint)
  {
    this->DraggingPoint = false;
    if (this->PointMoved)
    {
      this->ShowDesign();
      emit this->MovePointRequested(
        this->PointFrom[0], this->PointFrom[1], this->PointTo[0], this->PointTo[1]);
      return;
    }
    // A click: pick the point, or unpick it if it was picked; the last two are kept.
    const auto same = std::find(this->Picked.begin(), this->Picked.end(), this->PointFrom);
    if (same != this->Picked.end())
    {
      this->Picked.erase(same);
    }
    else
    {
      this->Picked.push_back(this->PointFrom);
      if (this->Picked.size() > 2)
      {
        this->Picked.erase(this->Picked.begin());
      }
    }
    emit this->PointsPicked(static_cast<int>(this->Picked.size()));
    this->ShowDesign();
    return;
  }
  (void)event;
  const int element = this->Dragged;
  this->Dragged = -1;
  if (element < 0 || !this->Moved)
  {
    return;
  }
  const tfd::Design& shown = this->Owner->GetShownDesign();
  if (element >= static_cast<int>(shown.elements.size()))
  {
    return;
  }
  const tfd::DesignElement& e = shown.elements[element];
  if (this->Turning)
  {
    emit this->RotateRequested(element, e.rotation - this->StartRotation);
  }
  else
  {
    emit this->MoveRequested(element, e.center[0], e.center[1]);
  }
}

void DesignView::keyPressEvent(QKeyEvent* event)
{
  if (event->key() == Qt::Key_Escape)
  {
    this->Drawing = false;
    this->Corners.clear();
    this->ClearPickedPoints();
    this->ShowDesign();
    return;
  }
  if (this->Drawing && (event->key() == Qt::Key_Return || event->key() == Qt::Key_Enter))
  {
    this->FinishPolygon();
    return;
  }
  const int n = static_cast<int>(this->Owner->GetDesign().elements.size());
  if (this->Selected < 0 || this->Selected >= n)
  {
    QVTKOpenGLNativeWidget::keyPressEvent(event);
    return;
  }
  switch (event->key())
  {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
      emit this->RemoveRequested(this->Selected);
      break;
    case Qt::Key_R:
      emit this->RotateRequested(this->Selected,
        (event->modifiers() & Qt::ShiftModifier ? -1.0 : 1.0) * 3.14159265358979323846 / 12.0);
      break;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      emit this->ScaleRequested(this->Selected, 1.25);
      break;
    case Qt::Key_Minus:
      emit this->ScaleRequested(this->Selected, 0.8);
      break;
    default:
      QVTKOpenGLNativeWidget::keyPressEvent(event);
  }
}

void DesignView::SetSelected(int element)
{
  this->Selected = element;
  this->ShowDesign();
}

void DesignView::ShowDesign()
{
  const tfd::Design& design = this->Owner->GetShownDesign();
  const auto& b = design.domain.bounds;
  if (b[1] - b[0] != this->Bounds[0] || b[3] - b[2] != this->Bounds[1])
  {
    this->FitCamera();
  }
  this->HandleLayer->RemoveAllViewProps();
  if (this->Handles)
  {
    const double size = this->HandleSize();
    for (const auto& actor : tfdcli::ElementHandles(design, size))
    {
      this->HandleLayer->AddActor(actor);
    }
    if (this->Selected >= 0 && this->Selected < static_cast<int>(design.elements.size()))
    {
      for (const auto& actor : SelectionFrame(design.elements[this->Selected], size))
      {
        this->HandleLayer->AddActor(actor);
      }
    }
  }
  // Editing: the picked points and a dragged point's way (orange), the polygon drawn (magenta).
  const double orange[3] = { 1.0, 0.5, 0.0 }, magenta[3] = { 0.85, 0.0, 0.85 };
  if (!this->Picked.empty() || this->DraggingPoint)
  {
    Polygon way, marks = this->Picked;
    if (this->DraggingPoint && this->PointMoved)
    {
      way = { this->PointFrom, this->PointTo };
      marks.push_back(this->PointTo);
    }
    this->HandleLayer->AddActor(EditOverlay(way, marks, this->HandleSize(), orange));
  }
  if (this->Drawing && !this->Corners.empty())
  {
    this->HandleLayer->AddActor(
      EditOverlay(this->Corners, { this->Corners.front() }, 0.3 * this->HandleSize(), magenta));
  }
  // While a drag is previewed, the handles are drawn with the field of the move, which follows.
  if (!this->Owner->IsPreviewing())
  {
    this->Render();
  }
}

void DesignView::ShowResult(const FieldResult& result)
{
  this->Shown = result;
  this->ShownGeneration = result.generation;
  if (!result.field)
  {
    this->Render();
    return;
  }
  const double size = this->HandleSize();
  // While a drag is previewed, half the texels (the texture's set-up samples the field at every
  // texel, on this thread); the same size for every field of the drag, so that the animated
  // texture goes on from what it shows and only a new field's steps are uploaded. The release
  // draws it in full.
  const int texel = this->Owner->IsPreviewing() ? 2 : 1;
  const int pw = std::clamp(this->width(), 64, 768) / texel;
  const int ph = std::clamp(this->height(), 64, 768) / texel;
  tfdcli::TextureOptions options;
  options.minorField = this->MinorField;
  options.color = this->Color;
  tfdcli::SetUpIBFVMapper(this->Mapper, result.field, result.surface, pw, ph, options);
  this->Texture->VisibilityOn();
  this->TopologyLayer->RemoveAllViewProps();
  if (this->Topology)
  {
    tfdcli::AddTopology(
      this->TopologyLayer, result.points, result.separatrices, size, this->height());
    if (auto rings = DesignedRings(result.points, size))
    {
      this->TopologyLayer->AddActor(rings);
    }
  }
  this->Render();
}

void DesignView::SetMinorField(bool minor)
{
  this->MinorField = minor;
  this->ShowResult(FieldResult(this->Shown));
}

void DesignView::SetColorByAnisotropy(bool color)
{
  this->Color = color;
  this->ShowResult(FieldResult(this->Shown));
}

void DesignView::SetShowTopology(bool show)
{
  this->Topology = show;
  this->ShowResult(FieldResult(this->Shown));
}

void DesignView::SetShowHandles(bool show)
{
  this->Handles = show;
  this->ShowDesign();
}

void DesignView::SetWarmUpFrames(int frames)
{
  this->WarmUpFrames = frames;
  this->Mapper->SetWarmUpFrames(frames);
}

void DesignView::SetAnimate(bool animate)
{
  this->Mapper->SetAnimate(animate);
  // A still texture needs no frames of its own: the view draws when something changes.
  animate ? this->Animation.start() : this->Animation.stop();
}

} // namespace tfddesigner
