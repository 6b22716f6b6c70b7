# Cost of one Floquet analysis of the simplest walking model, beside one stride (the baseline).
add_executable(bench_analysis floquet_bench.cpp)
target_link_libraries(bench_analysis PRIVATE pdw_analysis benchmark::benchmark)
# pdw sweep's cost targets, a plain program printing a table: the simplest model over 0.009-0.0195
# (<= 20 s) and a kneed walker in the exact model over 0.05-0.30 (<= 60 s), beside baselines.
add_executable(bench_sweep sweep_bench.cpp)
target_link_libraries(bench_sweep PRIVATE pdw_evolve pdw_io)
target_compile_definitions(bench_sweep PRIVATE PDW_SOURCE_ROOT="${PDW_SOURCE_ROOT}")
# Multipliers estimated from noisy data against the exact ones of pdw's models: a plain program
# printing tables (docs/results/data_estimates.md).
add_executable(bench_data_estimates data_estimates_bench.cpp)
target_link_libraries(bench_data_estimates PRIVATE pdw_evolve pdw_io)
target_compile_definitions(bench_data_estimates PRIVATE PDW_SOURCE_ROOT="${PDW_SOURCE_ROOT}")
# pdw analyse --data / --trajectory's cost targets: 10^5 sections <= 2 s, Rosenstein on 10^5 samples <= 10 s.
add_executable(bench_data data_bench.cpp)
target_link_libraries(bench_data PRIVATE pdw_analysis)
