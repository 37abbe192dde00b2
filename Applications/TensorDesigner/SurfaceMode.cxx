#include "SurfaceMode.h"

#include "DesignView.h"
#include "MainWindow.h"
#include "StrokesView.h"
#include "SurfaceView.h"

#include "FieldJob.h"

#include "Error.h"
#include "tfdSurfaceFieldIO.h"

#include "vtkPolyData.h"

#include <QFileInfo>
#include <QStackedWidget>

#include <filesystem>
#include <map>
#include <mutex>
#include <utility>

namespace tfddesigner
{

namespace
{
namespace fs = std::filesystem;

std::string Absolute(const fs::path& path)
{
  return fs::absolute(path).lexically_normal().string();
}
} // namespace

bool IsMeshFile(const std::string& path)
{
  const QString suffix = QFileInfo(QString::fromStdString(path)).suffix().toLower();
  for (const char* mesh : { "off", "ply", "obj", "stl", "vtp", "vtk" })
  {
    if (suffix == mesh)
    {
      return true;
    }
  }
  return false;
}

tfd::Design NewSurfaceDesign(const std::string& meshPath)
{
  tfd::Design d;
  d.combine = tfd::Combination::Sum;
  d.domain.surface = Absolute(meshPath);
  try
  {
    SurfaceOf(d); // refused here, with its reason, rather than when the field is computed
  }
  catch (const tfd::Error& e)
  {
    // Named as the user named it.
    std::string why = e.what();
    for (std::size_t at = why.find(d.domain.surface); at != std::string::npos;
         at = why.find(d.domain.surface, at + meshPath.size()))
    {
      why.replace(at, d.domain.surface.size(), meshPath);
    }
    throw tfd::Error(why);
  }
  return d;
}

tfd::Design WithAbsoluteSurface(const tfd::Design& design, const std::string& designPath)
{
  if (!tfd::IsSurfaceDesign(design))
  {
    return design;
  }
  tfd::Design d = design;
  const fs::path named(design.domain.surface);
  d.domain.surface =
    Absolute(named.is_absolute() ? named : fs::absolute(designPath).parent_path() / named);
  SurfaceOf(d);
  return d;
}

tfd::Design ForSaving(const tfd::Design& design, const std::string& savePath)
{
  if (!tfd::IsSurfaceDesign(design))
  {
    return design;
  }
  tfd::Design d = design;
  const fs::path folder = fs::path(Absolute(savePath)).parent_path();
  d.domain.surface = fs::path(Absolute(design.domain.surface)).lexically_relative(folder).string();
  return d;
}

vtkSmartPointer<vtkPolyData> SurfaceOf(const tfd::Design& design)
{
  // A few meshes: the one shown, and those undo may go back to.
  static std::mutex mutex;
  static std::map<std::pair<std::string, bool>, vtkSmartPointer<vtkPolyData>> kept;
  const std::pair<std::string, bool> key(design.domain.surface, design.input.has_value());
  std::lock_guard<std::mutex> lock(mutex);
  const auto found = kept.find(key);
  if (found != kept.end())
  {
    return found->second;
  }
  vtkSmartPointer<vtkPolyData> mesh;
  try
  {
    mesh = tfdcli::DesignSurface(design, "");
  }
  catch (const tfd::Error& e)
  {
    const std::string why = e.what();
    throw tfd::Error(why.find(design.domain.surface) == std::string::npos
        ? design.domain.surface + ": " + why
        : why);
  }
  tfd::SurfaceMesh checked;
  const std::string why = tfd::ReadSurfaceMesh(mesh, checked);
  if (!why.empty())
  {
    throw tfd::Error(design.domain.surface + ": not a surface TFD can use: " + why);
  }
  if (kept.size() >= 4)
  {
    kept.erase(kept.begin());
  }
  kept.emplace(key, mesh);
  return mesh;
}

// The window's surface mode: the surface view takes the planar view's place while the shown
// design is on a surface, and its gestures become the same actions as the planar view's, with
// [x, y, z] points.
void MainWindow::BuildSurfaceMode()
{
  this->Surface = new SurfaceView(&this->Document, this);
  this->Views->addWidget(this->Surface);
  connect(&this->Document, &Session::DesignChanged, this, [this]() {
    QWidget* view = this->GetShownView();
    if (this->Views->currentWidget() != view)
    {
      this->Views->setCurrentWidget(view);
    }
  });
  // The panel edits the planar view's selection: the surface view's is kept there too.
  connect(this->Surface, &SurfaceView::ElementPicked, this, [this](int i) {
    this->View->SetSelected(i);
    this->RefreshPanel();
  });
  connect(this->Surface, &SurfaceView::ClickedAt, this, [this](double x, double y, double z) {
    if (this->Placing.empty())
    {
      this->Surface->SetSelected(-1);
      this->View->SetSelected(-1);
      this->RefreshPanel();
      return;
    }
    const Json element = { { "type", this->Placing }, { "center", { x, y, z } } };
    if (this->Do(Json{ { "action", "add" }, { "element", element } }))
    {
      const int added = static_cast<int>(this->Document.GetDesign().elements.size()) - 1;
      this->Surface->SetSelected(added);
      this->View->SetSelected(added);
    }
    this->Placing.clear();
    this->RefreshPanel();
  });
  connect(this->Surface, &SurfaceView::MoveRequested, this,
    [this](int i, double x, double y, double z) {
      this->Do(Json{ { "action", "move" }, { "element", i }, { "to", { x, y, z } } });
      this->Document.ClearPreview();
    });
  // Turning, removing and scaling are the planar view's gestures, whatever the view.
  connect(this->Surface, &SurfaceView::RotateRequested, this->View, &DesignView::RotateRequested);
  connect(this->Surface, &SurfaceView::ScaleRequested, this->View, &DesignView::ScaleRequested);
  connect(this->Surface, &SurfaceView::RemoveRequested, this, [this](int i) {
    if (this->Do(Json{ { "action", "remove" }, { "element", i } }))
    {
      this->Surface->SetSelected(-1);
      this->View->SetSelected(-1);
    }
  });
}

QVTKOpenGLNativeWidget* MainWindow::GetShownView()
{
  if (this->Document.IsStrokesMode())
  {
    return this->Strokes;
  }
  if (tfd::IsSurfaceDesign(this->Document.GetShownDesign()))
  {
    return this->Surface;
  }
  return this->View;
}

long long MainWindow::GetShownGeneration() const
{
  if (this->Document.IsStrokesMode())
  {
    return this->Strokes->GetShownGeneration();
  }
  return tfd::IsSurfaceDesign(this->Document.GetShownDesign())
    ? this->Surface->GetShownGeneration()
    : this->View->GetShownGeneration();
}

} // namespace tfddesigner
