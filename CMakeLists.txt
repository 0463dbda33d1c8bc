cmake_minimum_required(VERSION 3.20)
project(glassgen VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# SANITIZE=address,undefined from the Makefile.
set(GLASSGEN_SANITIZE "" CACHE STRING "comma-separated -fsanitize= list")
if(GLASSGEN_SANITIZE)
  add_compile_options(-fsanitize=${GLASSGEN_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${GLASSGEN_SANITIZE})
endif()
add_compile_options(-Wall -Wextra -Wno-unused-parameter)
if(GLASSGEN_SANITIZE)
  # GCC 12's ASan instrumentation makes -Wmaybe-uninitialized report libstdc++'s
  # own std::regex/std::function internals (GCC bug 105562 and kin); the normal
  # build keeps the warning, so real cases are still caught there.
  add_compile_options(-Wno-maybe-uninitialized)
endif()
# CI builds with GLASSGEN_WERROR=ON: a warning fails the build.
option(GLASSGEN_WERROR "treat warnings as errors" OFF)
if(GLASSGEN_WERROR)
  add_compile_options(-Werror)
endif()
# Tests need GoogleTest; the tool alone (make scene) does not.
option(GLASSGEN_BUILD_TESTS "build the GoogleTest suite" ON)

find_package(Threads REQUIRED)
find_package(CGAL REQUIRED)
# Debian's OpenImageIOConfig.cmake references OpenCV and PyImath paths that
# are not installed; pkg-config describes the library correctly.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
# Portable SIMD with runtime dispatch (cells/fast_cells_simd.cpp); headers
# only, cells/hwy_runtime.cpp stands in for libhwy.so.
find_package(hwy REQUIRED)
# PNG layers are written on zlib alone (image/png_file.cpp).
find_package(ZLIB REQUIRED)
# The print PDF is drawn on cairo's PDF surface by libglassgen_pdf.so (export/cairo/).
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(benchmark QUIET)

# The libraries, one per folder of generator/src (generator/src/CMakeLists.txt).
set(GLASSGEN_VERSION ${PROJECT_VERSION})
add_subdirectory(generator/src)
add_subdirectory(generator/studio)

add_executable(glassgen ${CMAKE_SOURCE_DIR}/generator/cmd/glassgen.cpp)
target_link_libraries(glassgen PRIVATE glassgen_app glassgen_studio)
# OpenImageIO is loaded on first use from bin/libglassgen_image.so (image/image_io.h).
add_dependencies(glassgen glassgen_image_oiio)

# stitch: assembles tiled renders (scripts/render_tiles.sh). PNG jobs with
# libpng alone; it execs bin/stitch_oiio (OpenImageIO) for any other format,
# so building stitch builds both.
find_package(PNG REQUIRED)
add_library(stitch_common STATIC ${CMAKE_SOURCE_DIR}/generator/tools/stitch_common.cpp)
add_executable(stitch ${CMAKE_SOURCE_DIR}/generator/tools/stitch.cpp ${CMAKE_SOURCE_DIR}/generator/tools/stitch_png.cpp)
target_link_libraries(stitch PRIVATE stitch_common glassgen_image PNG::PNG)  # image: the PNG writer
add_executable(stitch_oiio ${CMAKE_SOURCE_DIR}/generator/tools/stitch_oiio.cpp)
target_link_libraries(stitch_oiio PRIVATE stitch_common PkgConfig::OIIO)
add_dependencies(stitch stitch_oiio)

# make install PREFIX=...: glassgen in bin/, the plugins it opens on first
# use in lib/glassgen/ (util/plugin.cpp looks there, beside ../lib/glassgen
# of the binary), the POV-Ray library in share/glassgen/pov/ (README: the
# Library_Path line that lets POV-Ray find it).
install(TARGETS glassgen RUNTIME DESTINATION bin)
install(TARGETS glassgen_image_oiio glassgen_pdf_cairo LIBRARY DESTINATION lib/glassgen)
install(FILES ${CMAKE_SOURCE_DIR}/pov/stainedglass.inc ${CMAKE_SOURCE_DIR}/pov/glass_surfaces.inc ${CMAKE_SOURCE_DIR}/pov/glass_types.inc
        DESTINATION share/glassgen/pov)

# Tests (GoogleTest, ctest labels unit/cli/render/cluster): tests/CMakeLists.txt.
if(GLASSGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The bench anchor: plain CGAL on glassgen's sites; links CGAL
# and the header-only lattice, nothing of glassgen's libraries.
add_executable(cgal_minimal ${CMAKE_SOURCE_DIR}/generator/bench/cgal_minimal.cpp)
target_include_directories(cgal_minimal PRIVATE ${CMAKE_SOURCE_DIR}/generator/src)
target_link_libraries(cgal_minimal PRIVATE CGAL::CGAL)

# Benchmarks: generator/bench/*.cpp, each a Google Benchmark binary.
if(benchmark_FOUND)
  file(GLOB GLASSGEN_BENCHES CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/generator/bench/*.cpp)
  list(REMOVE_ITEM GLASSGEN_BENCHES ${CMAKE_SOURCE_DIR}/generator/bench/cgal_minimal.cpp)
  foreach(src ${GLASSGEN_BENCHES})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE glassgen_app PkgConfig::OIIO benchmark::benchmark)
    add_dependencies(${name} glassgen_image_oiio)
  endforeach()
endif()
