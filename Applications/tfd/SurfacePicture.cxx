#include "Picture.h"

#include "Error.h"
#include "tfdIBFVMapper.h"
#include "tfdTensorArrays.h"

#include "vtkActor.h"
#include "vtkCamera.h"
#include "vtkGlyph3D.h"
#include "vtkLight.h"
#include "vtkLookupTable.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkPolyDataMapper.h"
#include "vtkProperty.h"
#include "vtkRenderWindow.h"
#include "vtkRenderer.h"
#include "vtkSphereSource.h"
#include "vtkTextActor.h"
#include "vtkTextProperty.h"
#include "vtkThreshold.h"
#include "vtkUnstructuredGrid.h"
#include "vtkDataSetMapper.h"
#include "vtkWindowToImageFilter.h"

#include <algorithm>
#include <cmath>

namespace tfdcli
{

namespace
{
// Lines drawn over a surface (which is pushed back a little so that it does not hide them).
vtkSmartPointer<vtkActor> LinesOnSurface(vtkDataSet* lines, double r, double g, double b, double width)
{
  vtkNew<vtkDataSetMapper> mapper;
  mapper->SetInputData(lines);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  actor->GetProperty()->SetColor(r, g, b);
  actor->GetProperty()->SetLineWidth(width);
  actor->GetProperty()->LightingOff();
  return actor;
}
} // namespace

double BoundsDiagonal(const double b[6])
{
  return std::max(std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                    (b[5] - b[4]) * (b[5] - b[4])),
    1e-12);
}

vtkSmartPointer<vtkActor> SurfaceFieldActor(
  vtkPolyDataMapper* mapper, vtkPolyData* field, bool colour)
{
  mapper->SetInputData(field);
  mapper->SetResolveCoincidentTopologyToPolygonOffset();
  mapper->SetRelativeCoincidentTopologyPolygonOffsetParameters(2.0, 4.0);
  if (field->GetPointData()->GetArray(tfd::arrays::Anisotropy) && colour)
  {
    vtkSmartPointer<vtkLookupTable> lut = AnisotropyTable(field);
    mapper->SetScalarModeToUsePointFieldData();
    mapper->SelectColorArray(tfd::arrays::Anisotropy);
    mapper->SetScalarRange(lut->GetRange());
    mapper->SetLookupTable(lut);
  }
  else
  {
    mapper->ScalarVisibilityOff();
  }
  auto surface = vtkSmartPointer<vtkActor>::New();
  surface->SetMapper(mapper);
  surface->GetProperty()->SetInterpolationToGouraud();
  surface->GetProperty()->SetAmbient(0.35);
  surface->GetProperty()->SetDiffuse(0.7);
  return surface;
}

void AddSurfaceTopology(vtkRenderer* renderer, vtkPolyData* points, vtkPolyData* separatrices,
  double diagonal, int ph)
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
      pick->Update();
      renderer->AddActor(LinesOnSurface(pick->GetOutput(), family == 0 ? 0.75 : 0.05,
        family == 0 ? 0.05 : 0.5, family == 0 ? 0.05 : 0.15, 2.5));
    }
  }
  if (points && points->GetNumberOfPoints() > 0 && points->GetPointData()->GetArray("Type"))
  {
    vtkNew<vtkSphereSource> ball;
    ball->SetThetaResolution(16);
    ball->SetPhiResolution(12);
    renderer->AddActor(PointMarkers(points, ball, 0.02 * diagonal));
    AddPointLegend(renderer, points, ph);
  }
}

void SetSurfaceCamera(vtkRenderer* renderer, const double b[6], double azimuth, double elevation)
{
  // From the front, a little right and above: the view of the paper's figures.
  const double diagonal = BoundsDiagonal(b);
  const double c[3] = { 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), 0.5 * (b[4] + b[5]) };
  vtkCamera* camera = renderer->GetActiveCamera();
  camera->SetFocalPoint(c);
  camera->SetPosition(c[0] + 0.9 * diagonal, c[1] + 0.7 * diagonal, c[2] + 1.8 * diagonal);
  camera->SetViewUp(0.0, 1.0, 0.0);
  camera->SetViewAngle(30.0);
  camera->Azimuth(azimuth);
  camera->Elevation(elevation);
  camera->OrthogonalizeViewUp();
  renderer->ResetCamera();
  camera->Zoom(1.25);
  renderer->ResetCameraClippingRange();
}

void RenderSurfacePicture(vtkPolyData* field, vtkPolyData* fieldLines, const std::string& png,
  const PictureOptions& options)
{
  RequireDisplay();
  double b[6];
  field->GetBounds(b);
  const double diagonal = BoundsDiagonal(b);
  const int pw = std::clamp(options.width, 64, 8192);
  const int ph = std::clamp(options.height > 0 ? options.height : options.width * 3 / 4, 64, 8192);

  vtkNew<vtkRenderer> renderer;
  renderer->SetBackground(1.0, 1.0, 1.0);

  // The IBFV texture (paper 1, section V, in screen space) or the plain shaded surface.
  vtkSmartPointer<vtkPolyDataMapper> surfaceMapper;
  tfdIBFVMapper* ibfv = nullptr;
  if (options.gpuTexture)
  {
    auto m = vtkSmartPointer<tfdIBFVMapper>::New();
    m->SetMinorField(options.gpu.minorField);
    m->SetSeed(options.gpu.seed);
    m->SetComputeOnCPU(options.surfaceTextureOnCpu);
    ibfv = m;
    surfaceMapper = m;
  }
  else
  {
    surfaceMapper = vtkSmartPointer<vtkPolyDataMapper>::New();
  }
  renderer->AddActor(SurfaceFieldActor(surfaceMapper, field, !ibfv || options.gpu.color));

  if (fieldLines && fieldLines->GetNumberOfLines() > 0)
  {
    renderer->AddActor(LinesOnSurface(fieldLines, 0.15, 0.15, 0.2, 1.0));
  }
  AddSurfaceTopology(renderer, options.degeneratePoints, options.separatrices, diagonal, ph);
  if (!options.title.empty())
  {
    vtkNew<vtkTextActor> title;
    title->SetInput(options.title.c_str());
    title->GetTextProperty()->SetFontSize(16);
    title->GetTextProperty()->SetColor(0.0, 0.0, 0.0);
    title->SetDisplayPosition(8, ph - 26);
    renderer->AddActor2D(title);
  }

  SetSurfaceCamera(renderer, b, options.viewAzimuth, options.viewElevation);

  vtkNew<vtkRenderWindow> window;
  window->SetOffScreenRendering(1);
  window->SetMultiSamples(8);
  window->AddRenderer(renderer);
  window->SetSize(pw, ph);
  window->Render(); // with IBFV: the warm-up
  if (ibfv)
  {
    if (ibfv->GetFrame() < 0)
    {
      throw tfd::Error("the IBFV texture cannot be drawn in this OpenGL context (it needs "
                       "floating point render targets)");
    }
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

} // namespace tfdcli
