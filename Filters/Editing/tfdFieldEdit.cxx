#include "tfdFieldEdit.h"

#include "tfdPlanarDomain.h"
#include "tfdTensorArrays.h"

#include "Region.h"
#include "TriangleMesh.h"

#include "vtkCellData.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkNew.h"
#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPointData.h"

#include <algorithm>

tfdFieldEdit::tfdFieldEdit()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

void tfdFieldEdit::AddRegionPoint(double x, double y)
{
  this->Region.push_back({ x, y });
  this->Modified();
}

void tfdFieldEdit::RemoveAllRegionPoints()
{
  this->Region.clear();
  this->Modified();
}

void tfdFieldEdit::AddRegionPointId(vtkIdType id)
{
  this->RegionPointIds.push_back(id);
  this->Modified();
}

void tfdFieldEdit::AddRegionCellId(vtkIdType id)
{
  this->RegionCellIds.push_back(id);
  this->Modified();
}

void tfdFieldEdit::RemoveAllRegionIds()
{
  this->RegionPointIds.clear();
  this->RegionCellIds.clear();
  this->Modified();
}

namespace
{
// The region's point ids: inside the polygon, named, or corners of named cells; sorted, unique.
std::string GatherRegion(vtkDataSet* input, const tfd::TriangleMesh& mesh,
  const std::vector<std::array<double, 2>>& polygon, const std::vector<vtkIdType>& pointIds,
  const std::vector<vtkIdType>& cellIds, std::vector<std::int64_t>& region)
{
  if (!polygon.empty())
  {
    region = tfd::PointsInPolygon(mesh, polygon);
  }
  const vtkIdType points = input->GetNumberOfPoints(), cells = input->GetNumberOfCells();
  for (vtkIdType id : pointIds)
  {
    if (id < 0 || id >= points)
    {
      return "region point id " + std::to_string(id) + " is out of range (the field has " +
        std::to_string(points) + " points)";
    }
    region.push_back(id);
  }
  vtkNew<vtkIdList> corners;
  for (vtkIdType id : cellIds)
  {
    if (id < 0 || id >= cells)
    {
      return "region cell id " + std::to_string(id) + " is out of range (the field has " +
        std::to_string(cells) + " cells)";
    }
    input->GetCellPoints(id, corners);
    for (vtkIdType k = 0; k < corners->GetNumberOfIds(); ++k)
    {
      region.push_back(corners->GetId(k));
    }
  }
  std::sort(region.begin(), region.end());
  region.erase(std::unique(region.begin(), region.end()), region.end());
  return {};
}
} // namespace

int tfdFieldEdit::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  vtkDataArray* tensors = this->GetInputArrayToProcess(0, inputVector);
  if (!tensors)
  {
    vtkErrorMacro(<< "the input has no point tensors (set the active tensors or name the array "
                     "with SetInputArrayToProcess)");
    return 0;
  }
  tfd::PlanarDomain domain;
  std::string why = tfd::ReadPlanarDomain(input, domain);
  if (why.empty() && tensors->GetNumberOfTuples() != domain.numberOfPoints)
  {
    why = "the tensor array has " + std::to_string(tensors->GetNumberOfTuples()) +
      " tuples for " + std::to_string(domain.numberOfPoints) + " points";
  }
  std::vector<tfd::SymmetricTensor> t;
  if (why.empty())
  {
    tfd::ReadPlanarTensors(tensors, t, why);
  }
  if (why.empty() && this->Region.size() > 0 && this->Region.size() < 3)
  {
    why = "the region polygon needs at least 3 points (it has " +
      std::to_string(this->Region.size()) + ")";
  }
  const bool whole =
    this->Region.empty() && this->RegionPointIds.empty() && this->RegionCellIds.empty();
  if (why.empty() && whole && !this->AllowsWholeField())
  {
    why = "no region: give the polygon to edit inside with AddRegionPoint, or points or cells "
          "with AddRegionPointId / AddRegionCellId";
  }
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  const tfd::TriangleMesh mesh = tfd::MakeTriangleMesh(domain);
  std::vector<std::int64_t> region;
  if (!whole)
  {
    why = GatherRegion(
      input, mesh, this->Region, this->RegionPointIds, this->RegionCellIds, region);
  }
  if (why.empty() && !whole && region.empty())
  {
    why = "the region holds no point of the field";
  }
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  const std::size_t n = t.size();
  std::vector<double> mu(n), u(n), v(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    // Edits act on the deviator (eq. 1's A); mu is carried through unchanged.
    mu[k] = tfd::IsotropicPart(t[k]);
    const std::complex<double> w = tfd::Deviator(t[k]);
    u[k] = w.real();
    v[k] = w.imag();
  }
  this->UpdateProgress(0.2);
  why = this->Edit(mesh, region, whole, mu, u, v);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  // The isotropic part as the base the deviator is added to.
  for (std::size_t k = 0; k < n; ++k)
  {
    t[k] = tfd::IsotropicTensor(mu[k]);
  }
  output->CopyStructure(input);
  output->GetPointData()->PassData(input->GetPointData());
  output->GetCellData()->PassData(input->GetCellData());
  output->GetFieldData()->PassData(input->GetFieldData()); // the design's element centres
  if (!tfd::AddTensorFieldArrays(output->GetPointData(), static_cast<vtkIdType>(n), u.data(),
        v.data(), t.data()))
  {
    output->Initialize();
    vtkErrorMacro(<< "the edit produced NaN or infinite tensors");
    return 0;
  }
  this->UpdateProgress(1.0);
  return 1;
}

void tfdFieldEdit::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "RegionPoints: " << this->Region.size() << "\n";
  os << indent << "RegionPointIds: " << this->RegionPointIds.size() << "\n";
  os << indent << "RegionCellIds: " << this->RegionCellIds.size() << "\n";
}
