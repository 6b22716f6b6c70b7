# Library modules under src/, each with its own CMakeLists.txt (a module that is not there yet is
# skipped, so the tree builds while modules are being written).  Order matters: inner modules first.
foreach(module core model kneed sim ga evolve search io mpi mpi/walker models)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
