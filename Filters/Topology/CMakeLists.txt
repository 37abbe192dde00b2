set(classes
  tfdDegeneratePoints
  tfdHatching
  tfdHyperstreamlines
  tfdSeparatrices
  tfdTopologyAlgorithm)

vtk_module_add_module(TFD::FiltersTopology
  CLASSES ${classes}
  SOURCES tfdPolylineOutput.cxx
  PRIVATE_HEADERS tfdPolylineOutput.h)
vtk_module_link(TFD::FiltersTopology PUBLIC TFD::CoreTopology)
