# The plugin's tests (label "paraview"), in the plugin's build (-DTFD_PARAVIEW=ON): pvpython and
# pvbatch with python3-paraview's modules on PYTHONPATH only for them (docs/paraview.md).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
find_program(TFD_PVBATCH pvbatch)
find_program(TFD_MPIEXEC mpiexec)
set(TFD_PVPYTHON "${TFD_PARAVIEW_PYTHON_ROOT}/usr/bin/pvpython")
# The standalone build's command line, which the topology script is compared with.
set(TFD_EXECUTABLE "${PROJECT_SOURCE_DIR}/build/bin/tfd" CACHE FILEPATH
  "the tfd command of the standalone build (for the paraview.topology tests)")
set(tfd_pv_env
  "PYTHONPATH=${TFD_PARAVIEW_PYTHONPATH}:${PROJECT_SOURCE_DIR}/Utilities/paraview"
  "TFD_PARAVIEW_PLUGIN=$<TARGET_FILE:TFD>"
  "TFD_PVPYTHON=${TFD_PVPYTHON}" "TFD_PVBATCH=${TFD_PVBATCH}" "TFD_MPIEXEC=${TFD_MPIEXEC}"
  "TFD_EXECUTABLE=${TFD_EXECUTABLE}"
  # mpiexec refuses root unless told (containers run as root).
  "OMPI_ALLOW_RUN_AS_ROOT=1" "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1" "OMPI_MCA_rmaps_base_oversubscribe=1")
set(tfd_pv_out "${CMAKE_CURRENT_BINARY_DIR}/Temporary")
set(here "${CMAKE_CURRENT_SOURCE_DIR}")

add_test(NAME paraview.every_filter
  COMMAND "${TFD_PVPYTHON}" "${here}/every_filter.py" "${PROJECT_SOURCE_DIR}/Data" "${tfd_pv_out}/every")
file(MAKE_DIRECTORY "${tfd_pv_out}")
find_program(TFD_PARAVIEW_GUI paraview)
if (TFD_PARAVIEW_GUI)
  add_test(NAME paraview.gui_screenshot
    COMMAND "${Python3_EXECUTABLE}" "${here}/gui_screenshot.py"
      "${PROJECT_SOURCE_DIR}/Testing/Data/Baselines/ParaViewDesign.png" "${tfd_pv_out}/gui")
endif ()

if (EXISTS "${TFD_EXECUTABLE}")
  foreach (design IN ITEMS default five-elements)
    add_test(NAME paraview.topology_${design}
      COMMAND "${Python3_EXECUTABLE}" "${here}/compare_topology.py"
        "${PROJECT_SOURCE_DIR}/Data/Designs/${design}.json" "${tfd_pv_out}/topology-${design}")
  endforeach ()
  add_test(NAME paraview.topology_default_2_ranks
    COMMAND "${Python3_EXECUTABLE}" "${here}/compare_topology.py"
      "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" "${tfd_pv_out}/topology-2" 2)
else ()
  message(STATUS "no ${TFD_EXECUTABLE} (build the standalone build first): the paraview.topology "
    "tests are left out")
endif ()
if (TFD_PVBATCH AND TFD_MPIEXEC)
  add_test(NAME paraview.distributed_serial
    COMMAND "${Python3_EXECUTABLE}" "${here}/distributed.py" serial "${tfd_pv_out}/distributed")
  set_tests_properties(paraview.distributed_serial PROPERTIES FIXTURES_SETUP tfd_pv_serial)
  foreach (ranks RANGE 1 4)
    add_test(NAME paraview.distributed_${ranks}
      COMMAND "${Python3_EXECUTABLE}" "${here}/distributed.py" ranks ${ranks} "${tfd_pv_out}/distributed")
    set_tests_properties(paraview.distributed_${ranks} PROPERTIES FIXTURES_REQUIRED tfd_pv_serial)
  endforeach ()
endif ()

get_property(tfd_pv_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${tfd_pv_tests} PROPERTIES LABELS "paraview" ENVIRONMENT "${tfd_pv_env}"
  TIMEOUT 600)
