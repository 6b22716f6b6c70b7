# The MPI benchmark's pieces (scripts/bench-mpi runs them): the real walker's evaluation times
# (mpi_evaluation_times), what a job costs beyond its evaluation over MPI (mpi_overhead),
# and the scaling model over those figures (mpi_scaling_model).
add_executable(mpi_evaluation_times evaluation_times.cpp breeding_dependencies.cpp)
target_link_libraries(mpi_evaluation_times PRIVATE pdw_evolve pdw_io)
add_executable(mpi_scaling_model scaling_model.cpp)
target_link_libraries(mpi_scaling_model PRIVATE pdw_ga)
if(TARGET pdw_mpi)
  add_executable(mpi_overhead mpi_overhead.cpp)
  target_link_libraries(mpi_overhead PRIVATE pdw_mpi MPI::MPI_CXX)
endif()
# The GA's real schedule (ThreadEvaluator, ga.speculate off and on) over the run's recorded
# evaluation times, slept rather than computed: independent of the machine's load.
add_executable(ga_speculation_replay speculation_replay.cpp)
target_link_libraries(ga_speculation_replay PRIVATE pdw_evolve pdw_io)
