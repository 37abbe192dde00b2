#include "tfdCombinedTensorField.h"

#include "tfdStrokeFieldIO.h"

#include "StrokeFields.h"

#include "vtkImageData.h"
#include "vtkObjectFactory.h"

vtkStandardNewMacro(tfdCombinedTensorField);

struct tfdCombinedTensorField::Buffers
{
  tfd::StrokeFieldWorkspace workspace;
  tfd::CombinedTensorField field;
};

tfdCombinedTensorField::tfdCombinedTensorField()
  : Scratch(new Buffers)
{
}

tfdCombinedTensorField::~tfdCombinedTensorField() = default;

std::string tfdCombinedTensorField::Compute(const tfd::StrokeFieldInputs& inputs, vtkImageData* output)
{
  tfd::CombinedTensorField& f = this->Scratch->field;
  tfd::StrokeTensorField(inputs.image, inputs.regions, inputs.splines, inputs.strokes,
    inputs.strokeRegions, inputs.options, f, this->Scratch->workspace);
  if (!tfd::WritePixelTensors(output, f.width, f.height, f.tensors))
  {
    return "the combined field is not finite";
  }
  tfd::WritePixelValues(output, f.width, f.height, f.lineWeights, "LineWeight");
  tfd::WritePixelValues(output, f.width, f.height, f.userWeights, "UserWeight");
  tfd::WritePixelValues(output, f.width, f.height, f.colorWeights, "ColorWeight");
  return "";
}
