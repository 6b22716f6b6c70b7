# render/video: scene -> OSMesa frames -> MP4/PNG.  render/walker: a walker simulated and drawn.
# render/plot: gnuplot figures.
foreach(module video walker plot)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
