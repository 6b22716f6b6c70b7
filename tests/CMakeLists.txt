include(GoogleTest)

# pdw_add_test(NAME SOURCES... LIBS...): one GoogleTest executable, tests discovered into CTest.
function(pdw_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PDW_SOURCE_ROOT="${PDW_SOURCE_ROOT}")
  target_include_directories(${name} PRIVATE ${PDW_SOURCE_ROOT}/tests)  # tests/shared/
  gtest_discover_tests(${name} WORKING_DIRECTORY ${CMAKE_BINARY_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

# PDW_MPIRUN: how tests start N ranks (append -n N PROGRAM).  Open MPI wants --oversubscribe on a
# machine with fewer cores than ranks, and --allow-run-as-root in a container run as root.
if(TARGET pdw_mpi)
  set(PDW_MPIRUN ${MPIEXEC_EXECUTABLE})
  execute_process(COMMAND ${MPIEXEC_EXECUTABLE} --version OUTPUT_VARIABLE mpirun_version ERROR_QUIET)
  if(mpirun_version MATCHES "Open MPI|OpenRTE|open-mpi")
    list(APPEND PDW_MPIRUN --oversubscribe --allow-run-as-root)
  endif()
endif()

# Tests mirror the source tree; a folder that is not there yet is skipped.
foreach(dir core model kneed sim ga analysis evolve search io mpi render models commands app package fuzz sanitizers layers)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

if(PDW_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
