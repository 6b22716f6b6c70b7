# pdw_render: abstract scene snapshots -> OSMesa frames -> MP4 (libav*) and PNG.
# OSMesa enters only in osmesa_context.cpp and gl_renderer.cpp.  Link -lOSMesa alone (PkgConfig::OSMESA),
# never OpenGL::GL as well: with both, every glGetString returns NULL and nothing draws.
# Without OSMesa the no-op renderer is built instead, so everything still links and tests.
if(NOT TARGET PkgConfig::LIBAV OR NOT TARGET pdw_libyuv)
  message(STATUS "pdw_render: libav* or libyuv not found, render/video skipped")
  return()
endif()

set(PDW_RENDER_SOURCES
  camera.cpp
  clip_frame.cpp
  bitmap_font.cpp
  filmstrip.cpp
  png_codec.cpp
  render_mp4.cpp
  render_settings.cpp
  video_encoder.cpp)
if(TARGET PkgConfig::OSMESA)
  list(APPEND PDW_RENDER_SOURCES gl_renderer.cpp osmesa_context.cpp meshes.cpp)
else()
  message(STATUS "pdw_render: OSMesa not found, building the no-op renderer")
  list(APPEND PDW_RENDER_SOURCES noop_renderer.cpp)
endif()

add_library(pdw_render STATIC ${PDW_RENDER_SOURCES})
target_include_directories(pdw_render PUBLIC ${PDW_SOURCE_ROOT})
target_link_libraries(pdw_render PUBLIC pdw_core PRIVATE PkgConfig::LIBAV pdw_libyuv Threads::Threads)
if(TARGET PkgConfig::OSMESA)
  target_link_libraries(pdw_render PRIVATE PkgConfig::OSMESA)
  target_compile_definitions(pdw_render PUBLIC PDW_RENDER_DRAWS=1)
endif()
target_compile_definitions(pdw_render PUBLIC PDW_HAS_RENDER=1)
