# The test suite: ctest runs all of it (render tests need an X display: run under xvfb-run -a).
find_package(GTest REQUIRED)
include(GoogleTest)

# Core: VTK-free unit tests of the algorithms.
add_executable(tfdCoreTests
  Core/TestBandWindows.cxx
  Core/TestBasisField.cxx
  Core/TestBilateralFilter.cxx
  Core/TestDegeneratePoints.cxx
  Core/TestDesignFile.cxx
  Core/TestDispatch.cxx
  Core/TestDistanceTransform.cxx
  Core/TestEditing.cxx
  Core/TestExactDesign.cxx
  Core/TestFieldCombination.cxx
  Core/TestHyperstreamlines.cxx
  Core/TestIBFV.cxx
  Core/TestLineGradient.cxx
  Core/TestLargeBuffer.cxx
  Core/TestNearestLanes.cxx
  Core/TestPainterly.cxx
  Core/TestParallel.cxx
  Core/TestStrokeFields.cxx
  Core/TestStrokeSegmentation.cxx
  Core/TestStrokesFile.cxx
  Core/TestSurfaceIBFV.cxx
  Core/TestTopologicalEditing.cxx)
target_include_directories(tfdCoreTests PRIVATE Core)
target_link_libraries(tfdCoreTests PRIVATE
  TFD::Core tfdCoreSimd Eigen3::Eigen GTest::gtest_main ${OpenCV_LIBS})
# The distance transform's test compares with OpenCV's.
target_include_directories(tfdCoreTests SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
gtest_discover_tests(tfdCoreTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "core")

# Surfaces: the core's surface half, checked against CGAL (header-only here) and run on CGAL's data
# set, which the build extracts from Debian's libcgal-demo package (never committed).
find_package(CGAL QUIET)
add_executable(tfdSurfaceTests
  Surface/TestSurfaceMesh.cxx
  Surface/TestSurfaceDegeneratePoints.cxx
  Surface/TestSurfaceTracing.cxx
  Surface/TestCurvatureTensor.cxx
  Surface/TestPolarMap.cxx
  Surface/TestSurfaceDesign.cxx
  Surface/TestRemeshing.cxx
  Surface/TestHatching.cxx
  Surface/TestSurfaceEditing.cxx)
target_include_directories(tfdSurfaceTests PRIVATE Surface Core)
target_link_libraries(tfdSurfaceTests PRIVATE TFD::Core Eigen3::Eigen GTest::gtest_main)
if (CGAL_FOUND)
  target_link_libraries(tfdSurfaceTests PRIVATE CGAL::CGAL)
  target_compile_definitions(tfdSurfaceTests PRIVATE TFD_HAVE_CGAL=1)
endif ()
set(tfd_cgal_data "/usr/share/doc/libcgal-dev/data.tar.gz")
set(tfd_test_meshes "${CMAKE_CURRENT_BINARY_DIR}/meshes")
if (EXISTS "${tfd_cgal_data}")
  if (NOT EXISTS "${tfd_test_meshes}/data/meshes/eight.off")
    file(ARCHIVE_EXTRACT INPUT "${tfd_cgal_data}" DESTINATION "${tfd_test_meshes}"
      PATTERNS data/meshes/bunny00.off data/meshes/eight.off data/meshes/knot1.off
        data/meshes/elephant.off data/meshes/sphere.off data/meshes/armadillo.off)
  endif ()
  target_compile_definitions(tfdSurfaceTests PRIVATE
    "TFD_TEST_MESHES=\"${tfd_test_meshes}/data/meshes\"")
endif ()
if (TFD_SANITIZE)
  target_compile_definitions(tfdSurfaceTests PRIVATE TFD_SANITIZED=1)
  target_compile_definitions(tfdCoreTests PRIVATE TFD_SANITIZED=1)
endif ()
gtest_discover_tests(tfdSurfaceTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "surface")

# Portability (docs/internals/simd.md): every core source compiles for arm64, and the core tests
# pass on an emulated x86-64 processor without AVX, where only the baseline builds may run.
find_program(TFD_ARM64_CXX aarch64-linux-gnu-g++)
if (TFD_ARM64_CXX)
  get_target_property(tfd_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
  add_test(NAME portability.core_compiles_for_arm64
    COMMAND "${CMAKE_COMMAND}" "-DCOMPILER=${TFD_ARM64_CXX}"
      "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}/Filters/Core"
      "-DBINARY_DIR=${PROJECT_BINARY_DIR}/Filters/Core"
      "-DINCLUDES=${tfd_eigen_includes};${OpenCV_INCLUDE_DIRS}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/Portability/CompileForArm64.cmake")
  set_tests_properties(portability.core_compiles_for_arm64 PROPERTIES
    LABELS "portability" TIMEOUT 900)
endif ()
find_program(TFD_QEMU_X86_64 qemu-x86_64)
if (TFD_QEMU_X86_64 AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64" AND NOT TFD_SANITIZE)
  add_test(NAME portability.core_tests_without_avx
    COMMAND "${TFD_QEMU_X86_64}" -cpu Nehalem "$<TARGET_FILE:tfdCoreTests>")
  set_tests_properties(portability.core_tests_without_avx PROPERTIES
    LABELS "portability" TIMEOUT 1200 ENVIRONMENT "TFD_EXPECT_BASELINE=1")
endif ()

# VTK modules.
add_executable(tfdFilterTests
  Common/TestTensorArrays.cxx
  Common/TestXMLFieldCheck.cxx
  Design/TestDesignField.cxx
  Design/TestDesignPieces.cxx
  Editing/TestEditingFilters.cxx
  Editing/TestSurfaceEditingFilters.cxx
  LineSingularity/TestStrokeFieldFilters.cxx
  LineSingularity/TestStrokeSegmentationFilter.cxx
  Painterly/TestPainterlyFilter.cxx
  Rendering/TestIBFVImage.cxx
  Surface/TestRemeshingFilter.cxx
  Surface/TestSurfaceFilters.cxx
  Surface/TestHatchingFilter.cxx
  Topology/TestTopologyFilters.cxx)
target_include_directories(tfdFilterTests PRIVATE Core Surface)
target_compile_definitions(tfdFilterTests PRIVATE "TFD_DATA_DIR=\"${PROJECT_SOURCE_DIR}/Data\"")
target_link_libraries(tfdFilterTests PRIVATE
  TFD::Core TFD::FiltersDesign TFD::FiltersEditing TFD::FiltersTopology
  TFD::FiltersLineSingularity TFD::FiltersPainterly TFD::FiltersSurface TFD::RenderingIBFV
  Eigen3::Eigen
  GTest::gtest_main
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOXML VTK::FiltersFlowPaths)
if (EXISTS "${tfd_cgal_data}")
  target_compile_definitions(tfdFilterTests PRIVATE
    "TFD_TEST_MESHES=\"${tfd_test_meshes}/data/meshes\"")
endif ()
gtest_discover_tests(tfdFilterTests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "filters")

# Rendering: OpenGL tests in a render window (label "render"; a context that cannot run the IBFV
# mapper skips them: the program then exits with 125, which ctest reports as skipped).
# Regression images compare with Testing/Data/Baselines; failures leave theirs in Temporary.
add_executable(tfdRenderTests
  Rendering/RenderTestMain.cxx Rendering/TestIBFVMapper.cxx Rendering/TestIBFVRegression.cxx
  Rendering/TestSurfaceIBFVMapper.cxx)
target_include_directories(tfdRenderTests PRIVATE Core "${PROJECT_SOURCE_DIR}/Rendering/IBFV")
target_compile_definitions(tfdRenderTests PRIVATE
  "TFD_BASELINE_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/Data/Baselines\""
  "TFD_TEMPORARY_DIR=\"${CMAKE_CURRENT_BINARY_DIR}/Temporary\"")
file(MAKE_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
target_link_libraries(tfdRenderTests PRIVATE
  TFD::Core TFD::FiltersDesign TFD::FiltersTopology TFD::RenderingIBFV GTest::gtest
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersGeometry
  VTK::FiltersSources VTK::RenderingCore VTK::RenderingOpenGL2 VTK::TestingRendering)
vtk_module_autoinit(TARGETS tfdRenderTests MODULES VTK::RenderingCore VTK::RenderingOpenGL2)
gtest_discover_tests(tfdRenderTests DISCOVERY_TIMEOUT 60 PROPERTIES
  LABELS "render" SKIP_RETURN_CODE 125)
# The skip itself: Mesa made to offer an OpenGL 3.0 context, which cannot run the mapper.
add_test(NAME render.skips_without_the_gl_features
  COMMAND sh -c "out=$(MESA_GL_VERSION_OVERRIDE=3.0 \"$0\" --gtest_filter=IBFVMapper.ReleasingResourcesStartsAgain 2>&1); rc=$?; echo \"$out\"; test $rc -eq 125 && echo \"$out\" | grep -q 'cannot render into floating point textures'"
    "$<TARGET_FILE:tfdRenderTests>")
set_tests_properties(render.skips_without_the_gl_features PROPERTIES LABELS "render")

add_subdirectory(Cli)

if (TFD_WRAP_PYTHON AND NOT TFD_SANITIZE)
  add_test(NAME python.unittest
    COMMAND "${Python3_EXECUTABLE}" -m unittest discover -v -s "${CMAKE_CURRENT_SOURCE_DIR}/Python")
  set_tests_properties(python.unittest PROPERTIES
    LABELS "python;render"
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/${TFD_PYTHON_DESTINATION};TFD_EXECUTABLE=$<TARGET_FILE:tfd>")
endif ()

if (NOT TFD_SANITIZE)
  # Fields from real photographs (scikit-image's, copied from the system at test time) with the
  # defaults: few degenerate points, directions that follow the photograph's structure.
  set(photos "${CMAKE_CURRENT_SOURCE_DIR}/Photos")
  foreach (design IN ITEMS coffee-strokes coffee-strokes-2)
    add_test(NAME photos.${design}
      COMMAND "${Python3_EXECUTABLE}" "${photos}/check_photo_fields.py" --tfd "$<TARGET_FILE:tfd>"
        --work "${CMAKE_CURRENT_BINARY_DIR}/photos/${design}" strokes "${photos}/${design}.json")
  endforeach ()
  add_test(NAME photos.chelsea-edge-field
    COMMAND "${Python3_EXECUTABLE}" "${photos}/check_photo_fields.py" --tfd "$<TARGET_FILE:tfd>"
      --work "${CMAKE_CURRENT_BINARY_DIR}/photos/chelsea" edge)
  # A painting of chelsea.png along its edge field keeps its colours and follows the field.
  add_test(NAME photos.chelsea-painting
    COMMAND "${Python3_EXECUTABLE}" "${photos}/check_painting.py" --tfd "$<TARGET_FILE:tfd>"
      --work "${CMAKE_CURRENT_BINARY_DIR}/photos/chelsea-painting")
  set_tests_properties(photos.coffee-strokes photos.coffee-strokes-2 photos.chelsea-edge-field
    photos.chelsea-painting PROPERTIES LABELS "photos" SKIP_RETURN_CODE 125 TIMEOUT 300)
endif ()

if (TFD_WRAP_PYTHON AND NOT TFD_SANITIZE)
  # Every example of README.md and docs/ run as the docs show it (docs/internals/doc-tests.md
  # says how a block is marked); the runner's own tests show that it fails on broken examples.
  add_test(NAME docs.examples
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/Docs/run_doc_examples.py"
      --source-dir "${PROJECT_SOURCE_DIR}" --build-dir "${CMAKE_BINARY_DIR}"
      --tfd "$<TARGET_FILE:tfd>" --pythonpath "${CMAKE_BINARY_DIR}/${TFD_PYTHON_DESTINATION}"
      --work-dir "${CMAKE_CURRENT_BINARY_DIR}/docs")
  # tfd-designer's journals (docs/designer.md) go to the build tree, not the user's own.
  set_tests_properties(docs.examples PROPERTIES LABELS "docs;render" TIMEOUT 900
    ENVIRONMENT "TFD_DESIGNER_SESSION_DIR=${CMAKE_CURRENT_BINARY_DIR}/docs-sessions;QT_QPA_PLATFORM=xcb")
  add_test(NAME docs.runner
    COMMAND "${Python3_EXECUTABLE}" -m unittest discover -v -s "${CMAKE_CURRENT_SOURCE_DIR}/Docs")
  set_tests_properties(docs.runner PROPERTIES LABELS "docs")
endif ()

if (NOT TFD_SANITIZE)
  # Install into a scratch prefix, then build and run a separate project against it.
  add_test(NAME consumer.find_package
    COMMAND "${CMAKE_COMMAND}"
      -DTFD_BUILD_DIR=${CMAKE_BINARY_DIR}
      -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/Consumer
      -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
      -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
      -DPYTHON_EXECUTABLE=${Python3_EXECUTABLE}
      -DEXPECT_PYTHON=${TFD_WRAP_PYTHON}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/Consumer/RunConsumer.cmake")
  set_tests_properties(consumer.find_package PROPERTIES LABELS "install" TIMEOUT 600)
endif ()

if (TFD_DESIGNER)
  add_subdirectory(Designer)
endif ()
