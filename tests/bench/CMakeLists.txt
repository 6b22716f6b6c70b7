# Benchmarks print figures beside a baseline measured in the same run (scripts/bench runs them all).
foreach(dir sim ga analysis kneed search render mpi)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
