#include "tfdDesignField.h"

#include "tfdDesign.h"
#include "tfdPlanarDomain.h"
#include "tfdSurfaceFieldIO.h"
#include "tfdTensorArrays.h"

#include "BasisField.h"
#include "FieldEdits.h"
#include "LargeBuffer.h"
#include "Parallel.h"
#include "TriangleMesh.h"
#include "Design.h"
#include "Error.h"
#include "SurfaceDesign.h"
#include "SurfaceEditing.h"
#include "SurfaceTransport.h"

#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(tfdDesignField);
vtkCxxSetObjectMacro(tfdDesignField, Design, tfdDesign);


namespace
{
const char* const Overflow = "the sampled field overflows (a NaN or infinite tensor): lower the "
                             "element orders or scales, or raise the decay";

// The field data naming every element's centre and index (docs/arrays.md).
void AddElementArrays(vtkDataSet* output, const tfd::Design& design,
  const std::vector<std::array<double, 3>>& centres)
{
  vtkNew<vtkDoubleArray> centers;
  centers->SetName(tfd::arrays::ElementCenter);
  centers->SetNumberOfComponents(3);
  vtkNew<vtkDoubleArray> indices;
  indices->SetName(tfd::arrays::ElementIndex);
  for (std::size_t i = 0; i < design.elements.size(); ++i)
  {
    centers->InsertNextTuple3(centres[i][0], centres[i][1], centres[i][2]);
    indices->InsertNextValue(tfd::ElementIndex(design.elements[i]));
  }
  output->GetFieldData()->AddArray(centers);
  output->GetFieldData()->AddArray(indices);
}
} // namespace

struct tfdDesignField::Buffers
{
  tfd::TensorFieldArrays arrays;
  tfd::LargeVector<double> u, v; // big: in huge pages where the system gives them
};

tfdDesignField::tfdDesignField()
  : Scratch(new Buffers)
{
  this->SetNumberOfInputPorts(1);
  this->SetNumberOfOutputPorts(1);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
}

tfdDesignField::~tfdDesignField()
{
  this->SetDesign(nullptr);
}

vtkMTimeType tfdDesignField::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->Design)
  {
    t = std::max(t, this->Design->GetMTime());
  }
  return t;
}

int tfdDesignField::FillInputPortInformation(int, vtkInformation* info)
{
  info->Remove(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE());
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Append(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  return 1;
}

int tfdDesignField::RequestDataObject(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  vtkDataObject* input = this->GetNumberOfInputConnections(0) > 0
    ? vtkDataObject::GetData(inputVector[0], 0)
    : nullptr;
  vtkDataObject* output = vtkDataObject::GetData(outInfo);
  const bool wantMesh = vtkPolyData::SafeDownCast(input) != nullptr;
  if (!output || (wantMesh ? !vtkPolyData::SafeDownCast(output) : !vtkImageData::SafeDownCast(output)))
  {
    vtkDataObject* fresh =
      wantMesh ? static_cast<vtkDataObject*>(vtkPolyData::New()) : vtkImageData::New();
    outInfo->Set(vtkDataObject::DATA_OBJECT(), fresh);
    fresh->Delete();
  }
  return 1;
}

int tfdDesignField::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  if (this->GetNumberOfInputConnections(0) > 0)
  {
    return 1; // the input's structure passes through
  }
  const tfd::Design empty;
  const tfd::Design& design = this->Design ? this->Design->GetDesign() : empty;
  const std::string why = tfd::ValidateDomain(design.domain, this->MaximumNumberOfPoints);
  if (!why.empty())
  {
    vtkErrorMacro(<< "design domain: " << why);
    return 0;
  }
  const tfd::Grid grid = tfd::DomainGrid(design.domain);
  vtkInformation* outInfo = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, grid.size[0] - 1, 0, grid.size[1] - 1, 0, 0 };
  const double origin[3] = { grid.origin[0], grid.origin[1], 0.0 };
  const double spacing[3] = { grid.spacing[0], grid.spacing[1], 1.0 };
  outInfo->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  outInfo->Set(vtkDataObject::ORIGIN(), origin, 3);
  outInfo->Set(vtkDataObject::SPACING(), spacing, 3);
  // Any sub-extent (docs/paraview.md); slabs of rows, which TFD's topology filters ask for, cost
  // only their rows.
  outInfo->Set(vtkAlgorithm::CAN_PRODUCE_SUB_EXTENT(), 1);
  return 1;
}

namespace
{
// The requested extent within the whole grid: points [e0, e1] x [e2, e3] (the whole grid when
// nothing narrower is asked for).
void RequestedWindow(vtkInformation* outInfo, const tfd::Grid& grid, int window[6])
{
  const int whole[6] = { 0, grid.size[0] - 1, 0, grid.size[1] - 1, 0, 0 };
  std::copy(whole, whole + 6, window);
  if (outInfo->Has(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT()))
  {
    int asked[6];
    outInfo->Get(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(), asked);
    for (int k = 0; k < 2; ++k)
    {
      window[2 * k] = std::max(whole[2 * k], asked[2 * k]);
      window[2 * k + 1] = std::min(whole[2 * k + 1], asked[2 * k + 1]);
    }
    if (window[0] > window[1] || window[2] > window[3])
    {
      std::copy(whole, whole + 6, window); // an empty request: the whole grid, as VTK does
    }
  }
}

// Keeps columns [i0, i1] of rows of nx values, in place.
template <typename T>
void KeepColumns(T* values, vtkIdType rows, int nx, int i0, int i1)
{
  const int w = i1 - i0 + 1;
  if (w == nx)
  {
    return;
  }
  for (vtkIdType r = 0; r < rows; ++r)
  {
    if (r * nx + i0 != r * w) // forward, so rows never overwrite what is still to be moved
    {
      std::copy(values + r * nx + i0, values + r * nx + i0 + w, values + r * w);
    }
  }
}

} // namespace

int tfdDesignField::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* output = vtkDataSet::GetData(outputVector, 0);
  vtkDataSet* input =
    this->GetNumberOfInputConnections(0) > 0 ? vtkDataSet::GetData(inputVector[0], 0) : nullptr;
  const tfd::Design empty;
  const tfd::Design& design = this->Design ? this->Design->GetDesign() : empty;

  for (const tfd::DesignElement& e : design.elements)
  {
    const std::string why = tfd::ValidateElement(e);
    if (!why.empty())
    {
      vtkErrorMacro(<< "design element: " << why);
      return 0;
    }
  }
  if (const std::string why = tfd::ValidateCombination(design); !why.empty())
  {
    vtkErrorMacro(<< "design: " << why);
    return 0;
  }

  // A surface field for a surface input, and for a surface design on any mesh (a flat one too).
  auto* polys = vtkPolyData::SafeDownCast(input);
  if (polys && tfd::IsSurfaceDesign(design))
  {
    return this->SampleOnSurface(polys, design, inputVector, output);
  }
  if (polys && tfd::IsSurface(polys))
  {
    vtkErrorMacro(<< "the mesh is not planar: a planar design is sampled on planar meshes; a "
                     "design on a surface names it (\"domain\": {\"surface\": ...}) and gives "
                     "[x, y, z] centres (docs/design-files.md)");
    return 0;
  }
  if (tfd::IsSurfaceDesign(design))
  {
    vtkErrorMacro(<< "a surface design is sampled on its surface: connect the mesh ("
                  << design.domain.surface << ") to the input");
    return 0;
  }

  // 1. Where to sample: as a source, the requested piece of the grid (window), computed on the
  // rows it covers, or on the whole grid where the design's edits need all of it.
  tfd::PlanarDomain samples;
  std::string why;
  int window[6] = { 0, -1, 0, -1, 0, 0 };
  int rows[2] = { 0, 0 }; // the rows computed, [rows[0], rows[1])
  if (!input)
  {
    why = tfd::ValidateDomain(design.domain, this->MaximumNumberOfPoints);
    samples.isGrid = true;
    samples.grid = tfd::DomainGrid(design.domain);
    RequestedWindow(outputVector->GetInformationObject(0), samples.grid, window);
    const bool whole = !design.edits.empty();
    rows[0] = whole ? 0 : window[2];
    rows[1] = whole ? samples.grid.size[1] : window[3] + 1;
    samples.numberOfPoints = static_cast<vtkIdType>(samples.grid.size[0]) * (rows[1] - rows[0]);
  }
  else
  {
    why = tfd::ReadPlanarDomain(input, samples);
    rows[1] = samples.isGrid ? samples.grid.size[1] : 0; // every row of a given image
  }
  if (why.empty() && samples.numberOfPoints > this->MaximumNumberOfPoints)
  {
    why = "the input has " + std::to_string(samples.numberOfPoints) + " points, more than " +
      "MaximumNumberOfPoints (" + std::to_string(this->MaximumNumberOfPoints) + ")";
  }
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }

  // 2. The input field the design is added to, if any.
  std::vector<tfd::SymmetricTensor> base;
  if (input)
  {
    vtkDataArray* tensors = this->GetInputArrayToProcess(0, inputVector);
    vtkInformation* selection = this->GetInputArrayInformation(0);
    if (!tensors && selection->Has(vtkDataObject::FIELD_NAME()))
    {
      vtkErrorMacro(<< "the input has no point array '"
                    << selection->Get(vtkDataObject::FIELD_NAME()) << "' to add the design to");
      return 0;
    }
    if (tensors)
    {
      if (tensors->GetNumberOfTuples() != samples.numberOfPoints)
      {
        vtkErrorMacro(<< "input tensor array has " << tensors->GetNumberOfTuples()
                      << " tuples for " << samples.numberOfPoints << " points");
        return 0;
      }
      if (!tfd::ReadPlanarTensors(tensors, base, why))
      {
        vtkErrorMacro(<< why);
        return 0;
      }
    }
  }

  // 3. Evaluate in blocks, reporting progress and honouring abort between them.
  const tfd::BasisField field(design, this->CutoffTolerance);
  tfd::LargeVector<double>& u = this->Scratch->u;
  tfd::LargeVector<double>& v = this->Scratch->v;
  u.resize(samples.numberOfPoints);
  v.resize(samples.numberOfPoints);
  const int blocks = 20;
  this->UpdateProgress(0.0);
  if (samples.isGrid)
  {
    const tfd::GridSampler sampler(field, samples.grid);
    const int count = rows[1] - rows[0];
    for (int b = 0; b < blocks && !this->GetAbortExecute(); ++b)
    {
      const int r0 = rows[0] + static_cast<int>(static_cast<long long>(count) * b / blocks);
      const int r1 = rows[0] + static_cast<int>(static_cast<long long>(count) * (b + 1) / blocks);
      // The core's threads, not vtkSMPTools: ParaView's VTK has no threaded SMP backend.
      tfd::ParallelFor(r0, r1, [&](std::int64_t j0, std::int64_t j1) {
        sampler.EvaluateRows(static_cast<int>(j0), static_cast<int>(j1), u.data(), v.data(), rows[0]);
      });
      this->UpdateProgress(0.9 * (b + 1) / blocks);
    }
  }
  else
  {
    const vtkIdType n = samples.numberOfPoints;
    for (int b = 0; b < blocks && !this->GetAbortExecute(); ++b)
    {
      const vtkIdType k0 = n * b / blocks;
      const vtkIdType k1 = n * (b + 1) / blocks;
      tfd::ParallelFor(k0, k1, [&](std::int64_t a, std::int64_t e) {
        field.EvaluatePoints(samples.coordinates + samples.stride * a, e - a, samples.stride,
          u.data() + a, v.data() + a);
      });
      this->UpdateProgress(0.9 * (b + 1) / blocks);
    }
  }
  if (this->GetAbortExecute())
  {
    output->Initialize();
    return 1;
  }

  // 4. Output: the input's structure (or the generated grid) plus the contract arrays.
  if (input)
  {
    output->CopyStructure(input);
    output->GetPointData()->PassData(input->GetPointData());
    output->GetCellData()->PassData(input->GetCellData());
  }
  else
  {
    auto* image = vtkImageData::SafeDownCast(output);
    image->SetExtent(window);
    image->SetOrigin(samples.grid.origin[0], samples.grid.origin[1], 0.0);
    image->SetSpacing(samples.grid.spacing[0], samples.grid.spacing[1], 1.0);
  }
  // 5. The design's edits, replayed in order on the whole field (the input's tensors and the
  // design's together).
  if (!design.edits.empty())
  {
    const vtkIdType n = samples.numberOfPoints;
    std::vector<double> mu(n, 0.0);
    for (vtkIdType k = 0; k < n && !base.empty(); ++k)
    {
      // The input's tensors split as eq. (1): mu apart, the deviator added to the design's.
      mu[k] = tfd::IsotropicPart(base[k]);
      const std::complex<double> w = tfd::Deviator(base[k]);
      u[k] += w.real();
      v[k] += w.imag();
    }
    const tfd::TriangleMesh mesh = tfd::MakeTriangleMesh(samples);
    why = tfd::ApplyEdits(design.edits, mesh, mu.data(), u.data(), v.data());
    if (!why.empty())
    {
      output->Initialize();
      vtkErrorMacro(<< "design " << why);
      return 0;
    }
    base.assign(n, tfd::SymmetricTensor{});
    for (vtkIdType k = 0; k < n; ++k)
    {
      base[k] = tfd::IsotropicTensor(mu[k]);
    }
  }
  if (!input)
  {
    // The window's rows and columns of what was computed.
    const int nx = samples.grid.size[0];
    const vtkIdType skip = static_cast<vtkIdType>(window[2] - rows[0]) * nx;
    const vtkIdType kept = static_cast<vtkIdType>(window[3] - window[2] + 1);
    for (double* values : { u.data(), v.data() })
    {
      if (skip > 0)
      {
        std::copy(values + skip, values + skip + kept * nx, values);
      }
      KeepColumns(values, kept, nx, window[0], window[1]);
    }
    if (!base.empty())
    {
      if (skip > 0)
      {
        std::copy(base.begin() + skip, base.begin() + skip + kept * nx, base.begin());
      }
      KeepColumns(base.data(), kept, nx, window[0], window[1]);
      base.resize(kept * (window[1] - window[0] + 1));
    }
    samples.numberOfPoints = kept * (window[1] - window[0] + 1);
  }
  if (!tfd::AddTensorFieldArrays(output->GetPointData(), samples.numberOfPoints, u.data(), v.data(),
        base.empty() ? nullptr : base.data(), &this->Scratch->arrays))
  {
    output->Initialize();
    vtkErrorMacro(<< Overflow);
    return 0;
  }
  // 6. Where the elements are, so that topology filters can tell designed points from induced.
  std::vector<std::array<double, 3>> at;
  for (const tfd::DesignElement& e : design.elements)
  {
    at.push_back({ e.center[0], e.center[1], 0.0 });
  }
  AddElementArrays(output, design, at);
  this->UpdateProgress(1.0);
  return 1;
}

int tfdDesignField::SampleOnSurface(vtkPolyData* input, const tfd::Design& design,
  vtkInformationVector** inputVector, vtkDataSet* output)
{
  if (design.combine == tfd::Combination::Exact)
  {
    vtkErrorMacro(<< "the exact combination is planar only for now: on a surface the elements "
                     "are summed (\"combine\": \"sum\")");
    return 0;
  }
  tfd::SurfaceMesh mesh;
  std::string why = tfd::ReadSurfaceMesh(input, mesh);
  if (why.empty() && mesh.NumberOfPoints() > this->MaximumNumberOfPoints)
  {
    why = "the surface has " + std::to_string(mesh.NumberOfPoints()) + " points, more than " +
      "MaximumNumberOfPoints (" + std::to_string(this->MaximumNumberOfPoints) + ")";
  }
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  // The input's tensors (the curvature tensor, for a design that names it) the elements are
  // added to.
  vtkDataArray* tensors = this->GetInputArrayToProcess(0, inputVector);
  vtkInformation* selection = this->GetInputArrayInformation(0);
  if (!tensors && selection->Has(vtkDataObject::FIELD_NAME()))
  {
    vtkErrorMacro(<< "the input has no point array '" << selection->Get(vtkDataObject::FIELD_NAME())
                  << "' to add the design to");
    return 0;
  }
  if (!tensors && design.input)
  {
    vtkErrorMacro(<< "the design adds its elements to the surface's " << design.input->field
                  << " tensor, and the input has no tensors: connect tfdCurvatureTensor's output");
    return 0;
  }
  this->UpdateProgress(0.1);
  // The cut-off is where an element's weight is negligible: its polar map stops there.
  tfd::SurfaceDesign surface(mesh, design.decay, std::max(this->CutoffTolerance, 1e-12));
  try
  {
    if (tensors)
    {
      tfd::SurfaceField base;
      why = tfd::ReadSurfaceField(tensors, mesh, base);
      if (!why.empty())
      {
        vtkErrorMacro(<< why);
        return 0;
      }
      surface.SetInput(base, design.input ? design.input->weight : 1.0);
    }
    surface.SetElements(tfd::SurfaceElementsOf(design));
  }
  catch (const tfd::Error& e)
  {
    vtkErrorMacro(<< "design " << e.what());
    return 0;
  }
  this->UpdateProgress(0.8);
  tfd::SurfaceField field = surface.Field();
  // The design's edits, replayed in order on the whole field, as in the plane.
  if (!design.edits.empty())
  {
    if (field.mu.empty())
    {
      field.mu.assign(field.u.size(), 0.0);
    }
    const tfd::SurfaceTransport transport(mesh);
    const tfd::PolarMapper mapper(mesh);
    why = tfd::ApplySurfaceEdits(design.edits, transport, mapper, field);
    if (!why.empty())
    {
      vtkErrorMacro(<< "design " << why);
      return 0;
    }
  }
  this->UpdateProgress(0.9);
  auto* out = vtkPolyData::SafeDownCast(output);
  out->CopyStructure(input);
  out->GetPointData()->PassData(input->GetPointData());
  out->GetCellData()->PassData(input->GetCellData());
  if (!tfd::AddSurfaceFieldArrays(out, mesh, field))
  {
    out->Initialize();
    vtkErrorMacro(<< Overflow);
    return 0;
  }
  // Where the elements sit on the surface (their centres snapped to it).
  std::vector<std::array<double, 3>> at;
  for (std::size_t i = 0; i < design.elements.size(); ++i)
  {
    at.push_back(tfd::PointPosition(mesh, surface.Placed(i).point));
  }
  AddElementArrays(output, design, at);
  this->UpdateProgress(1.0);
  return 1;
}

void tfdDesignField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Design: " << this->Design << "\n";
  os << indent << "CutoffTolerance: " << this->CutoffTolerance << "\n";
  os << indent << "MaximumNumberOfPoints: " << this->MaximumNumberOfPoints << "\n";
}
