#include "tfdPainterlyRendering.h"

#include "tfdBrushStrokePolyData.h"
#include "tfdPixelRaster.h"
#include "tfdStrokeFieldIO.h"
#include "tfdTensorArrays.h"

#include "Error.h"
#include "PainterlyRendering.h"

#include "vtkDataSetAttributes.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"
#include "vtkUnsignedCharArray.h"

#include <new>

vtkStandardNewMacro(tfdPainterlyRendering);

tfdPainterlyRendering::tfdPainterlyRendering()
{
  this->SetNumberOfInputPorts(3); // vtkImageAlgorithm dispatches the pipeline's requests
  this->SetNumberOfOutputPorts(2);
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
  this->SetInputArrayToProcess(
    1, 1, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::TENSORS);
  // The core's defaults, so that the two never drift apart.
  const tfd::PainterlyOptions defaults;
  this->Layers = defaults.layers;
  this->CoarseRadius = defaults.coarseRadius;
  this->Seed = static_cast<unsigned int>(defaults.seed);
  this->Emboss = defaults.render.emboss;
  this->Threshold = defaults.threshold;
  this->MaxLength = defaults.maxLength;
}

void tfdPainterlyRendering::SetInputData(vtkImageData* image)
{
  this->SetInputDataObject(0, image);
}

void tfdPainterlyRendering::SetFieldData(vtkImageData* field)
{
  this->SetInputDataObject(1, field);
}

void tfdPainterlyRendering::SetRegionsData(vtkImageData* regions)
{
  this->SetInputDataObject(2, regions);
}

vtkPolyData* tfdPainterlyRendering::GetStrokeOutput()
{
  return vtkPolyData::SafeDownCast(this->GetOutputDataObject(1));
}

int tfdPainterlyRendering::FillInputPortInformation(int port, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkImageData");
  info->Set(vtkAlgorithm::INPUT_IS_OPTIONAL(), port == 2 ? 1 : 0);
  return 1;
}

int tfdPainterlyRendering::FillOutputPortInformation(int port, vtkInformation* info)
{
  return port == 0 ? this->Superclass::FillOutputPortInformation(port, info)
                   : (info->Set(vtkDataObject::DATA_TYPE_NAME(), "vtkPolyData"), 1);
}

int tfdPainterlyRendering::RequestInformation(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  // The painting has the image's geometry; the strokes have no extent.
  vtkInformation* in = inputVector[0]->GetInformationObject(0);
  vtkInformation* painting = outputVector->GetInformationObject(0);
  if (in->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
  {
    painting->CopyEntry(in, vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  }
  for (auto* key : { vtkDataObject::SPACING(), vtkDataObject::ORIGIN(), vtkDataObject::DIRECTION() })
  {
    if (in->Has(key))
    {
      painting->CopyEntry(in, key);
    }
  }
  vtkDataObject::SetPointDataActiveScalarInfo(painting, VTK_UNSIGNED_CHAR, 3);
  vtkInformation* strokes = outputVector->GetInformationObject(1);
  strokes->Remove(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT());
  strokes->Set(vtkAlgorithm::CAN_HANDLE_PIECE_REQUEST(), 1);
  return 1;
}

int tfdPainterlyRendering::RequestUpdateExtent(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector*)
{
  // Every input whole: a stroke reaches across any piece.
  for (int port = 0; port < 3; ++port)
  {
    vtkInformation* in = inputVector[port]->GetInformationObject(0);
    if (in && in->Has(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()))
    {
      in->Set(vtkStreamingDemandDrivenPipeline::UPDATE_EXTENT(),
        in->Get(vtkStreamingDemandDrivenPipeline::WHOLE_EXTENT()), 6);
    }
  }
  return 1;
}

namespace
{
// The field's tensors on the image's grid, in the pixel frame: rows flip, xy changes sign.
std::string ReadPixelField(vtkImageData* field, vtkDataArray* tensors, int width, int height,
  std::vector<tfd::SymmetricTensor>& out)
{
  if (!field)
  {
    return "no tensor field on input port 1";
  }
  int dims[3];
  field->GetDimensions(dims);
  if (dims[0] != width || dims[1] != height || dims[2] != 1)
  {
    return "the tensor field is on a " + std::to_string(dims[0]) + " x " +
      std::to_string(dims[1]) + " x " + std::to_string(dims[2]) + " grid; the image is " +
      std::to_string(width) + " x " + std::to_string(height) + " pixels: it must be on the image's grid";
  }
  if (!tensors)
  {
    return "the tensor field has no point tensors (docs/arrays.md)";
  }
  std::vector<tfd::SymmetricTensor> vtkOrder;
  std::string why;
  if (!tfd::ReadPlanarTensors(tensors, vtkOrder, why))
  {
    return "the tensor field: " + why;
  }
  out.resize(vtkOrder.size());
  for (int j = 0; j < height; ++j)
  {
    for (int x = 0; x < width; ++x)
    {
      tfd::SymmetricTensor t = vtkOrder[static_cast<std::size_t>(j) * width + x];
      t.xy = -t.xy;
      out[static_cast<std::size_t>(height - 1 - j) * width + x] = t;
    }
  }
  return "";
}
} // namespace

int tfdPainterlyRendering::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* painting = vtkImageData::GetData(outputVector, 0);
  vtkPolyData* strokes = vtkPolyData::GetData(outputVector, 1);
  painting->Initialize();
  strokes->Initialize();
  try
  {
    this->Paint(inputVector, painting, strokes);
    this->UpdateProgress(1.0);
    return 1;
  }
  catch (const std::bad_alloc&)
  {
    vtkErrorMacro(<< "out of memory");
  }
  catch (const tfd::Error& e)
  {
    vtkErrorMacro(<< e.what());
  }
  painting->Initialize(); // nothing half made
  strokes->Initialize();
  return 0;
}

void tfdPainterlyRendering::Paint(
  vtkInformationVector** inputVector, vtkImageData* painting, vtkPolyData* strokes)
{
  vtkImageData* input = vtkImageData::GetData(inputVector[0], 0);
  tfd::Raster<float> image;
  std::string why = tfd::ImageToRaster(input, this->GetInputArrayToProcess(0, inputVector), image);
  std::vector<tfd::SymmetricTensor> tensors;
  if (why.empty())
  {
    why = ReadPixelField(vtkImageData::GetData(inputVector[1], 0),
      this->GetInputArrayToProcess(1, inputVector), image.width, image.height, tensors);
  }
  tfd::PainterlyOptions options;
  options.layers = this->Layers;
  options.coarseRadius = this->CoarseRadius;
  options.seed = this->Seed;
  options.render.emboss = this->Emboss;
  options.threshold = this->Threshold;
  options.maxLength = this->MaxLength;
  options.shape =
    this->Shape == TRACED ? tfd::PainterlyOptions::Shape::Traced : tfd::PainterlyOptions::Shape::Bent;
  vtkImageData* regions = vtkImageData::GetData(inputVector[2], 0);
  if (why.empty() && regions)
  {
    tfd::Raster<int> labels;
    why = tfd::ReadRegionImage(regions, image.width, image.height, labels);
    options.finestLayer = tfd::FinestLayersOfRegions(labels, options.layers);
  }
  if (!why.empty())
  {
    throw tfd::Error(why);
  }
  const tfd::Painting result = tfd::Paint(image, tensors, options, [this](double f) {
    this->UpdateProgress(0.95 * f);
    return !this->GetAbortExecute();
  });
  if (result.image.data.empty())
  {
    return; // aborted: the outputs stay empty
  }
  const int w = result.image.width, h = result.image.height;
  painting->CopyStructure(input);
  vtkNew<vtkUnsignedCharArray> rgb;
  rgb->SetName("Painting");
  rgb->SetNumberOfComponents(3);
  rgb->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
  for (int y = 0; y < h; ++y)
  {
    for (int x = 0; x < w; ++x)
    {
      rgb->SetTypedTuple(static_cast<vtkIdType>(h - 1 - y) * w + x, &result.image(x, y, 0));
    }
  }
  painting->GetPointData()->SetScalars(rgb);
  strokes->ShallowCopy(tfd::BrushStrokesToPolyData(input, result.strokes));
}

void tfdPainterlyRendering::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Shape: " << (this->Shape == TRACED ? "traced" : "bent") << "\n";
  os << indent << "Layers: " << this->Layers << "\n";
  os << indent << "CoarseRadius: " << this->CoarseRadius << "\n";
  os << indent << "Seed: " << this->Seed << "\n";
  os << indent << "Emboss: " << (this->Emboss ? "on" : "off") << "\n";
  os << indent << "Threshold: " << this->Threshold << "\n";
  os << indent << "MaxLength: " << this->MaxLength << "\n";
}
