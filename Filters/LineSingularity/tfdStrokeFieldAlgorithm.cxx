#include "tfdStrokeFieldAlgorithm.h"

#include "tfdPixelRaster.h"
#include "tfdStrokeFieldIO.h"

#include "Error.h"

#include "vtkDataArray.h"
#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <exception>
#include <new>

tfdStrokeFieldAlgorithm::tfdStrokeFieldAlgorithm()
{
  this->SetNumberOfInputPorts(4);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

void tfdStrokeFieldAlgorithm::SetRegionsData(vtkImageData* data)
{
  this->SetInputData(1, data);
}

void tfdStrokeFieldAlgorithm::SetSplinesData(vtkPolyData* data)
{
  this->SetInputData(2, data);
}

void tfdStrokeFieldAlgorithm::SetStrokesData(vtkPolyData* data)
{
  this->SetInputData(3, data);
}

int tfdStrokeFieldAlgorithm::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port <= 1)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
  }
  if (port >= 1)
  {
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int tfdStrokeFieldAlgorithm::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* out = outputVector->GetInformationObject(0);
  if (in && in->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    out->Set(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT(),
      in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  return 1;
}

int tfdStrokeFieldAlgorithm::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole images, always: the fields are global (distance transforms, nearest strokes).
  for (int port = 0; port <= 1; ++port)
  {
    for (int k = 0; k < inputVector[port]->GetNumberOfInformationObjects(); ++k)
    {
      vtkInformation* in = inputVector[port]->GetInformationObject(k);
      if (in->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
      {
        in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
          in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
      }
    }
  }
  return 1;
}

int tfdStrokeFieldAlgorithm::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* regions = vtkImageData::GetData(inputVector[1], 0);
  vtkPolyData* splines = vtkPolyData::GetData(inputVector[2], 0);
  vtkPolyData* strokes = vtkPolyData::GetData(inputVector[3], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);

  tfd::StrokeFieldInputs inputs;
  inputs.options.colorSigma = this->ColorSigma;
  inputs.options.colorScale = this->ColorScale;
  inputs.options.colorContrast = this->ColorContrast;
  inputs.options.continuityBand = this->ContinuityBand;
  std::string why;
  if (!image)
  {
    why = "no reference image on input port 0";
  }
  if (why.empty())
  {
    // Read the pixels also when only the size is needed: it checks the image the same way.
    why = tfd::ImageToRaster(image, this->GetInputArrayToProcess(0, inputVector), inputs.image);
  }
  const int width = inputs.image.width, height = inputs.image.height;
  if (why.empty() && this->NeedsGeometry())
  {
    if (regions)
    {
      why = tfd::ReadRegionImage(regions, width, height, inputs.regions);
    }
    else
    {
      inputs.regions = tfd::Raster<int>(width, height, 1, 1);
    }
    if (why.empty() && splines)
    {
      why = tfd::ReadSplinePolyData(splines, inputs.splines);
    }
    if (why.empty() && strokes && strokes->GetNumberOfCells() > 0)
    {
      why = tfd::ReadStrokePolyData(
        strokes, image, inputs.regions, inputs.strokes, inputs.strokeRegions);
    }
  }
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  this->UpdateProgress(0.3);
  if (this->GetAbortExecute())
  {
    return 0;
  }
  output->CopyStructure(image);
  try
  {
    why = this->Compute(inputs, output);
  }
  catch (const tfd::Error& e)
  {
    why = e.what();
  }
  catch (const std::bad_alloc&)
  {
    why = "out of memory";
  }
  if (!why.empty())
  {
    output->Initialize();
    vtkErrorMacro(<< why);
    return 0;
  }
  if (this->NeedsGeometry())
  {
    output->GetPointData()->AddArray(tfd::RasterToPointArray(inputs.regions, "RegionId"));
  }
  this->UpdateProgress(1.0);
  return 1;
}

void tfdStrokeFieldAlgorithm::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ColorSigma: " << this->ColorSigma << "\n";
  os << indent << "ColorScale: " << this->ColorScale << "\n";
  os << indent << "ColorContrast: " << this->ColorContrast << "\n";
  os << indent << "ContinuityBand: " << this->ContinuityBand << "\n";
}
