#include "tfdLineTensorField.h"

#include "tfdStrokeFieldIO.h"

#include "StrokeFields.h"

#include "vtkImageData.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(tfdLineTensorField);

std::string tfdLineTensorField::Compute(const tfd::StrokeFieldInputs& inputs, vtkImageData* output)
{
  const tfd::WeightedTensorRaster f = tfd::LineTensorField(inputs.regions, inputs.splines, inputs.options);
  if (!tfd::WritePixelTensors(output, f.width, f.height, f.tensors, true))
  {
    return "the line field is not finite";
  }
  tfd::WritePixelValues(output, f.width, f.height, f.weights, "LineWeight");
  return "";
}
