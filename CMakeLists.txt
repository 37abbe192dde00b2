cmake_minimum_required(VERSION 3.16)
project(TFD
  VERSION 0.1.0
  DESCRIPTION "Tensor Field Design toolkit"
  LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if (NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif ()

include(GNUInstallDirs)
include(CTest)

option(BUILD_SHARED_LIBS "Build shared libraries (one copy of each module for Python and apps)" ON)
option(TFD_WRAP_PYTHON "Build the Python package 'tfd'" ON)
option(TFD_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
# OFF builds the core for the baseline instruction set only (no x86-64-v3 builds, nothing that
# Filters/Core/simd picks at run time): the sanitizer build in CI tests exactly that code.
option(TFD_SIMD "Also build the core's vectorized loops for x86-64-v3, picked at run time" ON)
set(TFD_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(TFD_FUZZ "Build the libFuzzer targets of Testing/Fuzz (clang; Utilities/fuzz.sh)" OFF)
# The Qt app needs Qt 5 (qtbase5-dev) and VTK's GUISupportQt (libvtk9-qt-dev); without them the
# rest builds with -DTFD_DESIGNER=OFF.
option(TFD_DESIGNER "Build tfd-designer, the TensorDesigner Qt app" ON)
# ON makes this build directory the ParaView plugin's instead (docs/paraview.md): the core and the
# same VTK modules built a second time against ParaView 5.11's own VTK (paraview-dev), so nothing
# linked to the system VTK is ever loaded into ParaView. Use a build directory of its own.
option(TFD_PARAVIEW "Build the ParaView plugin (and only it) against ParaView's VTK" OFF)

if (TFD_SANITIZE)
  add_compile_options(-fsanitize=${TFD_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${TFD_SANITIZE})
endif ()
if (TFD_FUZZ)
  if (NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "TFD_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++), not "
      "${CMAKE_CXX_COMPILER_ID}: libFuzzer is part of clang")
  endif ()
  # Everything is instrumented for coverage and checked by ASan and UBSan; only the fuzz targets
  # link libFuzzer's main(). A UBSan report aborts, so libFuzzer keeps the input.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer
    -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif ()

# Everything lands in one tree, as it will be installed, so tests and Python find it in place.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_BINDIR}")
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}")
# Installed binaries find their libraries relative to themselves: bin/ -> lib/, and the Python
# modules three levels below lib/.
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR};$ORIGIN;$ORIGIN/../../..")

find_package(nlohmann_json 3 REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
# OpenCV is used privately by the core (image filters and distance transforms for stroke design).
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

if (TFD_PARAVIEW)
  add_subdirectory(Filters/Core)
  add_subdirectory(Applications/ParaView)
  return ()
endif ()

set(tfd_vtk_components
  CommonCore CommonDataModel CommonExecutionModel CommonMath
  FiltersCore FiltersGeneral FiltersSources FiltersGeometry FiltersFlowPaths
  ImagingCore IOImage IOXML IOLegacy IOPLY IOGeometry
  RenderingCore RenderingOpenGL2 RenderingFreeType RenderingAnnotation InteractionStyle
  TestingRendering)
if (TFD_WRAP_PYTHON)
  list(APPEND tfd_vtk_components Python WrappingPythonCore)
endif ()
set(tfd_vtk_optional "")
if (TFD_DESIGNER)
  list(APPEND tfd_vtk_optional GUISupportQt)
endif ()
find_package(VTK 9.1 REQUIRED COMPONENTS ${tfd_vtk_components}
  OPTIONAL_COMPONENTS ${tfd_vtk_optional})
if (TFD_DESIGNER)
  find_package(Qt5 5.12 COMPONENTS Widgets Test)
  find_package(Threads REQUIRED)
  if (NOT Qt5_FOUND OR NOT TARGET VTK::GUISupportQt)
    message(FATAL_ERROR "tfd-designer needs Qt 5 Widgets and Test (qtbase5-dev) and VTK's "
      "GUISupportQt (libvtk9-qt-dev): install them (Utilities/setup.sh does), or configure with "
      "-DTFD_DESIGNER=OFF to build without the app")
  endif ()
endif ()

add_subdirectory(Filters/Core)

vtk_module_find_modules(tfd_module_files "${CMAKE_CURRENT_SOURCE_DIR}/Filters"
  "${CMAKE_CURRENT_SOURCE_DIR}/Rendering")
vtk_module_scan(
  MODULE_FILES      ${tfd_module_files}
  PROVIDES_MODULES  tfd_modules
  WANT_BY_DEFAULT   ON
  ENABLE_TESTS      OFF)
vtk_module_build(
  MODULES               ${tfd_modules}
  INSTALL_EXPORT        TFD
  PACKAGE               TFD
  VERSION               "${PROJECT_VERSION}"
  SOVERSION             "${PROJECT_VERSION_MAJOR}"
  HEADERS_DESTINATION   "${CMAKE_INSTALL_INCLUDEDIR}/tfd"
  CMAKE_DESTINATION     "${CMAKE_INSTALL_LIBDIR}/cmake/TFD"
  HIERARCHY_DESTINATION "${CMAKE_INSTALL_LIBDIR}/vtk/hierarchy/TFD")

if (TFD_WRAP_PYTHON)
  set(TFD_PYTHON_DESTINATION
    "${CMAKE_INSTALL_LIBDIR}/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages"
    CACHE STRING "Where the Python package 'tfd' goes, relative to the prefix")
  vtk_module_wrap_python(
    MODULES             ${tfd_modules}
    TARGET              TFD::Python
    INSTALL_EXPORT      TFDPython
    PYTHON_PACKAGE      "tfd"
    MODULE_DESTINATION  "${TFD_PYTHON_DESTINATION}"
    CMAKE_DESTINATION   "${CMAKE_INSTALL_LIBDIR}/cmake/TFD"
    LIBRARY_DESTINATION "${CMAKE_INSTALL_LIBDIR}"
    BUILD_STATIC        OFF)
  # The package's __init__ gathers the wrapped modules under one name: `import tfd`.
  configure_file(Utilities/python/__init__.py
    "${CMAKE_BINARY_DIR}/${TFD_PYTHON_DESTINATION}/tfd/__init__.py" @ONLY)
  install(FILES "${CMAKE_BINARY_DIR}/${TFD_PYTHON_DESTINATION}/tfd/__init__.py"
    DESTINATION "${TFD_PYTHON_DESTINATION}/tfd")
endif ()

# The CMake package: find_package(TFD) gives TFD::Core and every TFD:: module.
include(CMakePackageConfigHelpers)
configure_package_config_file(Utilities/cmake/TFDConfig.cmake.in
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/TFD/TFDConfig.cmake"
  INSTALL_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/TFD")
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/TFD/TFDConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/TFD/TFDConfig.cmake"
  "${CMAKE_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/cmake/TFD/TFDConfigVersion.cmake"
  DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/TFD")

add_subdirectory(Applications/tfd)
if (TFD_DESIGNER)
  add_subdirectory(Applications/TensorDesigner)
endif ()

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
# The fuzz targets: replayed as tests in every build, libFuzzer programs with TFD_FUZZ.
if (BUILD_TESTING OR TFD_FUZZ)
  add_subdirectory(Testing/Fuzz)
endif ()
if (TFD_BUILD_BENCHMARKS)
  add_subdirectory(Testing/Benchmarks)
endif ()
