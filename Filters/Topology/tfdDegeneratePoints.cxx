#include "tfdDegeneratePoints.h"

#include "tfdTensorArrays.h"
#include "tfdTensorFieldInput.h"

#include "DegeneratePoints.h"
#include "DesignedPoints.h"

#include "vtkCellArray.h"
#include "vtkDataSet.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"

vtkStandardNewMacro(tfdDegeneratePoints);

tfdDegeneratePoints::tfdDegeneratePoints()
  : tfdTopologyAlgorithm(nullptr)
{
}

tfdDegeneratePoints::~tfdDegeneratePoints() = default;

std::vector<int> tfdDegeneratePoints::DesignedElements(
  vtkDataSet* input, const std::vector<tfd::DegeneratePoint>& points) const
{
  vtkFieldData* data = input ? input->GetFieldData() : nullptr;
  vtkDataArray* centers = data ? data->GetArray(tfd::arrays::ElementCenter) : nullptr;
  vtkDataArray* indices = data ? data->GetArray(tfd::arrays::ElementIndex) : nullptr;
  std::vector<tfd::DesignedCentre> designed;
  if (centers && indices && centers->GetNumberOfComponents() >= 2 &&
    indices->GetNumberOfTuples() == centers->GetNumberOfTuples())
  {
    for (vtkIdType k = 0; k < centers->GetNumberOfTuples(); ++k)
    {
      const double index = indices->GetComponent(k, 0);
      if (index != 0.0) // regular elements place no point
      {
        designed.push_back({ centers->GetComponent(k, 0), centers->GetComponent(k, 1), index,
          static_cast<int>(k) });
      }
    }
  }
  // A designed point lies where the element is, within a cluster's merge radius.
  return tfd::DesignedElements(
    points, designed, this->MergeRadius * this->Field().mesh.TypicalEdgeLength());
}

int tfdDegeneratePoints::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!this->ReadField(inputVector))
  {
    return 0;
  }
  this->UpdateProgress(0.2);

  std::vector<tfd::DegeneratePoint> points;
  if (!this->FindDegeneratePoints(points))
  {
    return 1;
  }
  this->UpdateProgress(0.7);

  const vtkIdType n = static_cast<vtkIdType>(points.size());
  vtkNew<vtkPoints> xyz;
  xyz->SetDataTypeToDouble();
  xyz->SetNumberOfPoints(n);
  vtkNew<vtkCellArray> verts;
  vtkNew<vtkDoubleArray> index;
  index->SetName("TensorIndex");
  index->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> type;
  type->SetName("Type");
  type->SetNumberOfTuples(n);
  vtkNew<vtkStringArray> typeName;
  typeName->SetName("TypeName");
  typeName->SetNumberOfValues(n);
  vtkNew<vtkIdTypeArray> cell;
  cell->SetName("CellId");
  cell->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> members;
  members->SetName("Members");
  members->SetNumberOfTuples(n);
  vtkNew<vtkIntArray> element;
  element->SetName(tfd::arrays::ElementId);
  element->SetNumberOfTuples(n);
  const std::vector<int> elements =
    this->DesignedElements(vtkDataSet::GetData(inputVector[0], 0), points);
  for (vtkIdType k = 0; k < n; ++k)
  {
    const tfd::DegeneratePoint& p = points[k];
    xyz->SetPoint(k, p.x, p.y, 0.0);
    verts->InsertNextCell(1, &k);
    index->SetValue(k, p.index);
    type->SetValue(k, static_cast<int>(p.type));
    typeName->SetValue(k, tfd::DegenerateTypeName(p.type));
    cell->SetValue(k, tfd::CellOfTriangle(this->Field().domain, p.triangle));
    members->SetValue(k, p.members);
    element->SetValue(k, elements[k]);
  }
  output->SetPoints(xyz);
  output->SetVerts(verts);
  output->GetPointData()->AddArray(index);
  output->GetPointData()->AddArray(type);
  output->GetPointData()->AddArray(typeName);
  output->GetPointData()->AddArray(cell);
  output->GetPointData()->AddArray(element);
  output->GetPointData()->AddArray(members);
  output->GetPointData()->SetActiveScalars("Type");
  this->UpdateProgress(1.0);
  return 1;
}
