# The ParaView plugin: the TFD modules of Filters/ and Rendering/ built again, against ParaView
# 5.11's own VTK (9.2, Debian's paraview-dev), with one server-manager XML per filter. Configured
# from the top level with -DTFD_PARAVIEW=ON in a build directory of its own (docs/paraview.md).
# python3-paraview unpacked in the build tree (Utilities/paraview/unpack-python.sh), unless it is
# installed: its wrapping hierarchy files are needed to build the plugin, its Python modules to run
# pvpython and pvbatch.
set(TFD_PARAVIEW_PYTHON_ROOT "${CMAKE_BINARY_DIR}/python3-paraview" CACHE PATH
  "where python3-paraview is unpacked")
if (NOT EXISTS "${TFD_PARAVIEW_PYTHON_ROOT}/usr/lib/python3/dist-packages/paraview/__init__.py")
  execute_process(
    COMMAND "${PROJECT_SOURCE_DIR}/Utilities/paraview/unpack-python.sh" "${TFD_PARAVIEW_PYTHON_ROOT}"
    RESULT_VARIABLE unpacked OUTPUT_QUIET)
  if (NOT unpacked EQUAL 0)
    message(FATAL_ERROR "could not unpack python3-paraview into ${TFD_PARAVIEW_PYTHON_ROOT}")
  endif ()
endif ()
set(TFD_PARAVIEW_PYTHONPATH "${TFD_PARAVIEW_PYTHON_ROOT}/usr/lib/python3/dist-packages")

# Debian's paraview-dev declares python3-paraview's files (pvpython, ParaView's Python modules) as
# imported targets, and CMake refuses a package whose files are missing. That package replaces
# python3-vtk9 and breaks the system VTK's Python, so it is only unpacked into the build tree for
# pvpython/pvbatch (Utilities/paraview/unpack-python.sh). The plugin links none of those targets:
# they are declared here first, pointing nowhere, and ParaView's definitions then stand aside.
find_path(TFD_PARAVIEW_CMAKE_DIR paraview-config.cmake
  PATH_SUFFIXES "lib/${CMAKE_LIBRARY_ARCHITECTURE}/cmake/paraview-5.11" lib/cmake/paraview-5.11
  DOC "where paraview-config.cmake is")
if (TFD_PARAVIEW_CMAKE_DIR)
  # The prefix the targets' paths are relative to: <prefix>/lib[/<arch>]/cmake/paraview-5.11.
  string(REGEX REPLACE "/lib(/[^/]+)?/cmake/paraview-5.11$" "" tfd_pv_prefix
    "${TFD_PARAVIEW_CMAKE_DIR}")
  file(GLOB tfd_pv_targets "${TFD_PARAVIEW_CMAKE_DIR}/*-targets.cmake"
    "${TFD_PARAVIEW_CMAKE_DIR}/vtk/*-targets.cmake")
  foreach (targets_file IN LISTS tfd_pv_targets)
    get_filename_component(config_glob "${targets_file}" NAME_WE)
    get_filename_component(dir "${targets_file}" DIRECTORY)
    file(GLOB config_files "${dir}/${config_glob}-*.cmake")
    set(missing FALSE)
    foreach (config_file IN LISTS config_files)
      file(STRINGS "${config_file}" checks REGEX "^list\\(APPEND _cmake_import_check_files_for_")
      foreach (check IN LISTS checks)
        string(REGEX MATCH "/(lib|bin)/[^\"]+" path "${check}")
        if (path AND NOT EXISTS "${tfd_pv_prefix}${path}")
          set(missing TRUE)
        endif ()
      endforeach ()
    endforeach ()
    if (missing)
      file(STRINGS "${targets_file}" expected REGEX "^foreach\\(_cmake_expected_target IN ITEMS ")
      string(REGEX REPLACE "^foreach\\(_cmake_expected_target IN ITEMS (.*)\\)$" "\\1" expected
        "${expected}")
      string(REPLACE " " ";" expected "${expected}")
      foreach (target IN LISTS expected)
        if (NOT TARGET "${target}")
          add_library("${target}" INTERFACE IMPORTED)
        endif ()
      endforeach ()
    endif ()
  endforeach ()
endif ()
find_package(ParaView 5.11 REQUIRED COMPONENTS RemotingCore RemotingServerManager RemotingApplication
  VTKExtensionsCore)
# ParaView's own VTK, with the modules TFD's modules use (their find-packages define X11, GLEW).
find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel CommonExecutionModel IOCore
  IOXMLParser RenderingCore RenderingOpenGL2 RenderingUI glew
  PATHS "${TFD_PARAVIEW_CMAKE_DIR}/vtk" NO_DEFAULT_PATH)
# The wrapping hierarchy of ParaView's VTK, from the unpacked package where it is not installed.
get_property(tfd_pv_imported DIRECTORY PROPERTY IMPORTED_TARGETS)
foreach (target IN LISTS tfd_pv_imported)
  get_property(hierarchy TARGET "${target}" PROPERTY INTERFACE_vtk_module_hierarchy)
  if (hierarchy AND NOT EXISTS "${hierarchy}")
    set_property(TARGET "${target}" PROPERTY INTERFACE_vtk_module_hierarchy
      "${TFD_PARAVIEW_PYTHON_ROOT}${hierarchy}")
  endif ()
endforeach ()
if (NOT PARAVIEW_USE_MPI)
  message(WARNING "this ParaView is built without MPI: the plugin's distributed tests are skipped")
endif ()

# Plugins go where ParaView's own go, under the build tree's lib/.
paraview_plugin_scan(
  PLUGIN_FILES      "${CMAKE_CURRENT_SOURCE_DIR}/Plugin/paraview.plugin"
  PROVIDES_PLUGINS  tfd_plugins
  ENABLE_BY_DEFAULT ON)
paraview_plugin_build(
  PLUGINS              ${tfd_plugins}
  RUNTIME_DESTINATION  "${CMAKE_INSTALL_BINDIR}"
  LIBRARY_DESTINATION  "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY_SUBDIRECTORY "paraview-${ParaView_VERSION_MAJOR}.${ParaView_VERSION_MINOR}/plugins"
  PLUGINS_FILE_NAME    "tfd.paraview.plugins.xml")

if (BUILD_TESTING)
  add_subdirectory("${PROJECT_SOURCE_DIR}/Testing/ParaView" "${PROJECT_BINARY_DIR}/Testing/ParaView")
endif ()
