#include "tfdHyperstreamlines.h"

#include "tfdPolylineOutput.h"
#include "tfdSurfaceFieldIO.h"
#include "tfdTensorFieldInput.h"

#include "DegeneratePoints.h"
#include "Hyperstreamlines.h"
#include "SurfaceDegeneratePoints.h"
#include "SurfaceTracing.h"

#include "vtkDataSet.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"

#include <algorithm>
#include <cmath>
#include <utility>

vtkStandardNewMacro(tfdHyperstreamlines);

struct tfdHyperstreamlines::Buffers
{
  tfd::PolylineArrays arrays;
};

tfdHyperstreamlines::tfdHyperstreamlines()
  : tfdTopologyAlgorithm("vtkDataSet")
  , Scratch(new Buffers)
{
}

int tfdHyperstreamlines::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataSet* seeds =
    this->GetNumberOfInputConnections(1) > 0 ? vtkDataSet::GetData(inputVector[1], 0) : nullptr;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  if (!this->ReadField(inputVector))
  {
    return 0;
  }
  // A distributed run has the whole field on every piece and traces the lines on the first
  // (evenly spaced seeds depend on every line before them).
  int piece, pieces;
  GetPiece(outputVector, piece, pieces);
  if (piece != 0)
  {
    return 1;
  }
  if (this->Seeding == SEEDS && !seeds)
  {
    vtkErrorMacro(<< "no seed points: connect them to input 1, or SetSeedingToEvenlySpaced()");
    return 0;
  }
  if (this->OnSurface())
  {
    return this->TraceOnSurface(seeds, output);
  }
  const tfd::TensorFieldInput& field = this->Field();

  std::vector<std::array<double, 2>> stops;
  if (this->StopAtDegeneratePoints)
  {
    std::vector<tfd::DegeneratePoint> points;
    if (!this->FindDegeneratePoints(points))
    {
      return 1;
    }
    for (const tfd::DegeneratePoint& p : points)
    {
      stops.push_back({ p.x, p.y });
    }
  }
  const tfd::StopPoints stopPoints(std::move(stops)); // sorted once for every line
  const tfd::EigenFamily family =
    this->Family == 0 ? tfd::EigenFamily::Major : tfd::EigenFamily::Minor;
  const tfd::EigenvectorField eigen(field.mesh, field.u.data(), field.v.data(), family);
  tfd::TraceOptions options;
  options.family = family;
  options.stepSize = this->StepSize;
  options.maximumLength = this->MaximumLength;

  std::vector<tfd::Trace> traces;
  std::vector<tfd::PolylineRecord> records;
  if (this->Seeding == SEEDS)
  {
    // Seeds are independent: trace them in parallel, in blocks between progress reports.
    const vtkIdType n = seeds->GetNumberOfPoints();
    std::vector<std::array<tfd::Termination, 2>> ends(n);
    std::vector<std::array<double, 2>> at(n);
    for (vtkIdType k = 0; k < n; ++k)
    {
      double x[3];
      seeds->GetPoint(k, x);
      at[k] = { x[0], x[1] };
    }
    traces.resize(n);
    const vtkIdType blocks = 4; // few: each block ends waiting for its longest line
    for (vtkIdType b = 0; b < blocks && !this->GetAbortExecute(); ++b)
    {
      vtkSMPTools::For(n * b / blocks, n * (b + 1) / blocks, [&](vtkIdType k0, vtkIdType k1) {
        tfd::TraceSeedsBothWays(eigen, &at[k0], static_cast<std::size_t>(k1 - k0), options,
          stopPoints, &traces[k0], &ends[k0]);
      });
      this->UpdateProgress(static_cast<double>(b + 1) / blocks);
    }
    for (std::size_t k = 0; k < traces.size(); ++k)
    {
      records.push_back(
        { &traces[k].xy, static_cast<vtkIdType>(k), family, ends[k][1], ends[k][0] });
    }
  }
  else
  {
    double b[6];
    input->GetBounds(b);
    const double diagonal = std::hypot(b[1] - b[0], b[3] - b[2]);
    const double separation = this->Separation > 0.0 ? this->Separation : diagonal / 30.0;
    if (separation < 0.25 * field.mesh.TypicalEdgeLength() ||
      diagonal / separation > 20000.0)
    {
      vtkErrorMacro(<< "Separation " << separation << " is too small for this field (at least "
                    << 0.25 * field.mesh.TypicalEdgeLength() << ")");
      return 0;
    }
    traces = tfd::EvenlySpacedHyperstreamlines(
      eigen, separation, 0.5 * (b[0] + b[1]), 0.5 * (b[2] + b[3]), options, stopPoints);
    for (const tfd::Trace& t : traces)
    {
      records.push_back({ &t.xy, -1, family, t.end, t.end });
    }
  }
  tfd::WritePolylines(records, true, output, &this->Scratch->arrays);
  this->UpdateProgress(1.0);
  return 1;
}

int tfdHyperstreamlines::TraceOnSurface(vtkDataSet* seeds, vtkPolyData* output)
{
  const tfd::SurfaceFieldInput& surface = this->Surface();
  const tfd::SurfaceMesh& mesh = *surface.mesh;
  std::vector<tfd::SurfaceMesh::Vector> stopPoints;
  std::vector<tfd::SurfaceMesh::Id> stopTriangles;
  if (this->StopAtDegeneratePoints)
  {
    std::vector<tfd::SurfaceDegeneratePoint> points;
    if (!this->FindSurfaceDegeneratePoints(points))
    {
      return 1;
    }
    for (const tfd::SurfaceDegeneratePoint& p : points)
    {
      stopPoints.push_back({ p.x, p.y, p.z });
      stopTriangles.push_back(p.triangle);
    }
  }
  const tfd::EigenFamily family =
    this->Family == 0 ? tfd::EigenFamily::Major : tfd::EigenFamily::Minor;
  tfd::TraceOptions options;
  options.family = family;
  options.stepSize = this->StepSize;
  options.maximumLength = this->MaximumLength;
  const double edge = mesh.TypicalEdgeLength();
  const tfd::SurfaceStops stops(
    std::move(stopPoints), std::move(stopTriangles), std::max(options.stopRadius * edge, 1e-300));
  const tfd::SurfaceEigenvectors eigen(*surface.transport, surface.field);

  std::vector<tfd::SurfaceTrace> traces;
  std::vector<std::array<tfd::Termination, 2>> ends;
  std::vector<std::vector<double>> joined;
  if (this->Seeding == SEEDS)
  {
    // Each seed starts in a triangle of its nearest vertex, at the seed's projection there;
    // the line goes both ways from it.
    const vtkIdType n = seeds->GetNumberOfPoints();
    joined.resize(n);
    ends.resize(n);
    for (vtkIdType k = 0; k < n && !this->GetAbortExecute(); ++k)
    {
      double x[3];
      seeds->GetPoint(k, x);
      const tfd::SurfaceMesh::Id vertex = mesh.NearestVertex({ x[0], x[1], x[2] });
      const tfd::SurfaceMesh::Id t = mesh.VertexTriangle(vertex);
      auto b = mesh.Barycentric(t, { x[0], x[1], x[2] });
      for (double& c : b)
      {
        c = std::clamp(c, 0.0, 1.0);
      }
      const double sum = b[0] + b[1] + b[2];
      for (double& c : b)
      {
        c /= sum;
      }
      const tfd::SurfaceLocation start = eigen.At(t, b);
      double direction[2] = { 1.0, 0.0 };
      const double reference[2] = { 1.0, 0.0 };
      eigen.Direction(start, family, reference, direction);
      const double back[2] = { -direction[0], -direction[1] };
      const tfd::SurfaceTrace forward =
        tfd::TraceSurfaceHyperstreamline(eigen, start, direction, options, stops);
      const tfd::SurfaceTrace backward =
        tfd::TraceSurfaceHyperstreamline(eigen, start, back, options, stops);
      // The backward half reversed, then the forward half from its second point.
      std::vector<double>& line = joined[k];
      for (std::size_t p = backward.xyz.size() / 3; p-- > 0;)
      {
        line.insert(line.end(), backward.xyz.begin() + 3 * p, backward.xyz.begin() + 3 * p + 3);
      }
      line.insert(line.end(), forward.xyz.begin() + std::min<std::size_t>(3, forward.xyz.size()),
        forward.xyz.end());
      ends[k] = { backward.end, forward.end };
      this->UpdateProgress(static_cast<double>(k + 1) / n);
    }
  }
  else
  {
    const double diagonal = mesh.BoundingDiagonal();
    const double separation = this->Separation > 0.0 ? this->Separation : diagonal / 30.0;
    if (separation < 0.25 * edge || diagonal / separation > 20000.0)
    {
      vtkErrorMacro(<< "Separation " << separation << " is too small for this field (at least "
                    << 0.25 * edge << ")");
      return 0;
    }
    traces = tfd::EvenlySpacedSurfaceHyperstreamlines(eigen, separation, 0.5 * separation, options, stops);
  }
  std::vector<tfd::PolylineRecord> records;
  for (std::size_t k = 0; k < joined.size(); ++k)
  {
    records.push_back({ &joined[k], static_cast<vtkIdType>(k), family, ends[k][1], ends[k][0], 3 });
  }
  for (const tfd::SurfaceTrace& t : traces)
  {
    records.push_back({ &t.xyz, -1, family, t.end, t.end, 3 });
  }
  tfd::WritePolylines(records, true, output, &this->Scratch->arrays);
  this->UpdateProgress(1.0);
  return 1;
}

tfdHyperstreamlines::~tfdHyperstreamlines() = default;

void tfdHyperstreamlines::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Seeding: " << (this->Seeding == SEEDS ? "seeds" : "evenly spaced") << "\n";
  os << indent << "Family: " << (this->Family == 0 ? "major" : "minor") << "\n";
  os << indent << "Separation: " << this->Separation << "\n";
  os << indent << "StepSize: " << this->StepSize << "\n";
  os << indent << "MaximumLength: " << this->MaximumLength << "\n";
  os << indent << "StopAtDegeneratePoints: " << this->StopAtDegeneratePoints << "\n";
}
