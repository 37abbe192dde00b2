#include "tfdDegeneratePoints.h"

#include "tfdTensorFieldInput.h"

#include "DegeneratePoints.h"

#include "vtkCellArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkIdTypeArray.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPThreadLocal.h"
#include "vtkSMPTools.h"
#include "vtkStringArray.h"

#include <algorithm>

vtkStandardNewMacro(tfdDegeneratePoints);

struct tfdDegeneratePoints::Buffers
{
  tfd::TensorFieldInput field;
};

tfdDegeneratePoints::tfdDegeneratePoints()
  : Scratch(new Buffers)
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

int tfdDegeneratePoints::FillInputPortInformation(int port, vtkInformation* info)
{
  tfd::FillTopologyInputPort(port, info, nullptr);
  return 1;
}

int tfdDegeneratePoints::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);

  tfd::TensorFieldInput& field = this->Scratch->field;
  const std::string why =
    tfd::ReadTensorFieldInput(input, this->GetInputArrayToProcess(0, inputVector), field);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  this->UpdateProgress(0.2);

  // Phase 1 per triangle, in parallel; sorted by triangle so the output order is reproducible.
  using Id = tfd::TriangleMesh::Id;
  vtkSMPThreadLocal<std::vector<tfd::FirstOrderZero>> localZeros;
  vtkSMPThreadLocal<std::vector<Id>> localZeroTriangles;
  vtkSMPTools::For(0, field.mesh.NumberOfTriangles(), 4096, [&](Id begin, Id end) {
    tfd::FindFirstOrderZeros(field.mesh, field.u.data(), field.v.data(), begin, end,
      localZeros.Local(), localZeroTriangles.Local());
  });
  std::vector<tfd::FirstOrderZero> zeros;
  std::vector<Id> zeroTriangles;
  for (auto& z : localZeros)
  {
    zeros.insert(zeros.end(), z.begin(), z.end());
  }
  for (auto& z : localZeroTriangles)
  {
    zeroTriangles.insert(zeroTriangles.end(), z.begin(), z.end());
  }
  std::sort(zeros.begin(), zeros.end(),
    [](const tfd::FirstOrderZero& a, const tfd::FirstOrderZero& b) { return a.triangle < b.triangle; });
  std::sort(zeroTriangles.begin(), zeroTriangles.end());
  if (this->GetAbortExecute())
  {
    return 1;
  }
  this->UpdateProgress(0.7);

  tfd::DegeneratePointOptions options;
  options.merge = this->MergeClusters;
  options.mergeRadius = this->MergeRadius;
  const std::vector<tfd::DegeneratePoint> points = tfd::ClassifyDegeneratePoints(
    field.mesh, field.u.data(), field.v.data(), zeros, zeroTriangles, options);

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
  for (vtkIdType k = 0; k < n; ++k)
  {
    const tfd::DegeneratePoint& p = points[k];
    xyz->SetPoint(k, p.x, p.y, 0.0);
    verts->InsertNextCell(1, &k);
    index->SetValue(k, p.index);
    type->SetValue(k, static_cast<int>(p.type));
    typeName->SetValue(k, tfd::DegenerateTypeName(p.type));
    cell->SetValue(k, tfd::CellOfTriangle(field.domain, p.triangle));
    members->SetValue(k, p.members);
  }
  output->SetPoints(xyz);
  output->SetVerts(verts);
  output->GetPointData()->AddArray(index);
  output->GetPointData()->AddArray(type);
  output->GetPointData()->AddArray(typeName);
  output->GetPointData()->AddArray(cell);
  output->GetPointData()->AddArray(members);
  output->GetPointData()->SetActiveScalars("Type");
  this->UpdateProgress(1.0);
  return 1;
}

tfdDegeneratePoints::~tfdDegeneratePoints() = default;

void tfdDegeneratePoints::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MergeClusters: " << this->MergeClusters << "\n";
  os << indent << "MergeRadius: " << this->MergeRadius << "\n";
}
