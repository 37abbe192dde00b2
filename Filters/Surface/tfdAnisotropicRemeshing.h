/**
 * @class tfdAnisotropicRemeshing
 * @brief A quad-dominant polygon mesh of a surface along a tensor field (paper 1, section VII,
 * Fig. 15, after Alliez et al. 2003).
 *
 * Evenly spaced major and minor hyperstreamlines on the surface, their crossings as vertices,
 * the line pieces between consecutive crossings as edges, dangling edges removed, and the faces
 * of that graph on the surface (docs/remeshing.md; the algorithm is tfd::AnisotropicRemeshing).
 *
 * Input 0: a vtkPolyData of triangles in 3D (checked: manifold, consistently oriented, no
 * zero-area triangles). Its point tensors (the active ones, or the array picked with
 * SetInputArrayToProcess(0, ...)) are the field. Input 1 (optional): a surface field on the
 * same mesh (the same points, for example tfdCurvatureTensor's or tfdDesignField's output),
 * whose Tensors are used instead. With no tensors on either, the field is the curvature tensor
 * of input 0 (tfd::CurvatureTensor).
 *
 * Output 0: the polygons (counterclockwise seen from the input's normals), with the cell array
 * `Sides` (the number of vertices). Output 1: the hyperstreamlines, polylines with the cell
 * array `Family` (0 major, 1 minor). Bad input (no spacing, a field on another mesh, a
 * non-manifold mesh, non-finite tensors) is an error with empty outputs.
 *
 * After an update the filter tells how the mesh came out: the quad fraction, how far its
 * vertices and face centroids are from the input surface (relative to the bounding-box diagonal
 * of the input, measured with vtkStaticCellLocator), the field's degenerate points and the
 * non-quad faces whose centroid lies within DegenerateRadius spacings of one of them.
 */
#ifndef tfdAnisotropicRemeshing_h
#define tfdAnisotropicRemeshing_h

#include "tfdFiltersSurfaceModule.h" // for export macro
#include "vtkPolyDataAlgorithm.h"

#include <vector> // for std::vector

class TFDFILTERSSURFACE_EXPORT tfdAnisotropicRemeshing : public vtkPolyDataAlgorithm
{
public:
  static tfdAnisotropicRemeshing* New();
  vtkTypeMacro(tfdAnisotropicRemeshing, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /// The distance between neighbouring lines of one family, in the mesh's units: about the edge
  /// length of the quads. Required (default 0, which is refused).
  vtkSetMacro(Spacing, double);
  vtkGetMacro(Spacing, double);
  ///@}

  ///@{
  /// A line ends where it comes closer than Test x Spacing to another of its family (default
  /// 0.5).
  vtkSetClampMacro(Test, double, 0.01, 1.0);
  vtkGetMacro(Test, double);
  ///@}

  ///@{
  /// Face walks with more sides are holes, not faces (default 12).
  vtkSetClampMacro(MaximumSides, int, 4, 1000);
  vtkGetMacro(MaximumSides, int);
  ///@}

  ///@{
  /// Non-quad faces within this many spacings of a degenerate point count as near it (default 1).
  vtkSetClampMacro(DegenerateRadius, double, 0.0, 1e6);
  vtkGetMacro(DegenerateRadius, double);
  ///@}

  ///@{
  /// A region to count irregular faces in (Fig. 15's comparison): the faces whose centroid lies
  /// within RegionRadius of RegionCenter (default radius 0: no region).
  vtkSetVector3Macro(RegionCenter, double);
  vtkGetVector3Macro(RegionCenter, double);
  vtkSetClampMacro(RegionRadius, double, 0.0, 1e300);
  vtkGetMacro(RegionRadius, double);
  ///@}

  /// The optional field on input 0's mesh (input 1).
  void SetFieldConnection(vtkAlgorithmOutput* field) { this->SetInputConnection(1, field); }
  void SetFieldData(vtkDataObject* field) { this->SetInputData(1, field); }

  ///@{
  /// How the last update came out (0 before one, or after an error).
  double GetQuadFraction() const { return this->QuadFraction; }
  vtkIdType GetNumberOfMajorLines() const { return this->MajorLines; }
  vtkIdType GetNumberOfMinorLines() const { return this->MinorLines; }
  vtkIdType GetNumberOfDanglingEdges() const { return this->DanglingEdges; }
  /// Distances to the input surface over the bounding-box diagonal of the input.
  double GetMaximumVertexDistance() const { return this->VertexDistance[0]; }
  double GetMeanVertexDistance() const { return this->VertexDistance[1]; }
  double GetMaximumCentroidDistance() const { return this->CentroidDistance[0]; }
  double GetMeanCentroidDistance() const { return this->CentroidDistance[1]; }
  /// The field's degenerate points.
  vtkIdType GetNumberOfDegeneratePoints() const
  {
    return static_cast<vtkIdType>(this->DegeneratePoints.size() / 3);
  }
  void GetDegeneratePoint(vtkIdType k, double x[3]) const
  {
    for (int i = 0; i < 3; ++i)
    {
      x[i] = this->DegeneratePoints[3 * k + i];
    }
  }
  vtkIdType GetIrregularFacesNearDegeneratePoints() const { return this->IrregularNear; }
  /// The faces in the region, and those of them that are not quads.
  vtkIdType GetFacesInRegion() const { return this->RegionFaces; }
  vtkIdType GetIrregularFacesInRegion() const { return this->RegionIrregular; }
  /// Whether the field was the curvature tensor (no tensors given).
  bool GetUsedCurvatureTensor() const { return this->UsedCurvature; }
  ///@}

protected:
  tfdAnisotropicRemeshing();
  ~tfdAnisotropicRemeshing() override = default;
  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

  double Spacing = 0.0;
  double Test = 0.5;
  int MaximumSides = 12;
  double DegenerateRadius = 1.0;
  double RegionCenter[3] = { 0.0, 0.0, 0.0 };
  double RegionRadius = 0.0;

private:
  double QuadFraction = 0.0;
  vtkIdType MajorLines = 0, MinorLines = 0, DanglingEdges = 0, IrregularNear = 0;
  vtkIdType RegionFaces = 0, RegionIrregular = 0;
  double VertexDistance[2] = { 0.0, 0.0 }, CentroidDistance[2] = { 0.0, 0.0 };
  std::vector<double> DegeneratePoints;
  bool UsedCurvature = false;

  tfdAnisotropicRemeshing(const tfdAnisotropicRemeshing&) = delete;
  void operator=(const tfdAnisotropicRemeshing&) = delete;
};

#endif
