#include "Session.h"

#include "FieldJob.h"
#include "SurfaceMode.h"

#include "AtomicFile.h"
#include "DesignFile.h"
#include "Error.h"

#include <QUndoCommand>

#include <set>

namespace tfddesigner
{

tfd::Design NewDesign()
{
  tfd::Design d;
  d.combine = tfd::Combination::Exact;
  return d;
}

Json JournalDocument(const Json& actions)
{
  Json j;
  j["format"] = "tfd-session";
  j["version"] = 1;
  j["actions"] = actions;
  return j;
}

Json JournalActions(const Json& document)
{
  if (!document.is_object())
  {
    throw tfd::Error(std::string("session: expected a JSON object, got ") + document.type_name());
  }
  // What the document is comes first: a design file given as a journal is told so.
  if (!document.contains("format") || document["format"] != "tfd-session")
  {
    throw tfd::Error("format: expected \"tfd-session\"");
  }
  for (auto it = document.begin(); it != document.end(); ++it)
  {
    if (it.key() != "format" && it.key() != "version" && it.key() != "actions")
    {
      throw tfd::Error(it.key() + ": unknown key (expected one of: actions, format, version)");
    }
  }
  if (!document.contains("version") || document["version"] != 1)
  {
    throw tfd::Error("version: expected 1 (the version this tfd-designer reads)");
  }
  if (!document.contains("actions") || !document["actions"].is_array())
  {
    throw tfd::Error("actions: expected an array of actions");
  }
  return document["actions"];
}

Json LoadJournal(const std::string& path)
{
  const std::string text = tfd::ReadFile(path);
  try
  {
    return JournalActions(Json::parse(text));
  }
  catch (const Json::exception& e)
  {
    throw tfd::Error(path + ": malformed JSON: " + e.what());
  }
  catch (const tfd::Error& e)
  {
    throw tfd::Error(path + ": " + e.what());
  }
}

// One performed action: the designs (and strokes scenes) before and after it, so undo and redo
// give them back exactly.
class DesignCommand : public QUndoCommand
{
public:
  DesignCommand(Session* session, tfd::Design before, tfd::Design after, const QString& text,
    StrokesScene sceneBefore, StrokesScene sceneAfter)
    : QUndoCommand(text)
    , Owner(session)
    , Before(std::move(before))
    , After(std::move(after))
    , SceneBefore(std::move(sceneBefore))
    , SceneAfter(std::move(sceneAfter))
  {
  }
  void undo() override { this->Owner->SetDocumentDesign(this->Before, this->SceneBefore); }
  void redo() override { this->Owner->SetDocumentDesign(this->After, this->SceneAfter); }

private:
  Session* Owner;
  tfd::Design Before;
  tfd::Design After;
  StrokesScene SceneBefore;
  StrokesScene SceneAfter;
};

namespace
{
[[noreturn]] void Fail(const std::string& what)
{
  throw tfd::Error(what);
}

// The keys an action may have besides "action"; the ones it must have come first.
const std::map<std::string, std::pair<std::set<std::string>, std::set<std::string>>>& Vocabulary()
{
  static const std::map<std::string, std::pair<std::set<std::string>, std::set<std::string>>>
    keys = {
      { "new", { {}, {} } },
      { "open", { {}, { "design", "mesh", "image", "strokes" } } }, // one of the first three
      { "stroke", { { "points" }, {} } },
      { "spline", { { "region", "spline" }, { "inward", "outward" } } },
      { "set-strokes", { { "key", "value" }, {} } },
      { "add", { { "element" }, {} } },
      { "move", { { "element", "to" }, {} } },
      { "rotate", { { "element", "angle" }, {} } },
      { "set", { { "element", "key", "value" }, {} } },
      { "set-design", { { "key", "value" }, {} } },
      { "remove", { { "element" }, {} } },
      { "cancel", { { "points" }, { "radius" } } },
      { "move-point", { { "point", "to" }, { "radius" } } },
      { "edit", { { "edit" }, {} } },
      { "undo", { {}, {} } },
      { "redo", { {}, {} } },
    };
  return keys;
}

std::string ActionNames()
{
  std::string names;
  for (const auto& entry : Vocabulary())
  {
    names += (names.empty() ? "" : ", ") + entry.first;
  }
  return names;
}

// Checks the action's shape; returns its name.
std::string CheckAction(const Json& action)
{
  if (!action.is_object())
  {
    Fail(std::string("expected an action object, got ") + action.type_name());
  }
  if (!action.contains("action") || !action["action"].is_string())
  {
    Fail("action: expected a string (one of: " + ActionNames() + ")");
  }
  const std::string name = action["action"].get<std::string>();
  const auto found = Vocabulary().find(name);
  if (found == Vocabulary().end())
  {
    Fail("unknown action '" + name + "' (expected one of: " + ActionNames() + ")");
  }
  const auto& [required, optional] = found->second;
  for (auto it = action.begin(); it != action.end(); ++it)
  {
    if (it.key() != "action" && !required.count(it.key()) && !optional.count(it.key()))
    {
      std::string list;
      for (const auto* set : { &required, &optional })
      {
        for (const std::string& k : *set)
        {
          list += (list.empty() ? "" : ", ") + k;
        }
      }
      Fail(it.key() + ": unknown key for the " + name + " action" +
        (list.empty() ? std::string(" (it takes none)") : " (expected " + list + ")"));
    }
  }
  for (const std::string& k : required)
  {
    if (!action.contains(k))
    {
      Fail(k + ": missing (the " + name + " action needs it)");
    }
  }
  return name;
}

double Number(const Json& j, const std::string& key)
{
  if (!j.is_number() || !std::isfinite(j.get<double>()))
  {
    Fail(key + ": expected a finite number, got " +
      (j.is_number() ? "a non-finite one" : j.type_name()));
  }
  return j.get<double>();
}

std::array<double, 2> Point(const Json& j, const std::string& key)
{
  if (!j.is_array() || j.size() != 2)
  {
    Fail(key + ": expected [x, y]");
  }
  return { Number(j[0], key + "[0]"), Number(j[1], key + "[1]") };
}

std::array<double, 3> Point3(const Json& j, const std::string& key)
{
  if (!j.is_array() || j.size() != 3)
  {
    Fail(key + ": expected [x, y, z] (a point of the surface)");
  }
  return { Number(j[0], key + "[0]"), Number(j[1], key + "[1]"), Number(j[2], key + "[2]") };
}

std::size_t ElementIndex(const Json& j, const tfd::Design& design)
{
  if (!j.is_number_integer())
  {
    Fail(std::string("element: expected an element's index (an integer), got ") + j.type_name());
  }
  const long long i = j.get<long long>();
  if (i < 0 || i >= static_cast<long long>(design.elements.size()))
  {
    Fail("element: index " + std::to_string(i) + " is out of range (the design has " +
      std::to_string(design.elements.size()) + " element" +
      (design.elements.size() == 1 ? "" : "s") + ")");
  }
  return static_cast<std::size_t>(i);
}

// The design with one change made to its design-file document, read back by the core: every
// check a design file gets applies, with its JSON path.
template <typename Change>
tfd::Design ChangedDocument(const tfd::Design& design, Change change)
{
  Json document = Json::parse(tfd::WriteDesign(design));
  change(document);
  return tfd::ParseDesign(document.dump());
}

// What is left of an element when its type changes: the keys every type has, and the twist
// between singular types; the new type's own keys start at their defaults.
Json Retyped(const Json& element, const Json& type)
{
  if (!type.is_string())
  {
    Fail(std::string("value: expected an element type (a string), got ") + type.type_name());
  }
  tfd::ElementType from, to;
  if (!tfd::ParseElementType(type.get<std::string>(), to))
  {
    Fail("value: unknown element type '" + type.get<std::string>() +
      "' (expected wedge, trisector, node, center, saddle, regular or order)");
  }
  tfd::ParseElementType(element["type"].get<std::string>(), from);
  Json out;
  out["type"] = type;
  for (const char* key : { "center", "rotation", "scale", "decay" })
  {
    if (element.contains(key))
    {
      out[key] = element[key];
    }
  }
  if (tfd::IsSingular(from) && tfd::IsSingular(to) && element.contains("twist"))
  {
    out["twist"] = element["twist"];
  }
  return out;
}

void CheckCombination(const tfd::Design& design)
{
  const std::string why = tfd::ValidateCombination(design);
  if (!why.empty())
  {
    Fail(why);
  }
}
} // namespace

Session::Session(QObject* parent)
  : QObject(parent)
  , Design(NewDesign())
{
}

void Session::SetDocumentDesign(const tfd::Design& design, const StrokesScene& scene)
{
  this->Design = design;
  this->Scene = scene;
  if (!this->HasPreview)
  {
    emit this->DesignChanged();
  }
}

void Session::Preview(const tfd::Design& design)
{
  this->PreviewDesign = design;
  this->HasPreview = true;
  emit this->DesignChanged();
}

void Session::ClearPreview()
{
  if (this->HasPreview)
  {
    this->HasPreview = false;
    emit this->DesignChanged();
  }
}

tfd::Design Session::Apply(const Json& action, bool sampleEdits) const
{
  const std::string name = action["action"].get<std::string>();
  const tfd::Design& d = this->Design;
  tfd::Design out = d;
  if (name == "new")
  {
    return NewDesign();
  }
  if (name == "open")
  {
    if (action.contains("design") + action.contains("mesh") + action.contains("image") != 1 ||
      (action.contains("strokes") && !action.contains("image")))
    {
      Fail("expected \"design\": a design file, or \"image\": an image (with \"strokes\": a "
           "strokes file, optionally), or \"mesh\": a surface mesh; one of the three");
    }
    if (action.contains("mesh"))
    {
      if (!action["mesh"].is_string())
      {
        Fail("mesh: expected the path of a mesh file (.off, .ply, .obj, .stl, .vtp, .vtk)");
      }
      return NewSurfaceDesign(action["mesh"].get<std::string>());
    }
    if (!action["design"].is_string())
    {
      Fail("design: expected the path of a design file");
    }
    const std::string path = action["design"].get<std::string>();
    return WithAbsoluteSurface(tfd::LoadDesign(path), path);
  }
  // On a surface, elements are placed at [x, y, z] and checked as a design file's are.
  if (tfd::IsSurfaceDesign(d) && (name == "add" || name == "move"))
  {
    if (name == "add" && !action["element"].is_object())
    {
      Fail("element: expected an element object, as in a surface design file's elements");
    }
    const std::size_t i =
      name == "add" ? d.elements.size() : ElementIndex(action["element"], d);
    const Json to = name == "add" ? Json() : Json(Point3(action["to"], "to"));
    return ChangedDocument(d, [&](Json& document) {
      if (name == "add")
      {
        document["elements"].push_back(action["element"]);
      }
      else
      {
        document["elements"][i]["center"] = to;
      }
    });
  }
  if (name == "add")
  {
    if (!action["element"].is_object())
    {
      Fail("element: expected an element object, as in a design file's elements");
    }
    out.elements.push_back(tfd::ParseDesignElement(action["element"].dump(), "element"));
    CheckCombination(out);
    return out;
  }
  if (name == "move")
  {
    out.elements[ElementIndex(action["element"], d)].center = Point(action["to"], "to");
    CheckCombination(out);
    return out;
  }
  if (name == "rotate")
  {
    out.elements[ElementIndex(action["element"], d)].rotation += Number(action["angle"], "angle");
    return out;
  }
  if (name == "remove")
  {
    out.elements.erase(out.elements.begin() + ElementIndex(action["element"], d));
    return out;
  }
  if (name == "set")
  {
    const std::size_t i = ElementIndex(action["element"], d);
    if (!action["key"].is_string())
    {
      Fail("key: expected an element key (a string)");
    }
    const std::string key = action["key"].get<std::string>();
    return ChangedDocument(d, [&](Json& document) {
      Json& element = document["elements"][i];
      if (key == "type")
      {
        element = Retyped(element, action["value"]);
      }
      else if (key == "decay" && action["value"].is_null())
      {
        element.erase("decay"); // back to the design's decay
      }
      else
      {
        element[key] = action["value"];
      }
    });
  }
  if (name == "set-design")
  {
    if (!action["key"].is_string())
    {
      Fail("key: expected a design key (a string)");
    }
    const std::string key = action["key"].get<std::string>();
    if (key != "name" && key != "combine" && key != "domain" && key != "decay")
    {
      Fail("key: '" + key +
        "' is not a design key set-design changes (expected combine, "
        "decay, domain or name)");
    }
    return ChangedDocument(d, [&](Json& document) { document[key] = action["value"]; });
  }
  // edit, cancel and move-point: the design's edits (paper 1, VI-B), replayed after the
  // elements; the field is sampled once here so an edit that cannot be done is refused now, with
  // its reason.
  if (name == "edit")
  {
    if (!action["edit"].is_object())
    {
      Fail("edit: expected an edit object, as in a design file's edits");
    }
    out = ChangedDocument(d, [&](Json& document) { document["edits"].push_back(action["edit"]); });
    if (sampleEdits)
    {
      tfdcli::SampleDesign(out, nullptr, 0.0);
    }
    return out;
  }
  tfd::FieldEdit edit;
  if (name == "cancel")
  {
    const Json& points = action["points"];
    if (!points.is_array() || points.size() != 2)
    {
      Fail("points: expected [[x1, y1], [x2, y2]]: near the two points to cancel");
    }
    edit.type = tfd::EditType::Cancel;
    edit.first = Point(points[0], "points[0]");
    edit.second = Point(points[1], "points[1]");
  }
  else
  {
    edit.type = tfd::EditType::Move;
    edit.first = Point(action["point"], "point");
    edit.second = Point(action["to"], "to");
  }
  if (action.contains("radius"))
  {
    edit.radius = Number(action["radius"], "radius");
    if (!(edit.radius >= 0.0))
    {
      Fail("radius: expected 0 or more");
    }
  }
  out.edits.push_back(edit);
  if (sampleEdits)
  {
    tfdcli::SampleDesign(out, nullptr, 0.0);
  }
  return out;
}

bool Session::ChecksField(const Json& action)
{
  const Json* name = action.is_object() && action.contains("action") ? &action["action"] : nullptr;
  return name && name->is_string() &&
    (*name == "edit" || *name == "cancel" || *name == "move-point");
}

tfd::Design Session::Planned(const Json& action) const
{
  CheckAction(action);
  return this->Apply(action, false);
}

void Session::Perform(const Json& action)
{
  const std::string name = CheckAction(action);
  if (name == "undo" || name == "redo")
  {
    const bool undo = name == "undo";
    if (undo ? !this->Stack.canUndo() : !this->Stack.canRedo())
    {
      Fail(undo ? "nothing to undo" : "nothing to redo");
    }
    const QString text = undo ? this->Stack.undoText() : this->Stack.redoText();
    undo ? this->Stack.undo() : this->Stack.redo();
    this->Journal.push_back(action);
    this->WriteJournal();
    emit this->ActionPerformed((undo ? "undid " : "redid ") + text);
    return;
  }
  // The strokes mode's actions change the scene; "new" and opening a design leave the mode.
  StrokesScene scene;
  tfd::Design after = this->Design;
  if (name == "open" && action.contains("image") && !action.contains("design") &&
    !action.contains("mesh"))
  {
    scene = OpenImage(action); // throws, changing nothing
  }
  else if (IsStrokesAction(name))
  {
    scene = ApplyStrokesAction(action, this->Scene);
  }
  else if (this->Scene.IsOpen() && name != "new" && name != "open")
  {
    Fail("the " + name + " action edits a design, and the session shows strokes on an image "
         "(open a design, or new, first)");
  }
  else
  {
    after = this->Apply(action);
  }
  this->Adopt(action, std::move(after), std::move(scene));
}

void Session::Adopt(const Json& action, tfd::Design after, StrokesScene scene)
{
  const std::string name = action["action"].get<std::string>();
  QString text = QString::fromStdString(name);
  if (action.contains("element") && action["element"].is_number_integer())
  {
    text += QString(" element %1").arg(action["element"].get<long long>());
  }
  if (name == "edit" && action["edit"].contains("type") && action["edit"]["type"].is_string())
  {
    text += QString(" (%1)").arg(QString::fromStdString(action["edit"]["type"].get<std::string>()));
  }
  this->Stack.push(new DesignCommand(
    this, this->Design, std::move(after), text, this->Scene, std::move(scene)));
  this->Journal.push_back(action);
  this->WriteJournal();
  emit this->ActionPerformed(text);
}

void Session::Replay(const Json& actions)
{
  if (!actions.is_array())
  {
    Fail("actions: expected an array of actions");
  }
  // A dry run on a copy first: a journal that fails anywhere leaves this session untouched.
  auto tryAll = [&actions](Session& session) {
    for (std::size_t k = 0; k < actions.size(); ++k)
    {
      try
      {
        session.Perform(actions[k]);
      }
      catch (const tfd::Error& e)
      {
        throw tfd::Error("actions[" + std::to_string(k) + "]: " + e.what());
      }
    }
  };
  {
    Session dry;
    dry.Design = this->Design;
    dry.Scene = this->Scene;
    tryAll(dry);
  }
  this->Batch = true;
  try
  {
    tryAll(*this);
  }
  catch (...)
  {
    this->Batch = false;
    this->WriteJournal();
    throw;
  }
  this->Batch = false;
  this->WriteJournal();
}

void Session::SetJournalFile(const std::string& path)
{
  this->JournalFile = path;
  this->WriteJournal();
}

void Session::WriteJournal()
{
  if (!this->JournalFile.empty() && !this->Batch)
  {
    tfd::WriteFileAtomically(this->JournalFile, JournalDocument(this->Journal).dump(2) + "\n");
  }
}

} // namespace tfddesigner
