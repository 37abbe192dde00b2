set(classes
  tfdAnisotropicRemeshing
  tfdCurvatureTensor
  tfdOFFReader)

vtk_module_add_module(TFD::FiltersSurface
  CLASSES ${classes}
  SOURCES tfdSurfaceFieldIO.cxx
  HEADERS tfdSurfaceFieldIO.h)
vtk_module_link(TFD::FiltersSurface PUBLIC TFD::CoreSurface)
