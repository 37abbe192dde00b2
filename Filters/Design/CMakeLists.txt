set(classes
  tfdDesign
  tfdDesignField
  tfdDesignReader)

vtk_module_add_module(TFD::FiltersDesign
  CLASSES ${classes})
vtk_module_link(TFD::FiltersDesign PUBLIC TFD::CoreEditing TFD::CoreSurface)
