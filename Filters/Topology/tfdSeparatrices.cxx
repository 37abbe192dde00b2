#include "tfdSeparatrices.h"

#include "tfdPolylineOutput.h"
#include "tfdTensorFieldInput.h"

#include "DegeneratePoints.h"
#include "Separatrices.h"
#include "SurfaceDegeneratePoints.h"
#include "SurfaceTracing.h"
#include "tfdSurfaceFieldIO.h"

#include "vtkDataArray.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"

vtkStandardNewMacro(tfdSeparatrices);

struct tfdSeparatrices::Buffers
{
  tfd::PolylineArrays arrays;
};

tfdSeparatrices::tfdSeparatrices()
  : tfdTopologyAlgorithm("vtkPolyData")
  , Scratch(new Buffers)
{
}

int tfdSeparatrices::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkPolyData* given = this->GetNumberOfInputConnections(1) > 0
    ? vtkPolyData::GetData(inputVector[1], 0)
    : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!this->ReadField(inputVector))
  {
    return 0;
  }
  int piece, pieces;
  GetPiece(outputVector, piece, pieces);
  if (this->OnSurface())
  {
    // A distributed run traces a surface's separatrices on the first piece.
    return piece == 0 ? this->TraceOnSurface(given, output) : 1;
  }
  const tfd::TensorFieldInput& field = this->Field();

  std::vector<tfd::DegeneratePoint> points;
  if (given)
  {
    vtkDataArray* type = given->GetPointData()->GetArray("Type");
    if (given->GetNumberOfPoints() > 0 && !type)
    {
      vtkErrorMacro(<< "the degenerate points (input 1) have no Type array; connect "
                       "tfdDegeneratePoints' output");
      return 0;
    }
    for (vtkIdType k = 0; k < given->GetNumberOfPoints(); ++k)
    {
      double x[3];
      given->GetPoint(k, x);
      tfd::DegeneratePoint p;
      p.x = x[0];
      p.y = x[1];
      p.type = static_cast<tfd::DegenerateType>(static_cast<int>(type->GetTuple1(k)));
      p.triangle = field.mesh.Locate(x[0], x[1]);
      if (p.triangle < 0)
      {
        p.type = tfd::DegenerateType::Region; // outside: a stop, never a seed
      }
      points.push_back(p);
    }
  }
  else
  {
    if (!this->FindDegeneratePoints(points))
    {
      return 1;
    }
  }
  // A distributed run: every piece has the whole field and all points (RequestUpdateExtent)
  // and traces the separatrices of every pieces-th point from its piece number on; the others
  // stay stops.
  for (std::size_t k = 0; k < points.size() && pieces > 1; ++k)
  {
    if (static_cast<int>(k % pieces) != piece)
    {
      points[k].type = tfd::DegenerateType::Region; // a stop, never a seed
    }
  }
  this->UpdateProgress(0.3);

  tfd::TraceOptions options;
  options.stepSize = this->StepSize;
  options.maximumLength = this->MaximumLength;
  options.stopRadius = this->StopRadius;
  const std::vector<tfd::Separatrix> separatrices = tfd::TraceSeparatrices(field.mesh,
    field.u.data(), field.v.data(), points, this->TraceMajor, this->TraceMinor, options);

  std::vector<tfd::PolylineRecord> records;
  for (const tfd::Separatrix& s : separatrices)
  {
    records.push_back({ &s.trace.xy, static_cast<vtkIdType>(s.seed), s.family, s.trace.end,
      s.trace.end });
  }
  tfd::WritePolylines(records, false, output, &this->Scratch->arrays);
  this->UpdateProgress(1.0);
  return 1;
}

int tfdSeparatrices::TraceOnSurface(vtkPolyData* given, vtkPolyData* output)
{
  const tfd::SurfaceFieldInput& surface = this->Surface();
  std::vector<tfd::SurfaceDegeneratePoint> points;
  if (given)
  {
    // On a surface a point is placed by its triangle: tfdDegeneratePoints' CellId.
    vtkDataArray* type = given->GetPointData()->GetArray("Type");
    vtkDataArray* cell = given->GetPointData()->GetArray("CellId");
    if (given->GetNumberOfPoints() > 0 && (!type || !cell))
    {
      vtkErrorMacro(<< "the degenerate points (input 1) have no Type or CellId array; connect "
                       "tfdDegeneratePoints' output");
      return 0;
    }
    const tfd::SurfaceMesh& mesh = *surface.mesh;
    for (vtkIdType k = 0; k < given->GetNumberOfPoints(); ++k)
    {
      tfd::SurfaceDegeneratePoint p;
      double x[3];
      given->GetPoint(k, x);
      p.x = x[0];
      p.y = x[1];
      p.z = x[2];
      p.type = static_cast<tfd::DegenerateType>(static_cast<int>(type->GetTuple1(k)));
      p.index = given->GetPointData()->GetArray("TensorIndex")
        ? given->GetPointData()->GetArray("TensorIndex")->GetTuple1(k)
        : 0.0;
      p.triangle = static_cast<tfd::SurfaceMesh::Id>(cell->GetTuple1(k));
      if (p.triangle < 0 || p.triangle >= mesh.NumberOfTriangles())
      {
        vtkErrorMacro(<< "degenerate point " << k << " names cell " << p.triangle
                      << ", which the surface does not have");
        return 0;
      }
      p.barycentric = mesh.Barycentric(p.triangle, { x[0], x[1], x[2] });
      points.push_back(p);
    }
  }
  else if (!this->FindSurfaceDegeneratePoints(points))
  {
    return 1;
  }
  this->UpdateProgress(0.3);
  tfd::TraceOptions options;
  options.stepSize = this->StepSize;
  options.maximumLength = this->MaximumLength;
  options.stopRadius = this->StopRadius;
  const tfd::SurfaceEigenvectors eigen(*surface.transport, surface.field);
  const std::vector<tfd::SurfaceSeparatrix> separatrices =
    tfd::TraceSurfaceSeparatrices(eigen, points, this->TraceMajor, this->TraceMinor, options);
  std::vector<tfd::PolylineRecord> records;
  for (const tfd::SurfaceSeparatrix& s : separatrices)
  {
    records.push_back({ &s.trace.xyz, static_cast<vtkIdType>(s.seed), s.family, s.trace.end,
      s.trace.end, 3 });
  }
  tfd::WritePolylines(records, false, output, &this->Scratch->arrays);
  this->UpdateProgress(1.0);
  return 1;
}

tfdSeparatrices::~tfdSeparatrices() = default;

void tfdSeparatrices::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "TraceMajor: " << this->TraceMajor << "\n";
  os << indent << "TraceMinor: " << this->TraceMinor << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "MaximumLength: " << this->MaximumLength << "\n";
  os << indent << "StopRadius: " << this->StopRadius << "\n";
}
