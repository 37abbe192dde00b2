#include "Picture.h"

#include "AtomicFile.h"
#include "Design.h"
#include "Error.h"
#include "FieldIO.h"
#include "tfdIBFVImage.h"
#include "tfdIBFVMapper.h"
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
#include "vtkTriangleFilter.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>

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
    { 0.55, 0.15, 0.70 }, // saddle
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
  { 0.85, 0.20, 0.75 }, // focus
  { 0.55, 0.15, 0.70 }, // saddle
  { 0.95, 0.55, 0.10 }, // higher-positive
  { 0.20, 0.20, 0.20 }, // higher-negative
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
  legend->UseBackgroundOn();
  legend->SetBackgroundColor(1.0, 1.0, 1.0);
  legend->SetBackgroundOpacity(0.85);
  legend->GetEntryTextProperty()->SetColor(0.0, 0.0, 0.0);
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
// The default picture of a field: its anisotropy as a light wash under major-eigenvector glyphs.
void AddGlyphs(vtkRenderer* renderer, vtkDataSet* field)
{
  double b[6];
  field->GetBounds(b);
  const double width = std::max(b[1] - b[0], 1e-12);

  vtkSmartPointer<vtkLookupTable> lut = AnisotropyTable(field);
  vtkNew<vtkDataSetMapper> washMapper;
  washMapper->SetInputData(field);
  washMapper->SetScalarModeToUsePointFieldData();
  washMapper->SelectColorArray(tfd::arrays::Anisotropy);
  washMapper->SetScalarRange(lut->GetRange());
  washMapper->SetLookupTable(lut);
  vtkNew<vtkActor> wash;
  wash->SetMapper(washMapper);
  renderer->AddActor(wash);

  // Major eigenvector glyphs on a coarse subset of the points, about 60 across.
  const double glyphSpacing = width / 60.0;
  vtkSmartPointer<vtkAlgorithm> subset;
  if (auto* image = vtkImageData::SafeDownCast(field))
  {
    int ext[6];
    image->GetExtent(ext);
    const int rate = std::max(1, (ext[1] - ext[0]) / 60);
    auto voi = vtkSmartPointer<vtkExtractVOI>::New();
    voi->SetInputData(image);
    voi->SetSampleRate(rate, rate, 1);
    subset = voi;
  }
  else
  {
    auto mask = vtkSmartPointer<vtkMaskPoints>::New();
    mask->SetInputData(field);
    mask->SetMaximumNumberOfPoints(6000);
    mask->RandomModeOn();
    mask->SetRandomModeType(2);
    subset = mask;
  }
  vtkNew<vtkLineSource> line;
  line->SetPoint1(-0.5, 0.0, 0.0);
  line->SetPoint2(0.5, 0.0, 0.0);
  vtkNew<vtkGlyph3D> glyphs;
  glyphs->SetInputConnection(subset->GetOutputPort());
  glyphs->SetSourceConnection(line->GetOutputPort());
  glyphs->SetInputArrayToProcess(1, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS,
    tfd::arrays::MajorEigenvector);
  glyphs->SetVectorModeToUseVector();
  glyphs->OrientOn();
  glyphs->SetScaleModeToDataScalingOff();
  glyphs->SetScaleFactor(0.8 * glyphSpacing);
  vtkNew<vtkPolyDataMapper> glyphMapper;
  glyphMapper->SetInputConnection(glyphs->GetOutputPort());
  glyphMapper->ScalarVisibilityOff();
  vtkNew<vtkActor> glyphActor;
  glyphActor->SetMapper(glyphMapper);
  glyphActor->GetProperty()->SetColor(0.1, 0.1, 0.15);
  glyphActor->GetProperty()->SetLineWidth(1.5);
  glyphActor->SetPosition(0.0, 0.0, 0.01 * width);
  renderer->AddActor(glyphActor);
}
} // namespace

namespace
{
// The texture's size in pixels: as many as the field's bounds cover on a pw x ph picture (the
// camera fits them in).
void TextureSize(vtkDataSet* field, int pw, int ph, int size[2])
{
  double b[6];
  field->GetBounds(b);
  const double width = std::max(b[1] - b[0], 1e-12);
  const double height = std::max(b[3] - b[2], 1e-12);
  const double scale = std::min(pw / width, ph / height);
  size[0] = std::max(2, static_cast<int>(std::lround(width * scale)));
  size[1] = std::max(2, static_cast<int>(std::lround(height * scale)));
}

// The field drawn by tfdIBFVMapper: its surface (triangulated for an image) coloured by the
// anisotropy, unlit, times the texture.
vtkSmartPointer<vtkActor> GpuTexture(vtkDataSet* field, int pw, int ph, const TextureOptions& o)
{
  vtkNew<tfdIBFVMapper> mapper;
  SetUpIBFVMapper(mapper, field, IBFVSurface(field), pw, ph, o);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->LightingOff();
  actor->GetProperty()->SetColor(1.0, 1.0, 1.0);
  return actor;
}
} // namespace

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

void SetUpIBFVMapper(tfdIBFVMapper* mapper, vtkDataSet* field, vtkPolyData* surface, int pw,
  int ph, const TextureOptions& o)
{
  mapper->SetInputData(surface);
  int size[2];
  TextureSize(field, pw, ph, size);
  mapper->SetSize(size);
  mapper->SetMinorField(o.minorField);
  mapper->SetSeed(o.seed);
  if (o.color && field->GetPointData()->GetArray(tfd::arrays::Anisotropy))
  {
    vtkSmartPointer<vtkLookupTable> lut = AnisotropyTable(field);
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray(tfd::arrays::Anisotropy);
    mapper->SetScalarRange(lut->GetRange());
    mapper->SetLookupTable(lut);
    mapper->ScalarVisibilityOn();
  }
  else
  {
    mapper->ScalarVisibilityOff();
  }
}

vtkSmartPointer<vtkImageData> MakeTexture(
  vtkDataSet* field, int pw, int ph, const TextureOptions& options)
{
  vtkNew<tfdIBFVImage> ibfv;
  ibfv->SetInputData(field);
  int size[2];
  TextureSize(field, pw, ph, size);
  ibfv->SetSize(size);
  ibfv->SetFrame(options.frames);
  ibfv->SetMinorField(options.minorField);
  ibfv->SetSeed(options.seed);
  if (options.color)
  {
    ibfv->ColorByAnisotropyOn();
    ibfv->SetLookupTable(AnisotropyTable(field));
  }
  UpdateOrThrow(ibfv, "IBFV picture");
  return ibfv->GetOutput();
}

void RenderFieldPicture(vtkDataSet* field, const tfd::Design* design, const std::string& png,
  const PictureOptions& options)
{
  RequireDisplay();
  double b[6];
  field->GetBounds(b);
  const double width = std::max(b[1] - b[0], 1e-12);
  const double height = std::max(b[3] - b[2], 1e-12);
  int pw = 0, ph = 0;
  PictureSize(field, options, pw, ph);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);
  vtkSmartPointer<vtkActor> gpu;
  if (options.texture)
  {
    // Pixels centred on the image's points, edge pixels drawn whole, so the texture covers the
    // field's bounds exactly.
    vtkNew<vtkImageActor> texture;
    texture->GetMapper()->SetInputData(options.texture);
    texture->GetMapper()->BorderOn();
    texture->InterpolateOff();
    renderer->AddActor(texture);
  }
  else if (options.gpuTexture)
  {
    gpu = GpuTexture(field, pw, ph, options.gpu);
    renderer->AddActor(gpu);
  }
  else
  {
    AddGlyphs(renderer, field);
  }

  if (design)
  {
    for (const auto& handles : ElementHandles(*design, 0.05 * width))
    {
      renderer->AddActor(handles);
    }
  }

  AddTopology(renderer, options.degeneratePoints, options.separatrices, 0.05 * width, ph);

  if (!options.title.empty())
  {
    vtkNew<vtkTextActor> title;
    title->SetInput(options.title.c_str());
    title->GetTextProperty()->SetFontSize(16);
    title->GetTextProperty()->SetColor(0.0, 0.0, 0.0);
    title->GetTextProperty()->SetBackgroundColor(1.0, 1.0, 1.0);
    title->GetTextProperty()->SetBackgroundOpacity(0.8);
    title->SetDisplayPosition(8, ph - 26);
    renderer->AddActor2D(title);
  }

  vtkCamera* camera = renderer->GetActiveCamera();
  camera->ParallelProjectionOn();
  camera->SetFocalPoint(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.0);
  camera->SetPosition(0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 10.0 * width);
  camera->SetViewUp(0.0, 1.0, 0.0);
  // The whole field in view, whatever the window's aspect ratio.
  camera->SetParallelScale(0.5 * std::max(height, width * ph / pw));
  renderer->ResetCameraClippingRange();

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(0);
  window->AddRenderer(renderer);
  window->SetSize(pw, ph);
  window->Render();
  if (gpu)
  {
    if (!tfdIBFVMapper::IsSupported(window))
    {
      throw tfd::Error("this OpenGL context cannot draw the IBFV texture (it needs floating point "
                       "framebuffer textures): use --cpu");
    }
    // The first render ran the warm-up and shows frame 0; each further render is a frame.
    for (int f = 0; f < options.gpu.frames; ++f)
    {
      window->Render();
    }
  }

  vtkNew<vtkWindowToImageFilter> grab;
  grab->SetInput(window);
  grab->ReadFrontBufferOff();
  grab->Update();
  WritePNG(grab->GetOutput(), png);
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
