vtk_module_add_module(TFD::FiltersPainterly
  CLASSES tfdPainterlyRendering
  SOURCES tfdBrushStrokePolyData.cxx
  NOWRAP_HEADERS tfdBrushStrokePolyData.h)
vtk_module_link(TFD::FiltersPainterly PUBLIC TFD::CorePainterly)
