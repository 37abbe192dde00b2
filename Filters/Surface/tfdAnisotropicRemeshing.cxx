#include "tfdAnisotropicRemeshing.h"

#include "tfdSurfaceFieldIO.h"

#include "CurvatureTensor.h"
#include "Error.h"
#include "Remeshing.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkGenericCell.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStaticCellLocator.h"

#include <algorithm>
#include <cmath>

vtkStandardNewMacro(tfdAnisotropicRemeshing);

namespace
{
// The largest and the mean distance of points to the surface, over `diagonal`.
void Distances(vtkStaticCellLocator* locator, const std::vector<tfd::SurfaceMesh::Vector>& points,
  double diagonal, double out[2])
{
  vtkNew<vtkGenericCell> cell;
  out[0] = out[1] = 0.0;
  for (const auto& p : points)
  {
    double x[3] = { p[0], p[1], p[2] }, closest[3], d2;
    vtkIdType id;
    int sub;
    locator->FindClosestPoint(x, closest, cell, id, sub, d2);
    const double d = std::sqrt(d2) / diagonal;
    out[0] = std::max(out[0], d);
    out[1] += d;
  }
  out[1] /= std::max<double>(1.0, static_cast<double>(points.size()));
}

// True when the two point sets are the same to within `tolerance` (each coordinate).
bool SamePoints(vtkPoints* a, vtkPoints* b, double tolerance)
{
  if (a->GetNumberOfPoints() != b->GetNumberOfPoints())
  {
    return false;
  }
  for (vtkIdType p = 0; p < a->GetNumberOfPoints(); ++p)
  {
    double x[3], y[3];
    a->GetPoint(p, x);
    b->GetPoint(p, y);
    for (int i = 0; i < 3; ++i)
    {
      if (!(std::abs(x[i] - y[i]) <= tolerance))
      {
        return false;
      }
    }
  }
  return true;
}
} // namespace

tfdAnisotropicRemeshing::tfdAnisotropicRemeshing()
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

int tfdAnisotropicRemeshing::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  if (port == 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int tfdAnisotropicRemeshing::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* input = vtkPolyData::GetData(inputVector[0], 0);
  vtkPolyData* fieldInput = vtkPolyData::GetData(inputVector[1], 0);
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPolyData* linesOut = vtkPolyData::GetData(outputVector, 1);
  this->QuadFraction = 0.0;
  this->MajorLines = this->MinorLines = this->DanglingEdges = this->IrregularNear = 0;
  this->RegionFaces = this->RegionIrregular = 0;
  this->VertexDistance[0] = this->VertexDistance[1] = 0.0;
  this->CentroidDistance[0] = this->CentroidDistance[1] = 0.0;
  this->DegeneratePoints.clear();
  this->UsedCurvature = false;

  tfd::SurfaceMesh mesh;
  std::string why = tfd::ReadSurfaceMesh(input, mesh);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  tfd::RemeshingOptions options;
  options.spacing = this->Spacing;
  options.test = this->Test;
  options.maximumSides = this->MaximumSides;
  why = tfd::CheckRemeshingOptions(options, mesh);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  vtkDataArray* tensors = nullptr;
  if (fieldInput)
  {
    if (!SamePoints(input->GetPoints(), fieldInput->GetPoints(), 1e-9 * mesh.BoundingDiagonal()))
    {
      vtkErrorMacro(<< "the field is on another mesh: its " << fieldInput->GetNumberOfPoints()
                    << " points are not the surface's " << input->GetNumberOfPoints());
      return 0;
    }
    tensors = fieldInput->GetPointData()->GetTensors();
    if (!tensors)
    {
      tensors = fieldInput->GetPointData()->GetArray("Tensors");
    }
    if (!tensors)
    {
      vtkErrorMacro(<< "the field input has no point tensors");
      return 0;
    }
  }
  else
  {
    tensors = this->GetInputArrayToProcess(0, inputVector);
  }
  tfd::SurfaceField field;
  if (tensors)
  {
    why = tfd::ReadSurfaceField(tensors, mesh, field);
    if (!why.empty())
    {
      vtkErrorMacro(<< why);
      return 0;
    }
  }
  else
  {
    field = tfd::CurvatureTensor(mesh).tensor;
    this->UsedCurvature = true;
  }
  this->UpdateProgress(0.1);

  const tfd::SurfaceTransport transport(mesh);
  const tfd::SurfaceEigenvectors eigenvectors(transport, field);
  const auto points = tfd::FindSurfaceDegeneratePoints(transport, field);
  tfd::RemeshingStatistics stats;
  std::vector<tfd::SurfaceTrace> lines;
  tfd::PolygonMesh remeshed;
  try
  {
    remeshed = tfd::AnisotropicRemeshing(eigenvectors, points, options, &stats, &lines);
  }
  catch (const tfd::Error& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }
  this->UpdateProgress(0.9);

  vtkNew<vtkPoints> xyz;
  xyz->SetDataTypeToDouble();
  xyz->SetNumberOfPoints(remeshed.NumberOfPoints());
  for (vtkIdType p = 0; p < remeshed.NumberOfPoints(); ++p)
  {
    xyz->SetPoint(p, &remeshed.xyz[3 * p]);
  }
  vtkNew<vtkCellArray> polys;
  vtkNew<vtkIntArray> sides;
  sides->SetName("Sides");
  for (vtkIdType f = 0; f < remeshed.NumberOfFaces(); ++f)
  {
    polys->InsertNextCell(remeshed.Sides(f));
    for (auto k = remeshed.offsets[f]; k < remeshed.offsets[f + 1]; ++k)
    {
      polys->InsertCellPoint(static_cast<vtkIdType>(remeshed.connectivity[k]));
    }
    sides->InsertNextValue(remeshed.Sides(f));
  }
  output->SetPoints(xyz);
  output->SetPolys(polys);
  output->GetCellData()->AddArray(sides);

  vtkNew<vtkPoints> linePoints;
  linePoints->SetDataTypeToDouble();
  vtkNew<vtkCellArray> polylines;
  vtkNew<vtkIntArray> family;
  family->SetName("Family");
  for (std::size_t l = 0; l < lines.size(); ++l)
  {
    const vtkIdType n = static_cast<vtkIdType>(lines[l].triangles.size());
    polylines->InsertNextCell(n);
    for (vtkIdType k = 0; k < n; ++k)
    {
      polylines->InsertCellPoint(linePoints->InsertNextPoint(&lines[l].xyz[3 * k]));
    }
    family->InsertNextValue(l < stats.majorLines ? 0 : 1);
  }
  linesOut->SetPoints(linePoints);
  linesOut->SetLines(polylines);
  linesOut->GetCellData()->AddArray(family);

  // How it came out.
  this->QuadFraction = tfd::QuadFraction(remeshed);
  this->MajorLines = static_cast<vtkIdType>(stats.majorLines);
  this->MinorLines = static_cast<vtkIdType>(stats.minorLines);
  this->DanglingEdges = static_cast<vtkIdType>(stats.danglingEdges);
  std::vector<tfd::SurfaceMesh::Vector> where;
  for (const auto& p : points)
  {
    where.push_back({ p.x, p.y, p.z });
    this->DegeneratePoints.insert(this->DegeneratePoints.end(), { p.x, p.y, p.z });
  }
  this->IrregularNear = static_cast<vtkIdType>(
    tfd::IrregularFacesNear(remeshed, where, this->DegenerateRadius * this->Spacing));
  if (this->RegionRadius > 0.0)
  {
    const std::vector<tfd::SurfaceMesh::Vector> center = { { this->RegionCenter[0],
      this->RegionCenter[1], this->RegionCenter[2] } };
    this->RegionIrregular =
      static_cast<vtkIdType>(tfd::IrregularFacesNear(remeshed, center, this->RegionRadius));
    for (vtkIdType f = 0; f < remeshed.NumberOfFaces(); ++f)
    {
      const auto c = remeshed.Centroid(f);
      const double d[3] = { c[0] - center[0][0], c[1] - center[0][1], c[2] - center[0][2] };
      this->RegionFaces += d[0] * d[0] + d[1] * d[1] + d[2] * d[2] <=
          this->RegionRadius * this->RegionRadius
        ? 1
        : 0;
    }
  }
  vtkNew<vtkPolyData> surface;
  surface->SetPoints(input->GetPoints());
  surface->SetPolys(input->GetPolys());
  vtkNew<vtkStaticCellLocator> locator;
  locator->SetDataSet(surface);
  locator->BuildLocator();
  std::vector<tfd::SurfaceMesh::Vector> vertices, centroids;
  for (vtkIdType p = 0; p < remeshed.NumberOfPoints(); ++p)
  {
    vertices.push_back({ remeshed.xyz[3 * p], remeshed.xyz[3 * p + 1], remeshed.xyz[3 * p + 2] });
  }
  for (vtkIdType f = 0; f < remeshed.NumberOfFaces(); ++f)
  {
    centroids.push_back(remeshed.Centroid(f));
  }
  Distances(locator, vertices, mesh.BoundingDiagonal(), this->VertexDistance);
  Distances(locator, centroids, mesh.BoundingDiagonal(), this->CentroidDistance);
  this->UpdateProgress(1.0);
  return 1;
}

void tfdAnisotropicRemeshing::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Spacing: " << this->Spacing << "\n";
  os << indent << "Test: " << this->Test << "\n";
  os << indent << "MaximumSides: " << this->MaximumSides << "\n";
  os << indent << "DegenerateRadius: " << this->DegenerateRadius << "\n";
  os << indent << "RegionCenter: " << this->RegionCenter[0] << ", " << this->RegionCenter[1]
     << ", " << this->RegionCenter[2] << "\n";
  os << indent << "RegionRadius: " << this->RegionRadius << "\n";
}
