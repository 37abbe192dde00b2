set(classes
  tfdDesign
  tfdDesignField)

vtk_module_add_module(TFD::FiltersDesign
  CLASSES ${classes}
  SOURCES tfdPlanarDomain.cxx tfdTensorArrays.cxx
  NOWRAP_HEADERS tfdPlanarDomain.h tfdTensorArrays.h)
vtk_module_link(TFD::FiltersDesign PUBLIC TFD::Core)
