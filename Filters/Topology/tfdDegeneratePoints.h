/**
 * @class   tfdDegeneratePoints
 * @brief   degenerate points of a planar tensor field, with tensor index and type
 *
 * Finds every isolated degenerate point of the piecewise-linear tensor field (linear in each
 * triangle; an image cell is two triangles split along its lower-left to upper-right diagonal),
 * computes its tensor index and classifies it (paper 1, sections II and VI-A): wedge (+1/2),
 * trisector (-1/2), node, center, focus (+1), saddle (-1), higher-positive and higher-negative
 * (|index| >= 3/2), and "region" for a connected set of triangles where the field vanishes.
 * A point exactly on an edge or vertex is reported once (docs/topology.md gives the rule).
 *
 * By default clusters of first-order points closer than MergeRadius are merged into one point
 * whose index is the winding of the field around the cluster: the piecewise-linear image of a
 * node, center, saddle or order-N element is such a cluster. MergeClusters off reports every
 * first-order point.
 *
 * Input: a 2D vtkImageData or planar triangle vtkPolyData with point tensors (the active ones by
 * default; 9 or 6 components). Output: vtkPolyData vertices with point arrays TensorIndex
 * (double), Type (int: 0 wedge, 1 trisector, 2 node, 3 center, 4 focus, 5 saddle,
 * 6 higher-positive, 7 higher-negative, 8 region), TypeName (string), CellId (the input cell it
 * lies in) and Members (first-order points merged into it).
 */
#ifndef tfdDegeneratePoints_h
#define tfdDegeneratePoints_h

#include "tfdFiltersTopologyModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr

class TFDFILTERSTOPOLOGY_EXPORT tfdDegeneratePoints : public vtkPolyDataAlgorithm
{
public:
  static tfdDegeneratePoints* New();
  vtkTypeMacro(tfdDegeneratePoints, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /**
   * Merge clusters of nearby first-order points into higher-order points. Default on.
   */
  vtkSetMacro(MergeClusters, bool);
  vtkGetMacro(MergeClusters, bool);
  vtkBooleanMacro(MergeClusters, bool);
  ///@}

  ///@{
  /**
   * Merge radius in typical edge lengths (grid spacing, or the median edge of a mesh).
   * Default 3; values below 2.5 are raised to 2.5 (the winding is taken two triangle rings
   * around a cluster, which must stay inside the radius).
   */
  vtkSetClampMacro(MergeRadius, double, 2.5, 1000.0);
  vtkGetMacro(MergeRadius, double);
  ///@}

protected:
  tfdDegeneratePoints();
  ~tfdDegeneratePoints() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  bool MergeClusters = true;
  double MergeRadius = 3.0;

private:
  tfdDegeneratePoints(const tfdDegeneratePoints&) = delete;
  void operator=(const tfdDegeneratePoints&) = delete;

  struct Buffers; // input buffers reused between executions
  std::unique_ptr<Buffers> Scratch;
};

#endif
