/**
 * @class   tfdLineTensorField
 * @brief   the line tensor field T_L of stroke design (paper 2, IV-B)
 *
 * The distance to the line singularities that count for each pixel's region (a spline side
 * flagged continuous counts for that side), its Sobel gradient, eq. 4, and the weight
 * w_L = 1 - d_L / d_L^max (array LineWeight). Output turned by 90 degrees: the major
 * eigenvector is tangent to the counting lines.
 *
 * Ports and output as in tfdStrokeFieldAlgorithm.
 */
#ifndef tfdLineTensorField_h
#define tfdLineTensorField_h

#include "tfdFiltersLineSingularityModule.h" // for export macro
#include "tfdStrokeFieldAlgorithm.h"

class TFDFILTERSLINESINGULARITY_EXPORT tfdLineTensorField : public tfdStrokeFieldAlgorithm
{
public:
  static tfdLineTensorField* New();
  vtkTypeMacro(tfdLineTensorField, tfdStrokeFieldAlgorithm);

protected:
  tfdLineTensorField() = default;
  ~tfdLineTensorField() override = default;

  std::string Compute(const tfd::StrokeFieldInputs& inputs, vtkImageData* output) override;

private:
  tfdLineTensorField(const tfdLineTensorField&) = delete;
  void operator=(const tfdLineTensorField&) = delete;
};

#endif
