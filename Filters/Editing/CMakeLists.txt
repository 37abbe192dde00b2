set(classes
  tfdFieldEdit
  tfdMatrixAction
  tfdPairCancellation
  tfdPointMovement
  tfdRegionSmoothing)

vtk_module_add_module(TFD::FiltersEditing
  CLASSES ${classes})
vtk_module_link(TFD::FiltersEditing PUBLIC TFD::CoreEditing TFD::CoreSurface)
