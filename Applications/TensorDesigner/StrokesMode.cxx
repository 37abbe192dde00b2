#include "StrokesMode.h"

#include "FieldIO.h"

#include "AtomicFile.h"
#include "Error.h"
#include "ImageFile.h"
#include "StrokeFields.h"

#include "tfdCombinedTensorField.h"

#include "vtkImageData.h"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace tfddesigner
{

namespace
{
using Json = nlohmann::ordered_json;

[[noreturn]] void Fail(const std::string& what)
{
  throw tfd::Error(what);
}

double FiniteNumber(const Json& j, const std::string& key)
{
  if (!j.is_number() || !std::isfinite(j.get<double>()))
  {
    Fail(key + ": expected a finite number, got " +
      (j.is_number() ? "a non-finite one" : j.type_name()));
  }
  return j.get<double>();
}

std::string Path(const Json& action, const char* key, const char* what)
{
  if (!action[key].is_string() || action[key].get<std::string>().empty())
  {
    Fail(std::string(key) + ": expected the path of " + what);
  }
  return action[key].get<std::string>();
}

// A strokes file's piece (a stroke, a spline change) as the file reader reads it, so an action
// is checked exactly as that piece of a file would be, with its path in the action.
tfd::StrokesDocument AsDocument(const Json& strokes, const Json& splines)
{
  Json document = { { "strokes", strokes } };
  if (!splines.is_null())
  {
    document["splines"] = Json::array({ splines });
  }
  return tfd::ParseStrokes(document.dump());
}

// The reader's message without the JSON path of the piece ("strokes[0].points" is the action's
// "points"; "splines[0]: ..." is about the action itself).
std::string WithoutPrefix(const std::string& message, const std::string& piece)
{
  for (const std::string& prefix : { piece + ".", piece + ": " })
  {
    if (message.rfind(prefix, 0) == 0)
    {
      return message.substr(prefix.size());
    }
  }
  return message;
}
} // namespace

bool IsImagePath(const std::string& path)
{
  const std::size_t dot = path.find_last_of('.');
  if (dot == std::string::npos || path.find_first_of("/\\", dot) != std::string::npos)
  {
    return false;
  }
  std::string suffix = path.substr(dot + 1);
  std::transform(suffix.begin(), suffix.end(), suffix.begin(),
    [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const char* image : { "png", "jpg", "jpeg", "tif", "tiff", "bmp", "pgm", "ppm" })
  {
    if (suffix == image)
    {
      return true;
    }
  }
  return false;
}

bool IsStrokesAction(const std::string& name)
{
  return name == "stroke" || name == "spline" || name == "set-strokes";
}

StrokesScene OpenImage(const Json& action)
{
  StrokesScene scene;
  scene.image = Path(action, "image", "an image (PNG, JPEG, TIFF, ...)");
  scene.pixels = std::make_shared<const tfd::Raster<float>>(tfd::ReadImageFile(scene.image));
  if (action.contains("strokes"))
  {
    scene.strokes = tfd::ReadStrokesFile(Path(action, "strokes", "a strokes file"));
    ComputeScene(scene, {}, false); // its strokes lie on the image, its changes name splines
  }
  return scene;
}

StrokesScene ApplyStrokesAction(const Json& action, const StrokesScene& scene)
{
  const std::string name = action["action"].get<std::string>();
  if (!scene.IsOpen())
  {
    Fail("the " + name + " action needs an image: open one first ({\"action\": \"open\", "
         "\"image\": PATH})");
  }
  StrokesScene out = scene;
  if (name == "stroke")
  {
    try
    {
      const tfd::StrokesDocument one = AsDocument(Json::array({ { { "points", action["points"] } } }), nullptr);
      out.strokes.strokes.push_back(one.strokes.front());
    }
    catch (const tfd::Error& e)
    {
      Fail(WithoutPrefix(e.what(), "strokes[0]"));
    }
  }
  else if (name == "spline")
  {
    Json change = action;
    change.erase("action");
    try
    {
      out.strokes.splines.push_back(
        AsDocument(Json::array({ { { "points", { { 0, 0 } } } } }), change).splines.front());
    }
    catch (const tfd::Error& e)
    {
      Fail(WithoutPrefix(e.what(), "splines[0]"));
    }
  }
  else
  {
    if (!action["key"].is_string() || (action["key"] != "tau" && action["key"] != "gamma"))
    {
      Fail("key: expected \"tau\" or \"gamma\"");
    }
    const double value = FiniteNumber(action["value"], "value");
    if (action["key"] == "tau")
    {
      if (!(value > 0.0))
      {
        Fail("value: tau must be > 0");
      }
      out.options.tau = value;
    }
    else
    {
      if (!(value >= 0.0))
      {
        Fail("value: gamma must be >= 0");
      }
      out.options.gamma = value;
    }
  }
  try
  {
    if (!out.strokes.strokes.empty() || !out.strokes.splines.empty())
    {
      ComputeScene(out, {}, false);
    }
  }
  catch (const tfd::Error& e)
  {
    // The segmentation's own words, without the filter's name: "strokes[2]: point 4 ..."
    Fail(WithoutPrefix(e.what(), "segmentation"));
  }
  return out;
}

vtkSmartPointer<vtkImageData> SceneImage(const StrokesScene& scene)
{
  if (!scene.pixels)
  {
    Fail("no image is open");
  }
  return tfdcli::ImageOf(*scene.pixels);
}

tfdcli::StrokeDesign ComputeScene(
  const StrokesScene& scene, const tfdcli::StopRequest& stop, bool withField)
{
  if (scene.strokes.strokes.empty())
  {
    Fail(scene.strokes.splines.empty() ? "no strokes yet: drag over the image to draw one"
                                       : "a spline change needs a stroke's region first");
  }
  return tfdcli::DesignFromStrokes(
    SceneImage(scene), scene.strokes, scene.options, tfd::StrokeFieldOptions(), stop, withField);
}

void SaveScene(const StrokesScene& scene, const std::string& path)
{
  const std::string extension = path.size() >= 4 ? path.substr(path.size() - 4) : "";
  if (extension == ".vti")
  {
    const tfdcli::StrokeDesign design = ComputeScene(scene);
    tfdcli::WriteField(design.field->GetOutput(), path);
    return;
  }
  if (scene.strokes.strokes.empty())
  {
    Fail("no strokes to save yet (a strokes file holds at least one)");
  }
  tfd::WriteFileAtomically(path, tfd::WriteStrokes(scene.strokes));
}

} // namespace tfddesigner
