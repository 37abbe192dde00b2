/**
 * @class   tfdHatching
 * @brief   pen-and-ink hatching lines of a surface: two families of evenly spaced
 *          hyperstreamlines of its curvature tensor or of a tensor field on it
 *
 * Paper 1, section VIII, after Hertzmann and Zorin (2000): the major and the minor family of a
 * surface tensor field, each traced evenly spaced over the whole surface (Jobard and Lefer on
 * the surface, docs/hatching.md), the two at once. The field is the surface's curvature tensor
 * (Rusinkiewicz's estimate, as tfdCurvatureTensor) by default, or the input's tensors (the
 * active ones unless SetInputArrayToProcess says otherwise) with UseCurvatureOff.
 *
 * Input: a vtkPolyData of triangles in 3D (manifold, consistently oriented). Output: the lines
 * as the contract's polylines (docs/arrays.md: cell arrays SeedPointId = -1, Family,
 * Termination, TerminationName, TerminationBackward) and the point array CellId, the input
 * triangle each point lies in. The drawing of the lines (tone, hidden lines, silhouettes) is
 * tfd::DrawHatching's (`tfd hatch`). Bad input (not a manifold triangle surface, a tensor array
 * of the wrong size, a spacing that is not a positive number) is an error with an empty output.
 */
#ifndef tfdHatching_h
#define tfdHatching_h

#include "tfdFiltersTopologyModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

class TFDFILTERSTOPOLOGY_EXPORT tfdHatching : public vtkPolyDataAlgorithm
{
public:
  static tfdHatching* New();
  vtkTypeMacro(tfdHatching, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Hatch the curvature tensor of the surface (on), or the input's tensors (off). Default on.
   */
  vtkSetMacro(UseCurvature, bool);
  vtkGetMacro(UseCurvature, bool);
  vtkBooleanMacro(UseCurvature, bool);
  ///@}

  ///@{
  /**
   * Distance between neighbouring lines of a family, as a fraction of the diagonal of the
   * surface's bounding box. Default 0.01. Must be a positive number, at least a quarter of the
   * typical edge length.
   */
  vtkSetMacro(Spacing, double);
  vtkGetMacro(Spacing, double);
  ///@}

  ///@{
  /**
   * A line stops where it comes this fraction of the spacing from another line. Default 0.5.
   */
  vtkSetMacro(TestRatio, double);
  vtkGetMacro(TestRatio, double);
  ///@}

  ///@{
  /**
   * Trace step in typical edge lengths. Default 0.25.
   */
  vtkSetMacro(StepSize, double);
  vtkGetMacro(StepSize, double);
  ///@}

  ///@{
  /**
   * End lines at the field's degenerate points (the umbilics of the curvature). Default on.
   */
  vtkSetMacro(StopAtDegeneratePoints, bool);
  vtkGetMacro(StopAtDegeneratePoints, bool);
  vtkBooleanMacro(StopAtDegeneratePoints, bool);
  ///@}

protected:
  tfdHatching();
  ~tfdHatching() override = default;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  tfdHatching(const tfdHatching&) = delete;
  void operator=(const tfdHatching&) = delete;

  bool UseCurvature = true;
  double Spacing = 0.01;
  double TestRatio = 0.5;
  double StepSize = 0.25;
  bool StopAtDegeneratePoints = true;
};

#endif
