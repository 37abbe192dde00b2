# tfdCore: the VTK-free algorithms (C++17, Eigen). Every VTK module and application calls into it.
# The default design lives once, in Data/Designs/default.json, and is compiled in from there.
set(tfd_default_design "${PROJECT_SOURCE_DIR}/Data/Designs/default.json")
file(READ "${tfd_default_design}" TFD_DEFAULT_DESIGN_JSON)
configure_file(DefaultDesign.cxx.in "${CMAKE_CURRENT_BINARY_DIR}/DefaultDesign.cxx" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${tfd_default_design}")

add_library(tfdCore
  AtomicFile.cxx
  BandWindows.cxx
  BasisField.cxx
  BilateralFilter.cxx
  BoundarySplines.cxx
  FieldCombination.cxx
  GaussianDerivatives.cxx
  "${CMAKE_CURRENT_BINARY_DIR}/DefaultDesign.cxx"
  DegeneratePoints.cxx
  Design.cxx
  DesignElement.cxx
  DesignFile.cxx
  DistanceTransform.cxx
  FieldEdits.cxx
  GeodesicSweep.cxx
  GridHarmonicFill.cxx
  Hyperstreamlines.cxx
  IBFV.cxx
  ImageEdgeField.cxx
  ImageFile.cxx
  LargeBuffer.cxx
  LineGradient.cxx
  MatrixAction.cxx
  NearestLanes.cxx
  PointTree.cxx
  Region.cxx
  RegionSmoothing.cxx
  Separatrices.cxx
  StrokeFields.cxx
  StrokeSegmentation.cxx
  StrokesFile.cxx
  SymmetricTensor.cxx
  TopologicalEditing.cxx
  TriangleMesh.cxx)
add_library(TFD::Core ALIAS tfdCore)
set_target_properties(tfdCore PROPERTIES
  EXPORT_NAME Core
  OUTPUT_NAME tfdCore
  VERSION "${PROJECT_VERSION}"
  SOVERSION "${PROJECT_VERSION_MAJOR}")
target_compile_features(tfdCore PUBLIC cxx_std_17)
target_include_directories(tfdCore PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tfd/Core>")
target_link_libraries(tfdCore PRIVATE nlohmann_json::nlohmann_json Eigen3::Eigen ${OpenCV_LIBS})
target_include_directories(tfdCore SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
# The SIMD kernels promise the same bits at every lane width (their tests check it): no product
# and sum may be fused into one FMA, which AVX-512 would otherwise allow the compiler to do.
set_source_files_properties(
  BandWindows.cxx BilateralFilter.cxx NearestLanes.cxx FieldCombination.cxx GaussianDerivatives.cxx
  GeodesicSweep.cxx LineGradient.cxx
  PROPERTIES
  COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off>")

set(tfd_core_headers
  AtomicFile.h BasisField.h DefaultDesign.h DegeneratePoints.h Design.h DesignElement.h DesignFile.h Error.h FieldEdits.h GridHarmonicFill.h
  Hyperstreamlines.h IBFV.h LargeBuffer.h LineSingularity.h MatrixAction.h Region.h RegionSmoothing.h Separatrices.h
  TopologicalEditing.h
  StrokesFile.h BoundarySplines.h StrokeSegmentation.h
  DistanceTransform.h ImageEdgeField.h ImageFile.h PointTree.h StrokeFields.h
  SymmetricTensor.h TriangleMesh.h)
install(TARGETS tfdCore EXPORT TFD
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
install(FILES ${tfd_core_headers} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/tfd/Core")
