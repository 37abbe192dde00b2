/**
 * @class   tfdTopologyAlgorithm
 * @brief   superclass of the filters of a planar tensor field's topology
 *
 * tfdDegeneratePoints, tfdSeparatrices and tfdHyperstreamlines read the same field and find its
 * degenerate points the same way, so that they agree on them: this class does both once.
 *
 * Port 0: the tensor field, a 2D vtkImageData or planar triangle vtkPolyData with point tensors
 * (the active ones by default; 9 or 6 components), read as the piecewise-linear deviator field
 * alpha(T) of paper 1, section VI-B3. Port 1, where a subclass has one: an optional data set.
 *
 * The degenerate points (paper 1, sections II and VI-A; docs/topology.md) are found triangle by
 * triangle in parallel, then clustered with MergeClusters and MergeRadius.
 * A vtkPolyData in 3D (points not all at one z) is a surface field (docs/arrays.md): world-space
 * tangent tensors, read into vertex frames and analysed on the surface's triangles through the
 * discrete connection (paper 1, section VII).
 *
 * Distributed runs (several pieces, as under pvbatch with MPI; docs/paraview.md):
 * tfdDegeneratePoints asks for its piece of the field grown by GhostLevels() ghost levels (of
 * an image: a slab of rows, PieceExtent) and reports the points of the piece's own cells only;
 * the filters with a second input
 * ask for the whole field and all of that input on every piece, and say in their RequestData
 * which share of the lines a piece traces.
 */
#ifndef tfdTopologyAlgorithm_h
#define tfdTopologyAlgorithm_h

#include "tfdFiltersTopologyModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <memory> // for std::unique_ptr
#include <vector> // for std::vector

namespace tfd
{
struct DegeneratePoint;
struct SurfaceDegeneratePoint;
struct SurfaceFieldInput;
struct TensorFieldInput;
}

class TFDFILTERSTOPOLOGY_EXPORT tfdTopologyAlgorithm : public vtkPolyDataAlgorithm
{
public:
  vtkTypeMacro(tfdTopologyAlgorithm, vtkPolyDataAlgorithm);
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

  ///@{
  /**
   * Where the field has the point array RegionId (the stroke-field filters write it), the
   * field is designed region by region and is discontinuous across their boundaries, the line
   * singularities, by design: a triangle whose corners lie in different regions is then not
   * searched, since its zero would be the interpolation's between two fields. Default on.
   */
  vtkSetMacro(SkipRegionBoundaries, bool);
  vtkGetMacro(SkipRegionBoundaries, bool);
  vtkBooleanMacro(SkipRegionBoundaries, bool);
  ///@}

protected:
  /// optionalType: the data type of the optional input 1, or nullptr for no input 1.
  explicit tfdTopologyAlgorithm(const char* optionalType);
  ~tfdTopologyAlgorithm() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestUpdateExtent(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  /// The ghost levels a piece needs to find the points of its own cells as the whole field
  /// would: a cluster's merge radius, plus the two triangle rings its winding is taken on.
  int GhostLevels() const;
  /// This execution's piece and number of pieces (0 and 1 outside a distributed run).
  static void GetPiece(vtkInformationVector* outputVector, int& piece, int& pieces);
  /// The extent of a piece of an image (a slab of rows of the whole extent), grown by ghost
  /// levels; returns 0 where the piece is empty.
  static int PieceExtent(const int whole[6], int piece, int pieces, int ghosts, int extent[6]);

  /// Reads port 0's field into Field(); false, the reason reported, where it cannot be used.
  bool ReadField(vtkInformationVector** inputVector);
  /// The field read last (its buffers are reused between executions).
  const tfd::TensorFieldInput& Field() const;
  /// The field's degenerate points with MergeClusters and MergeRadius; false, points empty,
  /// where the filter was told to abort.
  bool FindDegeneratePoints(std::vector<tfd::DegeneratePoint>& points);

  /// True when the field read last is a surface's: Surface() holds it then, Field() does not.
  bool OnSurface() const { return this->SurfaceRead; }
  const tfd::SurfaceFieldInput& Surface() const;
  /// The surface field's degenerate points with MergeClusters and MergeRadius.
  bool FindSurfaceDegeneratePoints(std::vector<tfd::SurfaceDegeneratePoint>& points);

  bool MergeClusters = true;
  double MergeRadius = 3.0;
  bool SkipRegionBoundaries = true;

private:
  tfdTopologyAlgorithm(const tfdTopologyAlgorithm&) = delete;
  void operator=(const tfdTopologyAlgorithm&) = delete;

  const char* OptionalType;
  std::unique_ptr<tfd::TensorFieldInput> Input;
  std::unique_ptr<tfd::SurfaceFieldInput> SurfaceInput;
  bool SurfaceRead = false;
  std::vector<int> Regions; ///< the field's RegionId per point, or empty
};

#endif
