#include "tfdStrokeSegmentation.h"

#include "tfdLineSingularityPolyData.h"
#include "tfdPixelRaster.h"
#include "tfdStrokeFieldIO.h"

#include "BoundarySplines.h"
#include "Error.h"
#include "StrokeSegmentation.h"
#include "StrokesFile.h"

#include "vtkDemandDrivenPipeline.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkIntArray.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

vtkStandardNewMacro(tfdStrokeSegmentation);

struct tfdStrokeSegmentation::Internals
{
  std::vector<tfd::Stroke> strokes;
  std::vector<tfd::SplineContinuityChange> changes;
  tfd::Segmentation result;
  std::vector<tfd::Stroke> segmented; // the strokes of the last execution, whatever the source
  tfd::SegmentationWorkspace workspace; // reused between executions
};

tfdStrokeSegmentation::tfdStrokeSegmentation()
  : Internal(new Internals)
{
  this->SetNumberOfInputPorts(2);
  this->SetNumberOfOutputPorts(4);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

tfdStrokeSegmentation::~tfdStrokeSegmentation()
{
  this->SetStrokesFileName(nullptr);
}

void tfdStrokeSegmentation::SetImageData(vtkImageData* image)
{
  this->SetInputDataInternal(0, image);
}

void tfdStrokeSegmentation::SetStrokesData(vtkPolyData* strokes)
{
  this->SetInputDataInternal(1, strokes);
}

vtkImageData* tfdStrokeSegmentation::GetRegionOutput()
{
  return vtkImageData::SafeDownCast(this->GetOutputDataObject(0));
}

vtkPolyData* tfdStrokeSegmentation::GetSplineOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

vtkPolyData* tfdStrokeSegmentation::GetBoundaryOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(2));
}

vtkPolyData* tfdStrokeSegmentation::GetStrokeOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(3));
}

void tfdStrokeSegmentation::SetStrokes(const std::vector<tfd::Stroke>& strokes)
{
  this->Internal->strokes = strokes;
  this->Modified();
}

void tfdStrokeSegmentation::SetSplineChanges(
  const std::vector<tfd::SplineContinuityChange>& changes)
{
  this->Internal->changes = changes;
  this->Modified();
}

const tfd::Segmentation& tfdStrokeSegmentation::GetSegmentation() const
{
  return this->Internal->result;
}

int tfdStrokeSegmentation::FillInputPortInformation(int port, vtkInformation* info)
{
  if (port == 0)
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  }
  else
  {
    info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPolyData");
    info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), 1);
  }
  return 1;
}

int tfdStrokeSegmentation::FillOutputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkDataObject::DATA_TYPE_NAME(), port == 0 ? "vtkImageData" : "vtkPolyData");
  return 1;
}

vtkTypeBool tfdStrokeSegmentation::ProcessRequest(
  vtkInformation* request, vtkInformationVector** inInfo, vtkInformationVector* outInfo)
{
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_DATA()))
  {
    return this->RequestData(request, inInfo, outInfo);
  }
  if (request->Has(vtkStreamingDemandDrivenPipeline::REQUEST_UPDATE_EXTENT()))
  {
    return this->RequestUpdateExtent(request, inInfo, outInfo);
  }
  if (request->Has(vtkDemandDrivenPipeline::REQUEST_INFORMATION()))
  {
    return this->RequestInformation(request, inInfo, outInfo);
  }
  return this->Superclass::ProcessRequest(request, inInfo, outInfo);
}

int tfdStrokeSegmentation::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The region image has the reference image's geometry; the polydata outputs have no extent.
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* regions = outputVector->GetInformationObject(0);
  for (auto* key : { vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT() })
  {
    if (in->Has(key))
    {
      regions->CopyEntry(in, key);
    }
  }
  for (auto* key :
    { vtkDataObject::SPACING(), vtkDataObject::ORIGIN(), vtkDataObject::DIRECTION() })
  {
    if (in->Has(key))
    {
      regions->CopyEntry(in, key);
    }
  }
  vtkDataObject::SetPointDataActiveScalarInfo(regions, VTK_INT, 1);
  for (int port = 1; port < 4; ++port)
  {
    vtkInformation* out = outputVector->GetInformationObject(port);
    out->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
    out->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  }
  return 1;
}

int tfdStrokeSegmentation::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // The whole image and all the strokes, whatever piece is asked for.
  vtkInformation* image = inputVector[0]->GetInformationObject(0);
  if (image->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    image->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
      image->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
  }
  if (vtkInformation* strokes = inputVector[1]->GetInformationObject(0))
  {
    strokes->Set(vtkStreamingDemandDrivenPipeline::UPDATE_PIECE_NUMBER(), 0);
    strokes->Set(vtkStreamingDemandDrivenPipeline::UPDATE_NUMBER_OF_PIECES(), 1);
  }
  return 1;
}

int tfdStrokeSegmentation::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  vtkPolyData* strokeInput = vtkPolyData::GetData(inputVector[1], 0);
  vtkImageData* regionsOut = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* splinesOut = vtkPolyData::GetData(outputVector, 1);
  vtkPolyData* boundariesOut = vtkPolyData::GetData(outputVector, 2);
  vtkPolyData* strokesOut = vtkPolyData::GetData(outputVector, 3);
  Internals& in = *this->Internal;
  in.result = tfd::Segmentation();
  in.segmented.clear();

  tfd::Raster<float> image;
  const std::string why =
    tfd::ImageToRaster(input, this->GetInputArrayToProcess(0, inputVector), image);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  std::vector<tfd::Stroke> strokes;
  std::vector<tfd::SplineContinuityChange> changes;
  try
  {
    if (strokeInput)
    {
      std::vector<int> ignored;
      const std::string bad =
        tfd::ReadStrokePolyData(strokeInput, input, tfd::Raster<int>(), strokes, ignored);
      if (!bad.empty())
      {
        vtkErrorMacro(<< bad);
        return 0;
      }
    }
    if (this->StrokesFileName && *this->StrokesFileName)
    {
      tfd::StrokesDocument doc = tfd::ReadStrokesFile(this->StrokesFileName);
      if (!strokeInput)
      {
        strokes = doc.strokes;
      }
      changes = doc.splines;
    }
    if (!strokeInput && !(this->StrokesFileName && *this->StrokesFileName))
    {
      strokes = in.strokes;
    }
    changes.insert(changes.end(), in.changes.begin(), in.changes.end());

    tfd::SegmentationOptions options;
    options.tau = this->Tau;
    options.gamma = this->Gamma;
    options.bilateralDiameter = this->BilateralDiameter;
    options.bilateralSigmaColor = this->BilateralSigmaColor;
    options.bilateralSigmaSpace = this->BilateralSigmaSpace;
    options.coverFraction = this->CoverFraction;
    options.gapWidth = this->GapWidth;
    tfd::BoundarySplineOptions splineOptions;
    splineOptions.sharpnessOffset = this->SharpnessOffset;
    splineOptions.keyPointSpacing = this->KeyPointSpacing;
    tfd::Segmentation result = tfd::SegmentStrokes(
      image, strokes, options, splineOptions,
      [this](double f)
      {
        this->UpdateProgress(0.9 * f);
        return !this->GetAbortExecute();
      },
      &in.workspace);
    if (this->GetAbortExecute())
    {
      return 1;
    }
    tfd::ApplySplineChanges(changes, result);
    in.result = std::move(result);
    in.segmented = std::move(strokes);
  }
  catch (const tfd::Error& e)
  {
    vtkErrorMacro(<< e.what());
    return 0;
  }

  regionsOut->CopyStructure(input);
  regionsOut->GetPointData()->SetScalars(tfd::RasterToPointArray(in.result.regions, "RegionId"));
  tfd::WriteSplinePolyData(input, in.result.boundaries, splinesOut);
  tfd::WriteBoundaryPolyData(input, in.result.boundaries, boundariesOut);
  // With the regions the segmentation found, so the field filters need not guess them from
  // the labels under the points (a stroke may lie partly in another region).
  strokesOut->ShallowCopy(
    tfd::StrokesToPolyData(input, in.segmented, &in.result.strokeRegions).GetPointer());
  this->UpdateProgress(1.0);
  return 1;
}

void tfdStrokeSegmentation::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "StrokesFileName: " << (this->StrokesFileName ? this->StrokesFileName : "(none)")
     << "\n";
  os << indent << "Tau: " << this->Tau << "\n";
  os << indent << "Gamma: " << this->Gamma << "\n";
  os << indent << "BilateralDiameter: " << this->BilateralDiameter << "\n";
  os << indent << "BilateralSigmaColor: " << this->BilateralSigmaColor << "\n";
  os << indent << "BilateralSigmaSpace: " << this->BilateralSigmaSpace << "\n";
  os << indent << "CoverFraction: " << this->CoverFraction << "\n";
  os << indent << "GapWidth: " << this->GapWidth << "\n";
  os << indent << "SharpnessOffset: " << this->SharpnessOffset << "\n";
  os << indent << "KeyPointSpacing: " << this->KeyPointSpacing << "\n";
  os << indent << "Strokes set from C++: " << this->Internal->strokes.size() << "\n";
}
