#include "StrokesFile.h"

#include "AtomicFile.h"
#include "BoundarySplines.h"
#include "Error.h"

#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>

namespace tfd
{

namespace
{
using Json = nlohmann::json;

[[noreturn]] void Reject(const std::string& where, const std::string& what)
{
  throw Error((where.empty() ? std::string("strokes") : where) + ": " + what);
}

std::string Got(const Json& j)
{
  return std::string(", got ") + j.type_name();
}

// Only the listed keys may appear in an object.
void OnlyKeys(const Json& object, const std::string& where, std::initializer_list<const char*> keys)
{
  for (auto it = object.begin(); it != object.end(); ++it)
  {
    bool known = false;
    std::string expected;
    for (const char* k : keys)
    {
      known = known || it.key() == k;
      expected += std::string(expected.empty() ? "" : ", ") + k;
    }
    if (!known)
    {
      Reject(where.empty() ? it.key() : where + "." + it.key(),
        "unknown key (expected one of: " + expected + ")");
    }
  }
}

const Json& ArrayAt(const Json& j, const std::string& where, std::size_t maximum)
{
  if (!j.is_array())
  {
    Reject(where, "expected an array" + Got(j));
  }
  if (j.empty())
  {
    Reject(where, "expected at least one entry, got an empty array");
  }
  if (j.size() > maximum)
  {
    Reject(where, "more than " + std::to_string(maximum) + " entries");
  }
  return j;
}

PixelPoint Point(const Json& j, const std::string& where)
{
  if (!j.is_array() || j.size() != 2)
  {
    Reject(where,
      "expected [x, y]" +
        (j.is_array() ? ", got an array of " + std::to_string(j.size()) : Got(j)));
  }
  PixelPoint p{};
  for (std::size_t d = 0; d < 2; ++d)
  {
    const std::string at = where + "[" + std::to_string(d) + "]";
    if (!j[d].is_number())
    {
      Reject(at, "expected a number" + Got(j[d]));
    }
    p[d] = j[d].get<double>();
    if (!std::isfinite(p[d]))
    {
      Reject(at, "expected a finite number");
    }
  }
  return p;
}

int Label(const Json& j, const std::string& where, int lowest)
{
  if (!j.is_number_integer())
  {
    Reject(
      where, "expected an integer" + (j.is_number() ? std::string(", got a fraction") : Got(j)));
  }
  // nlohmann keeps non-negative literals as unsigned: compare in that domain first.
  const bool tooLarge = j.is_number_unsigned()
    ? j.get<unsigned long long>() > static_cast<unsigned long long>(std::numeric_limits<int>::max())
    : j.get<long long>() > std::numeric_limits<int>::max();
  const long long value = tooLarge ? 0 : j.get<long long>();
  if (tooLarge || value < lowest)
  {
    Reject(where,
      "expected an integer from " + std::to_string(lowest) + " to " +
        std::to_string(std::numeric_limits<int>::max()));
  }
  return static_cast<int>(value);
}

bool Continuity(const Json& j, const std::string& where)
{
  if (j == "continuous")
  {
    return true;
  }
  if (j == "discontinuous")
  {
    return false;
  }
  Reject(where, "expected \"continuous\" or \"discontinuous\"");
}

Stroke ParseStroke(const Json& j, const std::string& where)
{
  if (!j.is_object())
  {
    Reject(where, "expected an object {\"points\": [[x, y], ...]}" + Got(j));
  }
  OnlyKeys(j, where, { "points" });
  if (!j.contains("points"))
  {
    Reject(where + ".points", "missing: the stroke's [x, y] pixel points in drawing order");
  }
  const Json& points = ArrayAt(j["points"], where + ".points", MaximumStrokePoints);
  Stroke s;
  s.points.reserve(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
  {
    s.points.push_back(Point(points[k], where + ".points[" + std::to_string(k) + "]"));
  }
  return s;
}

SplineContinuityChange ParseChange(const Json& j, const std::string& where)
{
  if (!j.is_object())
  {
    Reject(where, "expected an object" + Got(j));
  }
  OnlyKeys(j, where, { "region", "spline", "inward", "outward" });
  for (const char* key : { "region", "spline" })
  {
    if (!j.contains(key))
    {
      Reject(where + "." + key, "missing");
    }
  }
  if (!j.contains("inward") && !j.contains("outward"))
  {
    Reject(where, "expected \"inward\", \"outward\" or both");
  }
  SplineContinuityChange c;
  c.region = Label(j["region"], where + ".region", 1);
  c.spline = Label(j["spline"], where + ".spline", 0);
  if (j.contains("inward"))
  {
    c.setInward = true;
    c.inwardContinuous = Continuity(j["inward"], where + ".inward");
  }
  if (j.contains("outward"))
  {
    c.setOutward = true;
    c.outwardContinuous = Continuity(j["outward"], where + ".outward");
  }
  return c;
}
} // namespace

StrokesDocument ParseStrokes(const std::string& text)
{
  Json j;
  try
  {
    j = Json::parse(text);
  }
  catch (const Json::exception& e)
  {
    throw Error(std::string("strokes: malformed JSON: ") + e.what());
  }
  if (!j.is_object())
  {
    Reject("", "expected a JSON object {\"strokes\": [...]}" + Got(j));
  }
  OnlyKeys(j, "", { "strokes", "splines" });
  if (!j.contains("strokes"))
  {
    Reject("strokes", "missing: the list of strokes");
  }
  StrokesDocument doc;
  const Json& strokes = ArrayAt(j["strokes"], "strokes", MaximumStrokes);
  for (std::size_t k = 0; k < strokes.size(); ++k)
  {
    doc.strokes.push_back(ParseStroke(strokes[k], "strokes[" + std::to_string(k) + "]"));
  }
  if (j.contains("splines"))
  {
    const Json& splines = j["splines"];
    if (!splines.is_array())
    {
      Reject("splines", "expected an array" + Got(splines));
    }
    for (std::size_t k = 0; k < splines.size(); ++k)
    {
      doc.splines.push_back(ParseChange(splines[k], "splines[" + std::to_string(k) + "]"));
    }
  }
  return doc;
}

StrokesDocument ReadStrokesFile(const std::string& path)
{
  const std::string text = ReadFile(path);
  try
  {
    return ParseStrokes(text);
  }
  catch (const Error& e)
  {
    throw Error(path + ": " + e.what());
  }
}

std::string WriteStrokes(const StrokesDocument& document)
{
  // nlohmann writes doubles with the shortest digits that read back to the same value; keys in
  // the order of docs/strokes.md.
  using Ordered = nlohmann::ordered_json;
  auto line = [](const Ordered& j) { return j.dump(); };
  std::string out = "{\"strokes\": [";
  for (std::size_t k = 0; k < document.strokes.size(); ++k)
  {
    Ordered points = Ordered::array();
    for (const PixelPoint& p : document.strokes[k].points)
    {
      points.push_back({ p[0], p[1] });
    }
    out += std::string(k ? ",\n  " : "\n  ") + line(Ordered{ { "points", points } });
  }
  out += "]";
  if (!document.splines.empty())
  {
    out += ",\n \"splines\": [";
    for (std::size_t k = 0; k < document.splines.size(); ++k)
    {
      const SplineContinuityChange& c = document.splines[k];
      Ordered change = { { "region", c.region }, { "spline", c.spline } };
      if (c.setInward)
      {
        change["inward"] = c.inwardContinuous ? "continuous" : "discontinuous";
      }
      if (c.setOutward)
      {
        change["outward"] = c.outwardContinuous ? "continuous" : "discontinuous";
      }
      out += std::string(k ? ",\n  " : "\n  ") + line(change);
    }
    out += "]";
  }
  return out + "}\n";
}

void ApplySplineChanges(const std::vector<SplineContinuityChange>& changes, Segmentation& result)
{
  for (std::size_t k = 0; k < changes.size(); ++k)
  {
    const SplineContinuityChange& c = changes[k];
    const std::string where = "splines[" + std::to_string(k) + "]";
    RegionBoundary* boundary = nullptr;
    for (RegionBoundary& b : result.boundaries)
    {
      if (b.region == c.region)
      {
        boundary = &b;
      }
    }
    if (!boundary)
    {
      throw Error(where + ": region " + std::to_string(c.region) + " does not exist (the " +
        "segmentation has " + std::to_string(result.boundaries.size()) + " region boundaries)");
    }
    if (c.spline < 0 || static_cast<std::size_t>(c.spline) >= boundary->splines.size())
    {
      throw Error(where + ": region " + std::to_string(c.region) + " has " +
        std::to_string(boundary->splines.size()) + " splines, no spline " +
        std::to_string(c.spline));
    }
    LineSingularitySpline& s = boundary->splines[static_cast<std::size_t>(c.spline)];
    if (c.setInward)
    {
      s.inwardContinuous = c.inwardContinuous;
    }
    if (c.setOutward)
    {
      s.outwardContinuous = c.outwardContinuous;
      // On a shared boundary the outward side is the neighbour's inward side.
      for (RegionBoundary& n : result.boundaries)
      {
        if (s.neighbourRegion > 0 && n.region == s.neighbourRegion && s.neighbourSpline >= 0 &&
          static_cast<std::size_t>(s.neighbourSpline) < n.splines.size())
        {
          n.splines[static_cast<std::size_t>(s.neighbourSpline)].inwardContinuous =
            c.outwardContinuous;
        }
      }
    }
  }
  UnifyContinuity(result.boundaries);
}

} // namespace tfd
