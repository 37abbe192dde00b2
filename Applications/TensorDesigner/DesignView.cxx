#include "DesignView.h"

#include "Picture.h"
#include "Session.h"

#include "tfdIBFVMapper.h"
#include "tfdTensorArrays.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkGlyph3D.h"
#include "vtkGlyphSource2D.h"
#include "vtkPointData.h"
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

  // A short warm-up: while a handle is dragged, every new field restarts the texture.
  this->Mapper->SetWarmUpFrames(12);
  this->Texture->SetMapper(this->Mapper);
  this->Texture->GetProperty()->LightingOff();
  this->Texture->GetProperty()->SetColor(1.0, 1.0, 1.0);
  this->Texture->VisibilityOff();
  this->FieldLayer->AddActor(this->Texture);

  this->setFocusPolicy(Qt::StrongFocus);
  this->setMinimumSize(320, 240);
  this->Animation.setInterval(33);
  connect(&this->Animation, &QTimer::timeout, this, [this]() {
    if (this->Texture->GetVisibility() && this->isVisible())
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

void DesignView::mousePressEvent(QMouseEvent* event)
{
  this->setFocus();
  const int hit = this->HandleAt(event->localPos());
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

void DesignView::mouseReleaseEvent(QMouseEvent*)
{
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
  this->Render();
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
  const int pw = std::clamp(this->width(), 64, 768), ph = std::clamp(this->height(), 64, 768);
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
  this->Mapper->SetWarmUpFrames(frames);
}

void DesignView::SetAnimate(bool animate)
{
  this->Mapper->SetAnimate(animate);
  // A still texture needs no frames of its own: the view draws when something changes.
  animate ? this->Animation.start() : this->Animation.stop();
}

} // namespace tfddesigner
