# The VTK-free core (C++17, namespace tfd), one library per subject. A subject sees the headers
# of the subjects it links and no others, so a file that includes a subject its target does not
# depend on fails to build. The layering, bottom up:
#
#   Common     grid, raster, symmetric tensor, triangle mesh, errors, files, buffers, ParallelFor
#   simd       the hand-written vector kernels behind one dispatch header (Filters/Core/simd)
#   Design     design elements, basis fields, design files              -> Common
#   Topology   degenerate points, hyperstreamlines, separatrices        -> Common
#   Editing    matrix actions, region smoothing, pair cancellation      -> Topology, Design
#   IBFV       paper 1's advection and blending                        -> Common
#   Strokes    paper 2: segmentation, splines, line/user/colour fields  -> Editing, simd
#   Surface    meshes in 3D, frames and transport, OFF files, editing (the surface half)
#                                                                     -> Topology, Design, Editing
#   Painterly  layered brush strokes along a field, their rendering and emboss -> Common
#
# Public headers sit in a subject's folder and are installed (flat, under include/tfd/Core);
# headers under a subject's detail/ folder are internal: not installed, included as
# "detail/Name.h" by the subject's own sources and its tests only.

# tfd_core_subject(Name SOURCES ... HEADERS ... [PUBLIC_LINK ...] [PRIVATE_LINK ...])
function (tfd_core_subject name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;HEADERS;PUBLIC_LINK;PRIVATE_LINK")
  set(target "tfdCore${name}")
  add_library(${target} ${arg_SOURCES})
  add_library(TFD::Core${name} ALIAS ${target})
  set_target_properties(${target} PROPERTIES
    EXPORT_NAME "Core${name}"
    VERSION "${PROJECT_VERSION}"
    SOVERSION "${PROJECT_VERSION_MAJOR}")
  target_compile_features(${target} PUBLIC cxx_std_17)
  # No product and sum fused into one FMA: every build of the core (baseline, x86-64-v3, other
  # processors) rounds alike, so results are the same bits wherever they run (docs/internals).
  # No errno from the maths functions (the core never reads it): sqrt then vectorizes.
  target_compile_options(${target} PRIVATE
    "$<$<CXX_COMPILER_ID:GNU,Clang>:-ffp-contract=off;-fno-math-errno>")
  target_include_directories(${target} PUBLIC
    "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}>"
    "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/tfd/Core>")
  target_link_libraries(${target} PUBLIC ${arg_PUBLIC_LINK} PRIVATE ${arg_PRIVATE_LINK})
  install(TARGETS ${target} EXPORT TFD
    LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")
  list(TRANSFORM arg_HEADERS PREPEND "${name}/")
  install(FILES ${arg_HEADERS} DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/tfd/Core")
endfunction ()

find_package(Threads REQUIRED)

tfd_core_subject(Common
  SOURCES Common/AtomicFile.cxx Common/FileHead.cxx Common/ImageFile.cxx Common/LargeBuffer.cxx Common/Parallel.cxx
    Common/SymmetricTensor.cxx Common/TriangleMesh.cxx
  HEADERS AtomicFile.h Error.h FileHead.h Grid.h ImageFile.h LargeBuffer.h Parallel.h Raster.h
    SymmetricTensor.h TriangleMesh.h
  PUBLIC_LINK Eigen3::Eigen
  PRIVATE_LINK Threads::Threads ${OpenCV_LIBS})
target_include_directories(tfdCoreCommon SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

add_subdirectory(simd)

# The default design lives once, in Data/Designs/default.json, and is compiled in from there.
set(tfd_default_design "${PROJECT_SOURCE_DIR}/Data/Designs/default.json")
file(READ "${tfd_default_design}" TFD_DEFAULT_DESIGN_JSON)
set(tfd_default_surface_design "${PROJECT_SOURCE_DIR}/Data/Designs/sphere.json")
file(READ "${tfd_default_surface_design}" TFD_DEFAULT_SURFACE_DESIGN_JSON)
configure_file(Design/DefaultDesign.cxx.in "${CMAKE_CURRENT_BINARY_DIR}/DefaultDesign.cxx" @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
  "${tfd_default_design}" "${tfd_default_surface_design}")
tfd_core_subject(Design
  SOURCES Design/BasisField.cxx Design/Design.cxx Design/DesignElement.cxx Design/DesignFile.cxx
    "${CMAKE_CURRENT_BINARY_DIR}/DefaultDesign.cxx"
  HEADERS BasisField.h DefaultDesign.h Design.h DesignElement.h DesignFile.h
  PUBLIC_LINK tfdCoreCommon
  PRIVATE_LINK tfdCoreSimd nlohmann_json::nlohmann_json)

tfd_core_subject(Topology
  SOURCES Topology/DegeneratePoints.cxx Topology/Hyperstreamlines.cxx Topology/Separatrices.cxx
    Topology/DesignedPoints.cxx Topology/RegionBoundaries.cxx
  HEADERS DegeneratePoints.h Hyperstreamlines.h Separatrices.h
    DesignedPoints.h RegionBoundaries.h
    TriangleRings.h
  PUBLIC_LINK tfdCoreCommon)

tfd_core_subject(Editing
  SOURCES Editing/FieldEdits.cxx Editing/GridHarmonicFill.cxx Editing/MatrixAction.cxx
    Editing/Region.cxx Editing/RegionSmoothing.cxx Editing/TopologicalEditing.cxx
  HEADERS FieldEdits.h GridHarmonicFill.h MatrixAction.h Region.h RegionSmoothing.h
    TopologicalEditing.h
  PUBLIC_LINK tfdCoreTopology tfdCoreDesign
  PRIVATE_LINK nlohmann_json::nlohmann_json)

tfd_core_subject(IBFV
  SOURCES IBFV/IBFV.cxx IBFV/SurfaceIBFV.cxx
  HEADERS IBFV.h SurfaceIBFV.h
  PUBLIC_LINK tfdCoreCommon)

tfd_core_subject(Strokes
  SOURCES Strokes/BandWindows.cxx Strokes/BilateralFilter.cxx Strokes/BoundarySplines.cxx
    Strokes/DistanceTransform.cxx Strokes/FieldCombination.cxx
    Strokes/GeodesicSweep.cxx Strokes/ImageEdgeField.cxx Strokes/LineGradient.cxx
    Strokes/NearestLanes.cxx Strokes/PointTree.cxx Strokes/StrokeFields.cxx
    Strokes/StrokeSegmentation.cxx Strokes/StrokesFile.cxx
  HEADERS BoundarySplines.h DistanceTransform.h ImageEdgeField.h LineSingularity.h PointTree.h
    StrokeFields.h StrokeSegmentation.h StrokesFile.h
  PUBLIC_LINK tfdCoreEditing
  PRIVATE_LINK tfdCoreSimd nlohmann_json::nlohmann_json ${OpenCV_LIBS})
target_include_directories(tfdCoreStrokes SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
tfd_core_subject(Surface
  SOURCES Surface/OffFile.cxx Surface/SurfaceMesh.cxx
    Surface/SurfaceShapes.cxx
    Surface/SurfaceTransport.cxx Surface/SurfaceDegeneratePoints.cxx
    Surface/SurfaceTracing.cxx
    Surface/CurvatureTensor.cxx
    Surface/PolarMap.cxx
    Surface/SurfaceDesign.cxx
    Surface/Remeshing.cxx
    Surface/Hatching.cxx
    Surface/SurfaceRegion.cxx Surface/SurfaceSmoothing.cxx Surface/SurfaceEditing.cxx
  HEADERS OffFile.h SurfaceField.h SurfaceMesh.h
    SurfaceShapes.h
    SurfaceTransport.h SurfaceDegeneratePoints.h
    SurfaceTracing.h
    CurvatureTensor.h
    PolarMap.h
    SurfaceDesign.h
    Remeshing.h
    Hatching.h
    SurfaceRegion.h SurfaceSmoothing.h SurfaceEditing.h
  PUBLIC_LINK tfdCoreTopology tfdCoreDesign tfdCoreEditing)

tfd_core_subject(Painterly
  SOURCES Painterly/GaussianSmoothing.cxx Painterly/LineField.cxx Painterly/PainterlyRendering.cxx
    Painterly/StrokeRendering.cxx
  HEADERS BrushStroke.h PainterlyRendering.h StrokeRendering.h
  PUBLIC_LINK tfdCoreCommon
  PRIVATE_LINK tfdCoreSimd)

# TFD::Core: every subject at once, for consumers that want the whole core.
add_library(tfdCore INTERFACE)
add_library(TFD::Core ALIAS tfdCore)
set_target_properties(tfdCore PROPERTIES EXPORT_NAME Core)
target_link_libraries(tfdCore INTERFACE
  tfdCoreCommon tfdCoreDesign tfdCoreTopology tfdCoreEditing tfdCoreIBFV tfdCoreStrokes
  tfdCoreSurface tfdCorePainterly)
install(TARGETS tfdCore EXPORT TFD)
