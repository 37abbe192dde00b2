set(classes
  tfdColorTensorField
  tfdCombinedTensorField
  tfdImageEdgeField
  tfdLineTensorField
  tfdStrokeFieldAlgorithm
  tfdStrokeSegmentation
  tfdStrokesReader
  tfdUserTensorField)

vtk_module_add_module(TFD::FiltersLineSingularity
  CLASSES ${classes}
  SOURCES tfdLineSingularityPolyData.cxx tfdPixelRaster.cxx tfdStrokeFieldIO.cxx
  NOWRAP_HEADERS tfdLineSingularityPolyData.h tfdPixelRaster.h tfdStrokeFieldIO.h)
vtk_module_link(TFD::FiltersLineSingularity PUBLIC TFD::CoreStrokes)
