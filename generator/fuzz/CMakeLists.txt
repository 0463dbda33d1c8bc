# libFuzzer targets (make fuzz): the libraries built with clang, ASan and
# UBSan and coverage instrumentation, one binary per fuzz_*.cpp. A separate
# project so the ordinary build never needs clang:
#   cmake -S generator/fuzz -B build-fuzz -G Ninja -DCMAKE_CXX_COMPILER=clang++
cmake_minimum_required(VERSION 3.20)
project(glassgen_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz targets need clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
get_filename_component(ROOT ${CMAKE_SOURCE_DIR}/../.. ABSOLUTE)
file(STRINGS ${ROOT}/CMakeLists.txt version_line REGEX "project\\(glassgen VERSION")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" GLASSGEN_VERSION "${version_line}")

find_package(Threads REQUIRED)
find_package(CGAL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(hwy REQUIRED)
find_package(ZLIB REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)

# Every library of generator/src (its CMakeLists.txt) instrumented; each
# target links the folder it fuzzes.
set(SAN -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
add_compile_options(${SAN} -fsanitize=fuzzer-no-link)
add_subdirectory(${ROOT}/generator/src ${CMAKE_BINARY_DIR}/src)

set(fuzz_options_LIBS glassgen_app)
set(fuzz_palette_LIBS glassgen_color)
set(fuzz_layout_LIBS glassgen_layout_json)
set(fuzz_cells_LIBS glassgen_cells)
file(GLOB TARGETS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/fuzz_*.cpp)
foreach(src ${TARGETS})
  get_filename_component(name ${src} NAME_WE)
  if(NOT DEFINED ${name}_LIBS)
    set(${name}_LIBS glassgen_app)
  endif()
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE ${${name}_LIBS})
  target_link_options(${name} PRIVATE ${SAN} -fsanitize=fuzzer)
endforeach()
