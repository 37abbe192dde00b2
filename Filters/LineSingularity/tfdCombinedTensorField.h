/**
 * @class   tfdCombinedTensorField
 * @brief   the combined tensor field of stroke design (paper 2, IV-B, eq. 3)
 *
 * T = (w_L T_L + w_U T_U + w_C T_C) / (w_L + w_U + w_C) per region, each region's field from
 * its own splines and strokes, w_C = max(e_1 / e_1^max - w_L, 0), w_U and w_C faded in over
 * ContinuityBand pixels near counting lines; arrays LineWeight, UserWeight, ColorWeight as used.
 * The output's major eigenvector is the designed line direction. Strokes and splines are
 * optional (a region without them follows the colour field).
 *
 * Ports and output as in tfdStrokeFieldAlgorithm.
 */
#ifndef tfdCombinedTensorField_h
#define tfdCombinedTensorField_h

#include "tfdFiltersLineSingularityModule.h" // for export macro
#include "tfdStrokeFieldAlgorithm.h"

#include <memory> // for std::unique_ptr

class TFDFILTERSLINESINGULARITY_EXPORT tfdCombinedTensorField : public tfdStrokeFieldAlgorithm
{
public:
  static tfdCombinedTensorField* New();
  vtkTypeMacro(tfdCombinedTensorField, tfdStrokeFieldAlgorithm);

protected:
  tfdCombinedTensorField();
  ~tfdCombinedTensorField() override;

  std::string Compute(const tfd::StrokeFieldInputs& inputs, vtkImageData* output) override;

private:
  tfdCombinedTensorField(const tfdCombinedTensorField&) = delete;
  void operator=(const tfdCombinedTensorField&) = delete;

  struct Buffers; // the core's workspace, kept between executions
  std::unique_ptr<Buffers> Scratch;
};

#endif
