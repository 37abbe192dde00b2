// Fuzz target: the strokes file (Filters/Core/Strokes/StrokesFile.cxx), and what `tfd strokes`
// does with strokes it accepted: segment an image with them, apply the file's spline changes,
// and build the combined tensor field of the regions.
#include "FuzzTarget.h"

#include "StrokeFields.h"
#include "StrokeSegmentation.h"
#include "StrokesFile.h"

#include <string>
#include <vector>

namespace
{
// A small grey picture, made once: a dark disk and a light square on a mid-grey ground, 48 x 40
// pixels, so strokes have regions to find and an input takes milliseconds.
const tfd::Raster<float>& Picture()
{
  static const tfd::Raster<float> picture = [] {
    tfd::Raster<float> image(48, 40, 1, 128.0f);
    for (int y = 0; y < image.height; ++y)
    {
      for (int x = 0; x < image.width; ++x)
      {
        if ((x - 14) * (x - 14) + (y - 20) * (y - 20) <= 81)
        {
          image(x, y) = 30.0f;
        }
        else if (x >= 28 && x <= 42 && y >= 8 && y <= 30)
        {
          image(x, y) = 220.0f;
        }
      }
    }
    return image;
  }();
  return picture;
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  const std::string text(reinterpret_cast<const char*>(data), size);
  tfd::fuzz::Run([&] {
    const tfd::StrokesDocument document = tfd::ParseStrokes(text);
    // Strokes outside the picture and changes to splines that do not exist are rejected here
    // with a tfd::Error, as `tfd strokes` rejects them for its image.
    tfd::Segmentation segmentation =
      tfd::SegmentStrokes(Picture(), document.strokes, tfd::SegmentationOptions{});
    tfd::ApplySplineChanges(document.splines, segmentation);
    std::vector<tfd::LineSingularitySpline> splines;
    for (const tfd::RegionBoundary& boundary : segmentation.boundaries)
    {
      splines.insert(splines.end(), boundary.splines.begin(), boundary.splines.end());
    }
    const tfd::CombinedTensorField field = tfd::fuzz::Accepted("the stroke field", [&] {
      return tfd::StrokeTensorField(Picture(), segmentation.regions, splines, document.strokes,
        segmentation.strokeRegions);
    });
    tfd::fuzz::Check(field.tensors.size() ==
        static_cast<std::size_t>(Picture().width) * static_cast<std::size_t>(Picture().height),
      "the stroke field does not cover the picture");
  });
  return 0;
}
