#include "tfdFieldEdit.h"

#include "tfdPlanarDomain.h"
#include "tfdSurfaceFieldIO.h"
#include "tfdTensorArrays.h"

#include "PolarMap.h"
#include "Region.h"
#include "SurfaceRegion.h"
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
#include "vtkPolyData.h"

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

void tfdFieldEdit::AddRegionSurfacePoint(double x, double y, double z)
{
  this->SurfaceRegion.push_back({ x, y, z });
  this->Modified();
}

void tfdFieldEdit::RemoveAllRegionSurfacePoints()
{
  this->SurfaceRegion.clear();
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
// The region's point ids: inside the polygon (given as `region`), named, or corners of named
// cells; sorted, unique, and not none.
std::string GatherRegion(vtkDataSet* input, const std::vector<vtkIdType>& pointIds,
  const std::vector<vtkIdType>& cellIds, std::vector<std::int64_t>& region)
{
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
  return region.empty() ? "the region holds no point of the field" : std::string();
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
  if (tfd::IsSurface(input))
  {
    return this->RequestSurface(input, tensors, output);
  }
  if (!this->SurfaceRegion.empty())
  {
    vtkErrorMacro(<< "a region on a surface (AddRegionSurfacePoint) was given for a planar field: "
                     "give its polygon with AddRegionPoint");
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
    if (!this->Region.empty())
    {
      region = tfd::PointsInPolygon(mesh, this->Region);
    }
    why = GatherRegion(input, this->RegionPointIds, this->RegionCellIds, region);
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

int tfdFieldEdit::RequestSurface(vtkDataSet* input, vtkDataArray* tensors, vtkDataSet* output)
{
  tfd::SurfaceFieldInput in;
  std::string why = tfd::ReadSurfaceFieldInput(vtkPolyData::SafeDownCast(input), tensors, in);
  if (why.empty() && !this->Region.empty())
  {
    why = "the field is on a surface: give its region as a closed polyline on it "
          "(AddRegionSurfacePoint), not a planar polygon";
  }
  const bool whole =
    this->SurfaceRegion.empty() && this->RegionPointIds.empty() && this->RegionCellIds.empty();
  if (why.empty() && whole && !this->AllowsWholeField())
  {
    why = "no region: give the polyline on the surface to edit inside with "
          "AddRegionSurfacePoint, or points or cells with AddRegionPointId / AddRegionCellId";
  }
  std::vector<std::int64_t> region;
  if (why.empty() && !this->SurfaceRegion.empty())
  {
    why = tfd::SurfaceRegionInsidePolygon(*in.mesh, this->SurfaceRegion, region);
  }
  if (why.empty() && !whole)
  {
    why = GatherRegion(input, this->RegionPointIds, this->RegionCellIds, region);
  }
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  this->UpdateProgress(0.2);
  const tfd::PolarMapper mapper(*in.mesh);
  why = this->EditSurface(*in.transport, mapper, region, whole, in.field);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  auto* out = vtkPolyData::SafeDownCast(output);
  out->CopyStructure(input);
  out->GetPointData()->PassData(input->GetPointData());
  out->GetCellData()->PassData(input->GetCellData());
  out->GetFieldData()->PassData(input->GetFieldData());
  if (!tfd::AddSurfaceFieldArrays(out, *in.mesh, in.field))
  {
    out->Initialize();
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
  os << indent << "RegionSurfacePoints: " << this->SurfaceRegion.size() << "\n";
}
