# One static library per folder, dependencies one way (a folder uses only
# the folders left of it):
#
#   util <- geom <- cells <- layout, image, color, raster, came, pattern, pov, photo <- app
#
# photo (--sites photo, --colors photo) reads the picture through image/ and
# uses color's palettes and pattern's cuttability checks and site nudging.
# raster uses color's noise and palette; pov (NAME.inc) assembles raster's
# texture and came's SDL. geom and cells know nothing of OpenImageIO or
# CLI11; OpenImageIO is linked by no library at all: image/ opens
# libglassgen_image.so (image/oiio/) on the first image read, and writes
# PNGs with its own run-length deflate (image/deflate_rle.h). CLI11 is private to app. Included by the top-level CMakeLists.txt and
# by generator/fuzz/CMakeLists.txt (GLASSGEN_VERSION set by either).

# glassgen_module(NAME [PUBLIC deps...] [PRIVATE deps...]): glassgen_NAME
# from generator/src/NAME/*.cpp; includes are written from generator/src.
function(glassgen_module name)
  cmake_parse_arguments(M "" "" "PUBLIC;PRIVATE" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  add_library(glassgen_${name} STATIC ${sources})
  target_include_directories(glassgen_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(glassgen_${name} PUBLIC ${M_PUBLIC} PRIVATE ${M_PRIVATE})
endfunction()

# PNG layers: libdeflate's CRC-32 and Adler-32 (image/png_file.cpp, image/deflate_rle.cpp).
if(NOT TARGET PkgConfig::LIBDEFLATE)
  pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
endif()

glassgen_module(util PUBLIC Threads::Threads)
glassgen_module(geom PUBLIC glassgen_util PRIVATE CGAL::CGAL)       # exact predicates
glassgen_module(cells PUBLIC glassgen_geom hwy::hwy PRIVATE CGAL::CGAL)  # verify: CGAL's Delaunay; SIMD kernel
glassgen_module(layout PUBLIC glassgen_cells PRIVATE nlohmann_json::nlohmann_json)
glassgen_module(image PUBLIC glassgen_util PRIVATE PkgConfig::LIBDEFLATE ${CMAKE_DL_LIBS})  # image reading on demand, PNG writing
glassgen_module(color PUBLIC glassgen_cells PRIVATE glassgen_image)     # image:PATH colours
glassgen_module(raster PUBLIC glassgen_color PRIVATE glassgen_image)    # PNG layers
glassgen_module(came PUBLIC glassgen_cells)
glassgen_module(pattern PUBLIC glassgen_cells PRIVATE PkgConfig::CAIRO)  # NAME_pattern.pdf
glassgen_module(pov PUBLIC glassgen_raster glassgen_came)
glassgen_module(photo PUBLIC glassgen_color glassgen_pattern PRIVATE glassgen_image)
glassgen_module(app PUBLIC glassgen_layout glassgen_pov glassgen_pattern glassgen_photo PRIVATE CLI11::CLI11)
# Build time (`make scene` compiles only bin/glassgen; measured on 2 cores):
# verify.cpp and delaunay.cpp instantiate the same CGAL Delaunay types, so
# they compile as one unity file and pay for CGAL once; the CLI11 bindings
# (options.cpp) run once per call, and -O1 makes that compile ~40% cheaper.
set_source_files_properties(cells/verify.cpp cells/delaunay.cpp PROPERTIES UNITY_GROUP cgal_delaunay)
set_target_properties(glassgen_cells PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
set_source_files_properties(app/options.cpp PROPERTIES COMPILE_OPTIONS $<$<CONFIG:Release>:-O1>)
# Release is -O3 where the numeric kernels are (cells, geom, raster, image,
# photo: make bench measures them) and -O2, ~20% cheaper to compile, for the
# writers and the command, whose run time is I/O and formatting.
foreach(m util layout color came pattern pov app)
  target_compile_options(glassgen_${m} PRIVATE $<$<CONFIG:Release>:-O2>)
endforeach()
# The per-texel row loops (clamps, float-to-byte) vectorise only when the
# compiler may assume no floating-point traps (none are enabled): the same
# results, no fast-math.
target_compile_options(glassgen_raster PRIVATE -fno-trapping-math)
# The version, for file headers and --version.
foreach(m pattern pov app)
  target_compile_definitions(glassgen_${m} PRIVATE GLASSGEN_VERSION="${GLASSGEN_VERSION}")
endforeach()

# libglassgen_image.so: the only code that links OpenImageIO, next to the
# binaries (bin/) where image/image_io.cpp finds it via /proc/self/exe.
add_library(glassgen_image_oiio MODULE ${CMAKE_CURRENT_SOURCE_DIR}/image/oiio/oiio_plugin.cpp)
target_include_directories(glassgen_image_oiio PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glassgen_image_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(glassgen_image_oiio PROPERTIES OUTPUT_NAME glassgen_image
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin CXX_VISIBILITY_PRESET hidden)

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
