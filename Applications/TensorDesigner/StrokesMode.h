// StrokesMode: tfd-designer's strokes on an image (paper 2; docs/designer.md, "Strokes on an
// image"). The document is a scene: the reference image, the strokes drawn over it and the spline
// changes (exactly a strokes file, docs/strokes.md) and the segmentation's Tau and Gamma. Its
// actions (open with an image, stroke, spline, set-strokes) make a new scene of the current one;
// the picture is computed by the same pipeline as `tfd strokes` (StrokeDesign.h).
#ifndef tfd_designer_StrokesMode_h
#define tfd_designer_StrokesMode_h

#include "FieldJob.h"
#include "Raster.h"
#include "StrokeDesign.h"
#include "StrokeSegmentation.h"
#include "StrokesFile.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>

namespace tfddesigner
{

/// What the strokes mode shows and saves. An empty image: the session is in design mode.
struct StrokesScene
{
  std::string image; ///< the reference image's path, as the open action gave it
  std::shared_ptr<const tfd::Raster<float>> pixels; ///< its pixels, read once when opened
  tfd::StrokesDocument strokes; ///< the strokes and spline changes (a strokes file)
  tfd::SegmentationOptions options; ///< Tau and Gamma (tfd strokes' defaults until set)

  bool IsOpen() const { return !this->image.empty(); }
};

/// Whether a path names an image by its suffix (png, jpg, jpeg, tif, tiff, bmp, pgm, ppm; any
/// case): what tfd-designer and File > Open open in the strokes mode.
bool IsImagePath(const std::string& path);

/// Whether an action's name is one of the strokes mode's (stroke, spline, set-strokes).
bool IsStrokesAction(const std::string& name);

/// The scene of {"action": "open", "image": PATH, "strokes": FILE (optional)}: the image read
/// (PNG, JPEG, TIFF, ...), the strokes file's strokes and changes. Throws tfd::Error naming the
/// file and what is wrong with it.
StrokesScene OpenImage(const nlohmann::ordered_json& action);

/// The scene that a stroke, spline or set-strokes action makes of scene. The scene it makes is
/// segmented once here, so a stroke outside the image or a change naming a spline that does not
/// exist is refused now, with its reason (tfd::Error), and nothing changes.
StrokesScene ApplyStrokesAction(const nlohmann::ordered_json& action, const StrokesScene& scene);

/// The reference image of a scene as the filters read it (tfdcli::ImageOf).
vtkSmartPointer<vtkImageData> SceneImage(const StrokesScene& scene);

/// Paper 2's pipeline on the scene, as `tfd strokes` runs it on a strokes file (default colour
/// options); without withField, only the segmentation. Throws tfd::Error.
tfdcli::StrokeDesign ComputeScene(
  const StrokesScene& scene, const tfdcli::StopRequest& stop = {}, bool withField = true);

/// Saves the scene: a .vti path gets the combined field (as tfd strokes -o writes it),
/// any other the strokes file. Atomic; throws tfd::Error.
void SaveScene(const StrokesScene& scene, const std::string& path);

} // namespace tfddesigner

#endif
