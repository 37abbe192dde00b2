#include "tfdImageEdgeField.h"

#include "tfdPixelRaster.h"
#include "tfdStrokeFieldIO.h"

#include "Error.h"
#include "ImageEdgeField.h"

#include "vtkDataSetAttributes.h"
#include "vtkDoubleArray.h"
#include "vtkImageData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"

#include <new>

vtkStandardNewMacro(tfdImageEdgeField);

tfdImageEdgeField::tfdImageEdgeField()
{
  this->SetInputArrayToProcess(
    0, 0, 0, vtkDataObject::FIELD_ASSOCIATION_POINTS, vtkDataSetAttributes::SCALARS);
}

int tfdImageEdgeField::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  vtkImageData* image = vtkImageData::GetData(inputVector[0], 0);
  vtkImageData* output = vtkImageData::GetData(outputVector, 0);
  tfd::Raster<float> raster;
  std::string why = tfd::ImageToRaster(image, this->GetInputArrayToProcess(0, inputVector), raster);
  if (!why.empty())
  {
    vtkErrorMacro(<< why);
    return 0;
  }
  this->UpdateProgress(0.1);
  tfd::ImageEdgeFieldOptions options;
  options.kind = this->Kind == VECTOR ? tfd::EdgeFieldKind::Vector : tfd::EdgeFieldKind::Tensor;
  options.sigma = this->Sigma;
  options.strongFraction = this->StrongFraction;
  options.scale = this->Scale;
  options.confidence = this->Confidence;
  options.contrast = this->Contrast;
  options.iterations = this->Iterations;
  tfd::ImageEdgeField field;
  try
  {
    field = tfd::ComputeImageEdgeField(raster, options);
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
    vtkErrorMacro(<< why);
    return 0;
  }
  this->UpdateProgress(0.8);
  const int w = field.width, h = field.height;
  output->CopyStructure(image);
  if (!tfd::WritePixelTensors(output, w, h, field.tensors))
  {
    output->Initialize();
    vtkErrorMacro(<< "the edge field is not finite");
    return 0;
  }
  tfd::WritePixelValues(
    output, w, h, std::vector<double>(field.strong.begin(), field.strong.end()), "Strong");
  if (!field.vectors.empty())
  {
    auto vectors = vtkSmartPointer<vtkDoubleArray>::New();
    vectors->SetName("EdgeVector");
    vectors->SetNumberOfComponents(3);
    vectors->SetNumberOfTuples(static_cast<vtkIdType>(w) * h);
    for (int y = 0; y < h; ++y)
    {
      for (int x = 0; x < w; ++x)
      {
        const std::size_t k = static_cast<std::size_t>(y) * w + x;
        // y flips with the frame
        const double v[3] = { field.vectors[2 * k], -field.vectors[2 * k + 1], 0.0 };
        vectors->SetTypedTuple(static_cast<vtkIdType>(h - 1 - y) * w + x, v);
      }
    }
    output->GetPointData()->AddArray(vectors);
  }
  this->UpdateProgress(1.0);
  return 1;
}

void tfdImageEdgeField::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Kind: " << (this->Kind == VECTOR ? "vector (VIEF)" : "tensor (TIEF)") << "\n";
  os << indent << "Sigma: " << this->Sigma << "\n";
  os << indent << "StrongFraction: " << this->StrongFraction << "\n";
  os << indent << "Scale: " << this->Scale << "\n";
  os << indent << "Confidence: " << this->Confidence << "\n";
  os << indent << "Contrast: " << this->Contrast << "\n";
  os << indent << "Iterations: " << this->Iterations << "\n";
}
