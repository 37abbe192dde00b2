/**
 * @class   tfdImageEdgeField
 * @brief   paper 1's image edge field: tensor-based (TIEF) or vector-based (VIEF)
 *
 * Paper 1, section III: the edge direction is perpendicular to the image gradient where the
 * gradient is strong (at least StrongFraction of its largest magnitude, Gaussian derivatives of
 * standard deviation Sigma on the grey image), and is propagated into the weak-gradient pixels by
 * the discrete harmonic fill (RegionSmoothing). TIEF fills the tensor whose minor eigenvector is
 * along the gradient; VIEF fills the gradient turned by pi/2 and gives it as a tensor, so its
 * opposite vectors cancel between the walls of a shape (see ImageEdgeField.h).
 *
 * Input: a 2D vtkImageData with point scalars of 1, 3 or 4 components (the active scalars unless
 * SetInputArrayToProcess(0, ...) names others). Output: the image's geometry with the tensor field
 * contract (Tensors, MajorEigenvector along the edges, MinorEigenvector, Anisotropy), Strong
 * (1 where the gradient fixed the value, else 0) and, for VIEF, EdgeVector (the filled vectors).
 */
#ifndef tfdImageEdgeField_h
#define tfdImageEdgeField_h

#include "tfdFiltersLineSingularityModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class TFDFILTERSLINESINGULARITY_EXPORT tfdImageEdgeField : public vtkImageAlgorithm
{
public:
  static tfdImageEdgeField* New();
  vtkTypeMacro(tfdImageEdgeField, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Kinds
  {
    TENSOR = 0, ///< TIEF
    VECTOR = 1  ///< VIEF
  };
  ///@{
  /** TIEF (tensor, default) or VIEF (vector). */
  vtkSetClampMacro(Kind, int, TENSOR, VECTOR);
  vtkGetMacro(Kind, int);
  void SetKindToTensor() { this->SetKind(TENSOR); }
  void SetKindToVector() { this->SetKind(VECTOR); }
  ///@}

  ///@{
  /** Standard deviation in pixels of the Gaussian derivative filters. Default 1. */
  vtkSetClampMacro(Sigma, double, 0.01, 100.0);
  vtkGetMacro(Sigma, double);
  ///@}

  ///@{
  /**
   * The integration scale of the gradient's structure tensor, a fraction of the image's larger
   * side. Default 0.02 (12 pixels for 600 x 400): a pixel is strong where the averaged tensor's
   * coherence is at least Confidence, with the contrast floor Contrast (ImageEdgeField.h). 0: the
   * paper's per-pixel gradient, strong from StrongFraction of the largest magnitude on.
   */
  vtkSetClampMacro(Scale, double, 0.0, 1.0);
  vtkGetMacro(Scale, double);
  vtkSetClampMacro(Confidence, double, 0.0, 1.0);
  vtkGetMacro(Confidence, double);
  vtkSetClampMacro(Contrast, double, 0.0, 1000.0);
  vtkGetMacro(Contrast, double);
  ///@}

  ///@{
  /** Without a Scale, a gradient is strong from this fraction of the largest magnitude on. Default 0.2. */
  vtkSetClampMacro(StrongFraction, double, 1e-6, 1.0);
  vtkGetMacro(StrongFraction, double);
  ///@}

  ///@{
  /** 0: exact harmonic fill (default); n > 0: n Gauss-Seidel sweeps. */
  vtkSetClampMacro(Iterations, int, 0, 1000000);
  vtkGetMacro(Iterations, int);
  ///@}

protected:
  tfdImageEdgeField();
  ~tfdImageEdgeField() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  int Kind = TENSOR;
  double Sigma = 1.0;
  double StrongFraction = 0.2;
  double Scale = 0.02;
  double Confidence = 0.5;
  double Contrast = 0.1;
  int Iterations = 0;

private:
  tfdImageEdgeField(const tfdImageEdgeField&) = delete;
  void operator=(const tfdImageEdgeField&) = delete;
};

#endif
