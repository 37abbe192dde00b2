/**
 * @class   tfdUserTensorField
 * @brief   the user tensor field T_U of stroke design (paper 2, IV-B, eq. 5)
 *
 * Each region's strokes (port 3, required) resampled at unit spacing, their tangents
 * v_j = (p_{j+3} - p_{j-3}) / 2, and per pixel the average of the tensors of the perpendiculars
 * of the 5 nearest stroke points weighted by exp(-|x - p_j| / 5), with the weight
 * w_U = 1 - d_U / d_U^max (array UserWeight). Output turned by 90 degrees: the major eigenvector
 * runs along the strokes.
 *
 * Ports and output as in tfdStrokeFieldAlgorithm.
 */
#ifndef tfdUserTensorField_h
#define tfdUserTensorField_h

#include "tfdFiltersLineSingularityModule.h" // for export macro
#include "tfdStrokeFieldAlgorithm.h"

class TFDFILTERSLINESINGULARITY_EXPORT tfdUserTensorField : public tfdStrokeFieldAlgorithm
{
public:
  static tfdUserTensorField* New();
  vtkTypeMacro(tfdUserTensorField, tfdStrokeFieldAlgorithm);

protected:
  tfdUserTensorField() = default;
  ~tfdUserTensorField() override = default;

  std::string Compute(const tfd::StrokeFieldInputs& inputs, vtkImageData* output) override;

private:
  tfdUserTensorField(const tfdUserTensorField&) = delete;
  void operator=(const tfdUserTensorField&) = delete;
};

#endif
