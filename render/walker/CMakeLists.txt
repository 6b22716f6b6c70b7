# pdw_walker_video: the pictures of one walker (pdw render, pdw run): its model (a VideoModel the
# commands make) simulated with a scene snapshot every frame, drawn and encoded by pdw_render,
# written by pdw_io.
if(NOT TARGET pdw_render)
  return()
endif()
add_library(pdw_walker_video STATIC walker_video.cpp)
target_include_directories(pdw_walker_video PUBLIC ${PDW_SOURCE_ROOT})
target_link_libraries(pdw_walker_video PUBLIC pdw_render pdw_io)
