#include "MainWindow.h"

#include "DesignView.h"
#include "StrokesView.h"
#include "SurfaceMode.h"
#include "SurfaceView.h"

#include "DesignFile.h"
#include "Error.h"

#include "vtkPolyData.h"

#include <QAction>
#include <QCheckBox>
#include <QCloseEvent>
#include <QComboBox>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QStatusBar>
#include <QToolBar>
#include <QVBoxLayout>

#include <cmath>

namespace tfddesigner
{

namespace
{
constexpr double Degree = 3.14159265358979323846 / 180.0;

const char* const ElementTypes[] = { "wedge", "trisector", "node", "center", "saddle", "regular",
  "order" };

QDoubleSpinBox* NumberBox(double lo, double hi, int decimals, double step)
{
  auto* box = new QDoubleSpinBox;
  box->setRange(lo, hi);
  box->setDecimals(decimals);
  box->setSingleStep(step);
  box->setKeyboardTracking(false);
  return box;
}

// An action's name ("cancel", "move-point", ...), for the status bar.
QString ActionName(const Json& action)
{
  return QString::fromStdString(action["action"].get<std::string>());
}

// The new element an "add" action places at (x, y): the type's defaults, as in a design file.
Json NewElement(const std::string& type, double x, double y)
{
  Json e;
  e["type"] = type;
  e["center"] = { x, y };
  return e;
}
} // namespace

MainWindow::MainWindow()
{
  this->setWindowTitle("TensorDesigner");
  this->View = new DesignView(&this->Document, this);
  this->Views = new QStackedWidget;
  this->Views->addWidget(this->View);
  this->setCentralWidget(this->Views);
  this->BuildSurfaceMode();
  this->BuildToolbar();
  this->BuildPanel();
  this->BuildStrokesMode();

  this->Message = new QLabel;
  this->Progress = new QProgressBar;
  // A determinate bar, updated a few times a second: an animated busy bar would repaint (and,
  // beside an OpenGL widget, recompose) the whole window many times a second.
  this->Progress->setRange(0, 100);
  this->Progress->setMaximumWidth(120);
  this->ProgressPoll.setInterval(250);
  connect(&this->ProgressPoll, &QTimer::timeout, this, [this]() {
    if (this->Worker.IsBusy())
    {
      this->Progress->setValue(static_cast<int>(100 * this->Worker.GetProgress()));
      this->Progress->show();
      this->CancelButton->show();
    }
  });
  this->Progress->hide();
  this->CancelButton = new QPushButton("Cancel");
  this->CancelButton->hide();
  this->statusBar()->addWidget(this->Message, 1);
  this->statusBar()->addPermanentWidget(this->Progress);
  this->statusBar()->addPermanentWidget(this->CancelButton);
  // The bar's height with the progress bar and button shown, kept when they are hidden: showing
  // them must not shrink the view, whose every resize redraws it whole.
  this->CancelButton->show();
  this->Progress->show();
  this->statusBar()->setMinimumHeight(this->statusBar()->sizeHint().height());
  this->CancelButton->hide();
  this->Progress->hide();
  connect(this->CancelButton, &QPushButton::clicked, this, [this]() {
    this->Worker.Cancel();
    this->ProgressPoll.stop();
    this->Progress->hide();
    this->CancelButton->hide();
    this->Message->setText("computation cancelled: the view shows an older field");
  });

  connect(&this->Document, &Session::DesignChanged, this, [this]() {
    this->ShowMode();
    this->Recompute();
    // Not while a drag is previewed: every repaint beside the OpenGL view recomposes the
    // window, which costs a frame on a software renderer; the panel catches up at the release.
    if (!this->Document.IsPreviewing())
    {
      this->RefreshPanel();
    }
  });
  connect(&this->Document, &Session::ActionPerformed, this,
    [this](const QString& text) { this->Message->setText(text); });
  connect(&this->Worker, &FieldWorker::Finished, this, &MainWindow::ShowResult);
  // Shown only for jobs that take a while (a quarter second or more).
  connect(&this->Worker, &FieldWorker::Started, this, [this](long long) {
    if (!this->ProgressPoll.isActive())
    {
      this->ProgressPoll.start();
    }
  });

  connect(this->View, &DesignView::ElementPicked, this, [this](int) { this->RefreshPanel(); });
  connect(this->View, &DesignView::PointsPicked, this, [this](int count) {
    this->CancelPair->setEnabled(count == 2);
    if (count > 0)
    {
      this->Message->setText(count == 2 ? "two degenerate points picked: Cancel pair removes them"
                                        : "one degenerate point picked: pick another to cancel");
    }
  });
  connect(this->View, &DesignView::MovePointRequested, this,
    [this](double fx, double fy, double tx, double ty) {
      this->Do(Json{ { "action", "move-point" }, { "point", { fx, fy } }, { "to", { tx, ty } } });
    });
  connect(this->View, &DesignView::PolygonDrawn, this, [this](const DesignView::Polygon& corners) {
    const std::string type = std::move(this->RegionEdit);
    this->RegionEdit.clear();
    if (type.empty())
    {
      return;
    }
    Json edit = { { "type", type } };
    if (type != "smooth")
    {
      edit["angle"] = this->EditAngle->value() * Degree;
    }
    edit["region"] = Json::array();
    for (const auto& c : corners)
    {
      edit["region"].push_back({ c[0], c[1] });
    }
    this->Do(Json{ { "action", "edit" }, { "edit", edit } });
  });
  // Picked points are positions in the field shown: a new action makes them stale.
  connect(&this->Document, &Session::ActionPerformed, this->View, &DesignView::ClearPickedPoints);
  connect(this->View, &DesignView::MoveRequested, this, [this](int i, double x, double y) {
    Json a = { { "action", "move" }, { "element", i }, { "to", { x, y } } };
    this->Do(a);
    this->Document.ClearPreview();
  });
  connect(this->View, &DesignView::RotateRequested, this, [this](int i, double radians) {
    Json a = { { "action", "rotate" }, { "element", i }, { "angle", radians } };
    this->Do(a);
    this->Document.ClearPreview();
  });
  connect(this->View, &DesignView::RemoveRequested, this, [this](int i) {
    if (this->Do(Json{ { "action", "remove" }, { "element", i } }))
    {
      this->View->SetSelected(-1);
    }
  });
  connect(this->View, &DesignView::ScaleRequested, this, [this](int i, double factor) {
    const double scale = this->Document.GetDesign().elements[i].scale * factor;
    this->Do(Json{ { "action", "set" }, { "element", i }, { "key", "scale" }, { "value", scale } });
  });
  connect(this->View, &DesignView::ClickedAt, this, [this](double x, double y) {
    if (this->Placing.empty())
    {
      this->View->ClearPickedPoints();
      this->View->SetSelected(-1);
      this->RefreshPanel();
      return;
    }
    if (this->Do(Json{ { "action", "add" }, { "element", NewElement(this->Placing, x, y) } }))
    {
      this->View->SetSelected(static_cast<int>(this->Document.GetDesign().elements.size()) - 1);
    }
    this->Placing.clear();
    this->RefreshPanel();
  });
  this->resize(1100, 760);
  // The first field once the event loop runs: by then a design given on the command line or a
  // recovered session has asked for its own, and the new design's would only be in its way.
  QTimer::singleShot(0, this, [this]() {
    if (this->Worker.GetGeneration() == 0)
    {
      this->Recompute();
    }
  });
  this->RefreshPanel();
}

MainWindow::~MainWindow() = default;

bool MainWindow::Do(const Json& action)
{
  try
  {
    // (In the strokes mode Perform refuses a design's edit, with its reason.)
    if (Session::ChecksField(action) && !this->Document.IsStrokesMode())
    {
      // The edited design's field is sampled by the worker, not here: ShowResult performs the
      // action, or says why it was refused, when it is done.
      tfd::Design after = this->Document.Planned(action);
      this->Checking = action;
      this->CheckGeneration = this->Worker.Request(after, Purpose::Check);
      this->Message->setText(QString("checking the %1...").arg(ActionName(action)));
      return true;
    }
    this->Document.Perform(action);
    return true;
  }
  catch (const tfd::Error& e)
  {
    this->Message->setText(QString("refused: ") + e.what());
    return false;
  }
}

bool MainWindow::SaveTo(const QString& path)
{
  try
  {
    if (this->Document.IsStrokesMode())
    {
      SaveScene(this->Document.GetScene(), path.toStdString());
    }
    else
    {
      // A surface design names its mesh relative to the file, as `tfd field` reads it.
      tfd::SaveDesign(
        ForSaving(this->Document.GetDesign(), path.toStdString()), path.toStdString());
    }
  }
  catch (const tfd::Error& e)
  {
    this->Message->setText(QString("not saved: ") + e.what());
    return false;
  }
  this->FileName = path;
  this->Document.GetUndoStack()->setClean();
  this->Message->setText("saved " + path);
  return true;
}

void MainWindow::BuildToolbar()
{
  QMenu* file = this->menuBar()->addMenu("&File");
  QToolBar* bar = this->addToolBar("Design");
  bar->setObjectName("design");
  QAction* newDesign = file->addAction("&New", this, [this]() {
    this->Do(Json{ { "action", "new" } });
  });
  newDesign->setShortcut(QKeySequence::New);
  QAction* open = file->addAction("&Open...", this, [this]() {
    const QString path = QFileDialog::getOpenFileName(this, "Open a design, a mesh or an image",
      QString(),
      "Designs, meshes and images (*.json *.off *.ply *.obj *.stl *.vtp *.vtk *.png *.jpg *.jpeg "
      "*.tif *.tiff *.bmp *.pgm *.ppm);;Design files (*.json);;"
      "Meshes (*.off *.ply *.obj *.stl *.vtp *.vtk);;"
      "Images (*.png *.jpg *.jpeg *.tif *.tiff *.bmp *.pgm *.ppm)");
    if (!path.isEmpty())
    {
      this->Open(path);
    }
  });
  open->setShortcut(QKeySequence::Open);
  QAction* saveAs = file->addAction("Save &As...", this, [this]() {
    const bool strokes = this->Document.IsStrokesMode();
    const QString path = QFileDialog::getSaveFileName(this,
      strokes ? "Save the strokes or the field" : "Save the design", this->FileName,
      strokes ? "Strokes files (*.json);;Fields (*.vti)" : "Design files (*.json)");
    if (!path.isEmpty())
    {
      this->SaveTo(path);
    }
  });
  saveAs->setShortcut(QKeySequence::SaveAs);
  QAction* save = file->addAction("&Save", this, [this, saveAs]() {
    this->FileName.isEmpty() ? saveAs->trigger() : (void)this->SaveTo(this->FileName);
  });
  save->setShortcut(QKeySequence::Save);
  file->addSeparator();
  file->addAction("&Quit", this, &QWidget::close)->setShortcut(QKeySequence::Quit);
  bar->addAction(open);
  bar->addAction(save);
  bar->addSeparator();

  QMenu* edit = this->menuBar()->addMenu("&Edit");
  QAction* undo = edit->addAction("&Undo", this, [this]() {
    this->Do(Json{ { "action", "undo" } });
  });
  undo->setShortcut(QKeySequence::Undo);
  QAction* redo = edit->addAction("&Redo", this, [this]() {
    this->Do(Json{ { "action", "redo" } });
  });
  redo->setShortcut(QKeySequence::Redo);
  QUndoStack* stack = this->Document.GetUndoStack();
  undo->setEnabled(false);
  redo->setEnabled(false);
  connect(stack, &QUndoStack::canUndoChanged, undo, &QAction::setEnabled);
  connect(stack, &QUndoStack::canRedoChanged, redo, &QAction::setEnabled);
  bar->addAction(undo);
  bar->addAction(redo);
  bar->addSeparator();

  // Placing: choose a type, then click in the view.
  for (const char* type : ElementTypes)
  {
    QAction* add = bar->addAction(QString("+ ") + type, this, [this, type]() {
      this->ArmPlacement(type);
      this->Message->setText(QString("click in the view to place a ") + type);
    });
    add->setToolTip(QString("Add a %1 element: click where it goes").arg(type));
  }
  bar->addSeparator();

  // Editing by picking (docs/designer.md): cancel the two picked points, or draw a region.
  this->CancelPair =
    edit->addAction("&Cancel pair", this, [this]() { this->CancelPickedPoints(); });
  this->CancelPair->setToolTip("Cancel the two picked degenerate points (click them first)");
  this->CancelPair->setEnabled(false);
  bar->addAction(this->CancelPair);
  for (const char* type : { "rotate", "reflect", "smooth" })
  {
    QAction* region = edit->addAction(QString(type) + " region", this,
      [this, type]() { this->ArmRegionEdit(type); });
    region->setToolTip(QString("Draw a polygon to %1 the field inside it").arg(type));
    bar->addAction(region);
  }
  // The angle of the region's rotation or reflection.
  this->EditAngle = NumberBox(-360, 360, 1, 15);
  this->EditAngle->setValue(90.0);
  this->EditAngle->setSuffix(QString::fromUtf8("\u00b0"));
  this->EditAngle->setToolTip("The angle a region is rotated by, or the reflection line's angle");
  bar->addWidget(this->EditAngle);
  bar->addSeparator();

  QMenu* view = this->menuBar()->addMenu("&View");
  auto toggle = [this, view, bar](const QString& name, bool on, auto set) {
    QAction* a = view->addAction(name);
    a->setCheckable(true);
    a->setChecked(on);
    connect(a, &QAction::toggled, this, [this, set](bool checked) { (this->View->*set)(checked); });
    bar->addAction(a);
  };
  toggle("Minor field", false, &DesignView::SetMinorField);
  toggle("Anisotropy colour", true, &DesignView::SetColorByAnisotropy);
  toggle("Topology", true, &DesignView::SetShowTopology);
  toggle("Handles", true, &DesignView::SetShowHandles);
  toggle("Animate", true, &DesignView::SetAnimate);
}

void MainWindow::SetElementKey(const char* key, const Json& value)
{
  const int i = this->View->GetSelected();
  if (i >= 0)
  {
    this->Do(Json{ { "action", "set" }, { "element", i }, { "key", key }, { "value", value } });
  }
}

void MainWindow::BuildPanel()
{
  auto* panel = new QWidget;
  auto* layout = new QVBoxLayout(panel);

  auto* elementBox = new QGroupBox("Selected element");
  auto* form = new QFormLayout(elementBox);
  this->ElementBox = elementBox;
  this->Type = new QComboBox;
  for (const char* t : ElementTypes)
  {
    this->Type->addItem(t);
  }
  form->addRow("type", this->Type);
  connect(this->Type, &QComboBox::textActivated, this,
    [this](const QString& t) { this->SetElementKey("type", t.toStdString()); });
  auto number = [this, form](const char* label, QDoubleSpinBox* box, auto value) {
    form->addRow(label, box);
    connect(box, &QDoubleSpinBox::editingFinished, this, [this, box, value]() {
      if (box->isEnabled())
      {
        value(box->value());
      }
    });
    return box;
  };
  // A point's coordinate: the centre (a move action) and the regular direction (a set action).
  auto coordinate = [this](bool centre, int axis, double v) {
    const int i = this->View->GetSelected();
    if (i < 0)
    {
      return;
    }
    const tfd::DesignElement& e = this->Document.GetDesign().elements[i];
    auto p = centre ? e.center : e.direction;
    if (p[axis] != v)
    {
      p[axis] = v;
      this->Do(centre
          ? Json{ { "action", "move" }, { "element", i }, { "to", p } }
          : Json{ { "action", "set" }, { "element", i }, { "key", "direction" }, { "value", p } });
    }
  };
  for (int axis = 0; axis < 2; ++axis)
  {
    this->Center[axis] = number(axis ? "centre y" : "centre x", NumberBox(-1e6, 1e6, 4, 0.05),
      [coordinate, axis](double v) { coordinate(true, axis, v); });
  }
  this->Rotation = number("rotation (deg)", NumberBox(-1e6, 1e6, 2, 5),
    [this](double v) { this->SetElementKey("rotation", v * Degree); });
  this->Scale = number(
    "scale", NumberBox(-1e6, 1e6, 4, 0.1), [this](double v) { this->SetElementKey("scale", v); });
  this->OwnDecay = new QCheckBox("own decay");
  form->addRow("", this->OwnDecay);
  this->ElementDecay = number(
    "decay", NumberBox(0, 1e6, 4, 0.1), [this](double v) { this->SetElementKey("decay", v); });
  connect(this->OwnDecay, &QCheckBox::toggled, this, [this](bool own) {
    this->SetElementKey("decay", own ? Json(this->ElementDecay->value()) : Json(nullptr));
  });
  this->Twist = number("twist (deg)", NumberBox(-1e6, 1e6, 2, 5),
    [this](double v) { this->SetElementKey("twist", v * Degree); });
  for (int axis = 0; axis < 2; ++axis)
  {
    this->Direction[axis] = number(axis ? "direction y" : "direction x",
      NumberBox(-1e6, 1e6, 4, 0.1), [coordinate, axis](double v) { coordinate(false, axis, v); });
  }
  this->Magnitude = number("magnitude", NumberBox(-1e6, 1e6, 4, 0.1),
    [this](double v) { this->SetElementKey("magnitude", v); });
  this->Order = new QSpinBox;
  this->Order->setRange(1, tfd::MaximumOrder);
  this->Order->setKeyboardTracking(false);
  form->addRow("order", this->Order);
  connect(this->Order, &QSpinBox::editingFinished, this,
    [this]() { this->SetElementKey("order", this->Order->value()); });
  for (int k = 0; k < 4; ++k)
  {
    const char* names[] = { "matrix a", "matrix b", "matrix c", "matrix d" };
    this->Matrix[k] = number(names[k], NumberBox(-1e6, 1e6, 4, 0.1), [this](double) {
      Json m = { { this->Matrix[0]->value(), this->Matrix[1]->value() },
        { this->Matrix[2]->value(), this->Matrix[3]->value() } };
      this->SetElementKey("matrix", m);
    });
  }
  layout->addWidget(elementBox);

  auto* designBox = new QGroupBox("Design");
  auto* designForm = new QFormLayout(designBox);
  auto domain = [this]() {
    Json d;
    d["bounds"] = { this->Bounds[0]->value(), this->Bounds[1]->value(), this->Bounds[2]->value(),
      this->Bounds[3]->value() };
    d["resolution"] = { this->Resolution[0]->value(), this->Resolution[1]->value() };
    this->Do(Json{ { "action", "set-design" }, { "key", "domain" }, { "value", d } });
  };
  const char* boundNames[] = { "x min", "x max", "y min", "y max" };
  for (int k = 0; k < 4; ++k)
  {
    this->Bounds[k] = NumberBox(-1e6, 1e6, 3, 0.5);
    designForm->addRow(boundNames[k], this->Bounds[k]);
    connect(this->Bounds[k], &QDoubleSpinBox::editingFinished, this, domain);
  }
  for (int k = 0; k < 2; ++k)
  {
    this->Resolution[k] = new QSpinBox;
    this->Resolution[k]->setRange(2, 8192);
    this->Resolution[k]->setKeyboardTracking(false);
    designForm->addRow(k == 0 ? "points x" : "points y", this->Resolution[k]);
    connect(this->Resolution[k], &QSpinBox::editingFinished, this, domain);
  }
  this->Decay = NumberBox(0, 1e6, 4, 0.1);
  designForm->addRow("decay", this->Decay);
  connect(this->Decay, &QDoubleSpinBox::editingFinished, this, [this]() {
    if (this->Decay->value() != this->Document.GetDesign().decay)
    {
      this->Do(
        Json{ { "action", "set-design" }, { "key", "decay" }, { "value", this->Decay->value() } });
    }
  });
  this->Combine = new QComboBox;
  this->Combine->addItems({ "exact", "sum" });
  designForm->addRow("combine", this->Combine);
  connect(this->Combine, &QComboBox::textActivated, this, [this](const QString& c) {
    this->Do(
      Json{ { "action", "set-design" }, { "key", "combine" }, { "value", c.toStdString() } });
  });
  layout->addWidget(designBox);
  layout->addStretch(1);

  auto* dock = this->Panel = new QDockWidget("Properties", this);
  dock->setObjectName("properties");
  dock->setWidget(panel);
  dock->setFeatures(QDockWidget::DockWidgetMovable | QDockWidget::DockWidgetFloatable);
  this->addDockWidget(Qt::RightDockWidgetArea, dock);
}

void MainWindow::RefreshPanel()
{
  const tfd::Design& d = this->Document.GetShownDesign();
  const int i = this->View->GetSelected();
  const bool selected = i >= 0 && i < static_cast<int>(d.elements.size());
  this->ElementBox->setEnabled(selected);
  // On a surface the centre is placed by picking and the domain is the mesh.
  const bool planar = !tfd::IsSurfaceDesign(d);
  const std::vector<QWidget*> planarOnly = { this->Center[0], this->Center[1], this->Bounds[0],
    this->Bounds[1], this->Bounds[2], this->Bounds[3], this->Resolution[0], this->Resolution[1] };
  for (QWidget* editor : planarOnly)
  {
    editor->setEnabled(planar);
  }
  const QList<QWidget*> editors = this->findChildren<QWidget*>();
  for (QWidget* w : editors)
  {
    w->blockSignals(true);
  }
  if (selected)
  {
    const tfd::DesignElement& e = d.elements[i];
    this->Type->setCurrentText(tfd::ElementTypeName(e.type));
    for (int axis = 0; axis < 2; ++axis)
    {
      this->Center[axis]->setValue(e.center[axis]);
      this->Direction[axis]->setEnabled(e.type == tfd::ElementType::Regular);
      this->Direction[axis]->setValue(e.direction[axis]);
    }
    this->Rotation->setValue(e.rotation / Degree);
    this->Scale->setValue(e.scale);
    this->OwnDecay->setChecked(e.decay.has_value());
    this->ElementDecay->setValue(tfd::EffectiveDecay(d, e));
    this->ElementDecay->setEnabled(e.decay.has_value());
    const bool regular = e.type == tfd::ElementType::Regular;
    const bool order = e.type == tfd::ElementType::Order;
    this->Twist->setEnabled(!regular);
    this->Twist->setValue(e.twist / Degree);
    this->Magnitude->setEnabled(regular);
    this->Magnitude->setValue(e.magnitude);
    this->Order->setEnabled(order);
    this->Order->setValue(e.order);
    for (int k = 0; k < 4; ++k)
    {
      this->Matrix[k]->setEnabled(order);
      this->Matrix[k]->setValue(e.matrix[k]);
    }
  }
  for (int k = 0; k < 4; ++k)
  {
    this->Bounds[k]->setValue(d.domain.bounds[k]);
  }
  this->Resolution[0]->setValue(d.domain.resolution[0]);
  this->Resolution[1]->setValue(d.domain.resolution[1]);
  this->Decay->setValue(d.decay);
  this->Combine->setCurrentText(tfd::CombinationName(d.combine));
  for (QWidget* w : editors)
  {
    w->blockSignals(false);
  }
}

bool MainWindow::CancelPickedPoints()
{
  const DesignView::Polygon& picked = this->View->GetPickedPoints();
  if (picked.size() != 2)
  {
    this->Message->setText("refused: pick two degenerate points to cancel first");
    return false;
  }
  const Json points = { { picked[0][0], picked[0][1] }, { picked[1][0], picked[1][1] } };
  return this->Do(Json{ { "action", "cancel" }, { "points", points } });
}

void MainWindow::ArmRegionEdit(const std::string& type)
{
  this->RegionEdit = type;
  this->View->BeginPolygon();
  this->Message->setText(QString::fromStdString(
    "click the corners of the region to " + type + "; double-click or Enter closes it"));
}

QString MainWindow::GetMessage() const
{
  return this->Message->text();
}

void MainWindow::Recompute()
{
  if (this->Adopting)
  {
    return; // the checked edit's field is the one to show
  }
  if (this->CheckGeneration != 0)
  {
    this->CheckGeneration = 0;
    this->Message->setText(QString("%1 not done: the design changed while it was checked")
                             .arg(ActionName(this->Checking)));
  }
  // While a drag is previewed, a coarser grid: the release computes the design's own.
  if (this->Document.IsStrokesMode())
  {
    this->Worker.RequestStrokes(this->Document.GetScene());
    return;
  }
  const bool drag = this->Document.IsPreviewing();
  this->Worker.Request(drag && this->DragPoints > 0
      ? OnCoarserGrid(this->Document.GetShownDesign(), this->DragPoints)
      : this->Document.GetShownDesign(),
    drag ? Purpose::Drag : Purpose::Show);
}

bool MainWindow::IsUpToDate() const
{
  return !this->Worker.IsBusy() && this->GetShownGeneration() == this->Worker.GetGeneration();
}

void MainWindow::ShowResult(const FieldResult& result)
{
  if (result.generation != this->Worker.GetGeneration())
  {
    return; // a newer edit came while this one computed: its field is on the way
  }
  this->ProgressPoll.stop();
  this->Progress->hide();
  this->CancelButton->hide();
  if (result.purpose == Purpose::Check && result.generation == this->CheckGeneration)
  {
    this->CheckGeneration = 0;
    if (!result.error.empty())
    {
      this->Message->setText(QString("refused: ") + result.error.c_str());
      FieldResult unchanged = this->View->GetShownResult(); // the design's own field stays
      unchanged.generation = result.generation;
      this->View->ShowResult(unchanged);
      return;
    }
    this->Adopting = true;
    this->Document.Adopt(this->Checking, result.design); // the status bar says what it did
    this->Adopting = false;
    this->View->ShowResult(result);
    return;
  }
  if (!result.error.empty())
  {
    this->Message->setText(QString(result.scene.IsOpen() ? "no field: " : "cannot draw the design: ") +
      result.error.c_str());
  }
  else if (!this->Document.IsPreviewing() &&
    (this->Message->text().isEmpty() || this->Message->text().startsWith("field ")))
  {
    const vtkIdType points = result.points ? result.points->GetNumberOfPoints() : 0;
    this->Message->setText(QString("field in %1 ms, %2 degenerate points")
                             .arg(std::lround(1000 * result.seconds))
                             .arg(points));
  }
  if (result.scene.IsOpen())
  {
    this->Strokes->ShowResult(result);
  }
  else if (tfd::IsSurfaceDesign(result.design))
  {
    this->Surface->ShowResult(result);
  }
  else
  {
    this->View->ShowResult(result);
  }
}

void MainWindow::closeEvent(QCloseEvent* event)
{
  if (this->AskBeforeClosing && !this->Document.GetUndoStack()->isClean())
  {
    const auto answer = QMessageBox::question(this, "Unsaved changes",
      "The design has changes that are not saved. Save them before closing?",
      QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel);
    if (answer == QMessageBox::Cancel ||
      (answer == QMessageBox::Save &&
        !(this->FileName.isEmpty() ? false : this->SaveTo(this->FileName))))
    {
      event->ignore();
      return;
    }
  }
  event->accept();
}

} // namespace tfddesigner
