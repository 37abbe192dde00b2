set(classes
  tfdDegeneratePoints
  tfdHyperstreamlines
  tfdSeparatrices)

vtk_module_add_module(TFD::FiltersTopology
  CLASSES ${classes}
  SOURCES tfdPolylineOutput.cxx tfdTensorFieldInput.cxx
  PRIVATE_HEADERS tfdPolylineOutput.h
  NOWRAP_HEADERS tfdTensorFieldInput.h)
vtk_module_link(TFD::FiltersTopology PUBLIC TFD::Core)
