# `mpirun -n 2 pdw evolve` end to end (with MPI only): the same files as one process, --resume across
# rank counts, a killed rank, more ranks than individuals.
if(NOT TARGET pdw_mpi)
  return()
endif()
add_test(NAME app.MpiEvolve COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_evolve.sh $<TARGET_FILE:pdw> ${PDW_SOURCE_ROOT}
                                    ${CMAKE_BINARY_DIR}/mpi_evolve_test ${PDW_MPIRUN})
set_tests_properties(app.MpiEvolve PROPERTIES TIMEOUT 300)
# A worker rank stopped mid-run (kill -STOP): the job ends at PDW_MPI_RANK_TIMEOUT naming it.
add_test(NAME app.MpiHungRank COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_hung_rank.sh $<TARGET_FILE:pdw> ${PDW_SOURCE_ROOT}
                                      ${CMAKE_BINARY_DIR}/mpi_hung_rank_test ${PDW_MPIRUN})
set_tests_properties(app.MpiHungRank PROPERTIES TIMEOUT 180)
# Under ASan, leak stacks taken with the slow unwinder reach Open MPI's libraries through its
# plugins, so tests/sanitizers/lsan.supp can name them.
if(PDW_SANITIZE STREQUAL "address")
  set_tests_properties(app.MpiEvolve app.MpiHungRank PROPERTIES ENVIRONMENT "ASAN_OPTIONS=fast_unwind_on_malloc=0")
endif()
