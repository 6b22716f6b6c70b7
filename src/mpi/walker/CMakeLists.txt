# pdw_walker_mpi: pdw under mpirun (mpi_launch.hpp): the process's MPI session, rank 0's evaluator
# factory for the walker problem and the other ranks' serving loop.  Built without MPI too, where
# it only refuses to run under an MPI launcher.  Above pdw_evolve and pdw_io (the walker problem and
# its bytes) and pdw_mpi, which know nothing of it.
add_library(pdw_walker_mpi STATIC mpi_launch.cpp)
target_include_directories(pdw_walker_mpi PUBLIC ${PDW_SOURCE_ROOT}/src)
target_link_libraries(pdw_walker_mpi PUBLIC pdw_evolve PRIVATE pdw_io pdw_core)
if(TARGET pdw_mpi)
  target_link_libraries(pdw_walker_mpi PRIVATE pdw_mpi)
endif()
