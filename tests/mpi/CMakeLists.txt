# The MPI evaluator under mpirun with 2 ranks (rank 1 serves the tests rank 0 runs).
if(NOT TARGET pdw_mpi)
  return()
endif()
add_executable(test_mpi_evaluator mpi_evaluator_test.cpp)
target_link_libraries(test_mpi_evaluator PRIVATE pdw_mpi MPI::MPI_CXX GTest::gtest)  # MPI: a test problem probes for messages
target_include_directories(test_mpi_evaluator PRIVATE ${PDW_SOURCE_ROOT}/tests)
add_test(NAME mpi.Evaluator COMMAND ${PDW_MPIRUN} -n 2 $<TARGET_FILE:test_mpi_evaluator>)
set_tests_properties(mpi.Evaluator PROPERTIES TIMEOUT 120)
# Under ASan, leak stacks taken with the slow unwinder reach Open MPI's libraries through its
# plugins, so tests/sanitizers/lsan.supp can name them.
if(PDW_SANITIZE STREQUAL "address")
  set_tests_properties(mpi.Evaluator PROPERTIES ENVIRONMENT "ASAN_OPTIONS=fast_unwind_on_malloc=0")
endif()
