#include "FieldJob.h"

#include "FieldIO.h"

#include "Design.h"
#include "Error.h"
#include "tfdCurvatureTensor.h"
#include "tfdDesign.h"
#include "tfdDesignField.h"
#include "tfdDegeneratePoints.h"
#include "tfdHyperstreamlines.h"
#include "tfdSeparatrices.h"
#include "tfdSurfaceFieldIO.h"
#include "tfdTensorArrays.h"

#include "Error.h"

#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

#include <cmath>
#include <filesystem>
#include <map>
#include <ostream>

namespace tfdcli
{

void UpdateUnlessStopped(vtkAlgorithm* algorithm, const std::string& what, const StopRequest& stop)
{
  if (!stop)
  {
    UpdateOrThrow(algorithm, what);
    return;
  }
  if (stop(0.0))
  {
    throw tfd::Error("cancelled");
  }
  vtkNew<vtkCallbackCommand> check;
  check->SetClientData(const_cast<StopRequest*>(&stop));
  check->SetCallback([](vtkObject* caller, unsigned long, void* data, void*) {
    auto* algorithm = static_cast<vtkAlgorithm*>(caller);
    if ((*static_cast<const StopRequest*>(data))(algorithm->GetProgress()))
    {
      algorithm->SetAbortExecute(1);
    }
  });
  const unsigned long tag = algorithm->AddObserver(vtkCommand::ProgressEvent, check);
  try
  {
    UpdateOrThrow(algorithm, what);
  }
  catch (const tfd::Error&)
  {
    algorithm->RemoveObserver(tag);
    if (stop(1.0))
    {
      throw tfd::Error("cancelled");
    }
    throw;
  }
  algorithm->RemoveObserver(tag);
  if (algorithm->GetAbortExecute() || stop(1.0))
  {
    throw tfd::Error("cancelled");
  }
}

vtkSmartPointer<vtkDataSet> SampleDesign(const tfd::Design& design, vtkPolyData* mesh,
  double cutoffTolerance, const StopRequest& stop)
{
  vtkNew<tfdDesign> holder;
  holder->SetDesign(design);
  vtkNew<tfdDesignField> field;
  field->SetDesign(holder);
  field->SetCutoffTolerance(cutoffTolerance);
  if (mesh)
  {
    field->SetInputData(mesh);
  }
  UpdateUnlessStopped(field, "cannot sample the design", stop);
  return vtkDataSet::SafeDownCast(field->GetOutputDataObject(0));
}

vtkSmartPointer<vtkPolyData> DesignSurface(
  const tfd::Design& design, const std::string& designPath, const std::string& surface)
{
  if (!tfd::IsSurfaceDesign(design))
  {
    throw tfd::Error("--surface needs a surface design, whose centres are [x, y, z] (\"domain\": "
                     "{\"surface\": \"MESH\"}, docs/design-files.md)");
  }
  std::string path = surface;
  if (path.empty())
  {
    const std::filesystem::path named(design.domain.surface);
    path = named.is_absolute() ? named.string()
                               : (std::filesystem::path(designPath).parent_path() / named).string();
  }
  vtkSmartPointer<vtkPolyData> mesh = ReadMesh(path);
  if (!design.input)
  {
    return mesh;
  }
  vtkNew<tfdCurvatureTensor> curvature;
  curvature->SetInputData(mesh);
  UpdateOrThrow(curvature, "cannot estimate the curvature of " + path);
  return curvature->GetOutput();
}

void PrintSummary(std::ostream& os, const tfd::Design& design, vtkDataSet* field)
{
  std::map<std::string, int> counts;
  for (const tfd::DesignElement& e : design.elements)
  {
    ++counts[tfd::ElementTypeName(e.type)];
  }
  os << "  design      " << (design.name.empty() ? "(unnamed)" : design.name) << "\n";
  os << "  elements    " << design.elements.size();
  const char* sep = ": ";
  for (const auto& c : counts)
  {
    os << sep << c.second << " " << c.first;
    sep = ", ";
  }
  os << " (total index " << (tfd::TotalIndex(design) > 0 ? "+" : "")
     << tfd::TotalIndex(design)
     << (design.combine == tfd::Combination::Exact ? ", combined exact" : "") << ")\n";
  double b[6];
  field->GetBounds(b);
  os << "  domain      [" << b[0] << ", " << b[1] << "] x [" << b[2] << ", " << b[3] << "]";
  if (tfd::IsSurfaceDesign(design))
  {
    os << " x [" << b[4] << ", " << b[5] << "], the surface " << design.domain.surface;
  }
  os << "\n";
  if (auto* image = vtkImageData::SafeDownCast(field))
  {
    int dims[3];
    image->GetDimensions(dims);
    os << "  grid        " << dims[0] << " x " << dims[1] << " points\n";
  }
  else
  {
    os << "  mesh        " << field->GetNumberOfPoints() << " points, " << field->GetNumberOfCells()
       << " triangles\n";
  }
  if (vtkDataArray* a = field->GetPointData()->GetArray(tfd::arrays::Anisotropy))
  {
    double r[2];
    a->GetRange(r);
    os << "  anisotropy  " << r[0] << " to " << r[1] << " (major minus minor eigenvalue)\n";
  }
}

FieldTopology ComputeTopology(vtkDataSet* field, bool merge, bool separatrices,
  const StopRequest& stop, const SeparatrixTracing& tracing)
{
  FieldTopology t;
  if (tfd::IsSurface(field))
  {
    tfd::SurfaceMesh mesh;
    const std::string why = tfd::ReadSurfaceMesh(vtkPolyData::SafeDownCast(field), mesh);
    if (!why.empty())
    {
      throw tfd::Error("not a surface TFD can use: " + why);
    }
    t.surface = true;
    t.euler = mesh.EulerCharacteristic();
    t.boundaryLoops = mesh.NumberOfBoundaryLoops();
  }
  vtkNew<tfdDegeneratePoints> points;
  points->SetInputData(field);
  points->SetMergeClusters(merge);
  UpdateUnlessStopped(points, "cannot find the degenerate points", stop);
  t.points = points->GetOutput();
  if (!separatrices)
  {
    return t;
  }
  vtkNew<tfdSeparatrices> lines;
  lines->SetInputData(field);
  lines->SetInputData(1, t.points);
  if (tracing.stepSize > 0.0)
  {
    lines->SetStepSize(tracing.stepSize);
  }
  if (tracing.maximumLength > 0.0)
  {
    lines->SetMaximumLength(tracing.maximumLength);
  }
  UpdateUnlessStopped(lines, "cannot trace the separatrices", stop);
  t.separatrices = lines->GetOutput();
  return t;
}

FieldTopology PictureTopology(vtkDataSet* field)
{
  FieldTopology topology = ComputeTopology(field, true, false);
  if (topology.points->GetNumberOfPoints() <= SeparatrixPictureLimit)
  {
    return ComputeTopology(field, true, true);
  }
  topology.separatricesLeftOut = true;
  return topology;
}

vtkSmartPointer<vtkPolyData> FieldLines(vtkPolyData* surfaceField, bool minor)
{
  vtkNew<tfdHyperstreamlines> lines;
  lines->SetInputData(surfaceField);
  lines->SetSeedingToEvenlySpaced();
  lines->SetFamily(minor ? 1 : 0);
  double b[6];
  surfaceField->GetBounds(b);
  lines->SetSeparation(
    std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) + (b[5] - b[4]) * (b[5] - b[4])) /
    40.0);
  UpdateOrThrow(lines, "cannot trace the field lines");
  return lines->GetOutput();
}

void PrintTopologySummary(std::ostream& os, const FieldTopology& topology)
{
  std::map<std::string, int> counts;
  double sum = 0.0;
  vtkPolyData* p = topology.points;
  auto* names = vtkStringArray::SafeDownCast(p->GetPointData()->GetAbstractArray("TypeName"));
  vtkDataArray* index = p->GetPointData()->GetArray("TensorIndex");
  for (vtkIdType k = 0; k < p->GetNumberOfPoints(); ++k)
  {
    ++counts[names->GetValue(k)];
    sum += index->GetTuple1(k);
  }
  os << "  degenerate  " << p->GetNumberOfPoints();
  const char* sep = ": ";
  for (const auto& c : counts)
  {
    os << sep << c.second << " " << c.first;
    sep = ", ";
  }
  os << " (index sum " << (sum > 0 ? "+" : "") << sum << ")\n";
  if (topology.surface)
  {
    os << "  surface     Euler characteristic " << topology.euler;
    if (topology.boundaryLoops == 0)
    {
      os << ", closed: the indices sum to it";
    }
    else
    {
      os << ", " << topology.boundaryLoops << " boundary loop" << (topology.boundaryLoops > 1 ? "s" : "");
    }
    os << "\n";
  }
  vtkDataArray* element = p->GetPointData()->GetArray(tfd::arrays::ElementId);
  vtkIdType designed = 0;
  for (vtkIdType k = 0; element && k < p->GetNumberOfPoints(); ++k)
  {
    designed += element->GetTuple1(k) >= 0;
  }
  if (designed > 0)
  {
    os << "  designed    " << designed << " at their elements' centres, "
       << p->GetNumberOfPoints() - designed << " induced\n";
  }
  if (topology.separatrices)
  {
    os << "  separatrices " << topology.separatrices->GetNumberOfLines() << "\n";
  }
  else if (topology.separatricesLeftOut)
  {
    os << "  separatrices not drawn: more than " << SeparatrixPictureLimit << " points\n";
  }
}

} // namespace tfdcli
