# tfd-designer, the TensorDesigner Qt app (docs/designer.md). Its document, commands and worker
# are a library so the tests drive the same code the app runs.
set(CMAKE_AUTOMOC ON)

add_library(tfdDesignerApp STATIC
  DesignView.cxx
  FieldWorker.cxx
  MainWindow.cxx
  MainWindowStrokes.cxx
  Recovery.cxx
  Session.cxx
  StrokesMode.cxx
  StrokesView.cxx
  SurfaceMode.cxx
  SurfaceView.cxx)
target_include_directories(tfdDesignerApp PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tfdDesignerApp PUBLIC
  tfdApplicationSupport Qt5::Widgets VTK::GUISupportQt Threads::Threads)

add_executable(tfd-designer tfd-designer.cxx)
target_link_libraries(tfd-designer PRIVATE tfdDesignerApp)
vtk_module_autoinit(TARGETS tfd-designer MODULES
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
install(TARGETS tfd-designer RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
