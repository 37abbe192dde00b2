// Session: tfd-designer's document. It holds the design; every change the user makes is one
// action (a JSON object of the session journal, docs/designer.md), performed as one command on
// a QUndoStack, and the actions performed so far are the journal, which is written to a file as
// it grows when the session has one. The GUI, --replay and recovery all go through Perform, so a
// journal replays to exactly the design the user saw.
#ifndef tfd_designer_Session_h
#define tfd_designer_Session_h

#include "Design.h"
#include "StrokesMode.h"

#include <QObject>
#include <QUndoStack>

#include <nlohmann/json.hpp>

#include <string>

namespace tfddesigner
{

using Json = nlohmann::ordered_json;

/// The design a session starts from and "new" makes: no elements, the default domain and decay,
/// combined exact.
tfd::Design NewDesign();

/// The journal document {"format": "tfd-session", "version": 1, "actions": [...]} of actions.
Json JournalDocument(const Json& actions);

/// The actions of a journal document; throws tfd::Error naming what is wrong with it.
Json JournalActions(const Json& document);

/// Reads a journal file (ReadFile + JSON + JournalActions); errors start with the path.
Json LoadJournal(const std::string& path);

class Session : public QObject
{
  Q_OBJECT
public:
  explicit Session(QObject* parent = nullptr);

  const tfd::Design& GetDesign() const { return this->Design; }
  /// The strokes mode's scene (StrokesMode.h); open while the session shows strokes on an image.
  const StrokesScene& GetScene() const { return this->Scene; }
  bool IsStrokesMode() const { return this->Scene.IsOpen(); }
  QUndoStack* GetUndoStack() { return &this->Stack; }

  /// Performs one action of the journal's vocabulary (docs/designer.md): on success it is one
  /// command on the undo stack (undo and redo move on the stack) and the journal's last entry;
  /// otherwise throws tfd::Error saying why, and nothing has changed.
  void Perform(const Json& action);

  /// The actions whose check samples the edited design's field (edit, cancel, move-point): the
  /// window has its worker sample it, off the GUI thread, instead of Perform: Planned makes the
  /// design with every other check (throws tfd::Error, changing nothing), Adopt performs it once
  /// its field sampled.
  static bool ChecksField(const Json& action);
  tfd::Design Planned(const Json& action) const;
  void Adopt(const Json& action, tfd::Design after, StrokesScene scene = StrokesScene());

  /// Performs a journal's actions in order. On the first failure, throws tfd::Error
  /// ("actions[k]: why") after taking back what the journal had done, so the session is as it
  /// was.
  void Replay(const Json& actions);

  /// The actions performed so far (undo and redo included), in order.
  const Json& GetJournal() const { return this->Journal; }

  /// Writes the journal to path after every action from now on (atomically: the file is always
  /// a whole journal); an empty path stops writing. Writes it once now.
  void SetJournalFile(const std::string& path);
  const std::string& GetJournalFile() const { return this->JournalFile; }

  /// Shows design in place of the document's without changing the document (a drag in progress,
  /// which becomes one action when it ends); ClearPreview goes back to the document.
  void Preview(const tfd::Design& design);
  void ClearPreview();
  bool IsPreviewing() const { return this->HasPreview; }
  /// The design to show: the preview while there is one, else the document's.
  const tfd::Design& GetShownDesign() const
  {
    return this->HasPreview ? this->PreviewDesign : this->Design;
  }

signals:
  /// The shown design changed (an action, an undo, a preview).
  void DesignChanged();
  /// An action was added to the journal.
  void ActionPerformed(const QString& summary);

private:
  friend class DesignCommand;
  void SetDocumentDesign(const tfd::Design& design, const StrokesScene& scene);
  // The design an action makes of the current one (undo and redo are not handled here); throws.
  tfd::Design Apply(const Json& action, bool sampleEdits = true) const;
  void WriteJournal();

  tfd::Design Design;
  StrokesScene Scene;
  tfd::Design PreviewDesign;
  bool HasPreview = false;
  QUndoStack Stack;
  Json Journal = Json::array();
  std::string JournalFile;
  bool Batch = false; // in Replay: the journal file is written once, at the end
};

} // namespace tfddesigner

#endif
