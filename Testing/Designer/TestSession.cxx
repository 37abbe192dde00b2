// The document of tfd-designer without its window: every action is one undoable command, random
// journals undo and redo exactly, a journal replays to the design it made, and bad journals are
// refused with their reason and change nothing.
#include "Session.h"

#include "AtomicFile.h"
#include "DesignFile.h"
#include "Error.h"

#include <QTemporaryDir>
#include <QtTest>

#include <random>

using tfddesigner::Json;
using tfddesigner::Session;

namespace
{
std::string Text(const Session& s)
{
  return tfd::WriteDesign(s.GetDesign());
}

// A random action of every kind the journal knows (but open, cancel and move-point, which the
// file tests cover), with indices that are sometimes out of range and values sometimes refused.
Json RandomAction(std::mt19937& random, const tfd::Design& d)
{
  auto uniform = [&](double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(random);
  };
  auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(random); };
  const int n = static_cast<int>(d.elements.size());
  // One element index in twenty is out of range: refused, nothing changed.
  const int element = pick(20) == 0 ? n + pick(3) : (n > 0 ? pick(n) : 0);
  static const char* types[] = { "wedge", "trisector", "node", "center", "saddle", "regular",
    "order" };
  switch (n == 0 ? 0 : pick(10))
  {
    case 0:
    case 1:
    {
      Json e = { { "type", types[pick(7)] }, { "center", { uniform(-1, 1), uniform(-1, 1) } } };
      if (pick(2))
      {
        e["rotation"] = uniform(-3, 3);
      }
      if (e["type"] == "order")
      {
        e["order"] = 1 + pick(4);
        e["matrix"] = { { 1, uniform(-1, 1) }, { 0, pick(2) ? 1 : -1 } };
      }
      if (e["type"] == "regular" && pick(2))
      {
        e["direction"] = { uniform(-1, 1), uniform(-1, 1) };
      }
      return { { "action", "add" }, { "element", e } };
    }
    case 2:
      return { { "action", "move" }, { "element", element },
        { "to", { uniform(-1, 1), uniform(-1, 1) } } };
    case 3:
      return { { "action", "rotate" }, { "element", element }, { "angle", uniform(-1, 1) } };
    case 4:
    {
      static const char* keys[] = { "scale", "decay", "twist", "magnitude", "order", "type",
        "rotation" };
      const std::string key = keys[pick(7)];
      Json value = uniform(0.1, 3);
      if (key == "order")
      {
        value = 1 + pick(5);
      }
      else if (key == "type")
      {
        value = types[pick(7)];
      }
      else if (key == "decay" && pick(3) == 0)
      {
        value = nullptr;
      }
      return { { "action", "set" }, { "element", element }, { "key", key }, { "value", value } };
    }
    case 5:
      return { { "action", "remove" }, { "element", element } };
    case 6:
      return { { "action", "set-design" }, { "key", "decay" }, { "value", uniform(0.2, 4) } };
    case 7:
    case 8:
      return { { "action", "undo" } };
    default:
      return { { "action", "redo" } };
  }
}
} // namespace

class TestSession : public QObject
{
  Q_OBJECT
private slots:
  void randomJournalsUndoAndRedoExactly();
  void journalReplaysToTheSameDesign();
  void badJournalsAreRefusedAndChangeNothing_data();
  void badJournalsAreRefusedAndChangeNothing();
  void brokenDesignIsRefusedAndChangesNothing();
  void journalFileGrowsWithEveryAction();
  void journalFilesAreChecked();
  void previewIsNotAnAction();
  void imageOpensAndUndoesBackToTheDesign();
};

void TestSession::randomJournalsUndoAndRedoExactly()
{
  for (unsigned seed = 1; seed <= 4; ++seed)
  {
    std::mt19937 random(seed);
    Session session;
    // The stack's own history, kept here: the designs after each command, and where we are.
    std::vector<std::string> states = { Text(session) };
    std::size_t at = 0;
    int done = 0, refused = 0;
    for (int k = 0; k < 200; ++k)
    {
      const Json action = RandomAction(random, session.GetDesign());
      const std::string before = Text(session);
      const std::string name = action["action"];
      try
      {
        session.Perform(action);
      }
      catch (const tfd::Error&)
      {
        ++refused;
        QCOMPARE(Text(session), before); // a refused action changes nothing
        continue;
      }
      ++done;
      if (name == "undo")
      {
        QVERIFY(at > 0);
        --at;
      }
      else if (name == "redo")
      {
        QVERIFY(at + 1 < states.size());
        ++at;
      }
      else
      {
        states.resize(at + 1);
        states.push_back(Text(session));
        ++at;
      }
      QCOMPARE(Text(session), states[at]);
    }
    QVERIFY2(done > 120, "most random actions should be possible");
    QVERIFY(refused > 0);
    QCOMPARE(session.GetJournal().size(), static_cast<std::size_t>(done));
    // Undo all: the initial design; redo all: the newest, byte for byte.
    while (session.GetUndoStack()->canUndo())
    {
      session.Perform(Json{ { "action", "undo" } });
    }
    QCOMPARE(Text(session), states.front());
    while (session.GetUndoStack()->canRedo())
    {
      session.Perform(Json{ { "action", "redo" } });
    }
    QCOMPARE(Text(session), states.back());
    QCOMPARE(session.GetUndoStack()->count(), static_cast<int>(states.size()) - 1);
  }
}

void TestSession::journalReplaysToTheSameDesign()
{
  std::mt19937 random(7);
  Session session;
  for (int k = 0; k < 200; ++k)
  {
    try
    {
      session.Perform(RandomAction(random, session.GetDesign()));
    }
    catch (const tfd::Error&)
    {
    }
  }
  QVERIFY(session.GetDesign().elements.size() > 0);
  // Through the file format and back: the journal alone makes the same design and history.
  const Json journal = tfddesigner::JournalActions(
    Json::parse(tfddesigner::JournalDocument(session.GetJournal()).dump(2)));
  Session again;
  again.Replay(journal);
  QCOMPARE(Text(again), Text(session));
  QCOMPARE(again.GetUndoStack()->count(), session.GetUndoStack()->count());
  QCOMPARE(again.GetUndoStack()->index(), session.GetUndoStack()->index());
}

void TestSession::badJournalsAreRefusedAndChangeNothing_data()
{
  QTest::addColumn<QString>("actions");
  QTest::addColumn<QString>("message");
  const char* wedge = R"({"action": "add", "element": {"type": "wedge", "center": [0.5, 0]}})";
  auto add = [&](const char* name, const std::string& tail, const char* message) {
    QTest::newRow(name) << QString::fromStdString(std::string("[") + wedge + tail + "]")
                        << QString(message);
  };
  add("unknown action", R"(, {"action": "explode"})",
    "actions[1]: unknown action 'explode' (expected one of: add, cancel,");
  add("index out of range", R"(, {"action": "move", "element": 2, "to": [0, 0]})",
    "actions[1]: element: index 2 is out of range (the design has 2 elements)");
  add("negative index", R"(, {"action": "remove", "element": -1})",
    "actions[1]: element: index -1 is out of range");
  add("index not an integer", R"(, {"action": "rotate", "element": 0.5, "angle": 1})",
    "actions[1]: element: expected an element's index (an integer), got number");
  add("broken element", R"(, {"action": "add", "element": {"type": "wedge", "rotaton": 1}})",
    "actions[1]: element.rotaton: unknown key for a wedge element");
  add("unknown type", R"(, {"action": "add", "element": {"type": "vortex"}})",
    "actions[1]: element.type: unknown element type 'vortex'");
  add("bad value", R"(, {"action": "set", "element": 0, "key": "scale", "value": "big"})",
    "actions[1]: elements[0].scale: expected a number, got string");
  add("key of another type",
    R"(, {"action": "set", "element": 0, "key": "direction", "value": [1, 0]})",
    "actions[1]: elements[0].direction: unknown key for a center element");
  add("shared centre when exact",
    R"(, {"action": "add", "element": {"type": "node", "center": [0.5, 0]}})", "actions[1]: ");
  add("missing key", R"(, {"action": "move", "element": 0})",
    "actions[1]: to: missing (the move action needs it)");
  add("unknown action key", R"(, {"action": "undo", "steps": 2})",
    "actions[1]: steps: unknown key for the undo action (it takes none)");
  add("nothing to redo", R"(, {"action": "redo"})", "actions[1]: nothing to redo");
  add("undo past the journal", R"(, {"action": "undo"}, {"action": "undo"})",
    "actions[2]: nothing to undo");
  add("not an object", R"(, 3)", "actions[1]: expected an action object, got number");
  add("missing design file", R"(, {"action": "open", "design": "no/such/design.json"})",
    "actions[1]: cannot open no/such/design.json");
  add("bad design key", R"(, {"action": "set-design", "key": "elements", "value": []})",
    "actions[1]: key: 'elements' is not a design key");
  add("edit not an object", R"(, {"action": "edit", "edit": [1, 2]})",
    "actions[1]: edit: expected an edit object");
  add("region of two corners",
    R"(, {"action": "edit", "edit": {"type": "smooth", "region": [[0, 0], [1, 0]]}})",
    "actions[1]: edits[0].region: ");
  add("bad domain",
    R"(, {"action": "set-design", "key": "domain", "value": {"resolution": [1, 5]}})",
    "actions[1]: domain.resolution[0]: expected an integer from 2");
  // The strokes mode (StrokesMode.h): on Data/Images/shapes.png, 256 x 192.
  const std::string image =
    R"(, {"action": "open", "image": ")" + std::string(TFD_SOURCE_DIR) + R"(/Data/Images/shapes.png"})";
  const std::string stroke = R"(, {"action": "stroke", "points": [[60, 80], [100, 112]]})";
  add("stroke without an image", stroke, "actions[1]: the stroke action needs an image");
  add("open a design and an image", R"(, {"action": "open", "design": "a.json", "image": "b.png"})",
    "actions[1]: expected \"design\": a design file, or \"image\"");
  add("missing image", R"(, {"action": "open", "image": "no/such/image.png"})",
    "actions[1]: cannot ");
  add("stroke outside the image", image + R"(, {"action": "stroke", "points": [[300, 5]]})",
    "actions[2]: stroke 0, point 0 (300.000000, 5.000000) lies outside the 256 x 192 image");
  add("stroke point not a pair", image + R"(, {"action": "stroke", "points": [[1]]})",
    "actions[2]: points[0]: expected [x, y]");
  add("spline that does not exist",
    image + stroke + R"(, {"action": "spline", "region": 1, "spline": 99, "inward": "discontinuous"})",
    "actions[3]: splines[0]: region 1 has ");
  add("spline without a side", image + stroke + R"(, {"action": "spline", "region": 1, "spline": 0})",
    "actions[3]: expected \"inward\", \"outward\" or both");
  add("tau not positive", image + R"(, {"action": "set-strokes", "key": "tau", "value": 0})",
    "actions[2]: value: tau must be > 0");
  add("unknown strokes key", image + R"(, {"action": "set-strokes", "key": "sigma", "value": 1})",
    "actions[2]: key: expected \"tau\" or \"gamma\"");
  add("design action on an image", image + R"(, {"action": "remove", "element": 0})",
    "actions[2]: the remove action edits a design, and the session shows strokes on an image");
}

void TestSession::badJournalsAreRefusedAndChangeNothing()
{
  QFETCH(QString, actions);
  QFETCH(QString, message);
  Session session;
  session.Perform(Json::parse(R"({"action": "add", "element": {"type": "center"}})"));
  const std::string before = Text(session);
  const int commands = session.GetUndoStack()->count();
  QString error;
  try
  {
    session.Replay(Json::parse(actions.toStdString()));
  }
  catch (const tfd::Error& e)
  {
    error = e.what();
  }
  QVERIFY2(error.startsWith(message), qPrintable("got: " + error));
  QCOMPARE(Text(session), before);
  QCOMPARE(session.GetUndoStack()->count(), commands);
  QCOMPARE(session.GetJournal().size(), std::size_t(1));
  QVERIFY(!session.IsStrokesMode());
}

void TestSession::imageOpensAndUndoesBackToTheDesign()
{
  Session session;
  session.Perform(Json::parse(R"({"action": "add", "element": {"type": "wedge"}})"));
  const std::string design = Text(session);
  const std::string image = std::string(TFD_SOURCE_DIR) + "/Data/Images/shapes.png";
  session.Replay(Json::parse(R"([{"action": "open", "image": ")" + image + R"("},
    {"action": "set-strokes", "key": "gamma", "value": 3},
    {"action": "stroke", "points": [[60, 80], [100, 112]]}])"));
  QVERIFY(session.IsStrokesMode());
  QCOMPARE(session.GetScene().pixels->width, 256);
  QCOMPARE(session.GetScene().options.gamma, 3.0);
  QCOMPARE(session.GetScene().strokes.strokes.size(), std::size_t(1));
  for (int k = 0; k < 3; ++k)
  {
    session.Perform(Json{ { "action", "undo" } });
  }
  QVERIFY(!session.IsStrokesMode());
  QCOMPARE(Text(session), design);
  for (int k = 0; k < 3; ++k)
  {
    session.Perform(Json{ { "action", "redo" } });
  }
  QCOMPARE(session.GetScene().strokes.strokes.size(), std::size_t(1));
  QCOMPARE(session.GetScene().strokes.strokes[0].points[1][1], 112.0);
  // "new" leaves the mode, and undo comes back to it.
  session.Perform(Json{ { "action", "new" } });
  QVERIFY(!session.IsStrokesMode());
  session.Perform(Json{ { "action", "undo" } });
  QCOMPARE(session.GetScene().options.gamma, 3.0);
  // An image with a strokes file: its strokes and its spline change.
  session.Perform(Json{ { "action", "open" }, { "image", image },
    { "strokes", std::string(TFD_SOURCE_DIR) + "/Data/Images/shapes.json" } });
  QCOMPARE(session.GetScene().strokes.strokes.size(), std::size_t(2));
  QCOMPARE(session.GetScene().strokes.splines.size(), std::size_t(1));
  QCOMPARE(session.GetScene().strokes.splines[0].region, 2);
}

void TestSession::brokenDesignIsRefusedAndChangesNothing()
{
  QTemporaryDir dir;
  const std::string path = dir.filePath("broken.json").toStdString();
  tfd::WriteFileAtomically(path, R"({"format": "tfd-design", "version": 1, "elements": [)");
  Session session;
  const std::string before = Text(session);
  try
  {
    session.Perform(Json{ { "action", "open" }, { "design", path } });
    QFAIL("a broken design was opened");
  }
  catch (const tfd::Error& e)
  {
    QVERIFY2(
      QString(e.what()).startsWith(QString::fromStdString(path + ": design: malformed JSON")),
      e.what());
  }
  QCOMPARE(Text(session), before);
  QVERIFY(!session.GetUndoStack()->canUndo());
}

void TestSession::journalFileGrowsWithEveryAction()
{
  QTemporaryDir dir;
  const std::string path = dir.filePath("journal.json").toStdString();
  Session session;
  session.SetJournalFile(path);
  QCOMPARE(tfddesigner::LoadJournal(path).size(), std::size_t(0));
  const char* actions[] = { R"({"action": "add", "element": {"type": "trisector"}})",
    R"({"action": "move", "element": 0, "to": [0.25, -0.5]})", R"({"action": "undo"})" };
  for (std::size_t k = 0; k < 3; ++k)
  {
    session.Perform(Json::parse(actions[k]));
    const Json written = tfddesigner::LoadJournal(path);
    QCOMPARE(written.size(), k + 1);
    QCOMPARE(written.back(), Json::parse(actions[k]));
  }
  // A refused action is not written.
  QVERIFY_EXCEPTION_THROWN(
    session.Perform(Json{ { "action", "remove" }, { "element", 4 } }), tfd::Error);
  QCOMPARE(tfddesigner::LoadJournal(path).size(), std::size_t(3));
}

void TestSession::journalFilesAreChecked()
{
  QTemporaryDir dir;
  auto errorOf = [&](const std::string& text) {
    const std::string path = dir.filePath("j.json").toStdString();
    tfd::WriteFileAtomically(path, text);
    try
    {
      tfddesigner::LoadJournal(path);
    }
    catch (const tfd::Error& e)
    {
      return QString(e.what()).mid(static_cast<int>(path.size()) + 2);
    }
    return QString();
  };
  QVERIFY(errorOf("{\"format\": \"tfd-session\"").startsWith("malformed JSON"));
  QCOMPARE(errorOf(R"({"format": "tfd-design", "version": 1, "actions": []})"),
    QString("format: expected \"tfd-session\""));
  QCOMPARE(errorOf(R"({"format": "tfd-session", "version": 2, "actions": []})"),
    QString("version: expected 1 (the version this tfd-designer reads)"));
  QCOMPARE(errorOf(R"({"format": "tfd-session", "version": 1, "actions": {}})"),
    QString("actions: expected an array of actions"));
  QCOMPARE(errorOf(R"({"format": "tfd-session", "version": 1, "actions": [], "x": 1})"),
    QString("x: unknown key (expected one of: actions, format, version)"));
  QCOMPARE(errorOf(R"({"format": "tfd-session", "version": 1, "actions": []})"), QString());
}

void TestSession::previewIsNotAnAction()
{
  Session session;
  session.Perform(Json::parse(R"({"action": "add", "element": {"type": "node"}})"));
  tfd::Design dragged = session.GetDesign();
  dragged.elements[0].center = { 0.3, 0.4 };
  int changes = 0;
  connect(&session, &Session::DesignChanged, [&]() { ++changes; });
  session.Preview(dragged);
  QCOMPARE(session.GetShownDesign().elements[0].center[0], 0.3);
  QCOMPARE(session.GetDesign().elements[0].center[0], 0.0);
  QCOMPARE(session.GetUndoStack()->count(), 1);
  session.ClearPreview();
  QCOMPARE(session.GetShownDesign().elements[0].center[0], 0.0);
  QCOMPARE(changes, 2);
}

QTEST_GUILESS_MAIN(TestSession)
#include "TestSession.moc"
