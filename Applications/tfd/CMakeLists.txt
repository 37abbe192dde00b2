add_executable(tfd
  tfd.cxx
  CommandLine.cxx
  DemoCommand.cxx
  EditCommand.cxx
  FieldCommand.cxx
  FieldIO.cxx
  FieldJob.cxx
  PaintCommand.cxx
  Picture.cxx
  RenderCommand.cxx
  StrokeDesign.cxx
  StrokesCommand.cxx
  SurfacePicture.cxx
  TopologyCommand.cxx)
target_compile_definitions(tfd PRIVATE TFD_VERSION="${PROJECT_VERSION}")
target_link_libraries(tfd PRIVATE
  TFD::Core
  TFD::FiltersDesign
  TFD::FiltersEditing
  TFD::FiltersLineSingularity
  TFD::FiltersPainterly
  TFD::FiltersSurface
  TFD::FiltersTopology
  TFD::RenderingIBFV
  nlohmann_json::nlohmann_json
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore VTK::FiltersGeneral VTK::FiltersGeometry VTK::FiltersSources VTK::ImagingCore
  VTK::IOImage VTK::IOXML VTK::IOLegacy VTK::IOPLY VTK::IOGeometry
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::RenderingAnnotation
  VTK::InteractionStyle)
vtk_module_autoinit(TARGETS tfd MODULES
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
install(TARGETS tfd RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
