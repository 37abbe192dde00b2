// Picture: an offscreen rendering of a tensor field, with the design's elements marked and
// optionally its topology, written to PNG. Every planar picture (tfd render, tfd field
// --picture, tfd strokes --render, tfd demo) is the same IBFV texture, on the GPU or the CPU,
// coloured by the anisotropy or laid over an image, with overlays sized for their number and a
// key to them.
#ifndef tfd_Picture_h
#define tfd_Picture_h

#include "FieldJob.h" // for StopRequest

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class tfdIBFVMapper;
class vtkActor;
class vtkAlgorithm;
class vtkDataSet;
class vtkImageData;
class vtkLookupTable;
class vtkPolyDataMapper;
class vtkPolyData;
class vtkRenderer;

namespace tfd
{
struct Design;
struct IBFVParameters;
}

namespace tfdcli
{

/// How the IBFV texture of a picture is made (tfdIBFVImage's parameters the command line sets).
struct TextureOptions
{
  int frames = 0;          ///< animation frames after the warm-up
  bool minorField = false; ///< follow the minor eigenvector
  unsigned int seed = 1;   ///< noise seed
  bool color = true;       ///< multiply by the anisotropy's colour
  /// The streaks' length in pixels; 0 follows the picture's size (tfd::ScaleIBFVParameters:
  /// about 19 pixels at 512, 4% of the larger side).
  double streakLength = 0.0;
  /// The contrast stretch; 0 is automatic (2 at the default streak length, more for longer ones).
  double contrast = 0.0;
};

/// The IBFV parameters of a picture of pw x ph pixels with options (the mapper's and the CPU
/// filter's, the same for both).
tfd::IBFVParameters PictureIBFVParameters(int pw, int ph, const TextureOptions& options,
  bool overImage);

struct PictureOptions
{
  int width = 900; ///< pixels
  int height = 0;  ///< pixels; 0: follows the field's aspect ratio
  std::string title;
  /// Topology overlays (may be null): degenerate points as dots coloured by type (yellow
  /// wedges, blue trisectors, as in the paper) with a legend, separatrices as lines.
  vtkPolyData* degeneratePoints = nullptr;
  vtkPolyData* separatrices = nullptr;
  /// An image over the field's bounds (an IBFV picture, grey or RGB scalars) drawn instead of
  /// the glyphs and the anisotropy wash.
  vtkImageData* texture = nullptr;
  /// Or draw the IBFV texture on the GPU (tfdIBFVMapper) with these options.
  bool gpuTexture = false;
  TextureOptions gpu;
  /// A surface's texture (with gpuTexture) computed on the CPU and only drawn with OpenGL
  /// (tfdIBFVMapper::ComputeOnCPU): the same picture without floating point render targets.
  bool surfaceTextureOnCpu = false;
  /// Leave the degenerate points' markers or the separatrices out (the points still tell which
  /// elements lost theirs).
  bool showPoints = true;
  bool showSeparatrices = true;
  /// An image on the field's grid (point scalars, grey or RGB, 0..255) drawn beneath the
  /// texture instead of the anisotropy's colours.
  vtkImageData* image = nullptr;
  /// Stroke designs (may be null): the user's strokes, the region boundaries and the splines
  /// (with their Type cell array: 0 dual, 1 single, 2 separatrix), in the field's coordinates.
  vtkPolyData* strokes = nullptr;
  vtkPolyData* boundaries = nullptr;
  vtkPolyData* splines = nullptr;
  /// A folder to write the animation's frames to (frame-0000.png ...), with gpu.frames + 1
  /// frames (the first the picture itself); empty: none.
  std::string animation;
  /// Surfaces: the camera turned from the default view by this azimuth and elevation (degrees).
  double viewAzimuth = 0.0, viewElevation = 0.0;
};

/// What RenderFieldPicture drew, for the summary: how the overlays were sized for their number.
struct PictureReport
{
  long long points = 0;          ///< degenerate points drawn
  double markerPixels = 0.0;     ///< their markers' diameter in pixels
  long long separatrices = 0;    ///< separatrices in the topology
  long long separatrixStride = 1; ///< every stride-th of them drawn
  int cancelledElements = 0;     ///< singular elements without their point (drawn crossed out)
  int frames = 0;                ///< animation frames written
  bool titleCut = false;         ///< the title did not fit on three lines and lost its middle
};

/// The summary line of a picture whose overlays were made smaller or thinned for their number
/// ("" when they were drawn at full size).
std::string PictureSummary(const PictureReport& report);

/// The font size (points) and the text of a title that fits a picture pw pixels wide: on one
/// line at the largest size from 16 down to 12, else wrapped at spaces onto up to three lines
/// at 12 down to 9, else at 9 cut in its middle with "...". textWidth (if given) gets the
/// widest line's width in pixels.
std::string FitTitle(const std::string& title, int pw, int& fontSize, int* textWidth = nullptr);

/// The picture's size in pixels for field: options.width by options.height, or by the field's
/// aspect ratio when height is 0, each clamped to [64, 8192].
void PictureSize(vtkDataSet* field, const PictureOptions& options, int& width, int& height);


/// The IBFV texture of field (CPU path), with one pixel per screen pixel of a picture of
/// pw x ph pixels showing the field's bounds. Throws tfd::Error with the filter's reason.
vtkSmartPointer<vtkImageData> MakeTexture(
  vtkDataSet* field, int pw, int ph, const TextureOptions& options);

/// Throws tfd::Error, saying what to do, when there is no X display to render pictures with.
/// Commands call it before any work, so a run that cannot finish writes nothing.
void RequireDisplay();

/// Renders field (with the contract's MajorEigenvector and Anisotropy arrays) and the elements of
/// design (may be null) to png, atomically. Throws tfd::Error when there is no display to render
/// with, the GPU texture cannot be drawn in it, or the file cannot be written.
PictureReport RenderFieldPicture(vtkDataSet* field, const tfd::Design* design,
  const std::string& png, const PictureOptions& options);

/// The texture-only picture without a display (tfd render --cpu --no-overlays): the CPU
/// texture of the part of the field a pw x ph picture shows, written to png.
void WriteTexturePicture(vtkDataSet* field, const PictureOptions& options, const std::string& png);

/// Renders a surface field (a vtkPolyData in 3D with the contract's Anisotropy) shaded and
/// washed by its anisotropy, with field lines (hyperstreamlines, may be null) drawn on it or,
/// with options.gpuTexture, the IBFV texture in screen space (tfdIBFVMapper), the
/// topology overlays of options as spheres and lines, seen from the front-right-above of its
/// bounding box, to png, atomically. Throws tfd::Error as RenderFieldPicture does.
void RenderSurfacePicture(vtkPolyData* field, vtkPolyData* fieldLines, const std::string& png,
  const PictureOptions& options);

/// The colours of degenerate point types (by tfd::DegenerateType code), and a legend of the
/// types present in points (with a Type array) in the lower left corner of a picture ph high.
vtkSmartPointer<vtkLookupTable> PointTypeTable();
/// The points (with a Type array) as copies of marker's output `size` across, coloured by type.
vtkSmartPointer<vtkActor> PointMarkers(vtkPolyData* points, vtkAlgorithm* marker, double size);
void AddPointLegend(vtkRenderer* renderer, vtkPolyData* points, int ph);

/// The anisotropy (major minus minor eigenvalue) as a light colour wash: a log scale over three
/// decades below the field's largest value, since decaying basis fields span many orders of
/// magnitude.
vtkSmartPointer<vtkLookupTable> AnisotropyTable(vtkDataSet* field);

/// The pieces of a picture, for views that keep their own renderer (tfd-designer):

/// The element handles: per element type present, one actor of outlined squares (singular
/// elements, turned by their rotation) or arrows (regular elements, along rotation + direction)
/// at the centres, `size` world units across, coloured by type.
std::vector<vtkSmartPointer<vtkActor>> ElementHandles(const tfd::Design& design, double size);

/// Adds the topology overlays (either may be null): separatrices as lines (major red, minor
/// green), degenerate points as dots `size` across coloured by type, and a legend of the types
/// present no taller than a third of a view ph pixels high.
void AddTopology(vtkRenderer* renderer, vtkPolyData* degeneratePoints, vtkPolyData* separatrices,
  double size, int ph);

/// The pieces of a surface picture, for views that keep their own renderer (tfd-designer):

/// The length of the diagonal of bounds (xmin, xmax, ymin, ymax, zmin, zmax), at least 1e-12.
double BoundsDiagonal(const double bounds[6]);

/// The actor of a surface field drawn by mapper (a tfdIBFVMapper or a plain one), shaded, and
/// washed by the anisotropy's colour when colour is set and the field has it.
vtkSmartPointer<vtkActor> SurfaceFieldActor(
  vtkPolyDataMapper* mapper, vtkPolyData* field, bool colour);

/// Adds the topology of a surface field (either may be null): separatrices as lines (major red,
/// minor green), degenerate points as balls 2% of the diagonal across coloured by type, and
/// their legend in a view ph pixels high.
void AddSurfaceTopology(vtkRenderer* renderer, vtkPolyData* degeneratePoints,
  vtkPolyData* separatrices, double diagonal, int ph);

/// The camera of a surface picture: from the front, right and above of bounds, turned by azimuth
/// and elevation (degrees), the bounds fitted in.
void SetSurfaceCamera(vtkRenderer* renderer, const double bounds[6], double azimuth,
  double elevation);

/// A surface design's element handles: per element, a ball `size` across at its world-space
/// centre, coloured by type; the element `selected` (-1: none) larger, with a black ring.
std::vector<vtkSmartPointer<vtkActor>> SurfaceElementHandles(
  const tfd::Design& design, double size, int selected);

/// The planar surface of field that tfdIBFVMapper draws (an image is triangulated). Throws
/// tfd::Error when its tensors cannot be drawn, or "cancelled" when stop says so.
vtkSmartPointer<vtkPolyData> IBFVSurface(vtkDataSet* field, const StopRequest& stop = {});

/// The same surface with the pixels of image (on field's grid, as PictureOptions::image) as its
/// colours (the point array PictureColour): what a stroke design's picture draws over its image.
vtkSmartPointer<vtkPolyData> IBFVSurfaceOverImage(
  vtkDataSet* field, vtkImageData* image, const StopRequest& stop = {});

/// A stroke design's overlays, as tfd strokes --render draws them: the region boundaries (thin,
/// black), the user's strokes (white) and the splines by their Type (dual cyan, single orange,
/// separatrix magenta), one actor per layer that has cells (any input may be null), with its
/// key's label and colour, lifted above the texture by lift world units per layer.
struct OverlayLayer
{
  vtkSmartPointer<vtkActor> actor;
  std::string label;
  double rgb[3];
};
std::vector<OverlayLayer> StrokeOverlays(
  vtkPolyData* strokes, vtkPolyData* boundaries, vtkPolyData* splines, double lift);
/// The key of such layers (a dash of each colour with its label) in the lower right corner of a
/// view pw x ph pixels, as the pictures draw their key.
void AddOverlayKey(vtkRenderer* renderer, const std::vector<OverlayLayer>& layers, int pw, int ph);

/// Sets mapper up to draw surface (IBFVSurface(field)) fitted into a view of pw x ph pixels: one
/// texel per pixel, the parameters of PictureIBFVParameters (streaks that follow the size),
/// options' seed and field, coloured by field's anisotropy when options.color, or by the image
/// beneath when the surface is IBFVSurfaceOverImage's.
void SetUpIBFVMapper(tfdIBFVMapper* mapper, vtkDataSet* field, vtkPolyData* surface, int pw,
  int ph, const TextureOptions& options);

/// Writes image (8-bit grey, RGB or RGBA scalars) to png, atomically; throws tfd::Error.
void WritePNG(vtkImageData* image, const std::string& png);

} // namespace tfdcli

#endif
