// Picture: an offscreen rendering of a tensor field as major-eigenvector glyphs over its
// anisotropy, with the design's elements marked and optionally its topology, written to PNG.
// (The IBFV texture will take the glyphs' place as the default picture.)
#ifndef tfd_Picture_h
#define tfd_Picture_h

#include <string>

class vtkDataSet;
class vtkPolyData;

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
  /// Topology overlays (may be null): degenerate points as dots coloured by type (yellow
  /// wedges, blue trisectors, as in the paper) with a legend, separatrices as lines.
  vtkPolyData* degeneratePoints = nullptr;
  vtkPolyData* separatrices = nullptr;
};

/// Throws tfd::Error, saying what to do, when there is no X display to render pictures with.
/// Commands call it before any work, so a run that cannot finish writes nothing.
void RequireDisplay();

/// Renders field (with the contract's MajorEigenvector and Anisotropy arrays) and the elements of
/// design (may be null) to png, atomically. Throws tfd::Error when there is no display to render
/// with or the file cannot be written.
void RenderFieldPicture(vtkDataSet* field, const tfd::Design* design, const std::string& png,
  const PictureOptions& options);

} // namespace tfdcli

#endif
