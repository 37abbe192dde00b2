#include "StrokesView.h"

#include "Picture.h"
#include "Session.h"

#include "tfdIBFVMapper.h"
#include "tfdStrokeFieldIO.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkGenericOpenGLRenderWindow.h"
#include "vtkImageActor.h"
#include "vtkImageCast.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderer.h"
#include "QVTKInteractor.h"

#include <QMouseEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace tfddesigner
{

namespace
{
// The stroke being drawn, in the world coordinates of an image h pixels high, above the rest.
vtkSmartPointer<vtkActor> DrawingActor(
  const std::vector<std::array<double, 2>>& stroke, int h, double z)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> line;
  line->InsertNextCell(static_cast<int>(stroke.size()));
  for (const auto& p : stroke)
  {
    line->InsertCellPoint(points->InsertNextPoint(p[0], h - 1 - p[1], z));
  }
  vtkNew<vtkPolyData> poly;
  poly->SetPoints(points);
  poly->SetLines(line);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(poly);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(1.0, 1.0, 0.3);
  actor->GetProperty()->SetLineWidth(3.0);
  actor->GetProperty()->LightingOff();
  return actor;
}

// The distance from p to the segment a-b.
double SegmentDistance(const QPointF& p, const QPointF& a, const QPointF& b)
{
  const QPointF ab = b - a, ap = p - a;
  const double length2 = QPointF::dotProduct(ab, ab);
  const double t =
    length2 > 0.0 ? std::clamp(QPointF::dotProduct(ap, ab) / length2, 0.0, 1.0) : 0.0;
  const QPointF nearest = a + t * ab;
  return std::hypot(p.x() - nearest.x(), p.y() - nearest.y());
}
} // namespace

StrokesView::StrokesView(Session* session, QWidget* parent)
  : QVTKOpenGLNativeWidget(parent)
  , Owner(session)
{
  qRegisterMetaType<tfddesigner::StrokesView::SplineSide>();
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  window->SetMultiSamples(0);
  this->setRenderWindow(window);
  window->SetNumberOfLayers(2);
  this->Layer->SetBackground(1.0, 1.0, 1.0);
  this->OverlayLayer->SetLayer(1);
  this->OverlayLayer->SetActiveCamera(this->Layer->GetActiveCamera());
  window->AddRenderer(this->Layer);
  window->AddRenderer(this->OverlayLayer);
  this->Layer->GetActiveCamera()->ParallelProjectionOn();
  this->interactor()->SetInteractorStyle(nullptr);

  // Pixels centred on the image's points, as the picture draws them.
  this->Image->GetMapper()->BorderOn();
  this->Image->InterpolateOff();
  this->Image->VisibilityOff();
  this->Layer->AddActor(this->Image);
  // A short warm-up, as the design's view has: every stroke, flip or slider step restarts it.
  this->Mapper->SetWarmUpFrames(12);
  this->Texture->SetMapper(this->Mapper);
  this->Texture->GetProperty()->LightingOff();
  this->Texture->GetProperty()->SetColor(1.0, 1.0, 1.0);
  this->Texture->VisibilityOff();
  this->Layer->AddActor(this->Texture);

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
  connect(session, &Session::DesignChanged, this, &StrokesView::ShowScene);
}

StrokesView::~StrokesView() = default;

void StrokesView::Render()
{
  if (this->isVisible())
  {
    this->renderWindow()->Render();
  }
}

void StrokesView::SetAnimate(bool animate)
{
  this->Mapper->SetAnimate(animate);
  animate ? this->Animation.start() : this->Animation.stop();
}

void StrokesView::SetWarmUpFrames(int frames)
{
  this->Mapper->SetWarmUpFrames(frames);
}

void StrokesView::FitCamera()
{
  const double w = std::max(1, this->Size[0]), h = std::max(1, this->Size[1]);
  const double pw = std::max(1, this->width()), ph = std::max(1, this->height());
  vtkCamera* camera = this->Layer->GetActiveCamera();
  // World x is the pixel's x, world y is h - 1 minus its y (VTK rows run up).
  camera->SetFocalPoint(0.5 * (w - 1), 0.5 * (h - 1), 0.0);
  camera->SetPosition(0.5 * (w - 1), 0.5 * (h - 1), 10.0 * w);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.51 * std::max(h, w * ph / pw));
  camera->SetClippingRange(w, 20.0 * w);
}

void StrokesView::resizeEvent(QResizeEvent* event)
{
  QVTKOpenGLNativeWidget::resizeEvent(event);
  this->FitCamera();
}

std::array<double, 2> StrokesView::OnImage(const QPointF& p) const
{
  const std::array<double, 2> q = this->ToPixel(p);
  return { std::clamp(q[0], -0.5, this->Size[0] - 0.5), std::clamp(q[1], -0.5, this->Size[1] - 0.5) };
}

std::array<double, 2> StrokesView::ToPixel(const QPointF& p) const
{
  vtkCamera* camera = this->Layer->GetActiveCamera();
  const double* f = camera->GetFocalPoint();
  const double perPixel = 2.0 * camera->GetParallelScale() / std::max(1, this->height());
  const double wy = f[1] - (p.y() - 0.5 * this->height()) * perPixel;
  return { f[0] + (p.x() - 0.5 * this->width()) * perPixel, this->Size[1] - 1 - wy };
}

QPointF StrokesView::ToWidget(const std::array<double, 2>& pixel) const
{
  vtkCamera* camera = this->Layer->GetActiveCamera();
  const double* f = camera->GetFocalPoint();
  const double perPixel = 2.0 * camera->GetParallelScale() / std::max(1, this->height());
  const double wy = this->Size[1] - 1 - pixel[1];
  return { 0.5 * this->width() + (pixel[0] - f[0]) / perPixel,
    0.5 * this->height() - (wy - f[1]) / perPixel };
}

void StrokesView::ShowScene()
{
  const StrokesScene& scene = this->Owner->GetScene();
  if (!scene.IsOpen())
  {
    this->ImagePath.clear();
    return;
  }
  if (scene.image != this->ImagePath || !this->Image->GetInput())
  {
    this->ImagePath = scene.image;
    this->Size[0] = scene.pixels->width;
    this->Size[1] = scene.pixels->height;
    // The image's 8-bit colours, as the texture's colours beneath are.
    vtkNew<vtkImageCast> bytes;
    bytes->SetInputData(SceneImage(scene));
    bytes->SetOutputScalarTypeToUnsignedChar();
    bytes->ClampOverflowOn();
    bytes->Update();
    this->Image->GetMapper()->SetInputData(bytes->GetOutput());
    this->Image->VisibilityOn();
    this->Texture->VisibilityOff();
    this->Shown = FieldResult();
    this->FitCamera();
  }
  this->ShowOverlays();
}

void StrokesView::ShowResult(const FieldResult& result)
{
  this->Shown = result;
  this->ShownGeneration = result.generation;
  if (result.field && result.surface)
  {
    tfdcli::TextureOptions options;
    const int pw = std::clamp(this->width(), 64, 768);
    const int ph = std::clamp(this->height(), 64, 768);
    tfdcli::SetUpIBFVMapper(this->Mapper, result.field, result.surface, pw, ph, options);
    this->Texture->VisibilityOn();
    this->Image->VisibilityOff();
  }
  else
  {
    this->Texture->VisibilityOff();
    this->Image->SetVisibility(this->Image->GetInput() != nullptr);
  }
  this->ShowOverlays();
}

void StrokesView::ShowOverlays()
{
  this->OverlayLayer->RemoveAllViewProps();
  const StrokesScene& scene = this->Owner->GetScene();
  if (!scene.IsOpen() || !this->Image->GetInput())
  {
    this->Render();
    return;
  }
  const double lift = 0.01 * std::max(1, this->Size[0]);
  // The scene's strokes at once; the segmentation's lines once its field is computed.
  const bool current = this->Shown.scene.image == scene.image;
  vtkSmartPointer<vtkPolyData> strokes = tfd::StrokesToPolyData(
    vtkImageData::SafeDownCast(this->Image->GetInput()), scene.strokes.strokes, nullptr);
  const std::vector<tfdcli::OverlayLayer> layers = tfdcli::StrokeOverlays(strokes,
    current ? this->Shown.boundaries.Get() : nullptr, current ? this->Shown.splines.Get() : nullptr,
    lift);
  for (const tfdcli::OverlayLayer& layer : layers)
  {
    this->OverlayLayer->AddActor(layer.actor);
  }
  tfdcli::AddOverlayKey(this->OverlayLayer, layers, this->width(), this->height());
  if (current)
  {
    tfdcli::AddTopology(this->OverlayLayer, this->Shown.points, nullptr,
      0.012 * std::max(this->Size[0], this->Size[1]), this->height());
  }
  if (this->Drawing.size() >= 2)
  {
    this->OverlayLayer->AddActor(DrawingActor(this->Drawing, this->Size[1], 3.0 * lift));
  }
  this->Render();
}

bool StrokesView::SplineAt(const QPointF& at, SplineSide& found) const
{
  vtkPolyData* splines = this->Shown.splines;
  vtkImageData* regions = this->Shown.regions;
  if (!splines || !regions || this->Shown.scene.image != this->Owner->GetScene().image)
  {
    return false;
  }
  vtkDataArray* regionIds = splines->GetCellData()->GetArray("RegionId");
  vtkDataArray* splineIds = splines->GetCellData()->GetArray("SplineId");
  vtkDataArray* inward = splines->GetCellData()->GetArray("InwardContinuous");
  vtkDataArray* outward = splines->GetCellData()->GetArray("OutwardContinuous");
  vtkDataArray* labels = regions->GetPointData()->GetArray("RegionId");
  if (!regionIds || !splineIds || !inward || !outward || !labels)
  {
    return false;
  }
  // The region under the click: a spline of that region is clicked on its inward side, one of
  // another region on its outward side.
  const std::array<double, 2> pixel = this->ToPixel(at);
  const int i = static_cast<int>(std::lround(pixel[0]));
  const int j = this->Size[1] - 1 - static_cast<int>(std::lround(pixel[1]));
  const int under = i >= 0 && j >= 0 && i < this->Size[0] && j < this->Size[1]
    ? static_cast<int>(labels->GetComponent(static_cast<vtkIdType>(j) * this->Size[0] + i, 0))
    : 0;
  double best = 8.0; // view pixels
  vtkIdType bestCell = -1;
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < splines->GetNumberOfCells(); ++c)
  {
    splines->GetCellPoints(c, ids);
    // On a shared boundary both regions' splines lie on the same curve: the clicked region's
    // wins.
    const double preference = static_cast<int>(regionIds->GetComponent(c, 0)) == under ? 0.0 : 0.5;
    for (vtkIdType k = 0; k + 1 < ids->GetNumberOfIds(); ++k)
    {
      double a[3], b[3];
      splines->GetPoint(ids->GetId(k), a);
      splines->GetPoint(ids->GetId(k + 1), b);
      const double d = preference +
        SegmentDistance(at, this->ToWidget({ a[0], this->Size[1] - 1 - a[1] }),
          this->ToWidget({ b[0], this->Size[1] - 1 - b[1] }));
      if (d < best)
      {
        best = d;
        bestCell = c;
      }
    }
  }
  if (bestCell < 0)
  {
    return false;
  }
  found.region = static_cast<int>(regionIds->GetComponent(bestCell, 0));
  found.spline = static_cast<int>(splineIds->GetComponent(bestCell, 0));
  const bool in = found.region == under;
  found.side = in ? "inward" : "outward";
  found.continuous = (in ? inward : outward)->GetComponent(bestCell, 0) != 0.0;
  return true;
}

void StrokesView::mousePressEvent(QMouseEvent* event)
{
  if (event->button() != Qt::LeftButton || !this->Owner->IsStrokesMode())
  {
    return;
  }
  this->Pressed = true;
  this->PressedAt = event->localPos();
  this->Drawing = { this->OnImage(event->localPos()) };
}

void StrokesView::mouseMoveEvent(QMouseEvent* event)
{
  if (!this->Pressed)
  {
    return;
  }
  const std::array<double, 2> p = this->OnImage(event->localPos());
  const auto& last = this->Drawing.back();
  // A point about every image pixel of the drag.
  if (std::hypot(p[0] - last[0], p[1] - last[1]) >= 1.0)
  {
    this->Drawing.push_back(p);
    this->ShowOverlays();
  }
}

void StrokesView::mouseReleaseEvent(QMouseEvent* event)
{
  if (!this->Pressed || event->button() != Qt::LeftButton)
  {
    return;
  }
  this->Pressed = false;
  std::vector<std::array<double, 2>> stroke;
  stroke.swap(this->Drawing);
  const QPointF moved = event->localPos() - this->PressedAt;
  if (std::hypot(moved.x(), moved.y()) < 4.0 && stroke.size() <= 2)
  {
    SplineSide side;
    this->ShowOverlays();
    if (this->SplineAt(event->localPos(), side))
    {
      emit this->SplineClicked(side);
    }
    else
    {
      emit this->ClickedAway();
    }
    return;
  }
  const std::array<double, 2> end = this->OnImage(event->localPos());
  if (std::hypot(end[0] - stroke.back()[0], end[1] - stroke.back()[1]) > 0.0)
  {
    stroke.push_back(end);
  }
  this->ShowOverlays();
  emit this->StrokeDrawn(stroke);
}

} // namespace tfddesigner
