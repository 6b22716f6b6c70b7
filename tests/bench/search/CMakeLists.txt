# The frontier search's evaluations per second in the exact model against the GA's evaluations of
# the same genomes in ODE (src/evolve's WalkerProblem), in one process, with their ratio.
add_executable(bench_search search_bench.cpp)
target_link_libraries(bench_search PRIVATE pdw_search pdw_evolve pdw_io)
target_compile_definitions(bench_search PRIVATE PDW_SOURCE_ROOT="${PDW_SOURCE_ROOT}")
