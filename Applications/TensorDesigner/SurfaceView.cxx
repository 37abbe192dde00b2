#include "SurfaceView.h"

#include "Picture.h"
#include "Session.h"

#include "tfdIBFVMapper.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellPicker.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkInteractorStyleTrackballCamera.h"
#include "vtkPolyData.h"
#include "vtkRenderer.h"
#include "QVTKInteractor.h"

#include <QKeyEvent>
#include <QMouseEvent>

#include <cmath>

namespace tfddesigner
{

namespace
{
constexpr double Pi = 3.14159265358979323846;
// How near (pixels) a handle's centre a press grabs it, and how far a press may move and still
// be a click.
constexpr double GrabPixels = 12.0;
constexpr double ClickPixels = 3.0;
} // namespace

SurfaceView::SurfaceView(Session* session, QWidget* parent)
  : QVTKOpenGLNativeWidget(parent)
  , Owner(session)
{
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  window->SetMultiSamples(0);
  this->setRenderWindow(window);
  this->Renderer->SetBackground(1.0, 1.0, 1.0);
  window->AddRenderer(this->Renderer);
  vtkNew<vtkInteractorStyleTrackballCamera> trackball;
  this->interactor()->SetInteractorStyle(trackball);
  this->Mapper->SetWarmUpFrames(this->WarmUpFrames);
  // Only the surface is picked (the handles, points and lines are not in the list).
  this->Picker->PickFromListOn();
  this->Picker->SetTolerance(1e-6);

  this->setFocusPolicy(Qt::StrongFocus);
  this->setMinimumSize(320, 240);
  this->Animation.setInterval(33);
  connect(&this->Animation, &QTimer::timeout, this, [this]() {
    if (this->Surface && this->isVisible() && !this->Owner->IsPreviewing())
    {
      this->Render();
    }
  });
  this->Animation.start();
  connect(session, &Session::DesignChanged, this, &SurfaceView::ShowDesign);
}

SurfaceView::~SurfaceView() = default;

void SurfaceView::Render()
{
  this->renderWindow()->Render();
}

double SurfaceView::HandleSize() const
{
  if (!this->Shown.field)
  {
    return 0.04;
  }
  double b[6];
  this->Shown.field->GetBounds(b);
  return 0.04 * tfdcli::BoundsDiagonal(b);
}

bool SurfaceView::PickSurface(const QPointF& p, std::array<double, 3>& at)
{
  if (!this->Surface)
  {
    return false;
  }
  const double r = this->devicePixelRatioF();
  if (!this->Picker->Pick(p.x() * r, (this->height() - p.y()) * r, 0.0, this->Renderer) ||
    this->Picker->GetCellId() < 0)
  {
    return false;
  }
  this->Picker->GetPickPosition(at.data());
  return true;
}

QPointF SurfaceView::ToWidget(const std::array<double, 3>& w) const
{
  this->Renderer->SetWorldPoint(w[0], w[1], w[2], 1.0);
  this->Renderer->WorldToDisplay();
  const double* d = this->Renderer->GetDisplayPoint();
  const double r = this->devicePixelRatioF();
  return { d[0] / r, this->height() - d[1] / r };
}

bool SurfaceView::IsHidden(const std::array<double, 3>& p)
{
  // Behind the surface: the surface point drawn where p is lies nearer the eye by more than a
  // handle's size.
  std::array<double, 3> front;
  if (!this->PickSurface(this->ToWidget(p), front))
  {
    return false;
  }
  const double* eye = this->Renderer->GetActiveCamera()->GetPosition();
  auto distance = [eye](const std::array<double, 3>& q) {
    return std::hypot(q[0] - eye[0], q[1] - eye[1], q[2] - eye[2]);
  };
  return distance(front) < distance(p) - this->HandleSize();
}

int SurfaceView::HandleAt(const QPointF& point)
{
  const tfd::Design& design = this->Owner->GetShownDesign();
  int best = -1;
  double bestDistance = GrabPixels;
  for (std::size_t i = 0; i < design.elements.size(); ++i)
  {
    const QPointF at = this->ToWidget(design.elements[i].worldCenter);
    const double d = std::hypot(at.x() - point.x(), at.y() - point.y());
    if (d <= bestDistance && !this->IsHidden(design.elements[i].worldCenter))
    {
      best = static_cast<int>(i);
      bestDistance = d;
    }
  }
  return best;
}

double SurfaceView::ScreenAngle(const QPointF& p, const std::array<double, 3>& centre) const
{
  const QPointF c = this->ToWidget(centre);
  return std::atan2(c.y() - p.y(), p.x() - c.x()); // counterclockwise on the screen
}

bool SurfaceView::event(QEvent* event)
{
  switch (event->type())
  {
    case QEvent::MouseButtonPress:
    case QEvent::MouseButtonDblClick:
    case QEvent::MouseMove:
    case QEvent::MouseButtonRelease:
      if (this->Mouse(static_cast<QMouseEvent*>(event)))
      {
        return true;
      }
      break;
    case QEvent::KeyPress:
    case QEvent::KeyRelease:
      // Keys never reach VTK's interactor (its 'e' and 'q' would end the event loop).
      if (event->type() == QEvent::KeyPress && this->Key(static_cast<QKeyEvent*>(event)))
      {
        return true;
      }
      return QOpenGLWidget::event(event);
    default:
      break;
  }
  return QVTKOpenGLNativeWidget::event(event);
}

bool SurfaceView::Mouse(QMouseEvent* event)
{
  const QPointF p = event->localPos();
  if (event->type() == QEvent::MouseButtonPress || event->type() == QEvent::MouseButtonDblClick)
  {
    this->setFocus();
    const int hit = this->HandleAt(p);
    const bool left = event->button() == Qt::LeftButton;
    if (hit >= 0 && (left || event->button() == Qt::RightButton))
    {
      this->SetSelected(hit);
      emit this->ElementPicked(hit);
      const tfd::DesignElement& e = this->Owner->GetShownDesign().elements[hit];
      this->Dragged = hit;
      this->Moved = false;
      this->Turning = !left || (event->modifiers() & Qt::ShiftModifier);
      this->GrabAngle = this->ScreenAngle(p, e.worldCenter);
      this->StartRotation = e.rotation;
      return true;
    }
    this->Pressed = left;
    this->PressedAt = p;
    return false; // the camera's
  }
  if (event->type() == QEvent::MouseMove)
  {
    if (this->Dragged < 0)
    {
      return false;
    }
    tfd::Design design = this->Owner->GetDesign();
    if (this->Dragged >= static_cast<int>(design.elements.size()))
    {
      this->Dragged = -1;
      return true;
    }
    tfd::DesignElement& e = design.elements[this->Dragged];
    if (this->Turning)
    {
      e.rotation = this->StartRotation + this->ScreenAngle(p, e.worldCenter) - this->GrabAngle;
    }
    else if (!this->PickSurface(p, e.worldCenter))
    {
      return true; // off the surface: the handle stays where it was last on it
    }
    this->Moved = true;
    this->Owner->Preview(design); // the field follows live; the action comes at the release
    return true;
  }
  // Release.
  if (this->Dragged >= 0)
  {
    const int element = this->Dragged;
    this->Dragged = -1;
    const tfd::Design& shown = this->Owner->GetShownDesign();
    if (this->Moved && element < static_cast<int>(shown.elements.size()))
    {
      const tfd::DesignElement& e = shown.elements[element];
      if (this->Turning)
      {
        emit this->RotateRequested(element, e.rotation - this->StartRotation);
      }
      else
      {
        emit this->MoveRequested(element, e.worldCenter[0], e.worldCenter[1], e.worldCenter[2]);
      }
    }
    return true;
  }
  if (this->Pressed && event->button() == Qt::LeftButton)
  {
    this->Pressed = false;
    std::array<double, 3> at;
    if (std::hypot(p.x() - this->PressedAt.x(), p.y() - this->PressedAt.y()) <= ClickPixels &&
      this->PickSurface(p, at))
    {
      emit this->ClickedAt(at[0], at[1], at[2]);
    }
  }
  return false;
}

bool SurfaceView::Key(QKeyEvent* event)
{
  const int n = static_cast<int>(this->Owner->GetDesign().elements.size());
  if (this->Selected < 0 || this->Selected >= n)
  {
    return false;
  }
  switch (event->key())
  {
    case Qt::Key_Delete:
    case Qt::Key_Backspace:
      emit this->RemoveRequested(this->Selected);
      return true;
    case Qt::Key_R:
      emit this->RotateRequested(
        this->Selected, (event->modifiers() & Qt::ShiftModifier ? -1.0 : 1.0) * Pi / 12.0);
      return true;
    case Qt::Key_Plus:
    case Qt::Key_Equal:
      emit this->ScaleRequested(this->Selected, 1.25);
      return true;
    case Qt::Key_Minus:
      emit this->ScaleRequested(this->Selected, 0.8);
      return true;
    default:
      return false;
  }
}

void SurfaceView::SetSelected(int element)
{
  this->Selected = element;
  this->ShowDesign();
}

void SurfaceView::ShowDesign()
{
  for (const auto& actor : this->HandleActors)
  {
    this->Renderer->RemoveActor(actor);
  }
  this->HandleActors.clear();
  const tfd::Design& design = this->Owner->GetShownDesign();
  if (tfd::IsSurfaceDesign(design))
  {
    this->HandleActors =
      tfdcli::SurfaceElementHandles(design, this->HandleSize(), this->Selected);
  }
  for (const auto& actor : this->HandleActors)
  {
    this->Renderer->AddActor(actor);
  }
  if (this->isVisible())
  {
    this->Render();
  }
}

void SurfaceView::ShowResult(const FieldResult& result)
{
  this->Shown = result;
  this->ShownGeneration = result.generation;
  this->Renderer->RemoveAllViewProps();
  this->Picker->InitializePickList();
  this->Surface = nullptr;
  auto* field = vtkPolyData::SafeDownCast(result.field);
  if (field && tfd::IsSurfaceDesign(result.design))
  {
    // While a drag is previewed, a short warm-up: every move restarts the texture.
    this->Mapper->SetWarmUpFrames(this->Owner->IsPreviewing() ? 4 : this->WarmUpFrames);
    this->Surface = tfdcli::SurfaceFieldActor(this->Mapper, field, true);
    this->Renderer->AddActor(this->Surface);
    this->Picker->AddPickList(this->Surface);
    double b[6];
    field->GetBounds(b);
    tfdcli::AddSurfaceTopology(this->Renderer, result.points, result.separatrices,
      tfdcli::BoundsDiagonal(b), this->height());
    if (result.design.domain.surface != this->ShownMesh)
    {
      tfdcli::SetSurfaceCamera(this->Renderer, b, 0.0, 0.0);
      this->ShownMesh = result.design.domain.surface;
    }
  }
  this->HandleActors.clear(); // removed with the rest; drawn again at the field's size
  this->ShowDesign();
}

void SurfaceView::SetWarmUpFrames(int frames)
{
  this->WarmUpFrames = frames;
  this->Mapper->SetWarmUpFrames(frames);
}

void SurfaceView::SetAnimate(bool animate)
{
  this->Mapper->SetAnimate(animate);
  animate ? this->Animation.start() : this->Animation.stop();
}

} // namespace tfddesigner
