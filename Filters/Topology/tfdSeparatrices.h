/**
 * @class   tfdSeparatrices
 * @brief   separatrices leaving the degenerate points of a planar tensor field
 *
 * Separatrices leave every point with hyperbolic sectors and no elliptic ones: wedges,
 * trisectors, saddles and negative higher-order points. A wedge's or trisector's directions are
 * the roots of the cubic of the local linear field (trisectors have three, wedges one or three);
 * a saddle's or higher-order point's are where the eigenvector is radial on a circle four edge
 * lengths around it (a point of index i has 2 - 2i per family; docs/topology.md). Each is
 * traced along the major and/or minor eigenvector field with fourth-order Runge-Kutta until it
 * leaves the domain, reaches another degenerate point, reaches MaximumLength, closes on itself or
 * runs into a cycle.
 *
 * Port 0: the tensor field (2D vtkImageData or planar triangle vtkPolyData with point tensors).
 * Port 1 (optional): its degenerate points, as tfdDegeneratePoints writes them (the "Type"
 * array is required); without it they are found here as tfdDegeneratePoints finds them, with
 * MergeClusters and MergeRadius (tfdTopologyAlgorithm's, the same properties as
 * tfdDegeneratePoints'; ignored when input 1 is connected), so that the separatrices leave the
 * points tfdDegeneratePoints reports with the same settings.
 * Output: polylines with cell arrays SeedPointId (the degenerate point's index), Family
 * (0 major, 1 minor), Termination (int) and TerminationName.
 */
#ifndef tfdSeparatrices_h
#define tfdSeparatrices_h

#include "tfdFiltersTopologyModule.h" // for export macro
#include "tfdTopologyAlgorithm.h"

#include <memory> // for std::unique_ptr

class TFDFILTERSTOPOLOGY_EXPORT tfdSeparatrices : public tfdTopologyAlgorithm
{
public:
  static tfdSeparatrices* New();
  vtkTypeMacro(tfdSeparatrices, tfdTopologyAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The degenerate points (optional second input). */
  void SetDegeneratePointsConnection(vtkAlgorithmOutput* output) { this->SetInputConnection(1, output); }

  ///@{
  /** Trace major (default on) and minor (default on) separatrices. */
  vtkSetMacro(TraceMajor, bool);
  vtkGetMacro(TraceMajor, bool);
  vtkBooleanMacro(TraceMajor, bool);
  vtkSetMacro(TraceMinor, bool);
  vtkGetMacro(TraceMinor, bool);
  vtkBooleanMacro(TraceMinor, bool);
  ///@}

  ///@{
  /**
   * Runge-Kutta step in typical edge lengths (default 0.25); maximum length in the field's units
   * (default 0: four times the domain's diagonal); distance, in edge lengths, at which another
   * degenerate point ends a separatrix (default 1).
   */
  vtkSetClampMacro(StepSize, double, 1e-3, 10.0);
  vtkGetMacro(StepSize, double);
  vtkSetClampMacro(MaximumLength, double, 0.0, VTK_DOUBLE_MAX);
  vtkGetMacro(MaximumLength, double);
  vtkSetClampMacro(StopRadius, double, 0.0, 100.0);
  vtkGetMacro(StopRadius, double);
  ///@}

protected:
  tfdSeparatrices();
  ~tfdSeparatrices() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool TraceMajor = true;
  bool TraceMinor = true;
  double StepSize = 0.25;
  double MaximumLength = 0.0;
  double StopRadius = 1.0;

private:
  /// RequestData's surface half: the given points (or the field's) and their lines in 3D.
  int TraceOnSurface(vtkPolyData* given, vtkPolyData* output);

  tfdSeparatrices(const tfdSeparatrices&) = delete;
  void operator=(const tfdSeparatrices&) = delete;

  struct Buffers; // output arrays reused between executions
  std::unique_ptr<Buffers> Scratch;
};

#endif
