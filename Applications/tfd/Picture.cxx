#include "Picture.h"

#include "AtomicFile.h"
#include "Design.h"
#include "Error.h"
#include "FieldIO.h"
#include "tfdIBFVImage.h"
#include "tfdIBFVMapper.h"
#include "tfdIBFVParameters.h"
#include "IBFV.h"
#include "tfdTensorFieldInput.h"
#include "tfdTensorArrays.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkCoordinate.h"
#include "vtkDataSetMapper.h"
#include "vtkCellArray.h"
#include "vtkDataSetSurfaceFilter.h"
#include "vtkDoubleArray.h"
#include "vtkExtractVOI.h"
#include "vtkGlyph3D.h"
#include "vtkGlyphSource2D.h"
#include "vtkIdTypeArray.h"
#include "vtkImageActor.h"
#include "vtkImageData.h"
#include "vtkImageMapper3D.h"
#include "vtkLegendBoxActor.h"
#include "vtkLineSource.h"
#include "vtkLookupTable.h"
#include "vtkMaskPoints.h"
#include "vtkNew.h"
#include "vtkPNGWriter.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkThreshold.h"
#include "vtkTextRenderer.h"
#include "vtkTrivialProducer.h"
#include "vtkScalarBarActor.h"
#include "vtkSphereSource.h"
#include "vtkProperty2D.h"
#include "vtkUnstructuredGrid.h"
#include "vtkIdList.h"
#include "vtkCellData.h"
#include "vtkUnsignedCharArray.h"
#include "vtkAlgorithmOutput.h"
#include "vtkTriangleFilter.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

namespace tfdcli
{

namespace
{
// Marker colours by element type; wedges yellow and trisectors blue as in the paper's figures.
void TypeColor(tfd::ElementType type, double rgb[3])
{
  static const double colors[][3] = {
    { 0.85, 0.10, 0.10 }, // regular
    { 1.00, 0.80, 0.00 }, // wedge
    { 0.10, 0.35, 1.00 }, // trisector
    { 0.10, 0.65, 0.20 }, // node
    { 0.90, 0.30, 0.00 }, // center
    { 0.00, 0.70, 0.70 }, // saddle: teal, apart from the center's orange
    { 0.35, 0.35, 0.35 }, // order
  };
  const double* c = colors[static_cast<int>(type)];
  std::copy(c, c + 3, rgb);
}

// Degenerate point colours by tfd::DegenerateType code.
const double PointColors[][3] = {
  { 1.00, 0.85, 0.00 }, // wedge: yellow
  { 0.10, 0.35, 1.00 }, // trisector: blue
  { 0.10, 0.65, 0.20 }, // node
  { 0.90, 0.20, 0.10 }, // center
  { 0.85, 0.20, 0.75 }, // focus: magenta
  { 0.00, 0.70, 0.70 }, // saddle: teal, far from the focus's magenta
  { 0.95, 0.55, 0.10 }, // higher-positive
  { 0.60, 0.60, 0.60 }, // higher-negative: light grey, readable on the dark key
  { 0.55, 0.40, 0.25 }, // region
};
const char* PointNames[] = { "wedge", "trisector", "node", "center", "focus", "saddle",
  "higher-positive", "higher-negative", "region" };

} // namespace

vtkSmartPointer<vtkActor> PointMarkers(vtkPolyData* points, vtkAlgorithm* marker, double size)
{
  vtkNew<vtkGlyph3D> dots;
  dots->SetInputData(points);
  dots->SetSourceConnection(marker->GetOutputPort());
  dots->SetScaleModeToDataScalingOff();
  dots->SetScaleFactor(size);
  dots->SetColorModeToColorByScalar();
  dots->SetInputArrayToProcess(3, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, "Type");
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(dots->GetOutputPort());
  mapper->SetLookupTable(PointTypeTable());
  mapper->SetScalarRange(0, 8);
  mapper->SetScalarModeToUsePointFieldData();
  mapper->SelectColorArray("Type");
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkLookupTable> PointTypeTable()
{
  auto colors = vtkSmartPointer<vtkLookupTable>::New();
  colors->SetNumberOfTableValues(9);
  colors->SetTableRange(0, 8);
  for (int k = 0; k < 9; ++k)
  {
    colors->SetTableValue(k, PointColors[k][0], PointColors[k][1], PointColors[k][2]);
  }
  colors->Build();
  return colors;
}

void AddPointLegend(vtkRenderer* renderer, vtkPolyData* points, int ph)
{
  vtkDataArray* type = points->GetPointData()->GetArray("Type");
  // The types present.
  bool present[9] = {};
  for (vtkIdType k = 0; k < points->GetNumberOfPoints(); ++k)
  {
    const int t = static_cast<int>(type->GetTuple1(k));
    present[std::clamp(t, 0, 8)] = true;
  }
  vtkNew<vtkLegendBoxActor> legend;
  legend->SetNumberOfEntries(static_cast<int>(std::count(present, present + 9, true)));
  vtkNew<vtkGlyphSource2D> symbol;
  symbol->SetGlyphTypeToCircle();
  symbol->FilledOn();
  symbol->Update();
  int entry = 0;
  for (int t = 0; t < 9; ++t)
  {
    if (present[t])
    {
      legend->SetEntry(entry++, symbol->GetOutput(), PointNames[t], const_cast<double*>(PointColors[t]));
    }
  }
  // Dark, so that light colours (the yellow wedge) read on it.
  legend->UseBackgroundOn();
  legend->SetBackgroundColor(0.12, 0.12, 0.14);
  legend->SetBackgroundOpacity(0.8);
  legend->GetEntryTextProperty()->SetColor(1.0, 1.0, 1.0);
  legend->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  legend->GetPositionCoordinate()->SetValue(8, 8);
  legend->GetPosition2Coordinate()->SetCoordinateSystemToDisplay();
  legend->GetPosition2Coordinate()->SetValue(150, std::min(ph / 3, 18 * entry + 10));
  renderer->AddActor2D(legend);
}

void AddTopology(vtkRenderer* renderer, vtkPolyData* degeneratePoints, vtkPolyData* separatrices,
  double size, int ph)
{
  if (separatrices && separatrices->GetNumberOfLines() > 0)
  {
    for (int family = 0; family < 2; ++family)
    {
      vtkNew<vtkThreshold> pick;
      pick->SetInputData(separatrices);
      pick->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, "Family");
      pick->SetLowerThreshold(family - 0.5);
      pick->SetUpperThreshold(family + 0.5);
      vtkNew<vtkDataSetMapper> mapper;
      mapper->SetInputConnection(pick->GetOutputPort());
      mapper->ScalarVisibilityOff();
      vtkNew<vtkActor> lines;
      lines->SetMapper(mapper);
      lines->GetProperty()->SetColor(family == 0 ? 0.75 : 0.05, family == 0 ? 0.05 : 0.5,
        family == 0 ? 0.05 : 0.15);
      lines->GetProperty()->SetLineWidth(2.0);
      lines->SetPosition(0.0, 0.0, 0.03 * size);
      renderer->AddActor(lines);
    }
  }
  vtkPolyData* points = degeneratePoints;
  vtkDataArray* type = points ? points->GetPointData()->GetArray("Type") : nullptr;
  if (!type || points->GetNumberOfPoints() == 0)
  {
    return;
  }
  vtkNew<vtkGlyphSource2D> disc;
  disc->SetGlyphTypeToCircle();
  disc->FilledOn();
  disc->SetResolution(24);
  vtkSmartPointer<vtkActor> actor = PointMarkers(points, disc, 0.6 * size);
  actor->SetPosition(0.0, 0.0, 0.05 * size);
  renderer->AddActor(actor);

  AddPointLegend(renderer, points, ph);
}

namespace
{
vtkSmartPointer<vtkActor> ElementMarkers(
  const tfd::Design& design, tfd::ElementType type, double size)
{
  vtkNew<vtkPoints> points;
  vtkNew<vtkDoubleArray> directions;
  directions->SetNumberOfComponents(3);
  for (const tfd::DesignElement& e : design.elements)
  {
    if (e.type != type)
    {
      continue;
    }
    points->InsertNextPoint(e.center[0], e.center[1], 0.02 * size);
    double angle = e.rotation;
    if (type == tfd::ElementType::Regular)
    {
      angle += std::atan2(e.direction[1], e.direction[0]);
    }
    directions->InsertNextTuple3(std::cos(angle), std::sin(angle), 0.0);
  }
  if (points->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  vtkNew<vtkPolyData> centers;
  centers->SetPoints(points);
  centers->GetPointData()->SetVectors(directions);
  vtkNew<vtkGlyphSource2D> shape;
  if (type == tfd::ElementType::Regular)
  {
    shape->SetGlyphTypeToArrow();
  }
  else
  {
    shape->SetGlyphTypeToSquare();
  }
  shape->FilledOff();
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputData(centers);
  glyphs->SetSourceConnection(shape->GetOutputPort());
  glyphs->SetScaleModeToDataScalingOff();
  glyphs->SetScaleFactor(size);
  glyphs->OrientOn();
  glyphs->SetVectorModeToUseVector();
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  double rgb[3];
  TypeColor(type, rgb);
  actor->GetProperty()->SetColor(rgb);
  actor->GetProperty()->SetLineWidth(3.0);
  return actor;
}
} // namespace

std::vector<vtkSmartPointer<vtkActor>> ElementHandles(const tfd::Design& design, double size)
{
  std::vector<vtkSmartPointer<vtkActor>> actors;
  for (int t = 0; t <= static_cast<int>(tfd::ElementType::Order); ++t)
  {
    if (auto markers = ElementMarkers(design, static_cast<tfd::ElementType>(t), size))
    {
      actors.push_back(markers);
    }
  }
  return actors;
}

std::vector<vtkSmartPointer<vtkActor>> SurfaceElementHandles(
  const tfd::Design& design, double size, int selected)
{
  std::vector<vtkSmartPointer<vtkActor>> actors;
  for (std::size_t i = 0; i < design.elements.size(); ++i)
  {
    const tfd::DesignElement& e = design.elements[i];
    const bool chosen = static_cast<int>(i) == selected;
    for (int ring = 0; ring < (chosen ? 2 : 1); ++ring)
    {
      vtkNew<vtkSphereSource> ball;
      ball->SetCenter(e.worldCenter.data());
      ball->SetRadius((ring ? 0.8 : 0.5) * size);
      ball->SetThetaResolution(16);
      ball->SetPhiResolution(12);
      vtkNew<vtkPolyDataMapper> mapper;
      mapper->SetInputConnection(ball->GetOutputPort());
      auto actor = vtkSmartPointer<vtkActor>::New();
      actor->SetMapper(mapper);
      double rgb[3] = { 0.0, 0.0, 0.0 };
      if (ring)
      {
        actor->GetProperty()->SetRepresentationToWireframe();
        actor->GetProperty()->LightingOff();
      }
      else
      {
        TypeColor(e.type, rgb);
      }
      actor->GetProperty()->SetColor(rgb);
      actor->PickableOff();
      actors.push_back(actor);
    }
  }
  return actors;
}

void RequireDisplay()
{
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display)
  {
    throw tfd::Error("no X display to render the picture with: run under `xvfb-run -a`, or "
                     "leave the picture out (tfd demo --no-picture)");
  }
}

void PictureSize(vtkDataSet* field, const PictureOptions& options, int& pw, int& ph)
{
  double b[6];
  field->GetBounds(b);
  const double width = std::max(b[1] - b[0], 1e-12);
  const double height = std::max(b[3] - b[2], 1e-12);
  pw = std::clamp(options.width, 64, 8192);
  ph = options.height > 0 ? options.height : static_cast<int>(std::lround(pw * height / width));
  ph = std::clamp(ph, 64, 8192);
}

vtkSmartPointer<vtkLookupTable> AnisotropyTable(vtkDataSet* field)
{
  auto lut = vtkSmartPointer<vtkLookupTable>::New();
  lut->SetHueRange(0.58, 0.58);
  lut->SetSaturationRange(0.0, 0.45);
  lut->SetValueRange(1.0, 0.85);
  lut->SetScaleToLog10();
  double range[2] = { 1e-3, 1.0 };
  if (vtkDataArray* a = field->GetPointData()->GetArray(tfd::arrays::Anisotropy))
  {
    a->GetRange(range);
    const double top = std::max(range[1], 1e-300);
    range[0] = std::max(range[0], 1e-3 * top);
    range[1] = top;
  }
  lut->SetRange(range);
  lut->Build();
  return lut;
}

namespace
{
// The view of a pw x ph picture: the field's bounds scaled to cover it, centred, with no
// margins (a picture of another aspect ratio than the field's shows its middle); the texture
// covers the whole bounds at the picture's pixel density, the picture starting on a texel.
struct View
{
  double b[6] = {};
  int pw = 0, ph = 0;
  int texture[2] = { 2, 2 };
  int offset[2] = { 0, 0 }; // the picture's lower left texel
  double texel[2] = { 1.0, 1.0 };
  double focal[2] = { 0.0, 0.0 };
  double PixelsPerUnit() const { return 1.0 / this->texel[1]; }
};

View ViewOf(vtkDataSet* field, int pw, int ph)
{
  View v;
  field->GetBounds(v.b);
  v.pw = pw;
  v.ph = ph;
  const double width = std::max(v.b[1] - v.b[0], 1e-12);
  const double height = std::max(v.b[3] - v.b[2], 1e-12);
  const double scale = std::max(pw / width, ph / height);
  const double extent[2] = { width, height };
  const int size[2] = { pw, ph };
  for (int k = 0; k < 2; ++k)
  {
    v.texture[k] = std::max({ 2, size[k], static_cast<int>(std::lround(extent[k] * scale)) });
    v.texel[k] = extent[k] / v.texture[k];
    v.offset[k] = (v.texture[k] - size[k]) / 2;
    v.focal[k] = v.b[2 * k] + (v.offset[k] + 0.5 * size[k]) * v.texel[k];
  }
  return v;
}

// Spline colours by type (paper 2): dual, single, separatrix.
const double SplineColors[3][3] = { { 0.0, 0.85, 1.0 }, { 1.0, 0.55, 0.0 }, { 1.0, 0.2, 0.9 } };
const char* SplineNames[3] = { "dual spline", "single spline", "separatrix spline" };
const double MajorColor[3] = { 0.85, 0.05, 0.05 };
const double MinorColor[3] = { 0.05, 0.6, 0.15 };
const double CancelledColor[3] = { 0.45, 0.45, 0.45 };

// The key's entries: a symbol, a label, a colour.
struct Key
{
  struct Entry
  {
    vtkSmartPointer<vtkPolyData> symbol;
    std::string label;
    double rgb[3];
  };
  std::vector<Entry> entries;

  void Add(vtkPolyData* symbol, const std::string& label, const double rgb[3])
  {
    Entry e{ symbol, label, { rgb[0], rgb[1], rgb[2] } };
    this->entries.push_back(e);
  }
};

vtkSmartPointer<vtkPolyData> Symbol(int glyph, bool filled)
{
  vtkNew<vtkGlyphSource2D> source;
  source->SetGlyphType(glyph);
  source->SetFilled(filled);
  source->SetResolution(16);
  source->Update();
  return source->GetOutput();
}

// The key in the lower left (or right) corner, dark so that light colours (the yellow wedge)
// read on it.
void AddKey(vtkRenderer* renderer, const Key& key, int pw, int ph, bool right = false)
{
  if (key.entries.empty())
  {
    return;
  }
  vtkNew<vtkLegendBoxActor> legend;
  legend->SetNumberOfEntries(static_cast<int>(key.entries.size()));
  // The entry colour would colour the text too: the symbols carry their colour as scalars and
  // the text stays white.
  double white[3] = { 1.0, 1.0, 1.0 };
  for (std::size_t k = 0; k < key.entries.size(); ++k)
  {
    const Key::Entry& e = key.entries[k];
    vtkNew<vtkPolyData> symbol;
    symbol->DeepCopy(e.symbol);
    vtkNew<vtkUnsignedCharArray> colour;
    colour->SetNumberOfComponents(3);
    for (vtkIdType p = 0; p < symbol->GetNumberOfPoints(); ++p)
    {
      colour->InsertNextTuple3(255 * e.rgb[0], 255 * e.rgb[1], 255 * e.rgb[2]);
    }
    symbol->GetPointData()->SetScalars(colour);
    legend->SetEntry(static_cast<int>(k), symbol, e.label.c_str(), white);
  }
  legend->ScalarVisibilityOn();
  legend->UseBackgroundOn();
  legend->SetBackgroundColor(0.12, 0.12, 0.14);
  legend->SetBackgroundOpacity(0.8);
  legend->BorderOff();
  legend->GetEntryTextProperty()->SetColor(1.0, 1.0, 1.0);
  legend->GetEntryTextProperty()->SetFontSize(12);
  const int rows = static_cast<int>(key.entries.size());
  const int height = std::min(ph / 2, 16 * rows + 8);
  const int width = std::min(pw / 3, 170);
  legend->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  legend->GetPositionCoordinate()->SetValue(right ? pw - width - 6 : 6, 6);
  legend->GetPosition2Coordinate()->SetCoordinateSystemToDisplay();
  legend->GetPosition2Coordinate()->SetValue(width, height);
  renderer->AddActor2D(legend);
}

// The anisotropy's colour bar at the right edge.
void AddColourBar(vtkRenderer* renderer, vtkLookupTable* table, int pw, int ph)
{
  vtkNew<vtkScalarBarActor> bar;
  bar->SetLookupTable(table);
  bar->SetTitle("anisotropy");
  bar->SetNumberOfLabels(3);
  bar->SetLabelFormat("%.2g");
  bar->UnconstrainedFontSizeOn();
  bar->GetTitleTextProperty()->SetFontSize(12);
  bar->GetTitleTextProperty()->SetColor(0.0, 0.0, 0.0);
  bar->GetTitleTextProperty()->ShadowOff();
  bar->GetTitleTextProperty()->ItalicOff();
  bar->GetLabelTextProperty()->SetFontSize(11);
  bar->GetLabelTextProperty()->SetColor(0.0, 0.0, 0.0);
  bar->GetLabelTextProperty()->ShadowOff();
  bar->GetLabelTextProperty()->ItalicOff();
  bar->DrawBackgroundOn();
  bar->GetBackgroundProperty()->SetColor(1.0, 1.0, 1.0);
  bar->GetBackgroundProperty()->SetOpacity(0.8);
  bar->GetPositionCoordinate()->SetCoordinateSystemToDisplay();
  const int width = 64, height = std::min(170, ph / 3);
  bar->GetPositionCoordinate()->SetValue(pw - width - 6, 6);
  bar->GetPosition2Coordinate()->SetCoordinateSystemToDisplay();
  bar->GetPosition2Coordinate()->SetValue(width, height);
  bar->SetBarRatio(0.25);
  renderer->AddActor2D(bar);
}

// Lines of polys (every stride-th cell) in one colour, width pixels wide, above the texture.
vtkSmartPointer<vtkActor> Lines(vtkAlgorithmOutput* lines, const double rgb[3], double width,
  double opacity, double z)
{
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputConnection(lines);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(const_cast<double*>(rgb));
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->SetOpacity(opacity);
  actor->GetProperty()->LightingOff();
  actor->SetPosition(0.0, 0.0, z);
  return actor;
}

// The cells of polys whose cell array `name` is value.
vtkSmartPointer<vtkThreshold> CellsWith(vtkPolyData* polys, const char* name, int value)
{
  auto pick = vtkSmartPointer<vtkThreshold>::New();
  pick->SetInputData(polys);
  pick->SetInputArrayToProcess(0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_CELLS, name);
  pick->SetLowerThreshold(value - 0.5);
  pick->SetUpperThreshold(value + 0.5);
  return pick;
}

// Which singular elements of design kept no degenerate point at their centre (an edit
// cancelled or moved it, Fig. 10): points' ElementId names the element a point sits on.
std::vector<bool> CancelledElements(const tfd::Design& design, vtkPolyData* points)
{
  std::vector<bool> cancelled(design.elements.size(), false);
  vtkDataArray* element =
    points ? points->GetPointData()->GetArray(tfd::arrays::ElementId) : nullptr;
  if (!element)
  {
    return cancelled;
  }
  std::vector<bool> kept(design.elements.size(), false);
  for (vtkIdType k = 0; k < element->GetNumberOfTuples(); ++k)
  {
    const long long e = static_cast<long long>(element->GetTuple1(k));
    if (e >= 0 && e < static_cast<long long>(kept.size()))
    {
      kept[e] = true;
    }
  }
  for (std::size_t e = 0; e < design.elements.size(); ++e)
  {
    cancelled[e] = design.elements[e].type != tfd::ElementType::Regular && !kept[e];
  }
  return cancelled;
}

// The cancelled elements: a grey box crossed out.
vtkSmartPointer<vtkActor> CancelledMarkers(
  const tfd::Design& design, const std::vector<bool>& cancelled, double size)
{
  vtkNew<vtkPoints> centres;
  for (std::size_t e = 0; e < design.elements.size(); ++e)
  {
    if (cancelled[e])
    {
      centres->InsertNextPoint(design.elements[e].center[0], design.elements[e].center[1],
        0.02 * size);
    }
  }
  if (centres->GetNumberOfPoints() == 0)
  {
    return nullptr;
  }
  vtkNew<vtkPolyData> at;
  at->SetPoints(centres);
  vtkNew<vtkGlyphSource2D> box;
  box->SetGlyphTypeToSquare();
  box->FilledOff();
  box->CrossOn();
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputData(at);
  glyphs->SetSourceConnection(box->GetOutputPort());
  glyphs->SetScaleModeToDataScalingOff();
  glyphs->SetScaleFactor(size);
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(glyphs->GetOutputPort());
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(const_cast<double*>(CancelledColor));
  actor->GetProperty()->SetLineWidth(3.0);
  return actor;
}

// The colours the texture multiplies (RGBA per point of field, named "PictureColour"): the
// image's pixels beneath, or the anisotropy through its table, or none (white: grey picture).
vtkSmartPointer<vtkUnsignedCharArray> PictureColours(
  vtkDataSet* field, const PictureOptions& options, bool color)
{
  auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
  colours->SetName("PictureColour");
  if (options.image)
  {
    vtkDataArray* pixels = options.image->GetPointData()->GetScalars();
    auto* grid = vtkImageData::SafeDownCast(field);
    int fd[3] = { 0, 0, 0 }, id[3] = { 0, 0, 0 };
    options.image->GetDimensions(id);
    if (grid)
    {
      grid->GetDimensions(fd);
    }
    if (!pixels || !grid || fd[0] != id[0] || fd[1] != id[1])
    {
      throw tfd::Error("--image: the image is " + std::to_string(id[0]) + " x " +
        std::to_string(id[1]) + " pixels, but the field " +
        (grid ? "has " + std::to_string(fd[0]) + " x " + std::to_string(fd[1]) + " points"
              : std::string("is not on an image grid")) +
        ": an image goes beneath a field on its own grid (tfd strokes, tfd edge-field)");
    }
    // 8-bit images are 0..255, 16-bit ones 0..65535.
    const int channels = pixels->GetNumberOfComponents();
    double top = 0.0;
    for (int c = 0; c < channels; ++c)
    {
      top = std::max(top, pixels->GetRange(c)[1]);
    }
    const double scale = top > 255.0 ? 1.0 / 257.0 : 1.0;
    colours->SetNumberOfComponents(4);
    colours->SetNumberOfTuples(pixels->GetNumberOfTuples());
    for (vtkIdType k = 0; k < pixels->GetNumberOfTuples(); ++k)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double value = pixels->GetComponent(k, channels >= 3 ? c : 0) * scale;
        colours->SetValue(4 * k + c, static_cast<unsigned char>(std::clamp(value, 0.0, 255.0) + 0.5));
      }
      colours->SetValue(4 * k + 3, 255);
    }
    return colours;
  }
  vtkDataArray* anisotropy = field->GetPointData()->GetArray(tfd::arrays::Anisotropy);
  if (!color || !anisotropy)
  {
    return nullptr;
  }
  colours.TakeReference(
    AnisotropyTable(field)->MapScalars(anisotropy, VTK_COLOR_MODE_MAP_SCALARS, -1));
  colours->SetName("PictureColour");
  return colours;
}

// The CPU texture of surface (IBFVSurface of a field, with its PictureColour array or none) at
// frame `frame` of ibfv, coloured: what the mapper draws, computed on the CPU.
vtkSmartPointer<vtkImageData> ColouredTexture(tfdIBFVImage* ibfv, vtkPolyData* surface, int frame)
{
  ibfv->SetFrame(frame);
  UpdateOrThrow(ibfv, "IBFV picture");
  auto out = vtkSmartPointer<vtkImageData>::New();
  out->ShallowCopy(ibfv->GetOutput());
  auto* colours =
    vtkUnsignedCharArray::SafeDownCast(surface->GetPointData()->GetArray("PictureColour"));
  if (!colours)
  {
    return out;
  }
  tfd::TensorFieldInput input;
  tfd::ReadTensorFieldInput(surface, surface->GetPointData()->GetTensors(), input);
  std::vector<double> channels[3];
  for (int c = 0; c < 3; ++c)
  {
    channels[c].resize(colours->GetNumberOfTuples());
    for (vtkIdType k = 0; k < colours->GetNumberOfTuples(); ++k)
    {
      channels[c][k] = colours->GetValue(4 * k + c);
    }
  }
  double b[6];
  surface->GetBounds(b);
  const int* size = ibfv->GetSize();
  const std::vector<std::uint8_t> rgb = tfd::SampleIBFVColours(input.mesh, channels[0].data(),
    channels[1].data(), channels[2].data(), { b[0], b[1], b[2], b[3] }, size[0], size[1]);
  vtkDataArray* grey = out->GetPointData()->GetScalars();
  vtkNew<vtkUnsignedCharArray> coloured;
  coloured->SetName("IBFV");
  coloured->SetNumberOfComponents(3);
  coloured->SetNumberOfTuples(grey->GetNumberOfTuples());
  for (vtkIdType k = 0; k < grey->GetNumberOfTuples(); ++k)
  {
    const int g = static_cast<int>(grey->GetComponent(k, 0));
    for (int c = 0; c < 3; ++c)
    {
      coloured->SetValue(3 * k + c, static_cast<unsigned char>((g * rgb[3 * k + c] + 127) / 255));
    }
  }
  out->GetPointData()->SetScalars(coloured);
  return out;
}

// The field with its picture colours (when there are any) as a point array.
vtkSmartPointer<vtkDataSet> WithPictureColours(
  vtkDataSet* field, const PictureOptions& options, bool color)
{
  vtkSmartPointer<vtkDataSet> coloured;
  coloured.TakeReference(field->NewInstance());
  coloured->ShallowCopy(field);
  if (vtkSmartPointer<vtkUnsignedCharArray> colours = PictureColours(field, options, color))
  {
    coloured->GetPointData()->AddArray(colours);
  }
  return coloured;
}

// A CPU IBFV filter set up for a picture of view with parameters p.
vtkSmartPointer<tfdIBFVImage> CpuIBFV(vtkPolyData* surface, const View& v, const tfd::IBFVParameters& p)
{
  auto ibfv = vtkSmartPointer<tfdIBFVImage>::New();
  ibfv->SetInputData(surface);
  ibfv->SetSize(const_cast<int*>(v.texture));
  tfd::CopyIBFVParameters(p, *ibfv);
  return ibfv;
}

// The GPU mapper of surface with the picture's parameters and colours (PictureColour as is).
void SetUpPictureMapper(tfdIBFVMapper* mapper, vtkPolyData* surface, const View& v,
  const tfd::IBFVParameters& p)
{
  mapper->SetInputData(surface);
  mapper->SetSize(const_cast<int*>(v.texture));
  tfd::CopyIBFVParameters(p, *mapper);
  if (surface->GetPointData()->GetArray("PictureColour"))
  {
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray("PictureColour");
    mapper->SetColorModeToDirectScalars();
    mapper->ScalarVisibilityOn();
  }
  else
  {
    mapper->ScalarVisibilityOff();
  }
}

double MarkerPixels(long long points, int pw, int ph)
{
  // A disc for each point's share of the picture, about 7% of it, within [3, 4.5% of the
  // smaller side] pixels: a five-point design gets large markers, thousands of points small ones.
  const double share = std::sqrt(static_cast<double>(pw) * ph / std::max<long long>(points, 1));
  return std::clamp(0.3 * share, 3.0, std::max(3.0, 0.045 * std::min(pw, ph)));
}
} // namespace

tfd::IBFVParameters PictureIBFVParameters(
  int pw, int ph, const TextureOptions& options, bool overImage)
{
  tfd::IBFVParameters base;
  base.minorField = options.minorField;
  base.seed = options.seed;
  tfd::IBFVParameters p = tfd::ScaleIBFVParameters(base, pw, ph, options.streakLength);
  if (options.contrast > 0.0)
  {
    p.contrast = options.contrast;
  }
  if (overImage)
  {
    // Over an image the streaks only shade it: light, and a third of the contrast.
    p.brightness = 0.8;
    p.contrast = std::min(100.0, p.contrast / 3.0);
  }
  return p;
}

std::string PictureSummary(const PictureReport& r)
{
  const bool small = r.points > 200, thinned = r.separatrixStride > 1 || r.separatrices > 300;
  if (!small && !thinned && r.cancelledElements == 0 && !r.titleCut)
  {
    return {};
  }
  std::ostringstream os;
  os << "  picture    ";
  const char* sep = " ";
  if (small)
  {
    os << sep << r.points << " points as " << std::lround(r.markerPixels) << "-pixel dots";
    sep = ", ";
  }
  if (thinned)
  {
    os << sep << r.separatrices << " separatrices 1 pixel wide";
    if (r.separatrixStride > 1)
    {
      os << ", 1 in " << r.separatrixStride << " drawn";
    }
    sep = ", ";
  }
  if (r.cancelledElements > 0)
  {
    os << sep << r.cancelledElements << " element" << (r.cancelledElements > 1 ? "s" : "")
       << " without their point crossed out";
  }
  if (r.titleCut)
  {
    os << sep << "the title cut to fit";
  }
  os << "\n";
  return os.str();
}

std::string FitTitle(const std::string& title, int pw, int& fontSize, int* textWidth)
{
  vtkTextRenderer* text = vtkTextRenderer::GetInstance();
  vtkNew<vtkTextProperty> property;
  const int room = pw - 16;
  const auto widthOf = [&](const std::string& s, int size) {
    property->SetFontSize(size);
    int bbox[4] = { 0, 0, 0, 0 };
    if (!text || !text->GetBoundingBox(property, s, bbox, 72))
    {
      return static_cast<int>(s.size()) * size * 6 / 10; // no text renderer: an estimate
    }
    return bbox[1] - bbox[0] + 1;
  };
  // Words onto at most three lines, each as wide as it fits.
  const auto wrap = [&](int size) {
    std::istringstream words(title);
    std::string word, line, lines;
    int count = 1;
    while (words >> word)
    {
      const std::string longer = line.empty() ? word : line + " " + word;
      if (!line.empty() && widthOf(longer, size) > room)
      {
        lines += line + "\n";
        line = word;
        ++count;
      }
      else
      {
        line = longer;
      }
    }
    return count <= 3 ? lines + line : std::string();
  };
  std::string shown;
  for (fontSize = 16; fontSize >= 9; --fontSize)
  {
    if (widthOf(title, fontSize) <= room)
    {
      shown = title;
      break;
    }
    // Smaller on one line down to 12 points, then on more lines.
    if (fontSize <= 12 && !(shown = wrap(fontSize)).empty() && widthOf(shown, fontSize) <= room)
    {
      break;
    }
    shown.clear();
  }
  if (shown.empty())
  {
    // Too long even on three lines at 9 points: cut its middle.
    fontSize = 9;
    shown = title;
    for (std::size_t keep = title.size(); keep > 4 && widthOf(shown, fontSize) > room; --keep)
    {
      shown = title.substr(0, keep / 2) + "..." + title.substr(title.size() - (keep - keep / 2));
    }
  }
  if (textWidth)
  {
    *textWidth = widthOf(shown, fontSize);
  }
  return shown;
}

namespace
{
// A planar image's grid as triangles, two per cell split along the diagonal from its lower left
// corner, the points in the image's order, so the image's point data is shared, not copied:
// what vtkDataSetSurfaceFilter and vtkTriangleFilter make of it, at a fraction of their cost.
vtkSmartPointer<vtkPolyData> GridTriangles(vtkImageData* image)
{
  int dims[3];
  image->GetDimensions(dims);
  if (dims[2] != 1 || dims[0] < 2 || dims[1] < 2)
  {
    return nullptr;
  }
  const vtkIdType nx = dims[0], ny = dims[1];
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(nx * ny);
  double x[3];
  for (vtkIdType k = 0; k < nx * ny; ++k)
  {
    image->GetPoint(k, x);
    points->SetPoint(k, x);
  }
  const vtkIdType triangles = 2 * (nx - 1) * (ny - 1);
  vtkNew<vtkIdTypeArray> offsets, connectivity;
  offsets->SetNumberOfValues(triangles + 1);
  connectivity->SetNumberOfValues(3 * triangles);
  vtkIdType t = 0;
  for (vtkIdType j = 0; j + 1 < ny; ++j)
  {
    for (vtkIdType i = 0; i + 1 < nx; ++i)
    {
      const vtkIdType p0 = j * nx + i, p1 = p0 + 1, p2 = p1 + nx, p3 = p0 + nx;
      for (const vtkIdType c : { p0, p1, p2, p0, p2, p3 })
      {
        connectivity->SetValue(t++, c);
      }
    }
  }
  for (vtkIdType k = 0; k <= triangles; ++k)
  {
    offsets->SetValue(k, 3 * k);
  }
  vtkNew<vtkCellArray> cells;
  cells->SetData(offsets, connectivity);
  auto surface = vtkSmartPointer<vtkPolyData>::New();
  surface->SetPoints(points);
  surface->SetPolys(cells);
  surface->GetPointData()->ShallowCopy(image->GetPointData());
  return surface;
}
} // namespace

vtkSmartPointer<vtkPolyData> IBFVSurface(vtkDataSet* field, const StopRequest& stop)
{
  vtkSmartPointer<vtkPolyData> surface = vtkPolyData::SafeDownCast(field);
  if (!surface && vtkImageData::SafeDownCast(field))
  {
    surface = GridTriangles(vtkImageData::SafeDownCast(field));
  }
  if (!surface)
  {
    vtkNew<vtkDataSetSurfaceFilter> outside;
    outside->SetInputData(field);
    vtkNew<vtkTriangleFilter> triangles;
    triangles->SetInputConnection(outside->GetOutputPort());
    UpdateUnlessStopped(outside, "IBFV surface", stop);
    UpdateUnlessStopped(triangles, "IBFV surface", stop);
    surface = triangles->GetOutput();
  }
  // The mapper only logs what is wrong with its input; say it here, before anything is drawn.
  tfd::TensorFieldInput check;
  const std::string why =
    tfd::ReadTensorFieldInput(surface, surface->GetPointData()->GetTensors(), check);
  if (!why.empty())
  {
    throw tfd::Error("IBFV picture: " + why);
  }
  return surface;
}

vtkSmartPointer<vtkPolyData> IBFVSurfaceOverImage(
  vtkDataSet* field, vtkImageData* image, const StopRequest& stop)
{
  PictureOptions options;
  options.image = image;
  return IBFVSurface(WithPictureColours(field, options, true), stop);
}

void SetUpIBFVMapper(tfdIBFVMapper* mapper, vtkDataSet* field, vtkPolyData* surface, int pw,
  int ph, const TextureOptions& o)
{
  const bool overImage = surface->GetPointData()->GetArray("PictureColour") != nullptr;
  SetUpPictureMapper(
    mapper, surface, ViewOf(field, pw, ph), PictureIBFVParameters(pw, ph, o, overImage));
  // A view that keeps the whole field in sight (tfd-designer) needs only the texels its larger
  // side shows: as many as the field's bounds cover when fitted into pw x ph.
  double b[6];
  field->GetBounds(b);
  const double width = std::max(b[1] - b[0], 1e-12), height = std::max(b[3] - b[2], 1e-12);
  const double fit = std::min(pw / width, ph / height);
  mapper->SetSize(std::max(2, static_cast<int>(std::lround(width * fit))),
    std::max(2, static_cast<int>(std::lround(height * fit))));
  if (!overImage && o.color && field->GetPointData()->GetArray(tfd::arrays::Anisotropy))
  {
    vtkSmartPointer<vtkLookupTable> lut = AnisotropyTable(field);
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray(tfd::arrays::Anisotropy);
    mapper->SetColorModeToMapScalars();
    mapper->SetScalarRange(lut->GetRange());
    mapper->SetLookupTable(lut);
    mapper->ScalarVisibilityOn();
  }
}

vtkSmartPointer<vtkImageData> MakeTexture(
  vtkDataSet* field, int pw, int ph, const TextureOptions& options)
{
  PictureOptions none;
  const vtkSmartPointer<vtkPolyData> surface =
    IBFVSurface(WithPictureColours(field, none, options.color));
  const View v = ViewOf(field, pw, ph);
  vtkSmartPointer<tfdIBFVImage> ibfv =
    CpuIBFV(surface, v, PictureIBFVParameters(pw, ph, options, false));
  return ColouredTexture(ibfv, surface, options.frames);
}

void WriteTexturePicture(vtkDataSet* field, const PictureOptions& options, const std::string& png)
{
  int pw = 0, ph = 0;
  PictureSize(field, options, pw, ph);
  const View v = ViewOf(field, pw, ph);
  const vtkSmartPointer<vtkPolyData> surface =
    IBFVSurface(WithPictureColours(field, options, options.gpu.color));
  vtkSmartPointer<tfdIBFVImage> ibfv =
    CpuIBFV(surface, v, PictureIBFVParameters(pw, ph, options.gpu, options.image != nullptr));
  // The part of the texture the picture shows.
  vtkNew<vtkExtractVOI> shown;
  shown->SetInputData(ColouredTexture(ibfv, surface, options.gpu.frames));
  shown->SetVOI(v.offset[0], v.offset[0] + pw - 1, v.offset[1], v.offset[1] + ph - 1, 0, 0);
  shown->Update();
  WritePNG(shown->GetOutput(), png);
}

std::vector<OverlayLayer> StrokeOverlays(
  vtkPolyData* strokes, vtkPolyData* boundaries, vtkPolyData* splines, double lift)
{
  std::vector<OverlayLayer> layers;
  const struct
  {
    vtkPolyData* lines;
    double rgb[3], width, opacity, z;
    const char* label;
  } strokeLayers[] = { { boundaries, { 0.0, 0.0, 0.0 }, 1.0, 0.6, 1.0, "region boundary" },
    { strokes, { 1.0, 1.0, 1.0 }, 4.0, 0.9, 1.5, "stroke" } };
  for (const auto& layer : strokeLayers)
  {
    if (layer.lines && layer.lines->GetNumberOfCells() > 0)
    {
      vtkNew<vtkTrivialProducer> lines;
      lines->SetOutput(layer.lines);
      layers.push_back({ Lines(lines->GetOutputPort(), layer.rgb, layer.width, layer.opacity,
                           layer.z * lift),
        layer.label, { layer.rgb[0], layer.rgb[1], layer.rgb[2] } });
    }
  }
  if (splines && splines->GetNumberOfCells() > 0 && splines->GetCellData()->GetArray("Type"))
  {
    for (int type = 0; type < 3; ++type)
    {
      vtkSmartPointer<vtkThreshold> pick = CellsWith(splines, "Type", type);
      pick->Update();
      if (pick->GetOutput()->GetNumberOfCells() > 0)
      {
        const double* rgb = SplineColors[type];
        layers.push_back({ Lines(pick->GetOutputPort(), rgb, 2.5, 1.0, 2.0 * lift),
          SplineNames[type], { rgb[0], rgb[1], rgb[2] } });
      }
    }
  }
  return layers;
}

void AddOverlayKey(vtkRenderer* renderer, const std::vector<OverlayLayer>& layers, int pw, int ph)
{
  Key key;
  for (const OverlayLayer& layer : layers)
  {
    key.Add(Symbol(VTK_DASH_GLYPH, false), layer.label, layer.rgb);
  }
  AddKey(renderer, key, pw, ph, true);
}

PictureReport RenderFieldPicture(vtkDataSet* field, const tfd::Design* design,
  const std::string& png, const PictureOptions& options)
{
  RequireDisplay();
  int pw = 0, ph = 0;
  PictureSize(field, options, pw, ph);
  const View v = ViewOf(field, pw, ph);
  const double perUnit = v.PixelsPerUnit();
  PictureReport report;

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->SetSize(pw, ph);
  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  window->AddRenderer(renderer);

  // The texture: given (tfd demo), or the GPU's, or the CPU's.
  const TextureOptions& texture = options.gpu;
  vtkSmartPointer<vtkPolyData> surface;
  vtkSmartPointer<tfdIBFVImage> cpu;
  vtkNew<vtkImageActor> image;
  // Pixels centred on the image's points, edge pixels drawn whole, so the texture covers the
  // field's bounds exactly.
  image->GetMapper()->BorderOn();
  image->InterpolateOff();
  vtkNew<tfdIBFVMapper> gpuMapper;
  vtkNew<vtkActor> gpu;
  if (options.texture)
  {
    image->GetMapper()->SetInputData(options.texture);
    renderer->AddActor(image);
  }
  else
  {
    surface = IBFVSurface(WithPictureColours(field, options, texture.color));
    const tfd::IBFVParameters p =
      PictureIBFVParameters(pw, ph, texture, options.image != nullptr);
    if (options.gpuTexture)
    {
      SetUpPictureMapper(gpuMapper, surface, v, p);
      gpu->SetMapper(gpuMapper);
      gpu->GetProperty()->LightingOff();
      gpu->GetProperty()->SetColor(1.0, 1.0, 1.0);
      renderer->AddActor(gpu);
    }
    else
    {
      cpu = CpuIBFV(surface, v, p);
      image->GetMapper()->SetInputData(ColouredTexture(cpu, surface, texture.frames));
      renderer->AddActor(image);
    }
  }

  const double width = std::max(v.b[1] - v.b[0], 1e-12);
  const double lift = 0.01 * width; // overlays above the texture, in this order
  Key key;
  // Stroke designs: region boundaries, the user's strokes, the splines by type.
  for (const OverlayLayer& layer :
    StrokeOverlays(options.strokes, options.boundaries, options.splines, lift))
  {
    renderer->AddActor(layer.actor);
    key.Add(Symbol(VTK_DASH_GLYPH, false), layer.label, layer.rgb);
  }

  // Separatrices by family; many are drawn thin and translucent, more than 2000 thinned.
  vtkPolyData* separatrices = options.showSeparatrices ? options.separatrices : nullptr;
  if (separatrices && separatrices->GetNumberOfLines() > 0)
  {
    report.separatrices = separatrices->GetNumberOfLines();
    report.separatrixStride = (report.separatrices + 1999) / 2000;
    const bool many = report.separatrices > 300;
    vtkSmartPointer<vtkPolyData> drawn = separatrices;
    if (report.separatrixStride > 1)
    {
      vtkNew<vtkIdList> every;
      for (vtkIdType c = 0; c < separatrices->GetNumberOfCells(); c += report.separatrixStride)
      {
        every->InsertNextId(c);
      }
      drawn = vtkSmartPointer<vtkPolyData>::New();
      drawn->CopyCells(separatrices, every); // with their cell data (Family)
    }
    for (int family = 0; family < 2; ++family)
    {
      vtkSmartPointer<vtkThreshold> pick = CellsWith(drawn, "Family", family);
      renderer->AddActor(Lines(pick->GetOutputPort(), family == 0 ? MajorColor : MinorColor,
        many ? 1.0 : 2.0, many ? 0.6 : 1.0, 3.0 * lift));
    }
    key.Add(Symbol(VTK_DASH_GLYPH, false), "major separatrix", MajorColor);
    key.Add(Symbol(VTK_DASH_GLYPH, false), "minor separatrix", MinorColor);
  }

  // The design's elements, those whose point an edit took away crossed out.
  const double elementSize = 0.04 * std::min(pw, ph) / perUnit;
  if (design)
  {
    const std::vector<bool> cancelled = CancelledElements(*design, options.degeneratePoints);
    tfd::Design kept = *design;
    kept.elements.clear();
    for (std::size_t e = 0; e < design->elements.size(); ++e)
    {
      if (!cancelled[e])
      {
        kept.elements.push_back(design->elements[e]);
      }
    }
    for (const auto& handles : ElementHandles(kept, elementSize))
    {
      handles->AddPosition(0.0, 0.0, 4.0 * lift);
      renderer->AddActor(handles);
    }
    for (int t = 0; t <= static_cast<int>(tfd::ElementType::Order); ++t)
    {
      const auto type = static_cast<tfd::ElementType>(t);
      if (std::any_of(kept.elements.begin(), kept.elements.end(),
            [type](const tfd::DesignElement& e) { return e.type == type; }))
      {
        double rgb[3];
        TypeColor(type, rgb);
        key.Add(Symbol(type == tfd::ElementType::Regular ? VTK_ARROW_GLYPH : VTK_SQUARE_GLYPH,
                  false),
          std::string(tfd::ElementTypeName(type)) + " element", rgb);
      }
    }
    report.cancelledElements =
      static_cast<int>(std::count(cancelled.begin(), cancelled.end(), true));
    if (auto crossed = CancelledMarkers(*design, cancelled, elementSize))
    {
      crossed->AddPosition(0.0, 0.0, 4.0 * lift);
      renderer->AddActor(crossed);
      vtkNew<vtkGlyphSource2D> box;
      box->SetGlyphTypeToSquare();
      box->FilledOff();
      box->CrossOn();
      box->Update();
      key.Add(box->GetOutput(), "element, point cancelled", CancelledColor);
    }
  }

  // Degenerate points, sized for their number.
  vtkPolyData* points = options.showPoints ? options.degeneratePoints : nullptr;
  vtkDataArray* type = points ? points->GetPointData()->GetArray("Type") : nullptr;
  if (type && points->GetNumberOfPoints() > 0)
  {
    report.points = points->GetNumberOfPoints();
    report.markerPixels = MarkerPixels(report.points, pw, ph);
    vtkNew<vtkGlyphSource2D> disc;
    disc->SetGlyphTypeToCircle();
    disc->FilledOn();
    disc->SetResolution(report.markerPixels > 8 ? 24 : 8);
    vtkSmartPointer<vtkActor> markers = PointMarkers(points, disc, report.markerPixels / perUnit);
    markers->SetPosition(0.0, 0.0, 5.0 * lift);
    markers->GetProperty()->LightingOff();
    renderer->AddActor(markers);
    bool present[9] = {};
    for (vtkIdType k = 0; k < points->GetNumberOfPoints(); ++k)
    {
      present[std::clamp(static_cast<int>(type->GetTuple1(k)), 0, 8)] = true;
    }
    for (int t = 0; t < 9; ++t)
    {
      if (present[t])
      {
        key.Add(Symbol(VTK_CIRCLE_GLYPH, true), PointNames[t], PointColors[t]);
      }
    }
  }
  AddKey(renderer, key, pw, ph);
  const bool anisotropyColours = !options.texture && !options.image && texture.color &&
    field->GetPointData()->GetArray(tfd::arrays::Anisotropy);
  if (anisotropyColours && pw >= 240 && ph >= 160)
  {
    AddColourBar(renderer, AnisotropyTable(field), pw, ph);
  }

  if (!options.title.empty())
  {
    int fontSize = 16;
    const std::string shown = FitTitle(options.title, pw, fontSize);
    report.titleCut = shown.find("...") != std::string::npos &&
      options.title.find("...") == std::string::npos;
    const int lines = static_cast<int>(std::count(shown.begin(), shown.end(), '\n')) + 1;
    vtkNew<vtkTextActor> title;
    title->SetInput(shown.c_str());
    title->GetTextProperty()->SetFontSize(fontSize);
    title->GetTextProperty()->SetColor(0.0, 0.0, 0.0);
    title->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
    title->GetTextProperty()->SetBackgroundOpacity(0.8);
    title->SetDisplayPosition(8, ph - lines * (fontSize + 4) - 6);
    renderer->AddActor2D(title);
  }

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(v.focal[0], v.focal[1], 0.0);
  camera->SetPosition(v.focal[0], v.focal[1], 10.0 * width);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetParallelScale(0.5 * ph * v.texel[1]);
  // One texel a pixel in both directions, though texels are not quite square (whole numbers of
  // them over the bounds): the GPU's linear lookups then land on texel centres as the CPU's do.
  camera->SetExplicitAspectRatio((pw * v.texel[0]) / (ph * v.texel[1]));
  camera->UseExplicitAspectRatioOn();
  renderer->ResetCameraClippingRange();

  window->Render();
  if (options.gpuTexture && !tfdIBFVMapper::IsSupported(window))
  {
    throw tfd::Error("this OpenGL context cannot draw the IBFV texture (it needs floating point "
                     "framebuffer textures): use --cpu");
  }
  const auto grab = [&window]() {
    vtkNew<vtkWindowToImageFilter> screen;
    screen->SetInput(window);
    screen->ReadFrontBufferOff();
    screen->ShouldRerenderOff();
    screen->Update();
    auto shot = vtkSmartPointer<vtkImageData>::New();
    shot->DeepCopy(screen->GetOutput());
    return shot;
  };
  // The first render ran the warm-up and shows frame 0 (or the CPU's frame `frames`); each
  // further GPU render is a frame. With an animation every frame is written.
  const bool animate = !options.animation.empty();
  if (animate)
  {
    std::error_code ec;
    std::filesystem::create_directories(options.animation, ec);
    if (ec)
    {
      throw tfd::Error("cannot create directory " + options.animation + ": " + ec.message());
    }
  }
  const int frames = options.texture ? 0 : texture.frames;
  for (int f = 0; f <= frames; ++f)
  {
    if (f > 0 || (cpu && animate))
    {
      if (cpu && animate)
      {
        image->GetMapper()->SetInputData(ColouredTexture(cpu, surface, f));
      }
      if (cpu && !animate)
      {
        break; // the CPU texture already shows the last frame
      }
      window->Render();
    }
    if (animate)
    {
      char name[32];
      std::snprintf(name, sizeof(name), "/frame-%04d.png", f);
      WritePNG(grab(), options.animation + name);
      ++report.frames;
    }
  }
  WritePNG(grab(), png);
  return report;
}

void WritePNG(vtkImageData* image, const std::string& png)
{
  const std::string temporary = tfd::TemporaryPathFor(png);
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->SetFileName(temporary.c_str());
  writer->Write();
  if (writer->GetErrorCode() != 0)
  {
    tfd::DiscardTemporaryFile(temporary);
    throw tfd::Error("cannot write " + png);
  }
  tfd::CommitTemporaryFile(temporary, png);
}

} // namespace tfdcli
