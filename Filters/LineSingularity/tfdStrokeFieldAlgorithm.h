/**
 * @class   tfdStrokeFieldAlgorithm
 * @brief   base of the filters that build the tensor fields of stroke design (paper 2, IV-B)
 *
 * Input ports (docs/strokes.md):
 *  - 0: the reference image, a 2D vtkImageData as VTK's readers give it (point scalars with 1, 3
 *    or 4 components; the active scalars unless SetInputArrayToProcess(0, ...) names others).
 *  - 1 (optional): the region image, a vtkImageData of the same dimensions with the int point
 *    array RegionId (0 outside every region, k inside region k), as tfdStrokeSegmentation's
 *    first output. Without it the whole image is region 1.
 *  - 2 (optional): the splines, vtkPolyData with the cell arrays RegionId, InwardContinuous,
 *    OutwardContinuous and Coefficients (a0x a0y a1x a1y a2x a2y a3x a3y in pixel coordinates),
 *    as tfdStrokeSegmentation's second output.
 *  - 3 (optional): the strokes, vtkPolyData of polylines in the image's world coordinates, cell
 *    order = stroke order; a cell array RegionId, if present, says which region each belongs to,
 *    otherwise the region under most of its points does.
 *
 * Output: a vtkImageData with the reference image's geometry and the tensor field contract
 * (docs/arrays.md): Tensors (active), MajorEigenvector, MinorEigenvector, Anisotropy, plus
 * RegionId and the weights the field has (LineWeight, UserWeight, ColorWeight). Every output's
 * major eigenvector is the designed line direction (the paper's tensors turned by 90 degrees,
 * see StrokeFields.h), so the topology filters and pictures use it unchanged.
 */
#ifndef tfdStrokeFieldAlgorithm_h
#define tfdStrokeFieldAlgorithm_h

#include "tfdFiltersLineSingularityModule.h" // for export macro
#include "vtkImageAlgorithm.h"

#include <string> // for std::string

class vtkAlgorithmOutput;
class vtkImageData;
class vtkPolyData;

namespace tfd
{
struct StrokeFieldInputs;
}

class TFDFILTERSLINESINGULARITY_EXPORT tfdStrokeFieldAlgorithm : public vtkImageAlgorithm
{
public:
  vtkTypeMacro(tfdStrokeFieldAlgorithm, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** Convenience: connect the region image (port 1), splines (port 2) and strokes (port 3). */
  void SetRegionsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetSplinesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  void SetStrokesConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(3, output); }
  void SetRegionsData(vtkImageData* data);
  void SetSplinesData(vtkPolyData* data);
  void SetStrokesData(vtkPolyData* data);
  ///@}

  ///@{
  /** Standard deviation in pixels of the colour field's Gaussian derivative filters. Default 1. */
  vtkSetClampMacro(ColorSigma, double, 0.01, 100.0);
  vtkGetMacro(ColorSigma, double);
  ///@}

  ///@{
  /**
   * The colour field's integration scale: the standard deviation of the Gaussian that averages
   * its structure tensor, as a fraction of the image's larger side. Default 0.02 (12 pixels for
   * 600 x 400); 0 leaves the tensor per pixel, as paper 2 prints it, with the confidence
   * e_1 / e_1^max.
   */
  vtkSetClampMacro(ColorScale, double, 0.0, 1.0);
  vtkGetMacro(ColorScale, double);
  ///@}

  ///@{
  /**
   * With an integration scale, the colour confidence is the coherence
   * (e_1 - e_2) / (e_1 + e_2 + ColorContrast * mean(e_1 + e_2)): pixels much less contrasted
   * than the image's average count for little. Default 0.1.
   */
  vtkSetClampMacro(ColorContrast, double, 0.0, 1000.0);
  vtkGetMacro(ColorContrast, double);
  ///@}

  ///@{
  /**
   * Width in pixels of the band near counting lines over which the user and colour weights fade
   * in, so that continuous sides are exactly tangent. Default 6; 0 gives eq. 3 as printed.
   */
  vtkSetClampMacro(ContinuityBand, double, 0.0, 1000.0);
  vtkGetMacro(ContinuityBand, double);
  ///@}

protected:
  tfdStrokeFieldAlgorithm();
  ~tfdStrokeFieldAlgorithm() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /** Whether the subclass reads the regions, splines and strokes (ports 1 to 3). */
  virtual bool NeedsGeometry() const { return true; }

  /**
   * Builds the field from the inputs into the output (whose structure is set); returns "" or
   * why it could not. Runs between progress 0.3 and 0.9.
   */
  virtual std::string Compute(const tfd::StrokeFieldInputs& inputs, vtkImageData* output) = 0;

  double ColorSigma = 1.0;
  double ColorScale = 0.02;
  double ColorContrast = 0.1;
  double ContinuityBand = 6.0;

private:
  tfdStrokeFieldAlgorithm(const tfdStrokeFieldAlgorithm&) = delete;
  void operator=(const tfdStrokeFieldAlgorithm&) = delete;
};

#endif
