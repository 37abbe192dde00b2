# Google Benchmark programs: run them with Testing/Benchmarks/run.sh (never from ctest).
find_package(benchmark REQUIRED)

add_executable(tfdBenchFieldEvaluation BenchFieldEvaluation.cxx RatioReporter.cxx)
target_include_directories(tfdBenchFieldEvaluation PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
target_link_libraries(tfdBenchFieldEvaluation PRIVATE
  TFD::Core TFD::FiltersDesign Eigen3::Eigen benchmark::benchmark
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
target_compile_definitions(tfdBenchFieldEvaluation PRIVATE
  "TFD_NUMPY_PEER=\"${CMAKE_CURRENT_SOURCE_DIR}/numpy_field.py\""
  "TFD_PYTHON=\"${Python3_EXECUTABLE}\"")

add_executable(tfdBenchTopology BenchTopology.cxx RatioReporter.cxx)
target_include_directories(tfdBenchTopology PRIVATE
  "${PROJECT_SOURCE_DIR}/Testing/Core" "${PROJECT_SOURCE_DIR}/Testing/Topology")
target_link_libraries(tfdBenchTopology PRIVATE
  TFD::Core TFD::FiltersDesign TFD::FiltersTopology benchmark::benchmark
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersFlowPaths)

add_executable(tfdBenchEditing BenchEditing.cxx RatioReporter.cxx)
target_link_libraries(tfdBenchEditing PRIVATE TFD::Core Eigen3::Eigen benchmark::benchmark)

add_executable(tfdBenchStrokeSegmentation BenchStrokeSegmentation.cxx RatioReporter.cxx)
target_include_directories(tfdBenchStrokeSegmentation SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tfdBenchStrokeSegmentation PRIVATE
  TFD::Core benchmark::benchmark ${OpenCV_LIBS})

add_executable(tfdBenchStrokeFields BenchStrokeFields.cxx RatioReporter.cxx)
target_include_directories(tfdBenchStrokeFields SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_include_directories(tfdBenchStrokeFields PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Core")
target_link_libraries(tfdBenchStrokeFields PRIVATE TFD::Core benchmark::benchmark ${OpenCV_LIBS})

add_executable(tfdBenchLibraries BenchLibraries.cxx RatioReporter.cxx)
target_include_directories(tfdBenchLibraries SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tfdBenchLibraries PRIVATE TFD::CoreStrokes benchmark::benchmark ${OpenCV_LIBS})

add_executable(tfdBenchIBFV BenchIBFV.cxx RatioReporter.cxx)
target_link_libraries(tfdBenchIBFV PRIVATE
  TFD::Core TFD::FiltersDesign TFD::RenderingIBFV benchmark::benchmark
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersGeometry
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS tfdBenchIBFV MODULES VTK::RenderingCore VTK::RenderingOpenGL2)

# tfd render's picture of a field with 5,579 degenerate points (needs an X display).
add_executable(tfdBenchPicture BenchPicture.cxx RatioReporter.cxx)
target_link_libraries(tfdBenchPicture PRIVATE tfdApplicationSupport benchmark::benchmark)
vtk_module_autoinit(TARGETS tfdBenchPicture MODULES
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)

add_executable(tfdBenchFieldFiles BenchFieldFiles.cxx)
target_link_libraries(tfdBenchFieldFiles PRIVATE
  TFD::Core TFD::FiltersDesign TFD::FiltersTopology benchmark::benchmark
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML)
target_compile_definitions(tfdBenchFieldFiles PRIVATE
  "TFD_DEFAULT_DESIGN=\"${PROJECT_SOURCE_DIR}/Data/Designs/default.json\"")

add_executable(tfdBenchSurfaceTopology BenchSurfaceTopology.cxx RatioReporter.cxx)
target_include_directories(tfdBenchSurfaceTopology PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Surface")
target_link_libraries(tfdBenchSurfaceTopology PRIVATE TFD::Core benchmark::benchmark)

# The curvature tensor against CGAL's jet fitting (header-only CGAL; skipped without it), on the
# bunny of CGAL's data set as the tests' build extracts it.
find_package(CGAL QUIET)
if (CGAL_FOUND)
  add_executable(tfdBenchCurvature BenchCurvature.cxx RatioReporter.cxx)
  target_include_directories(tfdBenchCurvature PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Surface")
  target_link_libraries(tfdBenchCurvature PRIVATE
    TFD::Core Eigen3::Eigen CGAL::CGAL benchmark::benchmark)
  target_compile_definitions(tfdBenchCurvature PRIVATE
    "TFD_BENCH_BUNNY=\"${PROJECT_BINARY_DIR}/Testing/meshes/data/meshes/bunny00.off\"")
endif ()

# Surface design on CGAL's bunny against CGAL's heat method (header-only CGAL with Eigen); the
# bunny comes from Debian's libcgal-demo data set, extracted here as Testing/ does (never
# committed).
set(tfd_cgal_data "/usr/share/doc/libcgal-dev/data.tar.gz")
if (CGAL_FOUND AND EXISTS "${tfd_cgal_data}")
  include("${CGAL_MODULES_DIR}/CGAL_Eigen3_support.cmake")
  set(tfd_bench_meshes "${CMAKE_CURRENT_BINARY_DIR}/meshes")
  if (NOT EXISTS "${tfd_bench_meshes}/data/meshes/bunny00.off")
    file(ARCHIVE_EXTRACT INPUT "${tfd_cgal_data}" DESTINATION "${tfd_bench_meshes}"
      PATTERNS data/meshes/bunny00.off)
  endif ()
  add_executable(tfdBenchSurfaceDesign BenchSurfaceDesign.cxx RatioReporter.cxx)
  target_link_libraries(tfdBenchSurfaceDesign PRIVATE
    TFD::Core CGAL::CGAL CGAL::Eigen3_support benchmark::benchmark)
  target_compile_definitions(tfdBenchSurfaceDesign PRIVATE
    "TFD_BUNNY=\"${tfd_bench_meshes}/data/meshes/bunny00.off\"")
endif ()

# Remeshing CGAL's elephant against CGAL's isotropic remeshing (header-only CGAL).
if (CGAL_FOUND AND EXISTS "${tfd_cgal_data}")
  if (NOT EXISTS "${tfd_bench_meshes}/data/meshes/elephant.off")
    file(ARCHIVE_EXTRACT INPUT "${tfd_cgal_data}" DESTINATION "${tfd_bench_meshes}"
      PATTERNS data/meshes/elephant.off)
  endif ()
  add_executable(tfdBenchRemeshing BenchRemeshing.cxx RatioReporter.cxx)
  target_link_libraries(tfdBenchRemeshing PRIVATE TFD::Core CGAL::CGAL benchmark::benchmark)
  target_compile_definitions(tfdBenchRemeshing PRIVATE
    "TFD_BENCH_ELEPHANT=\"${tfd_bench_meshes}/data/meshes/elephant.off\"")
endif ()

# IBFV on surfaces: the mapper on CGAL's bunny against the same mesh with a static texture.
if (EXISTS "${PROJECT_BINARY_DIR}/Testing/meshes/data/meshes/bunny00.off")
  add_executable(tfdBenchSurfaceIBFV BenchSurfaceIBFV.cxx RatioReporter.cxx)
  target_link_libraries(tfdBenchSurfaceIBFV PRIVATE
    TFD::FiltersSurface TFD::RenderingIBFV benchmark::benchmark
    VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2)
  target_compile_definitions(tfdBenchSurfaceIBFV PRIVATE
    "TFD_BENCH_BUNNY=\"${PROJECT_BINARY_DIR}/Testing/meshes/data/meshes/bunny00.off\"")
  vtk_module_autoinit(TARGETS tfdBenchSurfaceIBFV MODULES VTK::RenderingCore VTK::RenderingOpenGL2)
endif ()

if (TFD_DESIGNER)
  add_executable(tfdBenchDesigner BenchDesigner.cxx RatioReporter.cxx)
  target_include_directories(tfdBenchDesigner PRIVATE "${PROJECT_SOURCE_DIR}/Testing/Designer")
  target_link_libraries(tfdBenchDesigner PRIVATE tfdDesignerApp benchmark::benchmark)
  vtk_module_autoinit(TARGETS tfdBenchDesigner MODULES
    VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
endif ()

# Painterly rendering on scikit-image's coffee.png where it is installed (never copied into the
# tree), else on a synthetic image of its size.
find_package(OpenCV QUIET COMPONENTS photo)
execute_process(
  COMMAND "${Python3_EXECUTABLE}" -c "import os, skimage; print(os.path.join(os.path.dirname(skimage.__file__), 'data', 'coffee.png'))"
  OUTPUT_VARIABLE tfd_coffee OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
add_executable(tfdBenchPainterly BenchPainterly.cxx RatioReporter.cxx)
target_include_directories(tfdBenchPainterly SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
target_link_libraries(tfdBenchPainterly PRIVATE TFD::Core benchmark::benchmark ${OpenCV_LIBS})
if (tfd_coffee AND EXISTS "${tfd_coffee}")
  target_compile_definitions(tfdBenchPainterly PRIVATE "TFD_PHOTO=\"${tfd_coffee}\"")
endif ()

# Tracing on a surface against vtkStreamTracer's surface streamlines, and hatching, on CGAL's
# bunny (extracted here from Debian's libcgal-demo data set, never committed).
if (EXISTS "${tfd_cgal_data}")
  set(tfd_bench_meshes "${CMAKE_CURRENT_BINARY_DIR}/meshes")
  if (NOT EXISTS "${tfd_bench_meshes}/data/meshes/bunny00.off")
    file(ARCHIVE_EXTRACT INPUT "${tfd_cgal_data}" DESTINATION "${tfd_bench_meshes}"
      PATTERNS data/meshes/bunny00.off)
  endif ()
  add_executable(tfdBenchSurfaceTracing BenchSurfaceTracing.cxx RatioReporter.cxx)
  target_include_directories(tfdBenchSurfaceTracing SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
  target_link_libraries(tfdBenchSurfaceTracing PRIVATE
    TFD::Core benchmark::benchmark ${OpenCV_LIBS}
    VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersFlowPaths)
  target_compile_definitions(tfdBenchSurfaceTracing PRIVATE
    "TFD_BUNNY=\"${tfd_bench_meshes}/data/meshes/bunny00.off\"")
endif ()
