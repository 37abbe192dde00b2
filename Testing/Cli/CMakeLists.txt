# The tfd command line as a user meets it: help, the two jobs, and bad input.
set(out "${CMAKE_CURRENT_BINARY_DIR}/out")
file(MAKE_DIRECTORY "${out}")
set(data "${PROJECT_SOURCE_DIR}/Testing/Data")

# tfd_cli_test(NAME RC REGEX [RENDER] [NO_DISPLAY] ARGS... [FILES ...] [NO_FILES ...]): RENDER
# marks tests that open an OpenGL window (label "render"); NO_DISPLAY runs without DISPLAY.
function (tfd_cli_test name rc regex)
  cmake_parse_arguments(PARSE_ARGV 3 arg "RENDER;NO_DISPLAY" "" "ARGS;FILES;NO_FILES")
  set(launcher "")
  if (arg_NO_DISPLAY)
    set(launcher "${CMAKE_COMMAND};-E;env;--unset=DISPLAY;")
  endif ()
  add_test(NAME cli.${name}
    COMMAND "${CMAKE_COMMAND}"
      "-DCOMMAND=${launcher}$<TARGET_FILE:tfd>;${arg_ARGS}"
      "-DEXPECT_RC=${rc}"
      "-DEXPECT_OUTPUT=${regex}"
      "-DEXPECT_FILES=${arg_FILES}"
      "-DEXPECT_NO_FILES=${arg_NO_FILES}"
      -P "${CMAKE_CURRENT_SOURCE_DIR}/RunCli.cmake")
  set(labels "cli")
  if (arg_RENDER)
    list(APPEND labels "render")
  endif ()
  set_tests_properties(cli.${name} PROPERTIES LABELS "${labels}")
endfunction ()

tfd_cli_test(help 0 "commands:.*demo.*field" ARGS --help)
tfd_cli_test(no_arguments 2 "usage: tfd <command>")
tfd_cli_test(unknown_command 2 "unknown command 'frobnicate'" ARGS frobnicate)
tfd_cli_test(version 0 "tfd [0-9]+\\.[0-9]+" ARGS --version)
tfd_cli_test(demo_help 0 "--output DIR.*--no-picture" ARGS demo --help)
tfd_cli_test(field_help 0 "--resolution NX NY.*--mesh" ARGS field --help)

tfd_cli_test(demo 0 "total index \\+1.*400 x 300 points.*degenerate  6: 2 center, 3 trisector, 1 wedge \\(index sum \\+1\\)" RENDER
  ARGS demo -o "${out}/demo"
  FILES "${out}/demo/field.vti|${out}/demo/field.png|${out}/demo/design.json|${out}/demo/degenerate_points.vtp|${out}/demo/separatrices.vtp")
tfd_cli_test(field 0 "64 x 48 points"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" -o "${out}/field.vti"
    --resolution 64 48
  FILES "${out}/field.vti")
set_tests_properties(cli.field PROPERTIES FIXTURES_SETUP field_vti)
tfd_cli_test(field_on_mesh 0 "mesh +[0-9]+ points"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" --mesh "${data}/Meshes/disk.vtp"
    -o "${out}/mesh_field.vtp"
  FILES "${out}/mesh_field.vtp")

# Bad input: a clear message, a non-zero exit, and no file written.
tfd_cli_test(missing_design 1 "cannot open .*missing.json"
  ARGS field "${data}/missing.json" -o "${out}/bad1.vti" NO_FILES "${out}/bad1.vti")
tfd_cli_test(malformed_design 1 "malformed JSON"
  ARGS field "${data}/Designs/malformed.json" -o "${out}/bad2.vti" NO_FILES "${out}/bad2.vti")
tfd_cli_test(unknown_key 1 "elements\\[1\\]\\.rotaton: unknown key for a trisector element"
  ARGS field "${data}/Designs/unknown_key.json" -o "${out}/bad3.vti" NO_FILES "${out}/bad3.vti")
tfd_cli_test(singular_matrix 1 "elements\\[0\\]: matrix must have full rank"
  ARGS field "${data}/Designs/singular_matrix.json" -o "${out}/bad4.vti" NO_FILES "${out}/bad4.vti")
tfd_cli_test(combine_typo 1 "combine: unknown combination 'exakt' \\(expected \"sum\" or \"exact\"\\)"
  ARGS field "${data}/Designs/combine_typo.json" -o "${out}/bad_combine.vti"
    NO_FILES "${out}/bad_combine.vti")
# Five elements combined exact: each of the four singular ones is a point at its centre.
tfd_cli_test(field_exact 0 "combined exact"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/five-elements.json" -o "${out}/five.vti"
  FILES "${out}/five.vti")
set_tests_properties(cli.field_exact PROPERTIES FIXTURES_SETUP five_vti)
tfd_cli_test(topology_exact 0 "degenerate  6: 1 node, 1 saddle, 2 trisector, 2 wedge \\(index sum 0\\).*designed    4 at their elements' centres, 2 induced"
  ARGS topology "${out}/five.vti")
tfd_cli_test(topology_exact_json 0 "\"type\": \"saddle\",[^}]*\"element\": 1"
  ARGS topology "${out}/five.vti" --json)
set_tests_properties(cli.topology_exact cli.topology_exact_json PROPERTIES FIXTURES_REQUIRED five_vti)
# One element of every singular kind, exact: all eight are points at their centres.
tfd_cli_test(field_every_element 0 "combined exact"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/every-element.json" -o "${out}/every.vti"
  FILES "${out}/every.vti")
set_tests_properties(cli.field_every_element PROPERTIES FIXTURES_SETUP every_vti)
tfd_cli_test(topology_every_element 0 "1 center, 1 focus, 1 higher-negative, 1 higher-positive, 1 node, 1 saddle.*designed    8 at their elements' centres"
  ARGS topology "${out}/every.vti")
set_tests_properties(cli.topology_every_element PROPERTIES FIXTURES_REQUIRED every_vti)
tfd_cli_test(absurd_resolution 2 "--resolution: expected an integer from 2 to 8192"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" -o "${out}/bad5.vti"
    --resolution 100000 10 NO_FILES "${out}/bad5.vti")
tfd_cli_test(non_triangle_mesh 1 "only triangles are supported"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" --mesh "${data}/Meshes/quads.vtp"
    -o "${out}/bad6.vtp" NO_FILES "${out}/bad6.vtp")
tfd_cli_test(unreadable_mesh 1 "cannot read mesh|has no points"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json"
    --mesh "${data}/Designs/malformed.json.vtp" -o "${out}/bad7.vtp" NO_FILES "${out}/bad7.vtp")
tfd_cli_test(wrong_extension 1 "name it \\*.vtp"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" --mesh "${data}/Meshes/disk.vtp"
    -o "${out}/bad8.vti" NO_FILES "${out}/bad8.vti")
tfd_cli_test(missing_output 2 "missing -o FIELD"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json")
tfd_cli_test(unwritable_output 1 "cannot create a file in"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" -o "${out}/no/such/dir/f.vti")
tfd_cli_test(bad_option 2 "unknown option --colour" ARGS demo --colour red)
tfd_cli_test(option_needs_value 2 "--resolution needs 2 values"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" -o x.vti --resolution 5)
tfd_cli_test(demo_without_display 1 "no X display.*xvfb-run" NO_DISPLAY
  ARGS demo -o "${out}/nodisplay" NO_FILES "${out}/nodisplay")
tfd_cli_test(demo_no_picture 0 "wrote .*nopicture: design.json, field.vti" NO_DISPLAY
  ARGS demo --no-picture -o "${out}/nopicture" FILES "${out}/nopicture/field.vti")
tfd_cli_test(empty_mesh 1 "cannot read mesh .*empty.vtp|has no points"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" --mesh "${data}/Meshes/empty.vtp"
    -o "${out}/bad9.vtp" NO_FILES "${out}/bad9.vtp")
tfd_cli_test(nan_mesh 1 "NaN or infinite coordinate"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" --mesh "${data}/Meshes/nan_point.vtp"
    -o "${out}/bad10.vtp" NO_FILES "${out}/bad10.vtp")

# tfd topology on the field cli.field writes.
tfd_cli_test(topology_json 0 "\"degenerate_points\": \\[.*\"type\": \"center\".*\"separatrices\": [1-9][0-9]*"
  ARGS topology "${out}/field.vti" --json --separatrices "${out}/seps_json.vtp")
# Without --separatrices none are traced: null in the JSON.
tfd_cli_test(topology_json_no_separatrices 0 "\"separatrices\": null"
  ARGS topology "${out}/field.vti" --json)
tfd_cli_test(topology_files 0 "degenerate  [0-9]+: .*separatrices [0-9]+"
  ARGS topology "${out}/field.vti" --no-cluster -o "${out}/points.vtp" --separatrices "${out}/seps.vtp"
  FILES "${out}/points.vtp|${out}/seps.vtp")
set_tests_properties(cli.topology_json cli.topology_files cli.topology_json_no_separatrices
  PROPERTIES FIXTURES_REQUIRED field_vti)
tfd_cli_test(topology_help 0 "--no-cluster.*--json" ARGS topology --help)
tfd_cli_test(topology_no_tensors 1 "no point tensors"
  ARGS topology "${data}/Meshes/disk.vtp" -o "${out}/bad11.vtp" NO_FILES "${out}/bad11.vtp")
# A file VTK 9.1's reader would crash on (two cell arrays of one name, found by the fuzzer).
tfd_cli_test(topology_repeated_array_name 1 "CellData names two arrays Coefficients"
  ARGS topology "${PROJECT_SOURCE_DIR}/Testing/Fuzz/regressions/FieldFile/vtk_repeated_cell_array_name.vtp")
# One whose NumberOfComponents overflows: VTK 9.1's reader loops on it.
tfd_cli_test(topology_overflowing_components 1 "NumberOfComponents .* is not an integer from 1 to 1024"
  ARGS topology "${PROJECT_SOURCE_DIR}/Testing/Fuzz/regressions/FieldFile/vtk_overflowing_component_count.vtp")
tfd_cli_test(topology_missing_field 1 "cannot open field"
  ARGS topology "${data}/missing.vti")
tfd_cli_test(topology_unknown_format 1 "unknown format \\(expected .vti or .vtp\\)"
  ARGS topology "${PROJECT_SOURCE_DIR}/Data/Designs/default.json")
tfd_cli_test(topology_unreadable 1 "cannot read field|has no points"
  ARGS topology "${data}/Designs/malformed.json.vtp")

# tfd edit on the same field: smoothing the square between the centers removes the trisector-wedge
# pair the basis sum made there, and nothing else.
tfd_cli_test(edit_smooth 0 "smoothed inside"
  ARGS edit "${out}/field.vti" --smooth "${data}/Regions/center_square.json" -o "${out}/smoothed.vti"
  FILES "${out}/smoothed.vti")
set_tests_properties(cli.edit_smooth PROPERTIES FIXTURES_REQUIRED field_vti FIXTURES_SETUP smoothed_vti)
tfd_cli_test(edit_smooth_topology 0 "degenerate  4: 2 center, 2 trisector \\(index sum \\+1\\)"
  ARGS topology "${out}/smoothed.vti")
set_tests_properties(cli.edit_smooth_topology PROPERTIES FIXTURES_REQUIRED smoothed_vti)
tfd_cli_test(edit_rotate 0 "rotated by 90 degrees"
  ARGS edit "${out}/field.vti" --rotate 90 -o "${out}/rotated.vti" FILES "${out}/rotated.vti")
set_tests_properties(cli.edit_rotate PROPERTIES FIXTURES_REQUIRED field_vti FIXTURES_SETUP rotated_vti)
tfd_cli_test(edit_rotate_topology 0 "degenerate  6: 2 node, 3 trisector, 1 wedge"
  ARGS topology "${out}/rotated.vti")
set_tests_properties(cli.edit_rotate_topology PROPERTIES FIXTURES_REQUIRED rotated_vti)
tfd_cli_test(edit_help 0 "--rotate DEG.*--smooth POLY.json" ARGS edit --help)
tfd_cli_test(edit_no_action 2 "exactly one of --rotate, --reflect, --smooth"
  ARGS edit "${out}/field.vti" -o "${out}/bad12.vti")
tfd_cli_test(edit_bad_polygon 1 "two_points.json: polygon: expected an array of at least 3"
  ARGS edit "${out}/field.vti" --smooth "${data}/Regions/two_points.json" -o "${out}/bad13.vti"
  NO_FILES "${out}/bad13.vti")
tfd_cli_test(edit_bad_angle 2 "--rotate: expected a finite number"
  ARGS edit "${out}/field.vti" --rotate nan -o "${out}/bad14.vti" NO_FILES "${out}/bad14.vti")
set_tests_properties(cli.edit_bad_polygon PROPERTIES FIXTURES_REQUIRED field_vti)

# Paper 1's Fig. 10 kind of sequence on the default design: cancel the trisector-wedge pair the
# basis sum made between the centers (ids 2 and 3 at this resolution), then move a trisector.
tfd_cli_test(fig10_field 0 "160 x 120 points"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" -o "${out}/fig10.vti"
    --resolution 160 120 FILES "${out}/fig10.vti")
set_tests_properties(cli.fig10_field PROPERTIES FIXTURES_SETUP fig10)
tfd_cli_test(fig10_points 0 "\"id\": 2,[^}]*\"type\": \"wedge\".*\"id\": 3,[^}]*\"type\": \"trisector\""
  ARGS topology "${out}/fig10.vti" --json)
tfd_cli_test(fig10_cancel 0 "cancelled degenerate points 2 and 3"
  ARGS edit "${out}/fig10.vti" --cancel 2 3 -o "${out}/fig10_cancelled.vti"
  FILES "${out}/fig10_cancelled.vti")
set_tests_properties(cli.fig10_points cli.fig10_cancel PROPERTIES FIXTURES_REQUIRED fig10)

# Paper 1's Fig. 10 as a design file: its four edits replay after the elements, leaving the two
# centers and the four trisectors the basis sum adds (docs/editing.md).
tfd_cli_test(fig10_design 0 "elements    6: 2 center, 2 trisector, 2 wedge"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/fig10.json" -o "${out}/fig10_design.vti"
  FILES "${out}/fig10_design.vti")
set_tests_properties(cli.fig10_design PROPERTIES FIXTURES_SETUP fig10_design)
tfd_cli_test(fig10_design_points 0 "degenerate  6: 2 center, 4 trisector \\(index sum 0\\)"
  ARGS topology "${out}/fig10_design.vti")
set_tests_properties(cli.fig10_design_points PROPERTIES FIXTURES_REQUIRED fig10_design)
set_tests_properties(cli.fig10_cancel PROPERTIES FIXTURES_SETUP fig10_cancelled)
tfd_cli_test(fig10_cancelled 0 "degenerate  4: 2 center, 2 trisector \\(index sum \\+1\\)"
  ARGS topology "${out}/fig10_cancelled.vti")
tfd_cli_test(fig10_move 0 "moved degenerate point 3 to \\(0.0, 0.5\\)"
  ARGS edit "${out}/fig10_cancelled.vti" --move 3 0.0 0.5 -o "${out}/fig10_moved.vti"
  FILES "${out}/fig10_moved.vti")
tfd_cli_test(fig10_same_sign 1 "cannot cancel points 1 and 2: .*do not cancel: their indices sum to 2"
  ARGS edit "${out}/fig10_cancelled.vti" --cancel 1 2 -o "${out}/bad15.vti"
  NO_FILES "${out}/bad15.vti")
tfd_cli_test(fig10_negative_radius 1 "error: cannot edit the field: the radius must be a finite number, 0 or more, not -0.1"
  ARGS edit "${out}/fig10_cancelled.vti" --move 3 0.0 0.5 --radius -0.1 -o "${out}/bad16.vti"
  NO_FILES "${out}/bad16.vti")
set_tests_properties(cli.fig10_negative_radius PROPERTIES FIXTURES_REQUIRED fig10_cancelled)
set_tests_properties(cli.fig10_cancelled cli.fig10_move cli.fig10_same_sign PROPERTIES
  FIXTURES_REQUIRED fig10_cancelled)
set_tests_properties(cli.fig10_move PROPERTIES FIXTURES_SETUP fig10_moved)
tfd_cli_test(fig10_moved 0 "\"type\": \"trisector\",[^}]*\"x\": -?0\\.0[0-9]*[^}]*\"y\": 0\\.5[0-9]*"
  ARGS topology "${out}/fig10_moved.vti" --json)
set_tests_properties(cli.fig10_moved PROPERTIES FIXTURES_REQUIRED fig10_moved)

# tfd strokes: the design from strokes over an image, and its bad input.
set(images "${PROJECT_SOURCE_DIR}/Data/Images")
set(strokes_data "${data}/StrokeFields")
tfd_cli_test(strokes_help 0 "--tau T.*--splines S.vtp.*--regions R.vti.*--render OUT.png"
  ARGS strokes --help)
tfd_cli_test(strokes 0 "256 x 192 pixels.*strokes +2.*regions +2.*1 separatrix"
  ARGS strokes "${images}/shapes.png" "${images}/shapes.json" -o "${out}/strokes.vti"
    --splines "${out}/strokes_splines.vtp" --regions "${out}/strokes_regions.vti"
  FILES "${out}/strokes.vti|${out}/strokes_splines.vtp|${out}/strokes_regions.vti")
tfd_cli_test(strokes_render 0 "wrote .*strokes.png" RENDER
  ARGS strokes "${images}/touching.png" "${images}/touching.json" -o "${out}/touching.vti"
    --render "${out}/strokes.png"
  FILES "${out}/touching.vti|${out}/strokes.png")
tfd_cli_test(strokes_missing_image 1 "cannot open image .*missing.png"
  ARGS strokes "${strokes_data}/missing.png" "${images}/shapes.json" -o "${out}/sbad1.vti"
  NO_FILES "${out}/sbad1.vti")
tfd_cli_test(strokes_unreadable_image 1 "cannot read image .*truncated.png: not an image file, or truncated"
  ARGS strokes "${strokes_data}/truncated.png" "${images}/shapes.json" -o "${out}/sbad2.vti"
  NO_FILES "${out}/sbad2.vti")
tfd_cli_test(strokes_not_an_image 1 "cannot read image .*shapes.json"
  ARGS strokes "${images}/shapes.json" "${images}/shapes.json" -o "${out}/sbad3.vti"
  NO_FILES "${out}/sbad3.vti")
tfd_cli_test(strokes_bad_color_scale 2 "--color-scale must be a fraction from 0 to 1"
  ARGS strokes "${images}/shapes.png" "${images}/shapes.json" -o "${out}/sbad_scale.vti"
    --color-scale 2 NO_FILES "${out}/sbad_scale.vti")
# tfd edge-field: TIEF and VIEF of an image, and its bad input.
tfd_cli_test(edge_field_help 0 "--vector.*--scale F.*--confidence C.*--contrast C"
  ARGS edge-field --help)
tfd_cli_test(edge_field 0 "held +[0-9]+ pixels.*degenerate +[0-9]+:"
  ARGS edge-field "${images}/shapes.png" -o "${out}/edges.vti" FILES "${out}/edges.vti")
tfd_cli_test(edge_field_vector 0 "held +[0-9]+ pixels"
  ARGS edge-field "${images}/shapes.png" -o "${out}/edges_vief.vti" --vector --scale 0
  FILES "${out}/edges_vief.vti")
tfd_cli_test(edge_field_bad_confidence 2 "--confidence must be a number from 0 to 1"
  ARGS edge-field "${images}/shapes.png" -o "${out}/ebad1.vti" --confidence -1
  NO_FILES "${out}/ebad1.vti")
tfd_cli_test(edge_field_missing_image 1 "cannot open image .*missing.png"
  ARGS edge-field "${strokes_data}/missing.png" -o "${out}/ebad2.vti" NO_FILES "${out}/ebad2.vti")
tfd_cli_test(strokes_tau_zero 2 "--tau must be a number > 0"
  ARGS strokes "${images}/shapes.png" "${images}/shapes.json" -o "${out}/sbad4.vti" --tau 0
  NO_FILES "${out}/sbad4.vti")
tfd_cli_test(strokes_tau_negative 2 "--tau must be a number > 0"
  ARGS strokes "${images}/shapes.png" "${images}/shapes.json" -o "${out}/sbad5.vti" --tau -3
  NO_FILES "${out}/sbad5.vti")
tfd_cli_test(strokes_empty 1 "empty.json: strokes: expected at least one entry"
  ARGS strokes "${images}/shapes.png" "${strokes_data}/empty.json" -o "${out}/sbad6.vti"
  NO_FILES "${out}/sbad6.vti")
tfd_cli_test(strokes_outside 1 "stroke 0, point 1 .* lies outside the 256 x 192 image"
  ARGS strokes "${images}/shapes.png" "${strokes_data}/outside.json" -o "${out}/sbad7.vti"
  NO_FILES "${out}/sbad7.vti")
tfd_cli_test(strokes_missing_output 2 "missing -o FIELD.vti"
  ARGS strokes "${images}/shapes.png" "${images}/shapes.json")
tfd_cli_test(strokes_render_without_display 1 "no X display" NO_DISPLAY
  ARGS strokes "${images}/shapes.png" "${images}/shapes.json" -o "${out}/sbad8.vti"
    --render "${out}/sbad8.png" NO_FILES "${out}/sbad8.vti")

# tfd paint: paintings along each kind of field, the same bytes for a seed, and bad input.
set(paint_data "${data}/Painterly")
tfd_cli_test(paint_help 0 "--field F.vti.*--edge-field.*--layers N.*--seed S.*--no-emboss.*--strokes-out P.vtp"
  ARGS paint --help)
tfd_cli_test(paint_edge_field 0 "256 x 192 pixels.*image's edge field.*layer 1 +[1-9][0-9]* strokes of radius 4.1.*layer 3 +[0-9]+ strokes of radius 2.0"
  ARGS paint "${images}/shapes.png" --edge-field -o "${out}/paint_edges.png"
    --strokes-out "${out}/paint_edges.vtp"
  FILES "${out}/paint_edges.png|${out}/paint_edges.vtp")
tfd_cli_test(paint_strokes 0 "strokes .*shapes.json \\(2 regions; the background takes layer 1 only\\)"
  ARGS paint "${images}/shapes.png" --strokes "${images}/shapes.json" -o "${out}/paint_strokes.png"
    --layers 2 --traced
  FILES "${out}/paint_strokes.png")
tfd_cli_test(paint_design 0 "design .*default.json, sampled on the image's grid.*flat"
  ARGS paint "${images}/shapes.png" --design "${PROJECT_SOURCE_DIR}/Data/Designs/default.json"
    -o "${out}/paint_design.png" --no-emboss
  FILES "${out}/paint_design.png")
tfd_cli_test(paint_field 0 "field .*strokes.vti"
  ARGS paint "${images}/shapes.png" --field "${out}/strokes.vti" -o "${out}/paint_field.png"
  FILES "${out}/paint_field.png")
set_tests_properties(cli.strokes PROPERTIES FIXTURES_SETUP strokes_vti)
set_tests_properties(cli.paint_field PROPERTIES FIXTURES_REQUIRED strokes_vti)
# The same seed twice gives the same file (cli.paint_edge_field wrote the first).
tfd_cli_test(paint_again 0 "seed 1"
  ARGS paint "${images}/shapes.png" --edge-field -o "${out}/paint_edges_again.png" --seed 1
  FILES "${out}/paint_edges_again.png")
set_tests_properties(cli.paint_edge_field PROPERTIES FIXTURES_SETUP paint_edges)
set_tests_properties(cli.paint_again PROPERTIES FIXTURES_SETUP paint_edges_again
  FIXTURES_REQUIRED paint_edges)
add_test(NAME cli.paint_same_seed_same_bytes
  COMMAND "${CMAKE_COMMAND}" -E compare_files "${out}/paint_edges.png" "${out}/paint_edges_again.png")
set_tests_properties(cli.paint_same_seed_same_bytes PROPERTIES LABELS "cli"
  FIXTURES_REQUIRED "paint_edges;paint_edges_again")
tfd_cli_test(paint_no_field 2 "give exactly one of --field, --design, --strokes and --edge-field"
  ARGS paint "${images}/shapes.png" -o "${out}/pbad1.png" NO_FILES "${out}/pbad1.png")
tfd_cli_test(paint_two_fields 2 "give exactly one of"
  ARGS paint "${images}/shapes.png" --edge-field --strokes "${images}/shapes.json"
    -o "${out}/pbad2.png" NO_FILES "${out}/pbad2.png")
tfd_cli_test(paint_zero_layers 2 "--layers: expected an integer from 1 to 8, got '0'"
  ARGS paint "${images}/shapes.png" --edge-field --layers 0 -o "${out}/pbad3.png"
  NO_FILES "${out}/pbad3.png")
tfd_cli_test(paint_other_grid 1 "the tensor field is on a 64 x 48 x 1 grid; the image is 256 x 192 pixels"
  ARGS paint "${images}/shapes.png" --field "${out}/field.vti" -o "${out}/pbad4.png"
  NO_FILES "${out}/pbad4.png")
set_tests_properties(cli.paint_other_grid PROPERTIES FIXTURES_REQUIRED field_vti)
tfd_cli_test(paint_nan_field 1 "NaN or infinite value \\(tuple 37\\)"
  ARGS paint "${paint_data}/tiny.png" --field "${paint_data}/nan_16x12.vti" -o "${out}/pbad5.png"
  NO_FILES "${out}/pbad5.png")
tfd_cli_test(paint_mesh_field 1 "is not an image field \\(.vti\\)"
  ARGS paint "${images}/shapes.png" --field "${out}/mesh_field.vtp" -o "${out}/pbad6.png"
  NO_FILES "${out}/pbad6.png")
set_tests_properties(cli.paint_mesh_field PROPERTIES FIXTURES_REQUIRED mesh_field_vtp)
tfd_cli_test(paint_missing_image 1 "cannot open image .*missing.png"
  ARGS paint "${strokes_data}/missing.png" --edge-field -o "${out}/pbad7.png"
  NO_FILES "${out}/pbad7.png")
tfd_cli_test(paint_not_png 2 "name it \\*.png"
  ARGS paint "${images}/shapes.png" --edge-field -o "${out}/pbad8.jpg" NO_FILES "${out}/pbad8.jpg")
tfd_cli_test(paint_unwritable 1 "cannot create a file in"
  ARGS paint "${paint_data}/tiny.png" --edge-field -o "${out}/no/such/dir/p.png")

# tfd render: IBFV pictures.
tfd_cli_test(render_help 0 "--size W H.*--cpu.*--frames N" ARGS render --help)
tfd_cli_test(render_design 0 "degenerate  6: 2 center, 4 trisector.*texture +GPU, frame 3" RENDER
  ARGS render "${PROJECT_SOURCE_DIR}/Data/Designs/fig10.json" -o "${out}/render.png"
    --size 600 450 --frames 3
  FILES "${out}/render.png")
tfd_cli_test(render_design_cpu 0 "degenerate  6: 2 center, 4 trisector.*texture +CPU, frame 3" RENDER
  ARGS render "${PROJECT_SOURCE_DIR}/Data/Designs/fig10.json" -o "${out}/render_cpu.png" --cpu
    --size 600 450 --frames 3
  FILES "${out}/render_cpu.png")
tfd_cli_test(render_field_headless 0 "texture +CPU, frame 0, minor field" NO_DISPLAY
  ARGS render "${out}/field.vti" -o "${out}/render_plain.png" --cpu --no-overlays --minor
    --size 200 150
  FILES "${out}/render_plain.png")
set_tests_properties(cli.render_field_headless PROPERTIES FIXTURES_REQUIRED field_vti)
tfd_cli_test(render_on_mesh 0 "texture +CPU" NO_DISPLAY
  ARGS render "${out}/mesh_field.vtp" -o "${out}/render_mesh.png" --cpu --no-overlays --grey
  FILES "${out}/render_mesh.png")
tfd_cli_test(render_on_mesh_gpu 0 "texture +GPU" RENDER
  ARGS render "${out}/mesh_field.vtp" -o "${out}/render_mesh_gpu.png" --no-overlays
  FILES "${out}/render_mesh_gpu.png")
set_tests_properties(cli.render_on_mesh_gpu PROPERTIES FIXTURES_REQUIRED mesh_field_vtp)
set_tests_properties(cli.field_on_mesh PROPERTIES FIXTURES_SETUP mesh_field_vtp)
set_tests_properties(cli.render_on_mesh PROPERTIES FIXTURES_REQUIRED mesh_field_vtp)
tfd_cli_test(render_without_tensors 1 "IBFV picture: the input has no point tensors" NO_DISPLAY
  ARGS render "${data}/Meshes/disk.vtp" -o "${out}/bad_render1.png" --cpu --no-overlays
  NO_FILES "${out}/bad_render1.png")
tfd_cli_test(render_missing_output 2 "missing -o OUT.png"
  ARGS render "${PROJECT_SOURCE_DIR}/Data/Designs/fig10.json" --cpu)
tfd_cli_test(render_bad_frames 2 "--frames: expected an integer from 0 to 100000"
  ARGS render "${PROJECT_SOURCE_DIR}/Data/Designs/fig10.json" -o "${out}/bad_render2.png" --cpu
    --frames -4 NO_FILES "${out}/bad_render2.png")
tfd_cli_test(render_without_display 1 "no X display.*xvfb-run" NO_DISPLAY
  ARGS render "${PROJECT_SOURCE_DIR}/Data/Designs/fig10.json" -o "${out}/bad_render3.png"
  NO_FILES "${out}/bad_render3.png")
tfd_cli_test(render_gpu_without_tensors 1 "no point tensors" RENDER
  ARGS render "${data}/Meshes/disk.vtp" -o "${out}/bad_render4.png" --no-overlays
  NO_FILES "${out}/bad_render4.png")

# How field files are encoded, old and new (docs/arrays.md): raw by default, zlib with --compress,
# the same tensors bit for bit as the earlier tfd's zlib and base64 file, which still reads.
add_test(NAME cli.field_files
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/field_files.py" "$<TARGET_FILE:tfd>"
    "${PROJECT_SOURCE_DIR}/Data/Designs/default.json"
    "${data}/Fields/default_16x12_zlib_base64.vti" "${out}/field_files")
set_tests_properties(cli.field_files PROPERTIES LABELS "cli")
# Pictures (docs/ibfv.md): GPU and CPU agree in every mode, stroke pictures show their image and
# type-coloured splines, no margins, whole titles, many points legible, animation frames.
add_test(NAME cli.pictures
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/pictures.py" "$<TARGET_FILE:tfd>"
    "${PROJECT_SOURCE_DIR}/Data" "${out}/pictures")
set_tests_properties(cli.pictures PROPERTIES LABELS "cli;render")
tfd_cli_test(render_bad_streak_length 2 "--streak-length must be a number from 1 to 2000"
  ARGS render "${PROJECT_SOURCE_DIR}/Data/Designs/fig10.json" -o "${out}/bad_render5.png"
    --streak-length 0 NO_FILES "${out}/bad_render5.png")
tfd_cli_test(render_bad_contrast 2 "--contrast must be a number from 0.1 to 100"
  ARGS render "${PROJECT_SOURCE_DIR}/Data/Designs/fig10.json" -o "${out}/bad_render6.png"
    --contrast 0 NO_FILES "${out}/bad_render6.png")
tfd_cli_test(render_image_other_grid 1 "--image: the image is 256 x 192 pixels, but the field has 400 x 300 points" RENDER
  ARGS render "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" -o "${out}/bad_render7.png"
    --image "${PROJECT_SOURCE_DIR}/Data/Images/shapes.png" NO_FILES "${out}/bad_render7.png")
tfd_cli_test(render_help_picture 0 "--streak-length L.*--contrast C.*--no-points.*--no-separatrices.*--image IMAGE.*--no-overlays"
  ARGS render --help)
tfd_cli_test(field_help_picture 0 "--picture OUT.png.*--streak-length L.*--image IMAGE" ARGS field --help)
tfd_cli_test(strokes_help_picture 0 "--render OUT.png.*--width W.*--animation DIR" ARGS strokes --help)
tfd_cli_test(field_help_compress 0 "--compress.*zlib.*--double-derived" ARGS field --help)
tfd_cli_test(edit_help_compress 0 "--compress.*--double-derived" ARGS edit --help)
tfd_cli_test(strokes_help_compress 0 "--compress.*--double-derived" ARGS strokes --help)

# Surfaces: the surface demo (its sphere, design and field feed the tests after it), surface
# designs, the curvature tensor, topology in 3D, and the errors bad meshes get.
tfd_cli_test(demo_surface 0 "6 center \\(total index \\+6\\).*10242 points, 20480 triangles.*degenerate  14: 6 center, 8 trisector \\(index sum \\+2\\).*Euler characteristic 2, closed.*designed    6 at their elements' centres, 8 induced"
  ARGS demo --surface --no-picture -o "${out}/surface_demo"
  FILES "${out}/surface_demo/sphere.off|${out}/surface_demo/design.json|${out}/surface_demo/field.vtp|${out}/surface_demo/degenerate_points.vtp|${out}/surface_demo/separatrices.vtp")
set_tests_properties(cli.demo_surface PROPERTIES FIXTURES_SETUP surface_demo)
tfd_cli_test(field_surface 0 "the surface sphere.off.*10242 points"
  ARGS field "${out}/surface_demo/design.json" -o "${out}/surface_field.vtp"
  FILES "${out}/surface_field.vtp")
tfd_cli_test(field_surface_override 0 "10242 points"
  ARGS field "${out}/surface_demo/design.json" --surface "${out}/surface_demo/sphere.off"
    -o "${out}/surface_field2.vtp"
  FILES "${out}/surface_field2.vtp")
tfd_cli_test(topology_surface_json 0 "\"type\": \"center\",[^}]*\"z\": [^}]*\"element\": 0"
  ARGS topology "${out}/surface_demo/field.vtp" --json)
tfd_cli_test(curvature_sphere 0 "k1 from 0\\.9[0-9]* to 1\\.0[0-9]*.*Euler characteristic 2"
  ARGS curvature "${out}/surface_demo/sphere.off" -o "${out}/sphere_curvature.vtp"
  FILES "${out}/sphere_curvature.vtp")
tfd_cli_test(render_surface 0 "degenerate  14: 6 center, 8 trisector.*texture     GPU, screen space" RENDER
  ARGS render "${out}/surface_demo/field.vtp" -o "${out}/surface_render.png"
  FILES "${out}/surface_render.png")
tfd_cli_test(render_surface_view 0 "texture     GPU, screen space, frame 3, minor field" RENDER
  ARGS render "${out}/surface_demo/field.vtp" -o "${out}/surface_view.png" --view 40 -20
    --frames 3 --minor --size 300 240
  FILES "${out}/surface_view.png")
tfd_cli_test(render_surface_bad_view 2 "--view: the azimuth must be in \\[-360, 360\\]" RENDER
  ARGS render "${out}/surface_demo/field.vtp" -o "${out}/surface_bad.png" --view 10 95
  NO_FILES "${out}/surface_bad.png")
# --cpu on a surface: the CPU path's picture is the GPU one within the stated tolerance.
add_test(NAME cli.render_surface_cpu
  COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/pictures.py" "$<TARGET_FILE:tfd>"
    "${PROJECT_SOURCE_DIR}/Data" "${out}/surface_pictures" "${out}/surface_demo/field.vtp")
set_tests_properties(cli.render_surface_cpu PROPERTIES LABELS "cli;render")
set_tests_properties(cli.field_surface cli.field_surface_override cli.topology_surface_json
  cli.curvature_sphere cli.render_surface cli.render_surface_view cli.render_surface_bad_view
  cli.render_surface_cpu PROPERTIES FIXTURES_REQUIRED surface_demo)
# tfd edit on the surface field: inside a closed polyline on the sphere (the cap around the north
# pole's center), the index sum stays the Euler characteristic; bad regions and pairs are errors.
tfd_cli_test(edit_surface_smooth 0 "smoothed inside .*north_cap.json.*wrote"
  ARGS edit "${out}/surface_demo/field.vtp" --smooth "${data}/Regions/north_cap.json"
    -o "${out}/surface_smoothed.vtp" FILES "${out}/surface_smoothed.vtp")
set_tests_properties(cli.edit_surface_smooth PROPERTIES FIXTURES_SETUP surface_smoothed)
tfd_cli_test(edit_surface_smooth_topology 0 "index sum \\+2\\).*Euler characteristic 2"
  ARGS topology "${out}/surface_smoothed.vtp")
set_tests_properties(cli.edit_surface_smooth_topology PROPERTIES FIXTURES_REQUIRED surface_smoothed)
tfd_cli_test(edit_surface_reflect 0 "reflected at 30 degrees inside"
  ARGS edit "${out}/surface_demo/field.vtp" --reflect 30 --region "${data}/Regions/north_cap.json"
    -o "${out}/surface_reflected.vtp" FILES "${out}/surface_reflected.vtp")
tfd_cli_test(edit_surface_same_sign 1 "cannot cancel points 0 and 2: the trisector at .*do not cancel: their indices sum to -1"
  ARGS edit "${out}/surface_demo/field.vtp" --cancel 0 2 -o "${out}/bad_surface1.vtp"
  NO_FILES "${out}/bad_surface1.vtp")
tfd_cli_test(edit_surface_planar_polygon 1 "center_square.json: \\[0\\]: expected \\[x, y, z\\]"
  ARGS edit "${out}/surface_demo/field.vtp" --smooth "${data}/Regions/center_square.json"
    -o "${out}/bad_surface2.vtp" NO_FILES "${out}/bad_surface2.vtp")
tfd_cli_test(edit_surface_move_without_z 2 "give the target's z with --z"
  ARGS edit "${out}/surface_demo/field.vtp" --move 6 0 0 -o "${out}/bad_surface3.vtp"
  NO_FILES "${out}/bad_surface3.vtp")
set_tests_properties(cli.edit_surface_smooth cli.edit_surface_reflect cli.edit_surface_same_sign
  cli.edit_surface_planar_polygon cli.edit_surface_move_without_z
  PROPERTIES FIXTURES_REQUIRED surface_demo)
if (EXISTS "${tfd_cgal_data}")
  tfd_cli_test(curvature_bunny 0 "37706 vertices, 75408 triangles.*index sum \\+2\\).*Euler characteristic 2"
    ARGS curvature "${tfd_test_meshes}/data/meshes/bunny00.off" -o "${out}/bunny_curvature.vtp"
    FILES "${out}/bunny_curvature.vtp")
  tfd_cli_test(curvature_eight 0 "index sum -2\\).*Euler characteristic -2"
    ARGS curvature "${tfd_test_meshes}/data/meshes/eight.off" -o "${out}/eight_curvature.vtp")
endif ()
tfd_cli_test(surface_far_center 1 "element 1: its centre \\(3, 3, 3\\) is [0-9.]+ from the surface, farther than 5%"
  ARGS field "${data}/Designs/surface_far.json" --surface "${out}/surface_demo/sphere.off"
    -o "${out}/bad_surface.vtp" NO_FILES "${out}/bad_surface.vtp")
tfd_cli_test(surface_needs_surface_design 1 "--surface needs a surface design"
  ARGS field "${PROJECT_SOURCE_DIR}/Data/Designs/default.json" --surface "${out}/surface_demo/sphere.off"
    -o "${out}/bad_surface2.vtp" NO_FILES "${out}/bad_surface2.vtp")
set_tests_properties(cli.surface_far_center cli.surface_needs_surface_design
  PROPERTIES FIXTURES_REQUIRED surface_demo)
tfd_cli_test(curvature_flipped 1 "triangles 0 and 1 disagree in orientation across edge \\(0, 2\\)"
  ARGS curvature "${data}/Meshes/flipped.off" -o "${out}/bad_c1.vtp" NO_FILES "${out}/bad_c1.vtp")
tfd_cli_test(curvature_nonmanifold 1 "edge \\(0, 1\\) is shared by 3 triangles"
  ARGS curvature "${data}/Meshes/nonmanifold_edge.off" -o "${out}/bad_c2.vtp" NO_FILES "${out}/bad_c2.vtp")
tfd_cli_test(curvature_quad 1 "face 0 has 4 corners; surfaces must be made of triangles"
  ARGS curvature "${data}/Meshes/quad.off" -o "${out}/bad_c3.vtp" NO_FILES "${out}/bad_c3.vtp")
tfd_cli_test(curvature_nan 1 "vertex 1 has a coordinate that is not finite"
  ARGS curvature "${data}/Meshes/nan.off" -o "${out}/bad_c4.vtp" NO_FILES "${out}/bad_c4.vtp")
tfd_cli_test(curvature_zero_area 1 "triangle 0 \\(vertices 0, 1, 2\\) has zero area"
  ARGS curvature "${data}/Meshes/zero_area.off" -o "${out}/bad_c5.vtp" NO_FILES "${out}/bad_c5.vtp")
tfd_cli_test(curvature_empty 1 "cannot read mesh .*empty.vtp"
  ARGS curvature "${data}/Meshes/empty.vtp" -o "${out}/bad_c6.vtp" NO_FILES "${out}/bad_c6.vtp")

# Remeshing: a planar field's grid as a flat surface, and the errors bad input gets.
tfd_cli_test(remesh_help 0 "--spacing S.*--field F.vtp.*--region X Y Z R" ARGS remesh --help)
tfd_cli_test(remesh_plane 0 "6 degenerate points.*mesh        [0-9]+ vertices, [0-9]+ faces, (8|9)[0-9]\\.[0-9]% quads.*vertices max 0\\.00e\\+00.*irregular   [0-9]+ faces.*region      [0-9]+ faces, [0-9]+ of them irregular"
  ARGS remesh "${out}/field.vti" --spacing 0.15 --region 2 1.5 0 0.5 -o "${out}/remesh_plane.ply"
    --lines "${out}/remesh_lines.vtp"
  FILES "${out}/remesh_plane.ply|${out}/remesh_lines.vtp")
set_tests_properties(cli.remesh_plane PROPERTIES FIXTURES_REQUIRED field_vti)
tfd_cli_test(remesh_spacing_zero 1 "the spacing must be a positive number"
  ARGS remesh "${data}/Meshes/disk.vtp" --spacing 0 -o "${out}/bad_r1.ply" NO_FILES "${out}/bad_r1.ply")
tfd_cli_test(remesh_spacing_nan 2 "--spacing: expected a finite number, got 'nan'"
  ARGS remesh "${data}/Meshes/disk.vtp" --spacing nan -o "${out}/bad_r2.ply" NO_FILES "${out}/bad_r2.ply")
tfd_cli_test(remesh_nonmanifold 1 "edge \\(0, 1\\) is shared by 3 triangles"
  ARGS remesh "${data}/Meshes/nonmanifold_edge.off" --spacing 0.5 -o "${out}/bad_r3.ply"
    NO_FILES "${out}/bad_r3.ply")
tfd_cli_test(remesh_other_mesh 1 "the field is on another mesh"
  ARGS remesh "${data}/Meshes/disk.vtp" --field "${out}/surface_demo/field.vtp" --spacing 0.5
    -o "${out}/bad_r4.ply" NO_FILES "${out}/bad_r4.ply")
set_tests_properties(cli.remesh_other_mesh PROPERTIES FIXTURES_REQUIRED surface_demo)
tfd_cli_test(remesh_format 2 "the mesh is written as .ply, .vtp or .obj"
  ARGS remesh "${data}/Meshes/disk.vtp" --spacing 0.5 -o "${out}/bad_r5.stl" NO_FILES "${out}/bad_r5.stl")

# tfd hatch: a designed field on the demo's sphere (SVG), the bunny's curvature (PNG), no display
# needed; and its errors.
tfd_cli_test(hatch_help 0 "--field F.vtp.*--view AZ EL.*--spacing S" ARGS hatch --help)
tfd_cli_test(hatch_sphere_field 0 "field +.*field.vtp.*lines +[1-9][0-9]* major, [1-9][0-9]* minor"
  NO_DISPLAY ARGS hatch "${out}/surface_demo/sphere.off" --field "${out}/surface_demo/field.vtp"
    -o "${out}/hatch_sphere.vtp" --picture "${out}/hatch_sphere.svg" --view 30 20 --spacing 0.02
  FILES "${out}/hatch_sphere.vtp|${out}/hatch_sphere.svg")
tfd_cli_test(hatch_other_mesh 1 "field .*field.vtp is on another mesh: 10242 points"
  ARGS hatch "${data}/Meshes/disk.vtp" --field "${out}/surface_demo/field.vtp"
    -o "${out}/bad_h1.vtp" NO_FILES "${out}/bad_h1.vtp")
set_tests_properties(cli.hatch_sphere_field cli.hatch_other_mesh
  PROPERTIES FIXTURES_REQUIRED surface_demo)
if (EXISTS "${tfd_cgal_data}")
  tfd_cli_test(hatch_bunny 0 "37706 vertices, 75408 triangles.*curvature tensor.*lines +[1-9][0-9]* major"
    NO_DISPLAY ARGS hatch "${tfd_test_meshes}/data/meshes/bunny00.off" -o "${out}/hatch_bunny.vtp"
      --picture "${out}/hatch_bunny.png" --width 500
    FILES "${out}/hatch_bunny.vtp|${out}/hatch_bunny.png")
endif ()
tfd_cli_test(hatch_spacing_zero 2 "--spacing: expected a positive fraction"
  ARGS hatch "${data}/Meshes/flipped.off" -o "${out}/bad_h2.vtp" --spacing 0
  NO_FILES "${out}/bad_h2.vtp")
tfd_cli_test(hatch_spacing_nan 2 "--spacing: expected a finite number, got 'nan'"
  ARGS hatch "${data}/Meshes/flipped.off" -o "${out}/bad_h3.vtp" --spacing nan
  NO_FILES "${out}/bad_h3.vtp")
tfd_cli_test(hatch_nonmanifold 1 "edge \\(0, 1\\) is shared by 3 triangles"
  ARGS hatch "${data}/Meshes/nonmanifold_edge.off" -o "${out}/bad_h4.vtp"
  NO_FILES "${out}/bad_h4.vtp")
tfd_cli_test(hatch_picture_type 2 "--picture: expected a .png or .svg name"
  ARGS hatch "${data}/Meshes/flipped.off" -o "${out}/bad_h5.vtp" --picture "${out}/bad_h5.jpg"
  NO_FILES "${out}/bad_h5.vtp|${out}/bad_h5.jpg")
