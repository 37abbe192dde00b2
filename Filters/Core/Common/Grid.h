// Grid: the regular planar grid a sampled field lives on, as vtkImageData stores a 2D image.
#ifndef tfd_Grid_h
#define tfd_Grid_h

namespace tfd
{

/// A regular grid of points x_i = origin[0] + i spacing[0], y_j = origin[1] + j spacing[1],
/// stored row by row (x fastest), as vtkImageData stores a 2D image.
struct Grid
{
  double origin[2] = { 0.0, 0.0 };
  double spacing[2] = { 1.0, 1.0 };
  int size[2] = { 0, 0 };
};

} // namespace tfd

#endif
