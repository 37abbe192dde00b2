/**
 * @class   tfdColorTensorField
 * @brief   the colour tensor field T_C of stroke design (paper 2, IV-B)
 *
 * Gaussian first derivatives (standard deviation ColorSigma) of each colour channel of the
 * reference image, their structure tensor scaled to unit trace, and the confidence
 * e_1 / e_1^max as ColorWeight (the combination takes the line weight off it). Reads only the
 * reference image. Output turned by 90 degrees: the major eigenvector runs along colour edges.
 *
 * Ports and output as in tfdStrokeFieldAlgorithm.
 */
#ifndef tfdColorTensorField_h
#define tfdColorTensorField_h

#include "tfdFiltersLineSingularityModule.h" // for export macro
#include "tfdStrokeFieldAlgorithm.h"

class TFDFILTERSLINESINGULARITY_EXPORT tfdColorTensorField : public tfdStrokeFieldAlgorithm
{
public:
  static tfdColorTensorField* New();
  vtkTypeMacro(tfdColorTensorField, tfdStrokeFieldAlgorithm);

protected:
  tfdColorTensorField() = default;
  ~tfdColorTensorField() override = default;

  std::string Compute(const tfd::StrokeFieldInputs& inputs, vtkImageData* output) override;
  bool NeedsGeometry() const override { return false; }
private:
  tfdColorTensorField(const tfdColorTensorField&) = delete;
  void operator=(const tfdColorTensorField&) = delete;
};

#endif
