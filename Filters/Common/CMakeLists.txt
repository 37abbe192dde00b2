# Shared plumbing, not filters: nothing here is wrapped for Python.
vtk_module_add_module(TFD::FiltersCommon
  SOURCES tfdPlanarDomain.cxx tfdTensorArrays.cxx tfdTensorFieldInput.cxx tfdXMLFieldCheck.cxx
  HEADERS tfdPlanarDomain.h tfdTensorArrays.h tfdTensorFieldInput.h tfdXMLFieldCheck.h)
vtk_module_link(TFD::FiltersCommon PUBLIC TFD::CoreCommon)
