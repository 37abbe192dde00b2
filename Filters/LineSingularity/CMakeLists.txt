set(classes)

vtk_module_add_module(TFD::FiltersLineSingularity
  CLASSES ${classes}
  SOURCES tfdPixelRaster.cxx
  NOWRAP_HEADERS tfdPixelRaster.h)
vtk_module_link(TFD::FiltersLineSingularity PUBLIC TFD::Core)
