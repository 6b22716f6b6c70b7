# The pdw command end to end, as users meet it: bad input, the main job on a tiny config, and
# the commands' exit codes and files.  Each command's function is tested directly in tests/commands,
# the libraries below it beside them (tests/evolve, tests/io).
pdw_add_test(pdw_app_tests SOURCES cli_errors_test.cpp run_test.cpp cmd_analyse_test.cpp cmd_sweep_test.cpp cmd_crosscheck_test.cpp cmd_certify_test.cpp cmd_measure_test.cpp interrupt_test.cpp bad_input_test.cpp field_flags_test.cpp
             assets_test.cpp
             LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(pdw_app_tests PRIVATE PDW_BINARY="$<TARGET_FILE:pdw>")
add_dependencies(pdw_app_tests pdw)

# report.html in a real browser (skips without Chromium).
add_subdirectory(browser)

# pdw evolve over MPI ranks (with MPI only).
add_subdirectory(mpi)
