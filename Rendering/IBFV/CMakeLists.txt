set(classes
  tfdIBFVImage)

vtk_module_add_module(TFD::RenderingIBFV
  CLASSES ${classes})
vtk_module_link(TFD::RenderingIBFV PUBLIC TFD::Core)
