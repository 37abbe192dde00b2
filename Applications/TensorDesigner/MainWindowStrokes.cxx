// MainWindow's strokes mode (docs/designer.md, "Strokes on an image"): the strokes view beside
// the design's in one stack, the toolbar with Tau and Gamma, the gestures of the strokes view as
// actions, and opening a file of either kind.
#include "MainWindow.h"

#include "DesignView.h"
#include "StrokesView.h"
#include "SurfaceMode.h"

#include <QAction>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QSlider>
#include <QStackedWidget>
#include <QToolBar>

#include <cmath>

namespace tfddesigner
{

namespace
{
// A slider of a Tau or Gamma value: integer steps of `step`, the value shown beside it.
QSlider* ValueSlider(QToolBar* bar, const char* name, int lo, int hi, double step, QLabel*& shown)
{
  bar->addWidget(new QLabel(QString(" %1 ").arg(name)));
  auto* slider = new QSlider(Qt::Horizontal);
  slider->setObjectName(name);
  slider->setRange(lo, hi);
  slider->setMaximumWidth(160);
  shown = new QLabel;
  shown->setMinimumWidth(36);
  QObject::connect(slider, &QSlider::valueChanged, shown,
    [shown, step](int v) { shown->setText(QString::number(v * step)); });
  bar->addWidget(slider);
  bar->addWidget(shown);
  return slider;
}
} // namespace

void MainWindow::BuildStrokesMode()
{
  this->Strokes = new StrokesView(&this->Document, this);
  this->Views->addWidget(this->Strokes);

  this->StrokesBar = this->addToolBar("Strokes");
  this->StrokesBar->setObjectName("strokes");
  QLabel* tauShown = nullptr;
  QLabel* gammaShown = nullptr;
  this->Tau = ValueSlider(this->StrokesBar, "tau", 1, 500, 1.0, tauShown);
  this->Tau->setToolTip("Region threshold on the geodesic distance: pixels plus gamma times the "
                        "grey levels crossed (docs/strokes.md)");
  this->Gamma = ValueSlider(this->StrokesBar, "gamma", 0, 200, 0.1, gammaShown);
  this->Gamma->setToolTip("How much the image's grey differences count in the distance");
  // One action per release (or per key step), not one per pixel of a drag.
  auto set = [this](QSlider* slider, const char* key, double step) {
    auto perform = [this, slider, key, step]() {
      const StrokesScene& scene = this->Document.GetScene();
      const double value = slider->value() * step;
      const double now = key[0] == 't' ? scene.options.tau : scene.options.gamma;
      if (scene.IsOpen() && std::abs(value - now) > 1e-9)
      {
        this->Do(Json{ { "action", "set-strokes" }, { "key", key }, { "value", value } });
      }
    };
    connect(slider, &QSlider::sliderReleased, this, perform);
    connect(slider, &QSlider::valueChanged, this, [slider, perform](int) {
      if (!slider->isSliderDown())
      {
        perform();
      }
    });
  };
  set(this->Tau, "tau", 1.0);
  set(this->Gamma, "gamma", 0.1);
  this->StrokesBar->hide();

  connect(this->Strokes, &StrokesView::StrokeDrawn, this,
    [this](const std::vector<std::array<double, 2>>& stroke) {
      Json points = Json::array();
      for (const auto& p : stroke)
      {
        points.push_back({ p[0], p[1] });
      }
      this->Do(Json{ { "action", "stroke" }, { "points", points } });
    });
  connect(this->Strokes, &StrokesView::SplineClicked, this, [this](const StrokesView::SplineSide& s) {
    this->Do(Json{ { "action", "spline" }, { "region", s.region }, { "spline", s.spline },
      { s.side, s.continuous ? "discontinuous" : "continuous" } });
  });
  connect(this->Strokes, &StrokesView::ClickedAway, this, [this]() {
    this->Message->setText("drag over the image to draw a stroke; click beside a spline to flip "
                           "that side's continuity");
  });
}

void MainWindow::ShowMode()
{
  const bool strokes = this->Document.IsStrokesMode();
  this->Views->setCurrentWidget(this->GetShownView());
  this->StrokesBar->setVisible(strokes);
  this->Panel->setVisible(!strokes);
  if (strokes)
  {
    const StrokesScene& scene = this->Document.GetScene();
    for (QSlider* slider : { this->Tau, this->Gamma })
    {
      slider->blockSignals(true);
    }
    this->Tau->setValue(static_cast<int>(std::lround(scene.options.tau)));
    this->Gamma->setValue(static_cast<int>(std::lround(10.0 * scene.options.gamma)));
    for (QSlider* slider : { this->Tau, this->Gamma })
    {
      slider->blockSignals(false);
    }
    this->setWindowTitle("TensorDesigner: " + QFileInfo(QString::fromStdString(scene.image)).fileName());
  }
  else
  {
    this->setWindowTitle("TensorDesigner");
  }
}

bool MainWindow::Open(const QString& path)
{
  const std::string file = path.toStdString();
  const bool image = IsImagePath(file);
  const bool mesh = !image && IsMeshFile(file);
  if (!image && !mesh && QFileInfo(path).suffix().toLower() != "json")
  {
    this->Message->setText("refused: " + path +
      ": not a design file (.json), a mesh (.off, .ply, .obj, .stl, .vtp, .vtk) or an image (PNG, "
      "JPEG, TIFF, BMP, PGM, PPM)");
    return false;
  }
  const char* key = image ? "image" : (mesh ? "mesh" : "design");
  if (!this->Do(Json{ { "action", "open" }, { key, file } }))
  {
    return false;
  }
  // Save goes back to a design file; an image's strokes and a mesh's design use Save As.
  this->FileName = (image || mesh) ? QString() : path;
  this->Document.GetUndoStack()->setClean();
  return true;
}

} // namespace tfddesigner
