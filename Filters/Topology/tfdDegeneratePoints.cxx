#include "tfdDegeneratePoints.h"

#include "tfdTensorArrays.h"
#include "tfdTensorFieldInput.h"

#include "DegeneratePoints.h"
#include "DesignedPoints.h"
#include "SurfaceDegeneratePoints.h"
#include "tfdSurfaceFieldIO.h"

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
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>

vtkStandardNewMacro(tfdDegeneratePoints);

tfdDegeneratePoints::tfdDegeneratePoints()
  : tfdTopologyAlgorithm(nullptr)
{
}

tfdDegeneratePoints::~tfdDegeneratePoints() = default;

std::vector<int> tfdDegeneratePoints::DesignedElements(
  vtkDataSet* input, const std::vector<std::array<double, 4>>& points, double edge) const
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
          static_cast<int>(k),
          centers->GetNumberOfComponents() >= 3 ? centers->GetComponent(k, 2) : 0.0 });
      }
    }
  }
  // A designed point lies where the element is, within a cluster's merge radius.
  return tfd::DesignedElements(points, designed, this->MergeRadius * edge);
}

std::vector<bool> tfdDegeneratePoints::OwnCells(
  vtkDataSet* input, vtkInformationVector* outputVector, const std::vector<vtkIdType>& cells)
{
  std::vector<bool> own(cells.size(), true);
  int piece, pieces;
  GetPiece(outputVector, piece, pieces);
  auto* image = vtkImageData::SafeDownCast(input);
  vtkInformation* inInfo = this->GetInputInformation(0, 0);
  if (image && pieces > 1 && inInfo->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    int whole[6], mine[6];
    inInfo->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), whole);
    const bool any = PieceExtent(whole, piece, pieces, 0, mine) != 0;
    const int* extent = image->GetExtent();
    const int nx = std::max(extent[1] - extent[0], 1); // cells per row
    for (std::size_t k = 0; k < cells.size(); ++k)
    {
      // The cell's row in the whole grid; a slab owns the cells from its first row of points up
      // to its last (the next slab's first), so the slabs' cells partition the grid.
      const int row = extent[2] + static_cast<int>(cells[k] / nx);
      own[k] = any && row >= mine[2] && row < mine[3];
    }
    return own;
  }
  if (vtkUnsignedCharArray* ghosts = input->GetCellGhostArray())
  {
    for (std::size_t k = 0; k < cells.size(); ++k)
    {
      own[k] = !(cells[k] >= 0 && cells[k] < ghosts->GetNumberOfTuples() &&
        (ghosts->GetValue(cells[k]) & vtkDataSetAttributes::DUPLICATECELL));
    }
  }
  return own;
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
  // Every point as x, y, z and index, with its type, cell and members.
  std::vector<std::array<double, 4>> located;
  std::vector<tfd::DegenerateType> types;
  std::vector<vtkIdType> cells;
  std::vector<int> memberCounts;
  double edge = 1.0;
  if (this->OnSurface())
  {
    std::vector<tfd::SurfaceDegeneratePoint> points;
    if (!this->FindSurfaceDegeneratePoints(points))
    {
      return 1;
    }
    for (const tfd::SurfaceDegeneratePoint& p : points)
    {
      located.push_back({ p.x, p.y, p.z, p.index });
      types.push_back(p.type);
      cells.push_back(p.triangle);
      memberCounts.push_back(p.members);
    }
    edge = this->Surface().mesh->TypicalEdgeLength();
  }
  else
  {
    std::vector<tfd::DegeneratePoint> points;
    if (!this->FindDegeneratePoints(points))
    {
      return 1;
    }
    for (const tfd::DegeneratePoint& p : points)
    {
      located.push_back({ p.x, p.y, 0.0, p.index });
      types.push_back(p.type);
      cells.push_back(tfd::CellOfTriangle(this->Field().domain, p.triangle));
      memberCounts.push_back(p.members);
    }
    edge = this->Field().mesh.TypicalEdgeLength();
  }
  // The owner rule of a distributed run (docs/paraview.md): a piece reports the points in its
  // own cells: of an image, the cells of its slab of rows (the rest of its input is ghost rows);
  // of a mesh, the cells not marked as ghosts.
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  const std::vector<bool> own = this->OwnCells(input, outputVector, cells);
  std::size_t kept = 0;
  for (std::size_t k = 0; k < located.size(); ++k)
  {
    if (own[k])
    {
      located[kept] = located[k];
      types[kept] = types[k];
      cells[kept] = cells[k];
      memberCounts[kept] = memberCounts[k];
      ++kept;
    }
  }
  located.resize(kept);
  types.resize(kept);
  cells.resize(kept);
  memberCounts.resize(kept);
  this->UpdateProgress(0.7);

  const vtkIdType n = static_cast<vtkIdType>(located.size());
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
    this->DesignedElements(input, located, edge);
  for (vtkIdType k = 0; k < n; ++k)
  {
    xyz->SetPoint(k, located[k][0], located[k][1], located[k][2]);
    verts->InsertNextCell(1, &k);
    index->SetValue(k, located[k][3]);
    type->SetValue(k, static_cast<int>(types[k]));
    typeName->SetValue(k, tfd::DegenerateTypeName(types[k]));
    cell->SetValue(k, cells[k]);
    members->SetValue(k, memberCounts[k]);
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
