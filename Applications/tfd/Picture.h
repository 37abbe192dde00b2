// Picture: an offscreen rendering of a tensor field as major-eigenvector glyphs over its
// anisotropy, with the design's elements marked, written to PNG. (The IBFV texture will take
// its place as the default picture.)
#ifndef tfd_Picture_h
#define tfd_Picture_h

#include <string>

class vtkDataSet;

namespace tfd
{
struct Design;
}

namespace tfdcli
{

struct PictureOptions
{
  int width = 900; ///< pixels; the height follows the field's aspect ratio
  std::string title;
};

/// Renders field (with the contract's MajorEigenvector and Anisotropy arrays) and the elements of
/// design (may be null) to png, atomically. Throws tfd::Error when there is no display to render
/// with or the file cannot be written.
void RenderFieldPicture(vtkDataSet* field, const tfd::Design* design, const std::string& png,
  const PictureOptions& options);

} // namespace tfdcli

#endif
