/**
 * @class tfdCurvatureTensor
 * @brief The curvature tensor of a triangle surface, as a surface tensor field.
 *
 * Per vertex, the shape operator of the surface estimated after Rusinkiewicz (2004): a
 * least-squares fit of the second fundamental form per triangle from its normals' changes,
 * averaged at each vertex over its triangles with Voronoi areas (docs/surfaces.md). With
 * normals facing out of a closed surface (triangles counterclockwise seen from outside), convex
 * parts have positive curvature; the major eigenvector is the direction of the larger principal
 * curvature k1 (around a cylinder), the minor one that of k2 (along its axis).
 *
 * Input: a vtkPolyData of triangles in 3D (checked: manifold, consistently oriented, no
 * zero-area triangles). Output: the input with the surface field contract (docs/arrays.md):
 * Tensors, Normals, MajorEigenvector, MinorEigenvector, Anisotropy (k1 - k2), and
 * PrincipalCurvatures (2 components: k1, k2). Bad input is an error with an empty output.
 */
#ifndef tfdCurvatureTensor_h
#define tfdCurvatureTensor_h

#include "tfdFiltersSurfaceModule.h" // for export macro

#include "vtkPolyDataAlgorithm.h"

class TFDFILTERSSURFACE_EXPORT tfdCurvatureTensor : public vtkPolyDataAlgorithm
{
public:
  static tfdCurvatureTensor* New();
  vtkTypeMacro(tfdCurvatureTensor, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

protected:
  tfdCurvatureTensor() = default;
  ~tfdCurvatureTensor() override = default;

  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;

private:
  tfdCurvatureTensor(const tfdCurvatureTensor&) = delete;
  void operator=(const tfdCurvatureTensor&) = delete;
};

#endif
