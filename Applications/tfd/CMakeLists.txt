# What the command line and tfd-designer share: running the filters on a design (FieldJob),
# field files (FieldIO), pictures (Picture, SurfacePicture) and stroke designs (StrokeDesign), so
# the app draws and computes exactly as tfd.
add_library(tfdApplicationSupport STATIC
  CommandLine.cxx
  FieldIO.cxx
  FieldJob.cxx
  Picture.cxx
  StrokeDesign.cxx
  SurfacePicture.cxx)
target_include_directories(tfdApplicationSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(tfdApplicationSupport PUBLIC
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

add_executable(tfd
  tfd.cxx
  CurvatureCommand.cxx
  DemoCommand.cxx
  EditCommand.cxx
  FieldCommand.cxx
  HatchCommand.cxx
  PaintCommand.cxx
  PictureOptions.cxx
  RemeshCommand.cxx
  RenderCommand.cxx
  StrokesCommand.cxx
  TopologyCommand.cxx)
target_compile_definitions(tfd PRIVATE TFD_VERSION="${PROJECT_VERSION}")
target_link_libraries(tfd PRIVATE tfdApplicationSupport)
vtk_module_autoinit(TARGETS tfd MODULES
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
install(TARGETS tfd RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
