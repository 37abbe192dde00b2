# Installs the TFD build tree into a scratch prefix, then configures, builds and runs the
# consumer project against that prefix alone. Also checks that the installed Python package
# imports from that prefix.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")

function (run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif ()
  message("${what}: ok\n${out}")
endfunction ()

run("install" "${CMAKE_COMMAND}" --install "${TFD_BUILD_DIR}" --prefix "${prefix}")
run("configure consumer" "${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE_DIR}" -B "${WORK_DIR}/build"
  "-DCMAKE_PREFIX_PATH=${prefix}" "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
  "-DPython3_EXECUTABLE=${PYTHON_EXECUTABLE}" -DCMAKE_BUILD_TYPE=Release)
run("build consumer" "${CMAKE_COMMAND}" --build "${WORK_DIR}/build")
run("run consumer" "${WORK_DIR}/build/consumer")
# The installed tool runs from its prefix (relative RPATHs).
run("installed tfd" "${prefix}/bin/tfd" --version)

file(GLOB_RECURSE init "${prefix}/__init__.py")
list(FILTER init INCLUDE REGEX "/tfd/__init__.py$")
if (NOT EXPECT_PYTHON)
  message("python package: not built")
elseif (NOT init)
  message(FATAL_ERROR "the Python package tfd was not installed")
else ()
  get_filename_component(pkg "${init}" DIRECTORY)
  get_filename_component(site "${pkg}" DIRECTORY)
  run("installed python package" "${CMAKE_COMMAND}" -E env "PYTHONPATH=${site}"
    "${PYTHON_EXECUTABLE}" -c "import tfd; d = tfd.tfdDesign(); d.LoadDefault(); print(d.GetNumberOfElements())")
endif ()
