# Fuzz targets (docs/internals/fuzzing.md): one Fuzz<Name>.cxx per kind of file TFD reads.
#
# Every build with tests compiles each target with the replay main() of FuzzReplayMain.cxx and
# replays its seeds and the crash inputs kept in regressions/<Name>/ as the test fuzz.<Name>
# (label "fuzz"). With TFD_FUZZ (clang) each is also linked with libFuzzer as tfdFuzz<Name>;
# Utilities/fuzz.sh builds and runs those, and reads the seed list written here as <Name>.seeds.

# tfd_fuzz_target(Name LINK libraries... SEEDS globs...)
function (tfd_fuzz_target name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "LINK;SEEDS")
  set(source "${CMAKE_CURRENT_SOURCE_DIR}/Fuzz${name}.cxx")
  file(GLOB seeds CONFIGURE_DEPENDS ${arg_SEEDS})
  if (NOT seeds)
    message(FATAL_ERROR "fuzz target ${name}: no seed matches ${arg_SEEDS}")
  endif ()
  # The kept crash inputs, globbed so that a new one re-runs CMake and joins the test.
  set(kept "${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}")
  file(GLOB regressions CONFIGURE_DEPENDS "${kept}/*")
  list(JOIN seeds "\n" seed_lines)
  file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/${name}.seeds" "${seed_lines}\n")

  if (BUILD_TESTING)
    add_executable(tfdFuzzReplay${name} "${source}" FuzzReplayMain.cxx)
    target_include_directories(tfdFuzzReplay${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(tfdFuzzReplay${name} PRIVATE ${arg_LINK})
    add_test(NAME fuzz.${name} COMMAND tfdFuzzReplay${name} ${seeds} ${regressions})
    set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz" TIMEOUT 120)
  endif ()
  if (TFD_FUZZ)
    add_executable(tfdFuzz${name} "${source}")
    target_include_directories(tfdFuzz${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_libraries(tfdFuzz${name} PRIVATE ${arg_LINK})
    target_link_options(tfdFuzz${name} PRIVATE -fsanitize=fuzzer)
  endif ()
endfunction ()

set(data "${PROJECT_SOURCE_DIR}/Data")
set(testdata "${PROJECT_SOURCE_DIR}/Testing/Data")
set(seeds "${CMAKE_CURRENT_SOURCE_DIR}/seeds")

tfd_fuzz_target(DesignFile
  LINK TFD::CoreDesign TFD::CoreEditing
  SEEDS "${data}/Designs/*.json" "${testdata}/Designs/*.json" "${seeds}/DesignFile/*")
tfd_fuzz_target(StrokesFile
  LINK TFD::CoreStrokes
  SEEDS "${data}/Images/*.json" "${testdata}/StrokeFields/*.json" "${seeds}/StrokesFile/*")
tfd_fuzz_target(RegionFile
  LINK TFD::CoreEditing
  SEEDS "${testdata}/Regions/*.json")
tfd_fuzz_target(FieldFile
  LINK TFD::FiltersCommon TFD::FiltersLineSingularity TFD::CoreTopology
    VTK::CommonCore VTK::CommonDataModel VTK::IOXML
  SEEDS "${testdata}/Meshes/*.vtp" "${seeds}/FieldFile/*")
