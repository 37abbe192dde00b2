set(classes
  tfdColorTensorField
  tfdCombinedTensorField
  tfdImageEdgeField
  tfdLineTensorField
  tfdStrokeFieldAlgorithm
  tfdUserTensorField)

vtk_module_add_module(TFD::FiltersLineSingularity
  CLASSES ${classes}
  SOURCES tfdPixelRaster.cxx tfdStrokeFieldIO.cxx
  NOWRAP_HEADERS tfdPixelRaster.h tfdStrokeFieldIO.h)
vtk_module_link(TFD::FiltersLineSingularity PUBLIC TFD::Core)
