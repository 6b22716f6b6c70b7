# pdw_experiment: the experiment's plain values (its config, what a run hands its store).  No ODE,
# no files: src/io reads and writes them.
add_library(pdw_experiment STATIC experiment_config.cpp config_field.cpp experiment_fields.cpp keys_added_later.cpp)
target_include_directories(pdw_experiment PUBLIC ${PDW_SOURCE_ROOT}/src)
target_link_libraries(pdw_experiment PUBLIC pdw_ga pdw_model pdw_core)

# pdw_evolve: the experiment layer.  The walker as a GA problem, the robustness check, the walker's
# stride map for the analyser, and the evolution run itself (phases, slope curriculum, winner
# choice, the paper's final step, seeding), which keeps what it makes in a RunStore; the walker
# as a family of stride maps in the slope and the models `pdw sweep` sweeps; the walks `pdw analyse`
# analyses.
add_library(pdw_evolve STATIC
  walker_problem.cpp
  robustness.cpp
  walker_stride_map.cpp
  kneed_walk.cpp
  ga_phase.cpp
  winner.cpp
  seeding.cpp
  final_step.cpp
  slope_curriculum.cpp
  evolution_run.cpp
  resume_check.cpp
  certify.cpp
  basin.cpp
  stability_fitness.cpp
  walk_period.cpp
  walker_sweep.cpp
  walker_analysis.cpp
  crosscheck.cpp
  sweep_models.cpp
  gait_walks.cpp)
target_include_directories(pdw_evolve PUBLIC ${PDW_SOURCE_ROOT}/src)
target_link_libraries(pdw_evolve PUBLIC pdw_experiment pdw_ga pdw_sim pdw_kneed pdw_analysis pdw_model pdw_core)
pdw_install_library(pdw_experiment)
pdw_install_library(pdw_evolve)
