# The command functions (src/commands), called directly: one test file per command.  The pdw
# binary end to end is tests/app.
pdw_add_test(pdw_commands_tests
  SOURCES analyse_test.cpp sweep_test.cpp simulate_test.cpp basin_test.cpp certify_test.cpp crosscheck_test.cpp
          evolve_test.cpp run_test.cpp render_test.cpp plot_test.cpp walker_input_test.cpp analyse_data_test.cpp
          trajectory_round_trip_test.cpp measure_test.cpp frontier_test.cpp pareto_test.cpp
  LIBS pdw_commands)
# render_test.cpp reads its MP4s back with tests/render/video's probe.
if(TARGET pdw_render)
  target_link_libraries(pdw_commands_tests PRIVATE pdw_render_fixture)
endif()
