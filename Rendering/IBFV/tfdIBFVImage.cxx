#include "tfdIBFVImage.h"

#include "tfdIBFVParameters.h"
#include "tfdTensorFieldInput.h"

#include "Error.h"
#include "IBFV.h"

#include "vtkDataSet.h"
#include "vtkDataSetAttributes.h"
#include "vtkFloatArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkLookupTable.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkSMPTools.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <algorithm>

vtkStandardNewMacro(tfdIBFVImage);
vtkCxxSetObjectMacro(tfdIBFVImage, LookupTable, vtkScalarsToColors);

struct tfdIBFVImage::Running
{
  // What the simulation was built from: a later frame of the same is reached by advancing it.
  tfd::IBFVSource source;
  std::unique_ptr<tfd::IBFVSimulation> simulation;
  std::vector<float> anisotropy;
};

tfdIBFVImage::tfdIBFVImage()
  : State(new Running)
{
  tfd::InitializeIBFVHolder(*this);
}

tfdIBFVImage::~tfdIBFVImage()
{
  this->SetLookupTable(nullptr);
}

vtkMTimeType tfdIBFVImage::GetMTime()
{
  vtkMTimeType t = this->Superclass::GetMTime();
  if (this->LookupTable)
  {
    t = std::max(t, this->LookupTable->GetMTime());
  }
  return t;
}

int tfdIBFVImage::FillInputPortInformation(int port, vtkInformation* info)
{
  tfd::FillTopologyInputPort(port, info, nullptr);
  return 1;
}

int tfdIBFVImage::RequestInformation(
  vtkInformation*, vtkInformationVector**, vtkInformationVector* outputVector)
{
  // The extent is the picture's; origin and spacing follow the input's bounds in RequestData.
  vtkInformation* out = outputVector->GetInformationObject(0);
  const int extent[6] = { 0, std::max(this->Size[0], 1) - 1, 0, std::max(this->Size[1], 1) - 1,
    0, 0 };
  out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(), extent, 6);
  vtkDataObject::SetPointDataActiveScalarInfo(
    out, VTK_UNSIGNED_CHAR, this->ColorByAnisotropy ? 3 : 1);
  return 1;
}

int tfdIBFVImage::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole field is needed for any part of the picture.
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  if (in->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

int tfdIBFVImage::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkDataSet* input = vtkDataSet::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  output->Initialize();

  const tfd::IBFVParameters p = tfd::IBFVParametersOf(*this);
  std::string why = tfd::CheckIBFVParameters(p);
  if (why.empty())
  {
    why = tfd::CheckIBFVSize(this->Size);
  }
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  vtkDataArray* tensors = this->GetInputArrayToProcess(0, inputVector);

  Running& run = *this->State;
  const bool same = run.simulation && run.source.Same(input, tensors, p, this->Size) &&
    run.simulation->Frame() <= static_cast<long long>(p.warmUpFrames) + this->Frame;
  std::array<double, 4> bounds{};
  if (input)
  {
    double b[6];
    input->GetBounds(b);
    bounds = { b[0], b[1], b[2], b[3] };
  }
  if (!same)
  {
    run.simulation.reset();
    tfd::TensorFieldInput field;
    why = tfd::ReadTensorFieldInput(input, tensors, field);
    if (!why.empty())
    {
      vtkErrorMacro(<< why);
      return 0;
    }
    this->UpdateProgress(0.1);
    try
    {
      tfd::IBFVDirections directions = tfd::SampleIBFVDirections(field.mesh, field.u.data(),
        field.v.data(), bounds, this->Size[0], this->Size[1], p.minorField,
        tfd::IBFVMargin(p, this->Size[0], this->Size[1]));
      run.anisotropy = tfd::IBFVPictureOf(directions, directions.anisotropy);
      run.simulation.reset(
        new tfd::IBFVSimulation(p, std::move(directions)));
    }
    catch (const tfd::Error& e)
    {
      vtkErrorMacro(<< e.what());
      return 0;
    }
    run.source.Remember(input, tensors, p, this->Size);
  }
  this->UpdateProgress(0.2);

  // Advance in chunks, checking for an abort between them.
  tfd::IBFVSimulation& sim = *run.simulation;
  const long long target = static_cast<long long>(p.warmUpFrames) + this->Frame;
  const long long start = sim.Frame();
  while (sim.Frame() < target)
  {
    sim.Advance(static_cast<int>(std::min<long long>(target - sim.Frame(), 10)));
    if (this->GetAbortExecute())
    {
      run.simulation.reset();
      return 1;
    }
    this->UpdateProgress(
      0.2 + 0.75 * static_cast<double>(sim.Frame() - start) / std::max(1LL, target - start));
  }

  const vtkIdType n = static_cast<vtkIdType>(this->Size[0]) * this->Size[1];
  vtkNew<vtkUnsignedCharArray> grey;
  grey->SetNumberOfTuples(n);
  sim.Compose(grey->GetPointer(0));
  vtkSmartPointer<vtkUnsignedCharArray> scalars = grey.Get();
  if (this->ColorByAnisotropy)
  {
    vtkNew<vtkFloatArray> anisotropy;
    anisotropy->SetArray(run.anisotropy.data(), n, 1);
    vtkSmartPointer<vtkScalarsToColors> table = this->LookupTable;
    if (!table)
    {
      vtkNew<vtkLookupTable> ramp;
      ramp->SetHueRange(0.0, 0.0);
      ramp->SetSaturationRange(0.0, 0.0);
      ramp->SetValueRange(0.35, 1.0);
      ramp->SetTableRange(anisotropy->GetRange(0));
      ramp->Build();
      table = ramp.Get();
    }
    vtkSmartPointer<vtkUnsignedCharArray> colors;
    colors.TakeReference(table->MapScalars(anisotropy, VTK_COLOR_MODE_MAP_SCALARS, 0));
    scalars = vtkSmartPointer<vtkUnsignedCharArray>::New();
    scalars->SetNumberOfComponents(3);
    scalars->SetNumberOfTuples(n);
    const unsigned char* g = grey->GetPointer(0);
    const unsigned char* c = colors->GetPointer(0);
    const int stride = colors->GetNumberOfComponents();
    unsigned char* rgb = scalars->GetPointer(0);
    vtkSMPTools::For(0, n, 4096, [&](vtkIdType begin, vtkIdType end) {
      for (vtkIdType k = begin; k < end; ++k)
      {
        for (int ch = 0; ch < 3; ++ch)
        {
          rgb[3 * k + ch] = static_cast<unsigned char>((g[k] * c[stride * k + ch] + 127) / 255);
        }
      }
    });
  }
  scalars->SetName("IBFV");

  const double dx = (bounds[1] - bounds[0]) / this->Size[0];
  const double dy = (bounds[3] - bounds[2]) / this->Size[1];
  output->SetExtent(0, this->Size[0] - 1, 0, this->Size[1] - 1, 0, 0);
  output->SetOrigin(bounds[0] + 0.5 * dx, bounds[2] + 0.5 * dy, 0.0);
  output->SetSpacing(dx, dy, 1.0);
  output->GetPointData()->SetScalars(scalars);
  this->UpdateProgress(1.0);
  return 1;
}

void tfdIBFVImage::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  tfd::PrintIBFVParameters(*this, os, indent);
  os << indent << "Frame: " << this->Frame << "\n";
  os << indent << "ColorByAnisotropy: " << this->ColorByAnisotropy << "\n";
  os << indent << "LookupTable: " << this->LookupTable << "\n";
}
