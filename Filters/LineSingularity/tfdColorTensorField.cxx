#include "tfdColorTensorField.h"

#include "tfdStrokeFieldIO.h"

#include "StrokeFields.h"

#include "vtkImageData.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(tfdColorTensorField);

std::string tfdColorTensorField::Compute(const tfd::StrokeFieldInputs& inputs, vtkImageData* output)
{
  const tfd::WeightedTensorRaster f = tfd::ColorTensorField(inputs.image, inputs.options);
  if (!tfd::WritePixelTensors(output, f.width, f.height, f.tensors, true))
  {
    return "the colour field is not finite";
  }
  tfd::WritePixelValues(output, f.width, f.height, f.weights, "ColorWeight");
  return "";
}
