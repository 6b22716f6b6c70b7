pdw_add_test(pdw_app_tests SOURCES cli_errors_test.cpp run_test.cpp evolve_resume_test.cpp curriculum_test.cpp LIBS pdw_io)
target_compile_definitions(pdw_app_tests PRIVATE PDW_BINARY="$<TARGET_FILE:pdw>")
add_dependencies(pdw_app_tests pdw)
