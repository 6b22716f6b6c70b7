# The exact model's cost targets, a plain program printing a table beside its baselines: one exact
# stride against one ODE stride at dt 0.001 (goal >= 10x faster), and the Floquet multipliers of one
# walker in the exact model (goal <= 0.1 s) against the same analysis of the ODE walker.
add_executable(bench_kneed kneed_bench.cpp)
target_link_libraries(bench_kneed PRIVATE pdw_evolve pdw_io)
target_compile_definitions(bench_kneed PRIVATE PDW_SOURCE_ROOT="${PDW_SOURCE_ROOT}")
