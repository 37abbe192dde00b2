#include "DesignFile.h"

#include "AtomicFile.h"
#include "Error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <set>

namespace tfd
{

namespace
{
using Json = nlohmann::json;
using OrderedJson = nlohmann::ordered_json;

const char* KindOf(const Json& j)
{
  return j.type_name();
}

[[noreturn]] void Fail(const std::string& path, const std::string& what)
{
  throw Error((path.empty() ? std::string("design") : path) + ": " + what);
}

std::string Join(const std::string& path, const std::string& key)
{
  return path.empty() ? key : path + "." + key;
}

// Every key of an object must be one of `allowed`.
void CheckKeys(const Json& object, const std::string& path, const std::set<std::string>& allowed,
  const std::string& context)
{
  for (auto it = object.begin(); it != object.end(); ++it)
  {
    if (!allowed.count(it.key()))
    {
      std::string list;
      for (const std::string& k : allowed)
      {
        list += (list.empty() ? "" : ", ") + k;
      }
      Fail(Join(path, it.key()), "unknown key" + context + " (expected one of: " + list + ")");
    }
  }
}

double Number(const Json& j, const std::string& path)
{
  if (!j.is_number())
  {
    Fail(path, std::string("expected a number, got ") + KindOf(j));
  }
  const double v = j.get<double>();
  if (!std::isfinite(v))
  {
    Fail(path, "expected a finite number");
  }
  return v;
}

int Integer(const Json& j, const std::string& path, long long lo, long long hi)
{
  if (!j.is_number_integer())
  {
    Fail(path, std::string("expected an integer, got ") +
        (j.is_number() ? "a fractional number" : KindOf(j)));
  }
  const long long v = j.is_number_unsigned()
    ? static_cast<long long>(std::min<unsigned long long>(j.get<unsigned long long>(),
        static_cast<unsigned long long>(std::numeric_limits<long long>::max())))
    : j.get<long long>();
  if (v < lo || v > hi)
  {
    Fail(path,
      "expected an integer from " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
        std::to_string(v));
  }
  return static_cast<int>(v);
}

template <std::size_t N>
std::array<double, N> Numbers(const Json& j, const std::string& path)
{
  if (!j.is_array() || j.size() != N)
  {
    Fail(path,
      "expected an array of " + std::to_string(N) + " numbers, got " +
        (j.is_array() ? "an array of " + std::to_string(j.size()) : std::string(KindOf(j))));
  }
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i)
  {
    out[i] = Number(j[i], path + "[" + std::to_string(i) + "]");
  }
  return out;
}

Domain ParseDomain(const Json& j, const std::string& path)
{
  if (!j.is_object())
  {
    Fail(path, std::string("expected an object, got ") + KindOf(j));
  }
  Domain d;
  if (j.contains("surface"))
  {
    CheckKeys(j, path, { "surface" }, " for a surface domain");
    if (!j["surface"].is_string() || j["surface"].get<std::string>().empty())
    {
      Fail(path + ".surface", "expected the path of a mesh file (.off, .ply, .obj, .stl, .vtp, .vtk)");
    }
    d.surface = j["surface"].get<std::string>();
    return d;
  }
  CheckKeys(j, path, { "bounds", "resolution", "surface" }, "");
  if (j.contains("bounds"))
  {
    d.bounds = Numbers<4>(j["bounds"], path + ".bounds");
  }
  if (j.contains("resolution"))
  {
    const Json& r = j["resolution"];
    if (!r.is_array() || r.size() != 2)
    {
      Fail(path + ".resolution", "expected an array of 2 integers [nx, ny]");
    }
    for (int k = 0; k < 2; ++k)
    {
      d.resolution[k] = Integer(
        r[k], path + ".resolution[" + std::to_string(k) + "]", 2, MaximumDesignPoints / 2);
    }
  }
  const std::string why = ValidateDomain(d, MaximumDesignPoints);
  if (!why.empty())
  {
    Fail(path, why);
  }
  return d;
}

DesignElement ParseElement(const Json& j, const std::string& path, bool surface)
{
  if (!j.is_object())
  {
    Fail(path, std::string("expected an object, got ") + KindOf(j));
  }
  if (!j.contains("type") || !j["type"].is_string())
  {
    Fail(path + ".type",
      "expected a string: wedge, trisector, node, center, saddle, regular or order");
  }
  DesignElement e;
  const std::string typeName = j["type"].get<std::string>();
  if (!ParseElementType(typeName, e.type))
  {
    Fail(path + ".type",
      "unknown element type '" + typeName +
        "' (expected wedge, trisector, node, center, saddle, regular or order)");
  }
  std::set<std::string> allowed = { "type", "center", "rotation", "scale", "decay" };
  if (e.type == ElementType::Regular)
  {
    allowed.insert({ "direction", "magnitude" });
  }
  else
  {
    allowed.insert("twist");
  }
  if (e.type == ElementType::Order)
  {
    allowed.insert({ "order", "matrix" });
  }
  if (surface)
  {
    allowed.insert("reference");
  }
  CheckKeys(j, path, allowed,
    std::string(" for a ") + typeName + " element" + (surface ? " on a surface" : ""));

  if (j.contains("center"))
  {
    if (surface)
    {
      e.worldCenter = Numbers<3>(j["center"], path + ".center");
    }
    else
    {
      e.center = Numbers<2>(j["center"], path + ".center");
    }
  }
  if (j.contains("reference"))
  {
    e.reference = Numbers<3>(j["reference"], path + ".reference");
    if ((*e.reference)[0] == 0.0 && (*e.reference)[1] == 0.0 && (*e.reference)[2] == 0.0)
    {
      Fail(path + ".reference", "expected a direction, not zero");
    }
  }
  if (j.contains("rotation"))
  {
    e.rotation = Number(j["rotation"], path + ".rotation");
  }
  if (j.contains("scale"))
  {
    e.scale = Number(j["scale"], path + ".scale");
  }
  if (j.contains("decay"))
  {
    e.decay = Number(j["decay"], path + ".decay");
    if (*e.decay < 0.0)
    {
      Fail(path + ".decay", "expected a number >= 0");
    }
  }
  if (j.contains("twist"))
  {
    e.twist = Number(j["twist"], path + ".twist");
  }
  if (j.contains("direction"))
  {
    if (surface)
    {
      e.worldDirection = Numbers<3>(j["direction"], path + ".direction");
      if (e.worldDirection[0] == 0.0 && e.worldDirection[1] == 0.0 && e.worldDirection[2] == 0.0)
      {
        Fail(path + ".direction", "expected a direction, not zero");
      }
    }
    else
    {
      e.direction = Numbers<2>(j["direction"], path + ".direction");
    }
  }
  if (j.contains("magnitude"))
  {
    e.magnitude = Number(j["magnitude"], path + ".magnitude");
  }
  if (j.contains("order"))
  {
    e.order = Integer(j["order"], path + ".order", 1, MaximumOrder);
  }
  if (j.contains("matrix"))
  {
    const Json& m = j["matrix"];
    if (!m.is_array() || m.size() != 2)
    {
      Fail(path + ".matrix", "expected [[a, b], [c, d]]");
    }
    const auto row0 = Numbers<2>(m[0], path + ".matrix[0]");
    const auto row1 = Numbers<2>(m[1], path + ".matrix[1]");
    e.matrix = { row0[0], row0[1], row1[0], row1[1] };
  }
  const std::string why = ValidateElement(e);
  if (!why.empty())
  {
    Fail(path, why);
  }
  return e;
}
InputField ParseInput(const Json& j, const std::string& path, bool surface)
{
  if (!surface)
  {
    Fail(path, "an input field needs a surface domain (\"domain\": {\"surface\": ...})");
  }
  if (!j.is_object())
  {
    Fail(path, std::string("expected an object, got ") + KindOf(j));
  }
  CheckKeys(j, path, { "field", "weight" }, "");
  InputField input;
  if (!j.contains("field") || j["field"] != "curvature")
  {
    Fail(path + ".field", "expected \"curvature\" (the surface's curvature tensor)");
  }
  if (j.contains("weight"))
  {
    input.weight = Number(j["weight"], path + ".weight");
  }
  return input;
}

// A polygon of [x, y] points (N = 2) or, on a surface, a closed polyline of [x, y, z] points.
template <std::size_t N>
std::vector<std::array<double, N>> Polygon(const Json& j, const std::string& path)
{
  if (!j.is_array() || j.size() < 3)
  {
    Fail(path, N == 2 ? "expected a polygon: an array of at least 3 [x, y] points"
                      : "expected a closed polyline on the surface: an array of at least 3 "
                        "[x, y, z] points");
  }
  std::vector<std::array<double, N>> polygon;
  for (std::size_t k = 0; k < j.size(); ++k)
  {
    polygon.push_back(Numbers<N>(j[k], path + "[" + std::to_string(k) + "]"));
  }
  return polygon;
}

// The edit's region, on a surface or in the plane.
void ParseEditRegion(const Json& j, const std::string& path, bool surface, FieldEdit& e)
{
  if (surface)
  {
    e.surfaceRegion = Polygon<3>(j, path);
  }
  else
  {
    e.region = Polygon<2>(j, path);
  }
}

FieldEdit ParseEdit(const Json& j, const std::string& path, bool surface)
{
  if (!j.is_object())
  {
    Fail(path, std::string("expected an object, got ") + KindOf(j));
  }
  static const std::pair<const char*, EditType> types[] = { { "rotate", EditType::Rotate },
    { "reflect", EditType::Reflect }, { "smooth", EditType::Smooth },
    { "cancel", EditType::Cancel }, { "move", EditType::Move } };
  if (!j.contains("type") || !j["type"].is_string())
  {
    Fail(path + ".type", "expected a string: rotate, reflect, smooth, cancel or move");
  }
  const std::string name = j["type"].get<std::string>();
  FieldEdit e;
  bool known = false;
  for (const auto& t : types)
  {
    if (name == t.first)
    {
      e.type = t.second;
      known = true;
    }
  }
  if (!known)
  {
    Fail(path + ".type",
      "unknown edit type '" + name + "' (expected rotate, reflect, smooth, cancel or move)");
  }
  switch (e.type)
  {
    case EditType::Rotate:
    case EditType::Reflect:
      CheckKeys(j, path, { "type", "angle", "region" }, " for a " + name + " edit");
      if (!j.contains("angle"))
      {
        Fail(path + ".angle", "missing (radians)");
      }
      e.angle = Number(j["angle"], path + ".angle");
      if (j.contains("region"))
      {
        ParseEditRegion(j["region"], path + ".region", surface, e);
      }
      break;
    case EditType::Smooth:
      CheckKeys(j, path, { "type", "region", "iterations", "weights" }, " for a smooth edit");
      if (!j.contains("region"))
      {
        Fail(path + ".region", "missing: the polygon to smooth inside");
      }
      ParseEditRegion(j["region"], path + ".region", surface, e);
      if (j.contains("iterations"))
      {
        e.iterations = Integer(j["iterations"], path + ".iterations", 0, 1000000);
      }
      if (j.contains("weights"))
      {
        if (j["weights"] != "cotangent" && j["weights"] != "uniform")
        {
          Fail(path + ".weights", "expected \"cotangent\" or \"uniform\"");
        }
        e.uniform = j["weights"] == "uniform";
      }
      break;
    case EditType::Cancel:
      CheckKeys(j, path, { "type", "points", "radius" }, " for a cancel edit");
      if (!j.contains("points") || !j["points"].is_array() || j["points"].size() != 2)
      {
        Fail(path + ".points", surface
            ? "expected [[x1, y1, z1], [x2, y2, z2]]: near the two points to cancel"
            : "expected [[x1, y1], [x2, y2]]: near the two points to cancel");
      }
      if (surface)
      {
        e.surfaceFirst = Numbers<3>(j["points"][0], path + ".points[0]");
        e.surfaceSecond = Numbers<3>(j["points"][1], path + ".points[1]");
      }
      else
      {
        e.first = Numbers<2>(j["points"][0], path + ".points[0]");
        e.second = Numbers<2>(j["points"][1], path + ".points[1]");
      }
      break;
    case EditType::Move:
      CheckKeys(j, path, { "type", "point", "target", "radius" }, " for a move edit");
      if (!j.contains("point") || !j.contains("target"))
      {
        Fail(path, "a move edit needs \"point\" (near the point to move) and \"target\"");
      }
      if (surface)
      {
        e.surfaceFirst = Numbers<3>(j["point"], path + ".point");
        e.surfaceSecond = Numbers<3>(j["target"], path + ".target");
      }
      else
      {
        e.first = Numbers<2>(j["point"], path + ".point");
        e.second = Numbers<2>(j["target"], path + ".target");
      }
      break;
  }
  if (j.contains("radius"))
  {
    e.radius = Number(j["radius"], path + ".radius");
    if (!(e.radius >= 0.0))
    {
      Fail(path + ".radius", "expected 0 or more: the least radius of the region the edit changes");
    }
  }
  return e;
}
// One element as a design file writes it; surface: with its world-space keys.
OrderedJson ElementJson(const DesignElement& e, bool surface)
{
  OrderedJson o;
  o["type"] = ElementTypeName(e.type);
  if (surface)
  {
    o["center"] = e.worldCenter;
    if (e.reference)
    {
      o["reference"] = *e.reference;
    }
  }
  else
  {
    o["center"] = e.center;
  }
  o["rotation"] = e.rotation;
  o["scale"] = e.scale;
  if (e.decay)
  {
    o["decay"] = *e.decay;
  }
  if (e.type == ElementType::Regular)
  {
    if (surface)
    {
      o["direction"] = e.worldDirection;
    }
    else
    {
      o["direction"] = e.direction;
    }
    o["magnitude"] = e.magnitude;
  }
  else if (e.twist != 0.0)
  {
    o["twist"] = e.twist;
  }
  if (e.type == ElementType::Order)
  {
    o["order"] = e.order;
    o["matrix"] = { { e.matrix[0], e.matrix[1] }, { e.matrix[2], e.matrix[3] } };
  }
  return o;
}
} // namespace

Design ParseDesign(const std::string& text)
{
  Json j;
  try
  {
    j = Json::parse(text);
  }
  catch (const Json::exception& e)
  {
    // nlohmann's message carries the byte position of the problem.
    throw Error(std::string("design: malformed JSON: ") + e.what());
  }
  if (!j.is_object())
  {
    Fail("", std::string("expected a JSON object, got ") + KindOf(j));
  }
  CheckKeys(
    j, "", { "format", "version", "name", "combine", "domain", "decay", "elements", "edits", "input" }, "");
  if (!j.contains("format") || j["format"] != "tfd-design")
  {
    Fail("format", "expected \"tfd-design\"");
  }
  if (!j.contains("version"))
  {
    Fail("version", "missing (this tfd reads version 1)");
  }
  const int version = Integer(j["version"], "version", 1, std::numeric_limits<int>::max());
  if (version != 1)
  {
    Fail("version", std::to_string(version) + " is newer than this tfd reads (1)");
  }
  if (j.contains("name") && !j["name"].is_string())
  {
    Fail("name", std::string("expected a string, got ") + KindOf(j["name"]));
  }

  Design d;
  if (j.contains("name"))
  {
    d.name = j["name"].get<std::string>();
  }
  if (j.contains("combine"))
  {
    const Json& c = j["combine"];
    if (!c.is_string() || !ParseCombination(c.get<std::string>(), d.combine))
    {
      Fail("combine", (c.is_string() ? "unknown combination '" + c.get<std::string>() + "'"
                                     : std::string("expected a string, got ") + KindOf(c)) +
          " (expected \"sum\" or \"exact\")");
    }
  }
  if (j.contains("domain"))
  {
    d.domain = ParseDomain(j["domain"], "domain");
  }
  if (j.contains("decay"))
  {
    d.decay = Number(j["decay"], "decay");
    if (d.decay < 0.0)
    {
      Fail("decay", "expected a number >= 0");
    }
  }
  if (j.contains("input"))
  {
    d.input = ParseInput(j["input"], "input", IsSurfaceDesign(d));
  }
  if (!j.contains("elements") || !j["elements"].is_array())
  {
    Fail("elements", "expected an array of design elements");
  }
  const Json& elements = j["elements"];
  for (std::size_t i = 0; i < elements.size(); ++i)
  {
    d.elements.push_back(
      ParseElement(elements[i], "elements[" + std::to_string(i) + "]", IsSurfaceDesign(d)));
  }
  if (j.contains("edits"))
  {
    const Json& edits = j["edits"];
    if (!edits.is_array())
    {
      Fail("edits", std::string("expected an array, got ") + KindOf(edits));
    }
    for (std::size_t i = 0; i < edits.size(); ++i)
    {
      d.edits.push_back(
        ParseEdit(edits[i], "edits[" + std::to_string(i) + "]", IsSurfaceDesign(d)));
    }
  }
  const std::string why = ValidateCombination(d);
  if (!why.empty())
  {
    Fail("elements", why);
  }
  return d;
}

std::string WriteDesign(const Design& d)
{
  OrderedJson j;
  j["format"] = "tfd-design";
  j["version"] = 1;
  if (!d.name.empty())
  {
    j["name"] = d.name;
  }
  if (d.combine != Combination::Sum)
  {
    j["combine"] = CombinationName(d.combine);
  }
  const bool surface = IsSurfaceDesign(d);
  if (surface)
  {
    j["domain"]["surface"] = d.domain.surface;
  }
  else
  {
    j["domain"]["bounds"] = d.domain.bounds;
    j["domain"]["resolution"] = d.domain.resolution;
  }
  if (d.input)
  {
    j["input"]["field"] = d.input->field;
    j["input"]["weight"] = d.input->weight;
  }
  j["decay"] = d.decay;
  j["elements"] = OrderedJson::array();
  for (const DesignElement& e : d.elements)
  {
    j["elements"].push_back(ElementJson(e, surface));
  }
  j["edits"] = OrderedJson::array();
  for (const FieldEdit& e : d.edits)
  {
    OrderedJson o;
    switch (e.type)
    {
      case EditType::Rotate:
      case EditType::Reflect:
        o["type"] = e.type == EditType::Rotate ? "rotate" : "reflect";
        o["angle"] = e.angle;
        if (!e.region.empty() || !e.surfaceRegion.empty())
        {
          o["region"] = surface ? OrderedJson(e.surfaceRegion) : OrderedJson(e.region);
        }
        break;
      case EditType::Smooth:
        o["type"] = "smooth";
        o["region"] = surface ? OrderedJson(e.surfaceRegion) : OrderedJson(e.region);
        o["iterations"] = e.iterations;
        o["weights"] = e.uniform ? "uniform" : "cotangent";
        break;
      case EditType::Cancel:
        o["type"] = "cancel";
        o["points"] = surface ? OrderedJson({ e.surfaceFirst, e.surfaceSecond })
                              : OrderedJson({ e.first, e.second });
        if (e.radius > 0.0)
        {
          o["radius"] = e.radius;
        }
        break;
      case EditType::Move:
        o["type"] = "move";
        o["point"] = surface ? OrderedJson(e.surfaceFirst) : OrderedJson(e.first);
        o["target"] = surface ? OrderedJson(e.surfaceSecond) : OrderedJson(e.second);
        if (e.radius > 0.0)
        {
          o["radius"] = e.radius;
        }
        break;
    }
    j["edits"].push_back(o);
  }
  return j.dump(2) + "\n";
}

DesignElement ParseDesignElement(const std::string& text, const std::string& path)
{
  Json j;
  try
  {
    j = Json::parse(text);
  }
  catch (const Json::exception& e)
  {
    throw Error(path + ": malformed JSON: " + e.what());
  }
  return ParseElement(j, path, false);
}

std::string WriteDesignElement(const DesignElement& element)
{
  return ElementJson(element, false).dump();
}

Design LoadDesign(const std::string& path)
{
  const std::string text = ReadFile(path);
  try
  {
    return ParseDesign(text);
  }
  catch (const Error& e)
  {
    throw Error(path + ": " + e.what());
  }
}

void SaveDesign(const Design& design, const std::string& path)
{
  WriteFileAtomically(path, WriteDesign(design));
}

} // namespace tfd
