# One static library per folder, dependencies one way (a folder uses only
# the folders left of it):
#
#   util <- geom <- cells <- curves, layout_json, image, color, design, raster, came, nest <- photo <- glass <- export <- app
#
# design (pieces, cuttability, site nudging) runs before colours; glass
# (the catalogue, each piece's glass and grain) after them; photo
# (--sites photo, --colors photo) reads the picture through image/ and uses
# color's palettes and design's cuttability checks and site nudging. raster
# uses color's noise and palette. export writes the files last: NAME.inc,
# the SVG, DXF, PDF and BOM cutting patterns and the print plan. geom and
# cells know nothing of OpenImageIO or CLI11; OpenImageIO is linked by no
# library at all: image/ opens libglassgen_image.so (image/oiio/) on the
# first image read, and writes PNGs with its own run-length deflate
# (image/deflate_rle.h); cairo likewise only by libglassgen_pdf.so
# (export/cairo/), opened on the first PDF. CLI11 is private to app.
# Included by the top-level CMakeLists.txt and by
# generator/fuzz/CMakeLists.txt (GLASSGEN_VERSION set by either).

# glassgen_module(NAME [PUBLIC deps...] [PRIVATE deps...] [EXCLUDE files...]):
# glassgen_NAME from generator/src/NAME/*.cpp but the EXCLUDEd ones (built
# elsewhere and added by hand); includes are written from generator/src.
function(glassgen_module name)
  cmake_parse_arguments(M "" "" "PUBLIC;PRIVATE;EXCLUDE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  foreach(f ${M_EXCLUDE})
    list(REMOVE_ITEM sources ${CMAKE_CURRENT_SOURCE_DIR}/${f})
  endforeach()
  add_library(glassgen_${name} STATIC ${sources})
  target_include_directories(glassgen_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(glassgen_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
endfunction()

# The three costliest files to compile come first: ninja 1.11 starts ready
# files in the order they are defined, so on 2 cores they overlap the many
# small ones instead of finishing last while one core idles (options.cpp,
# 7.8 CPU s, defined late it starts last and holds up the link). They need only
# headers, so nothing holds them back.
# verify.cpp and delaunay.cpp instantiate the same CGAL Delaunay types, so
# they compile as one unity file and pay for CGAL once, at -O2 (12.2 -> 10.7
# CPU s; CGAL's triangulation is not where make bench's time goes).
add_library(glassgen_cgal_delaunay OBJECT cells/verify.cpp cells/delaunay.cpp)
target_link_libraries(glassgen_cgal_delaunay PRIVATE glassgen_geom CGAL::CGAL)
set_target_properties(glassgen_cgal_delaunay PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(cells/verify.cpp cells/delaunay.cpp PROPERTIES UNITY_GROUP cgal_delaunay)
target_compile_options(glassgen_cgal_delaunay PRIVATE $<$<CONFIG:Release>:-O2>)
# CLI11 bindings (glassgen_app's, compiled apart only to start first).
add_library(glassgen_app_options OBJECT app/options.cpp)
target_include_directories(glassgen_app_options PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glassgen_app_options PRIVATE CLI11::CLI11)
target_compile_definitions(glassgen_app_options PRIVATE GLASSGEN_VERSION="${GLASSGEN_VERSION}")
# -Og: CLI11 is header-only, so this file compiles all of its parser: -O1
# 8.6, -Og 6.5, -O0 6.0 CPU s. -O0 cost every run 0.6 ms more than -O1
# (`glassgen --version` 1.33 -> 1.97 ms CPU), -Og 0.2 ms.
target_compile_options(glassgen_app_options PRIVATE $<$<CONFIG:Release>:-Og>)
# libglassgen_image.so: the only code that links OpenImageIO, next to the
# binaries (bin/) where image/image_io.cpp finds it via /proc/self/exe.
add_library(glassgen_image_oiio MODULE ${CMAKE_CURRENT_SOURCE_DIR}/image/oiio/oiio_plugin.cpp)
target_include_directories(glassgen_image_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glassgen_image_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(glassgen_image_oiio PROPERTIES OUTPUT_NAME glassgen_image
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin CXX_VISIBILITY_PRESET hidden)

# Highway's headers only: cells/hwy_runtime.cpp answers the dispatch calls
# instead of libhwy.so.1, whose constructor costs every run ~4 ms of CPU.
add_library(glassgen_hwy_headers INTERFACE)
target_include_directories(glassgen_hwy_headers INTERFACE $<TARGET_PROPERTY:hwy::hwy,INTERFACE_INCLUDE_DIRECTORIES>)

# PNG layers: libdeflate's CRC-32 and Adler-32 (image/png_file.cpp, image/deflate_rle.cpp).
if(NOT TARGET PkgConfig::LIBDEFLATE)
  pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
endif()
glassgen_module(util PUBLIC Threads::Threads ${CMAKE_DL_LIBS})  # dl: plugins (util/plugin.h)
glassgen_module(geom PUBLIC glassgen_util PRIVATE CGAL::CGAL)       # exact predicates
glassgen_module(cells PUBLIC glassgen_geom glassgen_hwy_headers PRIVATE CGAL::CGAL  # verify: CGAL's Delaunay; SIMD kernel
                EXCLUDE cells/verify.cpp cells/delaunay.cpp)
target_sources(glassgen_cells PRIVATE $<TARGET_OBJECTS:glassgen_cgal_delaunay>)
glassgen_module(curves PUBLIC glassgen_cells)  # --lines curved
glassgen_module(layout_json PUBLIC glassgen_cells PRIVATE nlohmann_json::nlohmann_json)
find_package(PNG REQUIRED)  # PNGs are read on libpng (image/png_read.h)
glassgen_module(image PUBLIC glassgen_util PRIVATE PkgConfig::LIBDEFLATE PNG::PNG ${CMAKE_DL_LIBS})  # image reading on demand, PNG writing
# udn colours' noise distribution is computed once at build time by the
# same object code (color/udn_noise.cpp, compiled once for both) instead of
# in every run (color/udn_noise.h).
add_library(glassgen_udn_noise OBJECT color/udn_noise.cpp)
target_include_directories(glassgen_udn_noise PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
add_executable(udn_table_gen color/gen/udn_table_gen.cpp $<TARGET_OBJECTS:glassgen_udn_noise>)
target_include_directories(udn_table_gen PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(udn_table_gen PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(udn_table ${CMAKE_CURRENT_BINARY_DIR}/udn_table_data.cpp)
add_custom_command(OUTPUT ${udn_table} COMMAND udn_table_gen ${udn_table} DEPENDS udn_table_gen
                   COMMENT "Generating the udn noise distribution (color/udn_noise.h)")
set_source_files_properties(${udn_table} PROPERTIES COMPILE_OPTIONS -O0)  # constant data only
glassgen_module(color PUBLIC glassgen_cells PRIVATE glassgen_image EXCLUDE color/udn_noise.cpp)  # image:PATH colours
target_sources(glassgen_color PRIVATE $<TARGET_OBJECTS:glassgen_udn_noise> ${udn_table})
glassgen_module(raster PUBLIC glassgen_color PRIVATE glassgen_image)    # PNG layers
glassgen_module(came PUBLIC glassgen_cells)
glassgen_module(design PUBLIC glassgen_cells)
# NAME_pattern.pdf is drawn by libglassgen_pdf.so (export/cairo/), the only
# code that links cairo, opened on the first PDF; built with every binary
# that links the export code.
add_library(glassgen_pdf_cairo MODULE ${CMAKE_CURRENT_SOURCE_DIR}/export/cairo/pdf_cairo.cpp)
target_include_directories(glassgen_pdf_cairo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glassgen_pdf_cairo PRIVATE PkgConfig::CAIRO)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND NOT GLASSGEN_SANITIZE)
  target_link_options(glassgen_pdf_cairo PRIVATE -Wl,--no-undefined)  # it must need nothing of glassgen's
endif()
target_compile_definitions(glassgen_pdf_cairo PRIVATE GLASSGEN_VERSION="${GLASSGEN_VERSION}")
target_compile_options(glassgen_pdf_cairo PRIVATE $<$<CONFIG:Release>:-O1>)
set_target_properties(glassgen_pdf_cairo PROPERTIES OUTPUT_NAME glassgen_pdf
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin CXX_VISIBILITY_PRESET hidden)
glassgen_module(photo PUBLIC glassgen_color glassgen_design PRIVATE glassgen_image)
# glass: the catalogue and each piece's glass (colours snap to it in CIELAB, photo's Lab).
glassgen_module(glass PUBLIC glassgen_color glassgen_photo PRIVATE nlohmann_json::nlohmann_json)
# nest: cut templates laid out on glass sheets (export writes the sheets).
glassgen_module(nest PUBLIC glassgen_geom)
glassgen_module(export PUBLIC glassgen_design glassgen_raster glassgen_came glassgen_glass glassgen_nest)
add_dependencies(glassgen_export glassgen_pdf_cairo)
glassgen_module(app PUBLIC glassgen_layout_json glassgen_curves glassgen_export glassgen_photo glassgen_glass
                PRIVATE CLI11::CLI11 nlohmann_json::nlohmann_json
                EXCLUDE app/options.cpp)
target_sources(glassgen_app PRIVATE $<TARGET_OBJECTS:glassgen_app_options>)
# Build time (`make scene` compiles only bin/glassgen): CPU seconds per file
# measured with ccache off, single runs on the shared 2-core machine.
# Release is -O3 where the numeric kernels are (cells, geom, raster, image,
# photo: make bench measures them) and -O2, ~20% cheaper to compile, for the
# writers and the command, whose run time is I/O and formatting.
foreach(m util layout_json color came design export app)
  target_compile_options(glassgen_${m} PRIVATE $<$<CONFIG:Release>:-O2>)
endforeach()
# -O1 (~30% cheaper again: svg.cpp 2.7 -> 1.8 s, the JSON reader 7.3 -> 4.2 s)
# for code that runs once per call or formats text: the command line and
# pipeline (app), reading NAME.json (nlohmann), the pattern files' writers.
set_source_files_properties(app/cli.cpp app/window.cpp app/window_writers.cpp
  layout_json/layout_json_read.cpp export/svg.cpp export/dxf.cpp export/bom.cpp
  export/print_plan.cpp export/stage.cpp PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)
# The per-texel row loops (clamps, float-to-byte) vectorise only when the
# compiler may assume no floating-point traps (none are enabled): the same
# results, no fast-math.
target_compile_options(glassgen_raster PRIVATE -fno-trapping-math)
# The version, for file headers and --version.
foreach(m export app)
  target_compile_definitions(glassgen_${m} PRIVATE GLASSGEN_VERSION="${GLASSGEN_VERSION}")
endforeach()

# Precompiled standard headers (GCC): the ones most files include, parsed
# once per build instead of in each of ~55 files (pieces.cpp 2.0 -> 1.7 CPU
# s). One header serves every -O1/-O2/-O3 file (GCC accepts it across those,
# not at -O0 or across sanitizer flags, so each build folder makes its own).
# Only std headers: a project header here would rebuild everything it touches.
option(GLASSGEN_PCH "precompile the common standard headers (GCC)" ON)
if(GLASSGEN_PCH AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_precompile_headers(glassgen_util PRIVATE <algorithm> <array> <cmath> <cstdint> <cstdio> <cstring>
                            <functional> <memory> <numeric> <optional> <string> <utility> <vector>)
  foreach(t geom cells curves cgal_delaunay layout_json image color raster came design export photo app)
    target_precompile_headers(glassgen_${t} REUSE_FROM glassgen_util)
  endforeach()
  set_source_files_properties(${udn_table} PROPERTIES SKIP_PRECOMPILE_HEADERS ON)  # -O0
endif()

# A new folder needs its own glassgen_module line above (with what it uses),
# or its sources would silently be left out of every binary.
file(GLOB folders LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${folders})
  get_filename_component(name ${dir} NAME)
  if(IS_DIRECTORY ${dir} AND NOT TARGET glassgen_${name})
    message(FATAL_ERROR "generator/src/${name}/ has no library: add glassgen_module(${name} PUBLIC <folders it uses>) "
                        "to generator/src/CMakeLists.txt and link it from the folders that use it")
  endif()
endforeach()
