# Every tests/*_test.cpp is one GoogleTest binary; each test is one ctest
# case named Suite.Test[/param] (NO_PRETTY_VALUES: the name generators give
# readable names, so ctest must not append "# GetParam() = <bytes>").
find_package(GTest REQUIRED)
include(GoogleTest)

# ctest labels: `ctest -L unit` (library calls, no subprocess), `-L cli` (runs
# bin/glassgen), `-L render` (POV-Ray), `-L cluster` (GNU parallel, ssh,
# Slurm). A binary is labelled by the list it is in; suites named in
# GLASSGEN_CLI_SUITES inside a unit binary run the command and are labelled cli.
set(GLASSGEN_UNIT_TESTS cells_test colors_test layers_test came_test pattern_test fuzz_regression_test
  fast_cells_test subdivision_test curves_test photo_test image_support_test print_plan_test inc_writer_test nudge_test
  parallel_test glass_test nest_test)
set(GLASSGEN_CLI_TESTS bad_input_test determinism_test signal_test verify_cli_test bench_quick_test dxf_test
  reentrant_test image_io_test shared_vertices_test photo_cli_test pdf_test nudge_cli_test curves_cli_test glass_cli_test
  glass_pattern_test overrides_test)
set(GLASSGEN_RENDER_TESTS pane_render_test scenes_render_test texture_render_test pov_library_test install_test
  glass_types_test)
set(GLASSGEN_CLUSTER_TESTS tiles_test)
set(GLASSGEN_CLI_SUITES CameCommand PatternCli LayersCli IncContents)
# Slow labels first, so that -j2 does not end on one long test (ctest keeps
# measured costs after the first run).
set(GLASSGEN_COST_unit 1)
set(GLASSGEN_COST_cli 2)
set(GLASSGEN_COST_render 5)
set(GLASSGEN_COST_cluster 5)
# A binary whose tests are longer still (COST for all its tests): the bench
# smoke runs (6-12 s each, mostly POV-Ray start-up waits) start first.
set(bench_quick_test_COST 12)

# Helpers every test may use (tests/support/): images, subprocesses, scratch folders, files.
# OpenImageIO only in libglassgen_test_image.so, opened on first use (PNGs are
# read with libpng): mapping it costs ~0.4 s CPU per process (support/image.h).
add_library(glassgen_test_image MODULE ${CMAKE_CURRENT_SOURCE_DIR}/support/oiio/image_oiio.cpp)
target_include_directories(glassgen_test_image PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glassgen_test_image PRIVATE PkgConfig::OIIO)
file(GLOB GLASSGEN_TEST_SUPPORT CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(glassgen_test_support STATIC ${GLASSGEN_TEST_SUPPORT})
target_include_directories(glassgen_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(PNG REQUIRED)  # PNGs are read with libpng (support/png_read.h)
target_link_libraries(glassgen_test_support PUBLIC GTest::gtest PRIVATE PNG::PNG ${CMAKE_DL_LIBS})
target_compile_definitions(glassgen_test_support PUBLIC
  GLASSGEN_BIN="$<TARGET_FILE:glassgen>"
  GLASSGEN_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
# On the one file that opens it: a target-wide definition would have to be
# defined in every test too, to use the precompiled header below.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/support/image.cpp PROPERTIES
  COMPILE_DEFINITIONS GLASSGEN_TEST_IMAGE_LIB="$<TARGET_FILE:glassgen_test_image>")
add_dependencies(glassgen_test_support glassgen_test_image)
# GoogleTest and the common std headers, precompiled once for every test
# binary (GLASSGEN_PCH: generator/src/CMakeLists.txt).
set(GLASSGEN_TEST_PCH OFF)
if(GLASSGEN_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set(GLASSGEN_TEST_PCH ON)
  target_precompile_headers(glassgen_test_support PRIVATE <gtest/gtest.h> <algorithm> <cmath> <cstdio> <fstream>
                            <functional> <map> <sstream> <string> <vector>)
endif()

# What a unit test links: its folder's library (and what it reads files
# with). Tests not listed (the black-box ones run bin/glassgen) get the
# whole pipeline.
set(cells_test_LIBS glassgen_cells)
set(subdivision_test_LIBS glassgen_geom)
set(curves_test_LIBS glassgen_curves glassgen_design glassgen_raster)
set(came_test_LIBS glassgen_came)
set(colors_test_LIBS glassgen_color nlohmann_json::nlohmann_json)
set(layers_test_LIBS glassgen_raster nlohmann_json::nlohmann_json)
set(pattern_test_LIBS glassgen_export nlohmann_json::nlohmann_json)
set(nudge_test_LIBS glassgen_photo)  # its start sites (photo/placement.h)
set(parallel_test_LIBS glassgen_util)
set(print_plan_test_LIBS glassgen_export)
set(inc_writer_test_LIBS glassgen_export)
set(photo_test_LIBS glassgen_photo)
set(glass_test_LIBS glassgen_glass)
set(nest_test_LIBS glassgen_nest)
set(glass_cli_test_LIBS glassgen_glass nlohmann_json::nlohmann_json)
set(pane_render_test_LIBS glassgen_came glassgen_curves glassgen_layout_json nlohmann_json::nlohmann_json)
set(texture_render_test_LIBS glassgen_color nlohmann_json::nlohmann_json)
set(fuzz_regression_test_LIBS glassgen_app)
set(reentrant_test_LIBS glassgen_app)
set(tiles_test_LIBS glassgen_image)  # its PNG writer for the scene's map
set(image_support_test_LIBS "")  # tests/support alone
set(glass_types_test_LIBS "")  # POV-Ray only

# Suites that run as ONE ctest test each (named after the suite): tables
# whose rows take milliseconds in-process, where a process per row (~0.25 s
# of CPU to start a test binary) would cost 50x the rows themselves. gtest
# still names each failing row; `bin/bad_input_test --gtest_filter=...` runs one.
set(bad_input_test_GROUPED "Table/BadInput.*")
# The four DXF cases share one glassgen run each and one python per reader
# (SetUpTestSuite): as separate processes each would import ezdxf twice.
set(dxf_test_GROUPED "Versions/DxfReaders.*")

# The sanitizer build reads tests/lsan.supp: leaks of system libraries' own caches.
set(GLASSGEN_TEST_ENV "")
if(GLASSGEN_SANITIZE)
  set(GLASSGEN_TEST_ENV ENVIRONMENT
      "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()

function(glassgen_discover name label filter)
  set(cost ${GLASSGEN_COST_${label}})
  if(DEFINED ${name}_COST)
    set(cost ${${name}_COST})
  endif()
  gtest_discover_tests(${name} NO_PRETTY_VALUES DISCOVERY_TIMEOUT 60 TEST_FILTER "${filter}"
                       PROPERTIES TIMEOUT 600 LABELS ${label} COST ${cost} ${GLASSGEN_TEST_ENV})
endfunction()

file(GLOB GLASSGEN_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
foreach(src ${GLASSGEN_TESTS})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(GLASSGEN_TEST_PCH)
    target_precompile_headers(${name} REUSE_FROM glassgen_test_support)
  endif()
  if(NOT DEFINED ${name}_LIBS)
    set(${name}_LIBS glassgen_app nlohmann_json::nlohmann_json)
  endif()
  target_link_libraries(${name} PRIVATE ${${name}_LIBS} glassgen_test_support GTest::gtest_main)
  # bin/glassgen, and bin/libglassgen_image.so that it (and in-process image reading) loads on first use.
  add_dependencies(${name} glassgen glassgen_image_oiio)
  set(label "")
  foreach(l unit cli render cluster)
    string(TOUPPER ${l} L)
    if(name IN_LIST GLASSGEN_${L}_TESTS)
      set(label ${l})
    endif()
  endforeach()
  if(NOT label)
    message(WARNING "tests/${name}.cpp has no label: add it to a list in tests/CMakeLists.txt (unit for now)")
    set(label unit)
  endif()
  # Grouped suites: one ctest test each, and left out of the per-test discovery.
  set(exclude "")
  foreach(group ${${name}_GROUPED})
    string(REGEX REPLACE "\\.\\*$" "" group_name "${group}")
    add_test(NAME ${group_name} COMMAND ${name} --gtest_filter=${group})
    set_tests_properties(${group_name} PROPERTIES LABELS ${label} TIMEOUT 600 COST ${GLASSGEN_COST_${label}} ${GLASSGEN_TEST_ENV})
    string(APPEND exclude ":${group}")
  endforeach()
  if(label STREQUAL unit)
    list(TRANSFORM GLASSGEN_CLI_SUITES APPEND ".*" OUTPUT_VARIABLE cli)
    list(JOIN cli ":" cli)
    glassgen_discover(${name} unit "-${cli}")
    glassgen_discover(${name} cli "${cli}")
  else()
    if(exclude)
      string(SUBSTRING "${exclude}" 1 -1 exclude)
      glassgen_discover(${name} ${label} "-${exclude}")
    else()
      glassgen_discover(${name} ${label} "*")
    endif()
  endif()
endforeach()
# tiles_test runs bin/stitch through scripts/render_tiles.sh.
if(TARGET tiles_test)
  add_dependencies(tiles_test stitch)
endif()

# The studio (generator/studio): its server's own tests, and its page in
# Debian's headless Chromium (Selenium), one ctest test per browser case so
# they run side by side; Debian's python3 (Selenium, Pillow, ezdxf). A
# failing browser case leaves a screenshot in BUILD/studio-shots.
set(studio_env "GLASSGEN_BIN=$<TARGET_FILE:glassgen>;GLASSGEN_SOURCE_DIR=${CMAKE_SOURCE_DIR};STUDIO_SHOTS=${CMAKE_BINARY_DIR}/studio-shots")
if(GLASSGEN_SANITIZE)
  string(APPEND studio_env ";LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0")
endif()
set(studio_tests "studio_server_test:"
    "studio_browser_test:StudioPage.test_lattice_window_and_slider"
    "studio_browser_test:StudioPage.test_photo_gives_a_photo_pattern"
    "studio_browser_test:StudioPage.test_piece_glass_change_reaches_svg_bom_and_zip"
    "studio_browser_test:StudioPage.test_render_shows_a_picture"
    "studio_browser_test:StudioPage.test_save_and_reopen_a_design")
foreach(t ${studio_tests})
  string(REPLACE ":" ";" parts "${t}")
  list(GET parts 0 script)
  list(GET parts 1 case)
  set(name ${script})
  if(case)
    string(REGEX REPLACE "^StudioPage\\.test_" "StudioPage." name "${case}")
  endif()
  add_test(NAME ${name} COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/studio/${script}.py ${case})
  set_tests_properties(${name} PROPERTIES LABELS studio TIMEOUT 600 COST 8 ENVIRONMENT "${studio_env}")
endforeach()
