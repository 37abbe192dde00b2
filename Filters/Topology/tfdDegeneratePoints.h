/**
 * @class   tfdDegeneratePoints
 * @brief   degenerate points of a planar or surface tensor field, with tensor index and type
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
 * first-order point. Both properties, and the reading of the input, come from
 * tfdTopologyAlgorithm, shared with tfdSeparatrices and tfdHyperstreamlines.
 *
 * Input: a 2D vtkImageData or planar triangle vtkPolyData with point tensors (the active ones by
 * default; 9 or 6 components), or a surface: a triangle vtkPolyData in 3D with world-space
 * tangent tensors, whose points' indices sum to its Euler characteristic where it is closed
 * (a merged point's index is then the sum of its triangles'). Output: vtkPolyData vertices with point arrays TensorIndex
 * (double), Type (int: 0 wedge, 1 trisector, 2 node, 3 center, 4 focus, 5 saddle,
 * 6 higher-positive, 7 higher-negative, 8 region), TypeName (string), CellId (the input cell it
 * lies in), Members (first-order points merged into it) and ElementId: where the input's field
 * data holds the design's ElementCenter and ElementIndex (tfdDesignField writes them), the
 * design element whose centre the point is (the point of the element's index nearest its
 * centre, within the merge radius), and -1 for a point the elements' combination induced (or
 * for every point of a field that names no elements).
 */
#ifndef tfdDegeneratePoints_h
#define tfdDegeneratePoints_h

#include "tfdFiltersTopologyModule.h" // for export macro
#include "tfdTopologyAlgorithm.h"

#include <array>  // for std::array
#include <vector> // for std::vector

class vtkDataSet;

class TFDFILTERSTOPOLOGY_EXPORT tfdDegeneratePoints : public tfdTopologyAlgorithm
{
public:
  static tfdDegeneratePoints* New();
  vtkTypeMacro(tfdDegeneratePoints, tfdTopologyAlgorithm);

protected:
  tfdDegeneratePoints();
  ~tfdDegeneratePoints() override;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  /// Which of the points (their input cells) this piece reports: all of them outside a
  /// distributed run (the owner rule, docs/paraview.md).
  std::vector<bool> OwnCells(vtkDataSet* input, vtkInformationVector* outputVector,
    const std::vector<vtkIdType>& cells);
  /// The ElementId of each point (x, y, z, tensor index; all -1 where the input names no
  /// elements); edge: the field's typical edge length.
  std::vector<int> DesignedElements(
    vtkDataSet* input, const std::vector<std::array<double, 4>>& points, double edge) const;

  tfdDegeneratePoints(const tfdDegeneratePoints&) = delete;
  void operator=(const tfdDegeneratePoints&) = delete;
};

#endif
