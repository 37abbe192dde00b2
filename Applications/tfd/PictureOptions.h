// PictureOptions: the picture options `tfd render`, `tfd field --picture` and `tfd strokes
// --render` share (one picture style): texture, overlays, the image beneath, the animation.
#ifndef tfd_PictureOptions_h
#define tfd_PictureOptions_h

#include "Picture.h"

#include "vtkImageData.h"
#include "vtkSmartPointer.h"

namespace tfdcli
{

class CommandLine;

/// Declares --cpu, --frames, --animation, --minor, --seed, --grey, --streak-length, --contrast,
/// --no-points, --no-separatrices and, when withImage, --image.
void DeclarePictureOptions(CommandLine& cl, bool withImage);

/// The options as given, with the image of --image read (kept alive by the returned holder).
/// Throws UsageError for a value out of range, tfd::Error for an unreadable image.
struct PictureRequest
{
  PictureOptions options;
  bool cpu = false;
  vtkSmartPointer<vtkImageData> image;
};
PictureRequest ReadPictureOptions(const CommandLine& cl);

/// Draws field as the request says (GPU unless --cpu), writes png and prints the picture's
/// summary line when its overlays were sized down or thinned.
void DrawPicture(vtkDataSet* field, const tfd::Design* design, const std::string& png,
  PictureRequest& request, std::ostream& os);

} // namespace tfdcli

#endif
