/**
 * @class   tfdPainterlyRendering
 * @brief   a painting of an image with brush strokes that follow a tensor field
 *
 * Paper 1, VII and paper 2, V-B: layered strokes after Hertzmann 1998, coarse to fine, each
 * layer placing strokes where the painting differs most from the image blurred to its brush;
 * stroke colours from the image, directions from the field's major eigenvector, strokes bent
 * by the field's curvature (default) or traced along it, ending where the colour changes; an
 * anti-aliased rendering and Hertzmann's paint-texture emboss (PainterlyRendering.h).
 *
 * Input port 0: the image, a 2D vtkImageData with point scalars of 1, 3 or 4 components (the
 * active scalars unless SetInputArrayToProcess(0, ...) names others; values 0..255, or 0..65535
 * for 16-bit images). Port 1: the tensor field on the same grid (the active point tensors,
 * docs/arrays.md, unless SetInputArrayToProcess(1, ...) names others): as tfdImageEdgeField,
 * tfdCombinedTensorField or tfdDesignField on the image's resolution give it. Port 2
 * (optional): a region image (RegionId, as tfdStrokeSegmentation gives it); its background
 * (label 0) then takes only the coarsest layer's strokes.
 *
 * Output port 0: the painting, the image's geometry with unsigned char RGB point scalars
 * "Painting". Port 1: the strokes as polylines with the cell arrays Width, Color and Layer
 * (tfdBrushStrokePolyData.h), in drawing order: RenderStrokes of them gives the painting again.
 */
#ifndef tfdPainterlyRendering_h
#define tfdPainterlyRendering_h

#include "tfdFiltersPainterlyModule.h" // for export macro
#include "vtkImageAlgorithm.h"

class vtkAlgorithmOutput;
class vtkImageData;
class vtkPolyData;

class TFDFILTERSPAINTERLY_EXPORT tfdPainterlyRendering : public vtkImageAlgorithm
{
public:
  static tfdPainterlyRendering* New();
  vtkTypeMacro(tfdPainterlyRendering, vtkImageAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The image (port 0), the tensor field (port 1) and the optional region image (port 2). */
  void SetInputData(vtkImageData* image);
  void SetFieldConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }
  void SetFieldData(vtkImageData* field);
  void SetRegionsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(2, output); }
  void SetRegionsData(vtkImageData* regions);

  vtkImageData* GetPaintingOutput() { return this->GetOutput(); }
  vtkPolyData* GetStrokeOutput();

  enum Shapes
  {
    BENT = 0,  ///< arcs of the field's curvature (paper 2)
    TRACED = 1 ///< traced along the field (paper 1)
  };
  ///@{
  /** How strokes follow the field. Default BENT. */
  vtkSetClampMacro(Shape, int, BENT, TRACED);
  vtkGetMacro(Shape, int);
  void SetShapeToBent() { this->SetShape(BENT); }
  void SetShapeToTraced() { this->SetShape(TRACED); }
  ///@}

  ///@{
  /** Number of layers, coarse to fine, each brush half the one before. Default 3. */
  vtkSetClampMacro(Layers, int, 1, 8);
  vtkGetMacro(Layers, int);
  ///@}

  ///@{
  /** The coarsest brush radius as a fraction of the image's larger side. Default 0.016. */
  vtkSetClampMacro(CoarseRadius, double, 1e-4, 1.0);
  vtkGetMacro(CoarseRadius, double);
  ///@}

  ///@{
  /** The seed of the stroke order; the same seed gives the same painting. Default 1. */
  vtkSetMacro(Seed, unsigned int);
  vtkGetMacro(Seed, unsigned int);
  ///@}

  ///@{
  /** Light the paint's relief (Hertzmann's emboss). Default on. */
  vtkSetMacro(Emboss, bool);
  vtkGetMacro(Emboss, bool);
  vtkBooleanMacro(Emboss, bool);
  ///@}

  ///@{
  /** Mean colour distance (0..255 RGB) in a cell that earns a stroke. Default 12. */
  vtkSetClampMacro(Threshold, double, 0.0, 1000.0);
  vtkGetMacro(Threshold, double);
  ///@}

  ///@{
  /** A stroke's longest centre line, in brush radii. Default 10. */
  vtkSetClampMacro(MaxLength, double, 0.0, 1000.0);
  vtkGetMacro(MaxLength, double);
  ///@}

protected:
  tfdPainterlyRendering();
  ~tfdPainterlyRendering() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int FillOutputPortInformation(int port, vtkInformation* info) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  /// RequestData's work; throws tfd::Error with what is wrong.
  void Paint(vtkInformationVector** inputVector, vtkImageData* painting, vtkPolyData* strokes);

  int Shape = BENT;
  int Layers = 3;
  double CoarseRadius = 0.016;
  unsigned int Seed = 1;
  bool Emboss = true;
  double Threshold = 12.0;
  double MaxLength = 10.0;

private:
  tfdPainterlyRendering(const tfdPainterlyRendering&) = delete;
  void operator=(const tfdPainterlyRendering&) = delete;
};

#endif
