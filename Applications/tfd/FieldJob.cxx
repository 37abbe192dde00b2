#include "FieldJob.h"

#include "FieldIO.h"

#include "Design.h"
#include "tfdDesign.h"
#include "tfdDesignField.h"
#include "tfdDegeneratePoints.h"
#include "tfdSeparatrices.h"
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
  os << "  domain      [" << b[0] << ", " << b[1] << "] x [" << b[2] << ", " << b[3] << "]\n";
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

FieldTopology ComputeTopology(
  vtkDataSet* field, bool merge, bool separatrices, const StopRequest& stop)
{
  FieldTopology t;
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
  UpdateUnlessStopped(lines, "cannot trace the separatrices", stop);
  t.separatrices = lines->GetOutput();
  return t;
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
}

} // namespace tfdcli
