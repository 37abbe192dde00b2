set(classes
  tfdDesign
  tfdDesignField)

vtk_module_add_module(TFD::FiltersDesign
  CLASSES ${classes}
  SOURCES tfdTensorArrays.cxx
  NOWRAP_HEADERS tfdTensorArrays.h)
vtk_module_link(TFD::FiltersDesign PUBLIC TFD::Core)
