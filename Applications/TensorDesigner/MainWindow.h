// MainWindow: tfd-designer's window. A toolbar to place elements, undo and redo, file and view
// actions; the view in the middle; a side panel with the selected element's properties and the
// design's domain and decay; a status bar that says what the last action did or why it was
// refused, and shows a progress bar with a cancel button while the field computes. Every change
// it makes goes through Session::Perform as one journal action.
#ifndef tfd_designer_MainWindow_h
#define tfd_designer_MainWindow_h

#include "FieldWorker.h"
#include "Session.h"

#include <QMainWindow>
#include <QVTKOpenGLNativeWidget.h>
#include <QTimer>

#include <functional>
#include <string>
#include <vector>

class QComboBox;
class QDoubleSpinBox;
class QFormLayout;
class QLabel;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QCheckBox;
class QAction;
class QDockWidget;
class QSlider;
class QStackedWidget;
class QToolBar;
class QVTKOpenGLNativeWidget;

namespace tfddesigner
{

class DesignView;
class StrokesView;
class SurfaceView;

class MainWindow : public QMainWindow
{
  Q_OBJECT
public:
  MainWindow();
  ~MainWindow() override;

  Session* GetSession() { return &this->Document; }
  DesignView* GetView() { return this->View; }
  /// The strokes mode's view (MainWindowStrokes.cxx), shown instead of the design's while the
  /// session shows strokes on an image.
  StrokesView* GetStrokesView() { return this->Strokes; }
  /// The view shown now: the design's, the surface design's or the strokes mode's.
  QVTKOpenGLNativeWidget* GetShownView();
  /// The generation of the field the shown view draws (0: none yet).
  long long GetShownGeneration() const;

  /// Opens a design file (.json) or an image (PNG, JPEG, TIFF, ...: the strokes mode) as one
  /// action; another file is refused with a message, and nothing changes.
  bool Open(const QString& path);
  FieldWorker* GetWorker() { return &this->Worker; }
  /// The view of surface designs (SurfaceView.h), in DesignView's place while one is shown.
  SurfaceView* GetSurfaceView() { return this->Surface; }

  /// Performs an action; a refused one is shown in the status bar. Returns whether it was done,
  /// or, for an edit whose field must sample (Session::ChecksField), sent to the worker to
  /// check: it is performed, or refused in the status bar, when the worker is done.
  bool Do(const Json& action);

  /// The design file the document was last opened from or saved to (empty: none).
  const QString& GetFileName() const { return this->FileName; }
  void SetFileName(const QString& name) { this->FileName = name; }
  /// Saves atomically to path; false (with the reason in the status bar) on failure.
  bool SaveTo(const QString& path);

  /// Whether the view shows the field of the document's current design.
  bool IsUpToDate() const;

  /// Don't ask before closing with unsaved changes (scripted runs).
  void SetAskBeforeClosing(bool ask) { this->AskBeforeClosing = ask; }

  /// The element type the next click in the view places (empty: none).
  void ArmPlacement(const std::string& type) { this->Placing = type; }

  /// Editing by picking: cancels the two picked degenerate points (one "cancel" action);
  /// starts a polygon in the view for a region edit of type "rotate", "reflect" or "smooth"
  /// (one "edit" action when it closes, rotate and reflect by the panel's edit angle).
  bool CancelPickedPoints();
  void ArmRegionEdit(const std::string& type);
  /// The most points of the grid computed while a drag is previewed (DragGridPoints); 0: the
  /// design's own grid.
  void SetDragGridPoints(long long points) { this->DragPoints = points; }

  /// The status bar's message.
  QString GetMessage() const;

protected:
  void closeEvent(QCloseEvent* event) override;

private:
  void BuildToolbar();
  void BuildPanel();
  void RefreshPanel();
  void Recompute();
  void ShowResult(const FieldResult& result);
  void SetElementKey(const char* key, const Json& value);
  // The surface mode (SurfaceMode.cxx): its view beside the planar one, its gestures as actions.
  void BuildSurfaceMode();
  // The strokes mode (MainWindowStrokes.cxx): its view, toolbar and sliders, and the switch
  // between it and the design's view and panel.
  void BuildStrokesMode();
  void ShowMode();

  Session Document;
  FieldWorker Worker;
  DesignView* View = nullptr;
  SurfaceView* Surface = nullptr;
  StrokesView* Strokes = nullptr;
  QStackedWidget* Views = nullptr;
  QToolBar* StrokesBar = nullptr;
  QDockWidget* Panel = nullptr;
  QSlider* Tau = nullptr;
  QSlider* Gamma = nullptr;
  QLabel* Message = nullptr;
  QProgressBar* Progress = nullptr;
  QPushButton* CancelButton = nullptr;
  QTimer ProgressPoll;
  QString FileName;
  std::string Placing;
  std::string RegionEdit; // the edit the polygon being drawn is for
  long long DragPoints = DragGridPoints;
  // An edit whose field the worker is sampling (CheckGeneration 0: none), and while it is
  // adopted, no new computation: its field is shown.
  Json Checking;
  long long CheckGeneration = 0;
  bool Adopting = false;
  QAction* CancelPair = nullptr;
  QDoubleSpinBox* EditAngle = nullptr;
  bool AskBeforeClosing = true;

  // The side panel's editors, refreshed from the design (signals blocked) after every change.
  QComboBox* Type = nullptr;
  QDoubleSpinBox* Center[2] = {};
  QDoubleSpinBox* Rotation = nullptr;
  QDoubleSpinBox* Scale = nullptr;
  QCheckBox* OwnDecay = nullptr;
  QDoubleSpinBox* ElementDecay = nullptr;
  QDoubleSpinBox* Twist = nullptr;
  QDoubleSpinBox* Direction[2] = {};
  QDoubleSpinBox* Magnitude = nullptr;
  QSpinBox* Order = nullptr;
  QDoubleSpinBox* Matrix[4] = {};
  QWidget* ElementBox = nullptr;
  QDoubleSpinBox* Bounds[4] = {};
  QSpinBox* Resolution[2] = {};
  QDoubleSpinBox* Decay = nullptr;
  QComboBox* Combine = nullptr;
};

} // namespace tfddesigner

#endif
