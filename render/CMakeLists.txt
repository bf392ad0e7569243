# Offscreen rendering: OSMesa (llvmpipe) context, OpenGL 3.3 core shaders, FreeType text,
# libpng output. Link OSMesa only, never libGL.
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_package(Freetype REQUIRED)
find_package(PNG REQUIRED)

add_library(granudamp_render STATIC
  cavity_trace.cpp
  contact_sheet.cpp
  frame_renderer.cpp
  gl_program.cpp
  glyph_atlas.cpp
  osmesa_context.cpp
  overlay.cpp
  png_io.cpp
  trajectory_renderer.cpp
  video_encoder.cpp
  view.cpp
)
target_include_directories(granudamp_render PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(granudamp_render PUBLIC granudamp_loader PRIVATE PkgConfig::OSMESA Freetype::Freetype PNG::PNG)
target_compile_options(granudamp_render PRIVATE ${GRANUDAMP_WARNINGS})
granudamp_precompiled_headers(granudamp_render LIBRARY)
