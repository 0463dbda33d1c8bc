# The studio: a local web server (cpp-httplib) over the pipeline. It depends
# on glassgen_app (the command line's entry point) and nothing depends on it
# but the glassgen command. The page and the render scene are embedded into
# the library at build time (embed.cmake).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
pkg_check_modules(LIBZIP REQUIRED IMPORTED_TARGET libzip)
# Every include of the POV-Ray library: NAME.inc includes some of them.
file(GLOB studio_pov_library CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/pov/*.inc)
set(studio_assets
  ${studio_pov_library}
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/studio.html
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/studio.js
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/studio.css
  ${CMAKE_CURRENT_SOURCE_DIR}/assets/studio.pov
  ${CMAKE_SOURCE_DIR}/scenes/quality/draft.ini
  ${CMAKE_SOURCE_DIR}/scenes/quality/preview.ini)
string(REPLACE ";" "|" studio_asset_list "${studio_assets}")  # one argument (embed.cmake splits it)
set(studio_embedded ${CMAKE_CURRENT_BINARY_DIR}/studio_assets.cpp)
add_custom_command(OUTPUT ${studio_embedded}
  COMMAND ${CMAKE_COMMAND} -DOUT=${studio_embedded} -DFILES=${studio_asset_list} -P ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  DEPENDS ${studio_assets} ${CMAKE_CURRENT_SOURCE_DIR}/embed.cmake
  COMMENT "Embedding the studio's page and render scene" VERBATIM)
set_source_files_properties(${studio_embedded} PROPERTIES COMPILE_OPTIONS -O0)  # constant data only
add_library(glassgen_studio STATIC page_design.cpp render.cpp server.cpp sessions.cpp studio_main.cpp shop_zip.cpp
            ${studio_embedded})
target_include_directories(glassgen_studio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(glassgen_studio PUBLIC glassgen_app
                      PRIVATE PkgConfig::HTTPLIB PkgConfig::LIBZIP nlohmann_json::nlohmann_json)
target_compile_options(glassgen_studio PRIVATE $<$<CONFIG:Release>:-O1>)  # request handling and formatting
