#include "tfdUserTensorField.h"

#include "tfdStrokeFieldIO.h"

#include "StrokeFields.h"

#include "vtkImageData.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(tfdUserTensorField);

std::string tfdUserTensorField::Compute(const tfd::StrokeFieldInputs& inputs, vtkImageData* output)
{
  if (inputs.strokes.empty())
  {
    return "no strokes: connect the strokes polydata to input port 3";
  }
  const tfd::WeightedTensorRaster f =
    tfd::UserTensorField(inputs.regions, inputs.strokes, inputs.strokeRegions, inputs.options);
  if (!tfd::WritePixelTensors(output, f.width, f.height, f.tensors, true))
  {
    return "the user field is not finite";
  }
  tfd::WritePixelValues(output, f.width, f.height, f.weights, "UserWeight");
  return "";
}
