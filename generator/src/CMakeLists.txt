# One static library per folder, dependencies one way (a folder uses only
# the folders left of it):
#
#   util <- geom <- cells <- layout, color, raster, came, pattern, pov <- app
#
# raster uses color's noise and palette; pov (NAME.inc) assembles raster's
# texture and came's SDL. geom and cells know nothing of OpenImageIO or
# CLI11; OpenImageIO is private to the folders that read or write images
# (color, raster), CLI11 to app. Included by the top-level CMakeLists.txt and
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

glassgen_module(util PUBLIC Threads::Threads)
glassgen_module(geom PUBLIC glassgen_util PRIVATE CGAL::CGAL)       # exact predicates
glassgen_module(cells PUBLIC glassgen_geom PRIVATE CGAL::CGAL)      # verify: CGAL's Delaunay
glassgen_module(layout PUBLIC glassgen_cells PRIVATE nlohmann_json::nlohmann_json)
glassgen_module(color PUBLIC glassgen_cells PRIVATE PkgConfig::OIIO)    # image:PATH colours
glassgen_module(raster PUBLIC glassgen_color PRIVATE PkgConfig::OIIO)   # PNG layers
glassgen_module(came PUBLIC glassgen_cells)
glassgen_module(pattern PUBLIC glassgen_cells)
glassgen_module(pov PUBLIC glassgen_raster glassgen_came)
glassgen_module(app PUBLIC glassgen_layout glassgen_pov glassgen_pattern PRIVATE CLI11::CLI11)
# The version, for file headers and --version.
foreach(m pattern pov app)
  target_compile_definitions(glassgen_${m} PRIVATE GLASSGEN_VERSION="${GLASSGEN_VERSION}")
endforeach()
