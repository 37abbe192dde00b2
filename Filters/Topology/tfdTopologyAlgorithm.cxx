#include "tfdTopologyAlgorithm.h"

#include "tfdSurfaceFieldIO.h"
#include "tfdTensorFieldInput.h"

#include "DegeneratePoints.h"
#include "Parallel.h"
#include "RegionBoundaries.h"
#include "SurfaceDegeneratePoints.h"

#include "vtkDataArray.h"
#include "vtkDataSet.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkDataSetAttributes.h"
#include "vtkExtentTranslator.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>

tfdTopologyAlgorithm::tfdTopologyAlgorithm(const char* optionalType)
  : OptionalType(optionalType)
  , Input(new tfd::TensorFieldInput)
  , SurfaceInput(new tfd::SurfaceFieldInput)
{
  this->SetNumberOfInputPorts(optionalType ? 2 : 1);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

tfdTopologyAlgorithm::~tfdTopologyAlgorithm() = default;

int tfdTopologyAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  tfd::FillTopologyInputPort(port, info, this->OptionalType);
  return 1;
}

int tfdTopologyAlgorithm::GhostLevels() const
{
  return static_cast<int>(std::ceil(this->MergeRadius)) + 2;
}

void tfdTopologyAlgorithm::GetPiece(vtkInformationVector* outputVector, int& piece, int& pieces)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  vtkInformation* info = outputVector->GetInformationObject(0);
  piece = info->Has(SDDP::UPDATE_PIECE_NUMBER()) ? info->Get(SDDP::UPDATE_PIECE_NUMBER()) : 0;
  pieces =
    info->Has(SDDP::UPDATE_NUMBER_OF_PIECES()) ? info->Get(SDDP::UPDATE_NUMBER_OF_PIECES()) : 1;
  if (pieces < 1 || piece < 0 || piece >= pieces)
  {
    piece = 0;
    pieces = 1;
  }
}

int tfdTopologyAlgorithm::PieceExtent(
  const int whole[6], int piece, int pieces, int ghosts, int extent[6])
{
  int all[6];
  std::copy(whole, whole + 6, all);
  vtkNew<vtkExtentTranslator> translator;
  return translator->PieceToExtentThreadSafe(
    piece, pieces, ghosts, all, extent, vtkExtentTranslator::Y_SLAB_MODE, 0);
}

int tfdTopologyAlgorithm::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  using SDDP = vtkStreamingDemandDrivenPipeline;
  int piece, pieces;
  GetPiece(outputVector, piece, pieces);
  // The degenerate points: this piece's slab of rows grown by the ghost levels (a field without
  // an extent: its piece, with as many ghost levels); the rest: everything. The extent is asked
  // for as one piece, so that the pipeline does not split it again.
  const bool ownPiece = this->OptionalType == nullptr && pieces > 1;
  for (int port = 0; port < this->GetNumberOfInputPorts(); ++port)
  {
    for (int i = 0; i < inputVector[port]->GetNumberOfInformationObjects(); ++i)
    {
      vtkInformation* in = inputVector[port]->GetInformationObject(i);
      const bool structured = in->Has(SDDP::WHOLE_EXTENT()) != 0;
      const bool split = ownPiece && !structured;
      in->Set(SDDP::UPDATE_PIECE_NUMBER(), split ? piece : 0);
      in->Set(SDDP::UPDATE_NUMBER_OF_PIECES(), split ? pieces : 1);
      in->Set(SDDP::UPDATE_NUMBER_OF_GHOST_LEVELS(), split ? this->GhostLevels() : 0);
      if (structured)
      {
        int whole[6], extent[6];
        in->Get(SDDP::WHOLE_EXTENT(), whole);
        PieceExtent(whole, ownPiece ? piece : 0, ownPiece ? pieces : 1,
          ownPiece ? this->GhostLevels() : 0, extent);
        in->Set(SDDP::UPDATE_EXTENT(), extent, 6);
      }
    }
  }
  return 1;
}

bool tfdTopologyAlgorithm::ReadField(vtkInformationVector** inputVector)
{
  vtkDataSet* given = vtkDataSet::GetData(inputVector[0], 0);
  this->SurfaceRead = tfd::IsSurface(given);
  if (this->SurfaceRead)
  {
    const std::string why = tfd::ReadSurfaceFieldInput(vtkPolyData::SafeDownCast(given),
      this->GetInputArrayToProcess(0, inputVector), *this->SurfaceInput);
    if (!why.empty())
    {
      vtkErrorMacro(<< why);
      return false;
    }
    return true;
  }
  const std::string why = tfd::ReadTensorFieldInput(vtkDataSet::GetData(inputVector[0], 0),
    this->GetInputArrayToProcess(0, inputVector), *this->Input);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return false;
  }
  this->Regions.clear();
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkDataArray* regions = input->GetPointData()->GetArray("RegionId");
  if (this->SkipRegionBoundaries && regions && regions->GetNumberOfComponents() == 1 &&
    regions->GetNumberOfTuples() == this->Input->mesh.NumberOfPoints())
  {
    this->Regions.resize(static_cast<std::size_t>(regions->GetNumberOfTuples()));
    for (vtkIdType k = 0; k < regions->GetNumberOfTuples(); ++k)
    {
      this->Regions[static_cast<std::size_t>(k)] = static_cast<int>(regions->GetComponent(k, 0));
    }
  }
  return true;
}

const tfd::TensorFieldInput& tfdTopologyAlgorithm::Field() const
{
  return *this->Input;
}

const tfd::SurfaceFieldInput& tfdTopologyAlgorithm::Surface() const
{
  return *this->SurfaceInput;
}

bool tfdTopologyAlgorithm::FindSurfaceDegeneratePoints(
  std::vector<tfd::SurfaceDegeneratePoint>& points)
{
  tfd::DegeneratePointOptions options;
  options.merge = this->MergeClusters;
  options.mergeRadius = this->MergeRadius;
  points = tfd::FindSurfaceDegeneratePoints(
    *this->SurfaceInput->transport, this->SurfaceInput->field, options);
  return !this->GetAbortExecute();
}

bool tfdTopologyAlgorithm::FindDegeneratePoints(std::vector<tfd::DegeneratePoint>& points)
{
  points.clear();
  const tfd::TensorFieldInput& field = *this->Input;
  // Phase 1 per triangle, in parallel on the core's threads (ParaView's VTK has no threaded SMP
  // backend), each block of triangles into its own lists, joined in block order.
  using Id = tfd::TriangleMesh::Id;
  const Id triangles = field.mesh.NumberOfTriangles(), block = 65536;
  const Id blocks = (triangles + block - 1) / block;
  std::vector<std::vector<tfd::FirstOrderZero>> blockZeros(blocks);
  std::vector<std::vector<Id>> blockTriangles(blocks);
  tfd::ParallelForEach(0, blocks, [&](std::int64_t b) {
    tfd::FindFirstOrderZeros(field.mesh, field.u.data(), field.v.data(), b * block,
      std::min(triangles, (b + 1) * block), blockZeros[b], blockTriangles[b]);
  });
  std::vector<tfd::FirstOrderZero> zeros;
  std::vector<Id> zeroTriangles;
  for (Id b = 0; b < blocks; ++b)
  {
    zeros.insert(zeros.end(), blockZeros[b].begin(), blockZeros[b].end());
    zeroTriangles.insert(zeroTriangles.end(), blockTriangles[b].begin(), blockTriangles[b].end());
  }
  // Sorted by triangle, the order of one thread (a triangle holds at most one zero): the output
  // does not depend on the threads.
  std::sort(zeros.begin(), zeros.end(), [](const tfd::FirstOrderZero& a,
                                           const tfd::FirstOrderZero& b) {
    return a.triangle < b.triangle;
  });
  std::sort(zeroTriangles.begin(), zeroTriangles.end());
  if (!this->Regions.empty())
  {
    tfd::DropAcrossRegions(field.mesh, this->Regions.data(), zeros, zeroTriangles);
  }
  if (this->GetAbortExecute())
  {
    return false;
  }
  // Phase 2: clusters, indices and types.
  tfd::DegeneratePointOptions options;
  options.merge = this->MergeClusters;
  options.mergeRadius = this->MergeRadius;
  points = tfd::ClassifyDegeneratePoints(
    field.mesh, field.u.data(), field.v.data(), zeros, zeroTriangles, options);
  return true;
}

void tfdTopologyAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "MergeClusters: " << this->MergeClusters << "\n";
  os << indent << "MergeRadius: " << this->MergeRadius << "\n";
  os << indent << "SkipRegionBoundaries: " << this->SkipRegionBoundaries << "\n";
}
