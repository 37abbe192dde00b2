# tfd-designer (label "app"): its document and journal without a window; its window under X with
# OpenGL (also "render"); the command line, replay, recovery and bad input through the program.
set(CMAKE_AUTOMOC ON)
set(designer_env "QT_QPA_PLATFORM=xcb")

add_executable(tfdDesignerSessionTests TestSession.cxx)
target_link_libraries(tfdDesignerSessionTests PRIVATE tfdDesignerApp Qt5::Test)
target_compile_definitions(tfdDesignerSessionTests PRIVATE TFD_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME app.session COMMAND tfdDesignerSessionTests)
set_tests_properties(app.session PROPERTIES LABELS "app" ENVIRONMENT "QT_QPA_PLATFORM=minimal")

add_executable(tfdDesignerWindowTests TestDesignerWindow.cxx)
target_link_libraries(tfdDesignerWindowTests PRIVATE tfdDesignerApp Qt5::Test)
vtk_module_autoinit(TARGETS tfdDesignerWindowTests MODULES
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
add_test(NAME app.window COMMAND tfdDesignerWindowTests)
# Alone: it times the event loop, which other tests' processes on the same cores would disturb.
set_tests_properties(app.window PROPERTIES LABELS "app;render" ENVIRONMENT "${designer_env}"
  SKIP_RETURN_CODE 125 TIMEOUT 300 RUN_SERIAL ON)

# The surfaces mode: picking and dragging on a mesh, bad meshes, the field `tfd field` samples.
add_executable(tfdDesignerSurfaceTests TestSurfaceMode.cxx)
target_link_libraries(tfdDesignerSurfaceTests PRIVATE tfdDesignerApp Qt5::Test)
target_compile_definitions(tfdDesignerSurfaceTests PRIVATE
  "TFD_EXECUTABLE=\"$<TARGET_FILE:tfd>\"" "TFD_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")
vtk_module_autoinit(TARGETS tfdDesignerSurfaceTests MODULES
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
add_test(NAME app.surface COMMAND tfdDesignerSurfaceTests)
set_tests_properties(app.surface PROPERTIES LABELS "app;render" ENVIRONMENT "${designer_env}"
  SKIP_RETURN_CODE 125 TIMEOUT 300)

# The strokes mode: drawing, flipping, refusing (in the source tree, for Data/Images).
add_executable(tfdDesignerStrokesTests TestStrokesMode.cxx)
target_link_libraries(tfdDesignerStrokesTests PRIVATE tfdDesignerApp Qt5::Test)
vtk_module_autoinit(TARGETS tfdDesignerStrokesTests MODULES
  VTK::RenderingCore VTK::RenderingOpenGL2 VTK::RenderingFreeType VTK::InteractionStyle)
add_test(NAME app.strokes COMMAND tfdDesignerStrokesTests WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(app.strokes PROPERTIES LABELS "app;render" ENVIRONMENT "${designer_env}"
  SKIP_RETURN_CODE 125 TIMEOUT 300)

set(sessions "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Sessions")
set(out "${CMAKE_CURRENT_BINARY_DIR}/out")
file(MAKE_DIRECTORY "${out}")

# The command line: help, and bad input refused with a message, exit 1 and no file written.
function (tfd_designer_test name rc regex)
  cmake_parse_arguments(PARSE_ARGV 3 arg "" "" "ARGS;NO_FILES")
  add_test(NAME app.${name}
    COMMAND "${CMAKE_COMMAND}"
      "-DCOMMAND=$<TARGET_FILE:tfd-designer>;--session-dir;${out}/sessions-${name};${arg_ARGS}"
      "-DEXPECT_RC=${rc}" "-DEXPECT_OUTPUT=${regex}" "-DEXPECT_NO_FILES=${arg_NO_FILES}"
      -P "${PROJECT_SOURCE_DIR}/Testing/Cli/RunCli.cmake"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(app.${name} PROPERTIES LABELS "app;render" ENVIRONMENT "${designer_env}")
endfunction ()
tfd_designer_test(help 0 "usage: tfd-designer.*--replay SESSION.*--recover" ARGS --help)
tfd_designer_test(unknown_option 2 "unknown option '--frobnicate'" ARGS --frobnicate)
file(WRITE "${out}/unknown-action.json"
  [[{"format": "tfd-session", "version": 1, "actions": [{"action": "add", "element": {"type": "wedge"}}, {"action": "explode"}]}]])
tfd_designer_test(unknown_action 1 "unknown-action.json: actions\\[1\\]: unknown action 'explode'"
  ARGS --replay "${out}/unknown-action.json" --save "${out}/bad1.json" --quit
  NO_FILES "${out}/bad1.json")
file(WRITE "${out}/out-of-range.json"
  [[{"format": "tfd-session", "version": 1, "actions": [{"action": "open", "design": "Data/Designs/default.json"}, {"action": "remove", "element": 5}]}]])
tfd_designer_test(index_out_of_range 1
  "actions\\[1\\]: element: index 5 is out of range \\(the design has 5 elements\\)"
  ARGS --replay "${out}/out-of-range.json" --save "${out}/bad2.json" --quit
  NO_FILES "${out}/bad2.json")
tfd_designer_test(broken_design 1 "malformed.json: design: malformed JSON"
  ARGS "${PROJECT_SOURCE_DIR}/Testing/Data/Designs/malformed.json" --save "${out}/bad3.json" --quit
  NO_FILES "${out}/bad3.json")
file(WRITE "${out}/notes.txt" "not a design\n")
tfd_designer_test(neither_design_nor_image 1
  "notes.txt: not a design file \\(.json\\), a mesh \\(.off.* or an image \\(PNG, JPEG"
  ARGS "${out}/notes.txt" --save "${out}/bad4.json" --quit NO_FILES "${out}/bad4.json")
tfd_designer_test(unreadable_image 1 "picture.png"
  ARGS "${out}/picture.png" --save "${out}/bad5.json" --quit NO_FILES "${out}/bad5.json")
file(WRITE "${out}/not-a-session.json" [[{"format": "tfd-design", "version": 1, "elements": []}]])
tfd_designer_test(not_a_session 1 "not-a-session.json: format: expected \"tfd-session\""
  ARGS --replay "${out}/not-a-session.json" --quit)

# Replaying a journal gives the file that tfd's Python package makes of the same actions.
if (TFD_WRAP_PYTHON AND NOT TFD_SANITIZE)
  add_test(NAME app.replay_matches_tfd
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/replay_with_tfd.py" compare
      --designer "$<TARGET_FILE:tfd-designer>" --work "${out}/replay"
      --expect "${PROJECT_SOURCE_DIR}/Data/Designs/fig10.json"
      --baseline "${CMAKE_CURRENT_SOURCE_DIR}/../Data/Baselines/DesignerFig10.png"
      "${sessions}/fig10-by-hand.json" "${sessions}/every-kind.json"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(app.replay_matches_tfd PROPERTIES LABELS "app;render;python"
    ENVIRONMENT "${designer_env};PYTHONPATH=${CMAKE_BINARY_DIR}/${TFD_PYTHON_DESTINATION}")
endif ()

# A surface journal: the same file as tfd's Python package makes of it.
if (TFD_WRAP_PYTHON AND NOT TFD_SANITIZE)
  add_test(NAME app.replay_surface_matches_tfd
    COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/replay_with_tfd.py" compare
      --designer "$<TARGET_FILE:tfd-designer>" --work "${out}/replay-surface"
      "${sessions}/sphere-by-hand.json"
    WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
  set_tests_properties(app.replay_surface_matches_tfd PROPERTIES LABELS "app;render;python"
    ENVIRONMENT "${designer_env};PYTHONPATH=${CMAKE_BINARY_DIR}/${TFD_PYTHON_DESTINATION}")
endif ()

# A strokes journal saves the strokes file it builds (Data/Images/shapes.json) and the field that
# tfd strokes writes of it, byte for byte.
add_test(NAME app.strokes_match_tfd
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/strokes_match_tfd.py"
    --designer "$<TARGET_FILE:tfd-designer>" --tfd "$<TARGET_FILE:tfd>"
    --journal "${sessions}/shapes-strokes.json" --image Data/Images/shapes.png
    --strokes Data/Images/shapes.json --tau 150 --gamma 3 --work "${out}/strokes"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(app.strokes_match_tfd PROPERTIES LABELS "app;render"
  ENVIRONMENT "${designer_env}")

# Killed mid-session, recovered at the next start to the last completed action.
add_test(NAME app.recover_after_kill
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/recover_after_kill.py"
    --designer "$<TARGET_FILE:tfd-designer>" --journal "${sessions}/fig10-by-hand.json"
    --work "${out}/recover"
  WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
set_tests_properties(app.recover_after_kill PROPERTIES LABELS "app;render"
  ENVIRONMENT "${designer_env}" TIMEOUT 300)
