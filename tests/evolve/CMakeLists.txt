pdw_add_test(pdw_evolve_tests
  SOURCES walker_problem_test.cpp robustness_test.cpp walker_stride_map_test.cpp crosscheck_test.cpp
          certify_test.cpp basin_test.cpp stability_fitness_test.cpp
  LIBS pdw_evolve pdw_io)
# The evolution run as functions: resume, seeding, goal, refinement, slope curriculum (in memory,
# and once in a run folder).
# The config's field table (pdw_experiment: no ODE, no files).
pdw_add_test(pdw_experiment_tests SOURCES config_field_test.cpp experiment_fields_test.cpp LIBS pdw_experiment)
pdw_add_test(pdw_evolution_run_tests
  SOURCES evolution_run_test.cpp slope_curriculum_test.cpp fault_injection_test.cpp
  LIBS pdw_evolve pdw_io)
