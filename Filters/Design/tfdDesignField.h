/**
 * @class   tfdDesignField
 * @brief   samples a tensor field design onto an image or a planar triangle mesh
 *
 * tfdDesignField evaluates the sum of the design's basis fields (paper 1, section VI-A; the
 * formulas are in docs/design-elements.md) at every point of its output and writes the tensor
 * field data contract (docs/arrays.md): the active point tensors "Tensors" (9 components),
 * "MajorEigenvector" (active vectors), "MinorEigenvector" and "Anisotropy".
 *
 * With nothing connected to its optional input the filter is a source: it generates a
 * vtkImageData covering the design's domain at the design's resolution. With a 2D vtkImageData
 * (one z slice) or a planar vtkPolyData of triangles connected, the output has the input's
 * structure and the design is sampled at its points; if the input carries a tensor array (by
 * default the active point tensors; pick another with SetInputArrayToProcess(0, 0, 0,
 * vtkDataObject::FIELD_ASSOCIATION_POINTS, name)) the design is added to it.
 *
 * A surface (a triangle vtkPolyData in 3D; docs/surfaces.md) takes a surface design: each
 * element carried to the surface by the geodesic polar map of its centre (snapped to the
 * surface), decaying in geodesic distance; the output is the surface field contract, with the
 * input's tensors (the curvature tensor) added times the design's input weight.
 * Bad input (a 3D image, an empty mesh, cells that are not triangles, a non-planar mesh, zero-area
 * triangles, non-finite points or tensors, a tensor array of the wrong size, a grid over
 * MaximumNumberOfPoints) is an error with an empty output. The filter reports progress and
 * honours AbortExecute; an aborted run also leaves the output empty.
 *
 * @sa tfdDesign
 */
#ifndef tfdDesignField_h
#define tfdDesignField_h

#include "tfdFiltersDesignModule.h" // for export macro
#include "vtkDataSetAlgorithm.h"

#include <memory> // for std::unique_ptr

class tfdDesign;
class vtkPolyData;
namespace tfd
{
struct Design;
}

class TFDFILTERSDESIGN_EXPORT tfdDesignField : public vtkDataSetAlgorithm
{
public:
  static tfdDesignField* New();
  vtkTypeMacro(tfdDesignField, vtkDataSetAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * The design to sample. Default: an empty design (the output is the input's tensors, or zero).
   */
  virtual void SetDesign(tfdDesign* design);
  vtkGetObjectMacro(Design, tfdDesign);
  ///@}

  ///@{
  /**
   * Decay cut-off tolerance: basis terms are skipped where they are certainly below this
   * magnitude, so each output tensor's deviator is within (number of elements) * tolerance of the
   * full sum. Default 0 (only terms below 1e-300 are skipped).
   */
  vtkSetClampMacro(CutoffTolerance, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(CutoffTolerance, double);
  ///@}

  ///@{
  /**
   * The largest image the filter generates, in points. Default 8192 * 8192.
   */
  vtkSetClampMacro(MaximumNumberOfPoints, vtkIdType, 4, VTK_ID_MAX);
  vtkGetMacro(MaximumNumberOfPoints, vtkIdType);
  ///@}

  /**
   * Includes the design's modification time.
   */
  vtkMTimeType GetMTime() override;

protected:
  tfdDesignField();
  ~tfdDesignField() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestDataObject(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestInformation(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  tfdDesign* Design = nullptr;
  double CutoffTolerance = 0.0;
  vtkIdType MaximumNumberOfPoints = 8192 * 8192;

private:
  /// RequestData for a surface input: the design carried by geodesic polar maps.
  int SampleOnSurface(vtkPolyData* input, const tfd::Design& design,
    vtkInformationVector** inputVector, vtkDataSet* output);

  tfdDesignField(const tfdDesignField&) = delete;
  void operator=(const tfdDesignField&) = delete;

  // Output arrays and scratch memory kept between executions (see tfd::TensorFieldArrays).
  struct Buffers;
  std::unique_ptr<Buffers> Scratch;
};

#endif
