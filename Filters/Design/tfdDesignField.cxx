#include "tfdDesignField.h"

#include "tfdDesign.h"
#include "tfdTensorArrays.h"

#include "BasisField.h"
#include "Design.h"

#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkCommand.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMatrix3x3.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

vtkStandardNewMacro(tfdDesignField);
vtkCxxSetObjectMacro(tfdDesignField, Design, tfdDesign);

namespace
{
// Where the design is sampled: a regular grid (the fast, separable path) or a list of points.
struct Samples
{
  bool isGrid = false;
  tfd::Grid grid;
  std::vector<double> xy; ///< interleaved x, y when !isGrid
  vtkIdType count = 0;
};

bool IsIdentity(vtkMatrix3x3* m)
{
  for (int r = 0; r < 3; ++r)
  {
    for (int c = 0; c < 3; ++c)
    {
      if (m->GetElement(r, c) != (r == c ? 1.0 : 0.0))
      {
        return false;
      }
    }
  }
  return true;
}

std::string ImageSamples(vtkImageData* image, Samples& s)
{
  int ext[6];
  image->GetExtent(ext);
  if (ext[0] > ext[1] || ext[2] > ext[3] || ext[4] > ext[5])
  {
    return "the input image is empty";
  }
  if (ext[4] != ext[5])
  {
    return "the input image is 3D (" + std::to_string(ext[5] - ext[4] + 1) +
      " z slices); tensor field design needs a 2D image with one z slice";
  }
  s.count = image->GetNumberOfPoints();
  if (IsIdentity(image->GetDirectionMatrix()))
  {
    const double* origin = image->GetOrigin();
    const double* spacing = image->GetSpacing();
    s.isGrid = true;
    s.grid.origin[0] = origin[0] + ext[0] * spacing[0];
    s.grid.origin[1] = origin[1] + ext[2] * spacing[1];
    s.grid.spacing[0] = spacing[0];
    s.grid.spacing[1] = spacing[1];
    s.grid.size[0] = ext[1] - ext[0] + 1;
    s.grid.size[1] = ext[3] - ext[2] + 1;
    return {};
  }
  s.xy.resize(2 * s.count);
  for (vtkIdType k = 0; k < s.count; ++k)
  {
    double p[3];
    image->GetPoint(k, p);
    s.xy[2 * k] = p[0];
    s.xy[2 * k + 1] = p[1];
  }
  return {};
}

std::string MeshSamples(vtkPolyData* mesh, Samples& s)
{
  const vtkIdType np = mesh->GetNumberOfPoints();
  if (np == 0 || mesh->GetNumberOfCells() == 0)
  {
    return "the input mesh is empty";
  }
  if (mesh->GetNumberOfVerts() || mesh->GetNumberOfLines() || mesh->GetNumberOfStrips())
  {
    return "the input mesh has vertex, line or strip cells; only triangles are supported";
  }
  vtkPoints* points = mesh->GetPoints();
  double bounds[6];
  points->GetBounds(bounds);
  s.count = np;
  s.xy.resize(2 * np);
  double zmin = VTK_DOUBLE_MAX, zmax = -VTK_DOUBLE_MAX;
  for (vtkIdType k = 0; k < np; ++k)
  {
    double p[3];
    points->GetPoint(k, p);
    if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2]))
    {
      return "input point " + std::to_string(k) + " has a NaN or infinite coordinate";
    }
    s.xy[2 * k] = p[0];
    s.xy[2 * k + 1] = p[1];
    zmin = std::min(zmin, p[2]);
    zmax = std::max(zmax, p[2]);
  }
  const double diagonal = std::hypot(bounds[1] - bounds[0], bounds[3] - bounds[2]);
  if (zmax - zmin > 1e-9 * std::max(diagonal, 1.0))
  {
    return "the input mesh is not planar (z varies from " + std::to_string(zmin) + " to " +
      std::to_string(zmax) + "); design on surfaces is not supported yet";
  }
  vtkCellArray* polys = mesh->GetPolys();
  vtkIdType npts = 0;
  const vtkIdType* ids = nullptr;
  vtkIdType cell = 0;
  const double areaFloor = 1e-14 * diagonal * diagonal;
  for (polys->InitTraversal(); polys->GetNextCell(npts, ids); ++cell)
  {
    if (npts != 3)
    {
      return "input cell " + std::to_string(cell) + " has " + std::to_string(npts) +
        " points; only triangles are supported (vtkTriangleFilter converts polygons)";
    }
    const double* a = &s.xy[2 * ids[0]];
    const double* b = &s.xy[2 * ids[1]];
    const double* c = &s.xy[2 * ids[2]];
    const double area = 0.5 * std::abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0]));
    if (!(area > areaFloor))
    {
      return "input triangle " + std::to_string(cell) + " has zero area";
    }
  }
  return {};
}
} // namespace

struct tfdDesignField::Buffers
{
  tfd::TensorFieldArrays arrays;
  std::vector<double> u, v;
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
  return 1;
}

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

  // 1. Where to sample.
  Samples samples;
  std::string why;
  if (!input)
  {
    why = tfd::ValidateDomain(design.domain, this->MaximumNumberOfPoints);
    samples.isGrid = true;
    samples.grid = tfd::DomainGrid(design.domain);
    samples.count = static_cast<vtkIdType>(samples.grid.size[0]) * samples.grid.size[1];
  }
  else if (auto* image = vtkImageData::SafeDownCast(input))
  {
    why = ImageSamples(image, samples);
  }
  else if (auto* mesh = vtkPolyData::SafeDownCast(input))
  {
    why = MeshSamples(mesh, samples);
  }
  else
  {
    why = std::string("unsupported input type ") + input->GetClassName();
  }
  if (why.empty() && samples.count > this->MaximumNumberOfPoints)
  {
    why = "the input has " + std::to_string(samples.count) + " points, more than " +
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
      if (tensors->GetNumberOfTuples() != samples.count)
      {
        vtkErrorMacro(<< "input tensor array has " << tensors->GetNumberOfTuples()
                      << " tuples for " << samples.count << " points");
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
  std::vector<double>& u = this->Scratch->u;
  std::vector<double>& v = this->Scratch->v;
  u.resize(samples.count);
  v.resize(samples.count);
  const int blocks = 20;
  this->UpdateProgress(0.0);
  if (samples.isGrid)
  {
    const tfd::GridSampler sampler(field, samples.grid);
    const int rows = samples.grid.size[1];
    for (int b = 0; b < blocks && !this->GetAbortExecute(); ++b)
    {
      const int r0 = static_cast<int>(static_cast<long long>(rows) * b / blocks);
      const int r1 = static_cast<int>(static_cast<long long>(rows) * (b + 1) / blocks);
      vtkSMPTools::For(r0, r1, 1, [&](int j0, int j1) {
        sampler.EvaluateRows(j0, j1, u.data(), v.data());
      });
      this->UpdateProgress(0.9 * (b + 1) / blocks);
    }
  }
  else
  {
    const vtkIdType n = samples.count;
    for (int b = 0; b < blocks && !this->GetAbortExecute(); ++b)
    {
      const vtkIdType k0 = n * b / blocks;
      const vtkIdType k1 = n * (b + 1) / blocks;
      vtkSMPTools::For(k0, k1, [&](vtkIdType a, vtkIdType e) {
        field.EvaluatePoints(samples.xy.data() + 2 * a, e - a, 2, u.data() + a, v.data() + a);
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
    image->SetExtent(0, samples.grid.size[0] - 1, 0, samples.grid.size[1] - 1, 0, 0);
    image->SetOrigin(samples.grid.origin[0], samples.grid.origin[1], 0.0);
    image->SetSpacing(samples.grid.spacing[0], samples.grid.spacing[1], 1.0);
  }
  if (!tfd::AddTensorFieldArrays(output->GetPointData(), samples.count, u.data(), v.data(),
        base.empty() ? nullptr : base.data(), &this->Scratch->arrays))
  {
    output->Initialize();
    vtkErrorMacro(<< "the sampled field overflows (a NaN or infinite tensor): lower the element "
                     "orders or scales, or raise the decay");
    return 0;
  }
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
