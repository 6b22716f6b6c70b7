# Fuzz targets of the parsers users feed (tests/fuzz/README.md).  Each fuzz_NAME.cpp is one
# LLVMFuzzerTestOneInput linked with fuzz_driver.cpp; the suite runs each over its corpus and a few
# thousand mutants (tests/fuzz/run: a million).
set(PDW_FUZZ_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(pdw_fuzz_targets walker_file experiment_config checkpoint cli data_table)
set(pdw_fuzz_libs_walker_file pdw_io)
set(pdw_fuzz_libs_experiment_config pdw_io)
set(pdw_fuzz_libs_checkpoint pdw_io pdw_ga)
set(pdw_fuzz_libs_data_table pdw_io)
# The command line: pdw's commands as pdw links them (src/app's pdw_cli: all of src/app but main.cpp).
set(pdw_fuzz_libs_cli pdw_cli)
# Seeds beyond tests/fuzz/corpus/NAME: the files pdw ships.
file(GLOB pdw_fuzz_seeds_walker_file ${PDW_SOURCE_ROOT}/assets/walkers/*.json ${PDW_SOURCE_ROOT}/assets/walkers/counterexamples/*.json ${PDW_SOURCE_ROOT}/docs/results/walkers/*.json)
file(GLOB pdw_fuzz_seeds_experiment_config ${PDW_SOURCE_ROOT}/assets/configs/*.toml ${PDW_SOURCE_ROOT}/docs/results/*.toml)
set(pdw_fuzz_seeds_checkpoint "")
set(pdw_fuzz_seeds_cli "")
set(pdw_fuzz_seeds_data_table "")
# Mutants per target in the suite's short run (about a second each in a release build).
set(pdw_fuzz_runs_walker_file 20000)
set(pdw_fuzz_runs_experiment_config 20000)
set(pdw_fuzz_runs_checkpoint 3000)
set(pdw_fuzz_runs_cli 3000)
set(pdw_fuzz_runs_data_table 20000)

foreach(t ${pdw_fuzz_targets})
  add_executable(fuzz_${t} fuzz_${t}.cpp fuzz_driver.cpp)
  target_link_libraries(fuzz_${t} PRIVATE Threads::Threads ${pdw_fuzz_libs_${t}})
  target_include_directories(fuzz_${t} PRIVATE ${PDW_FUZZ_DIR} ${PDW_SOURCE_ROOT}/src)
  # Configs are read as if they were in assets/configs, so their start_from walkers are found.
  target_compile_definitions(fuzz_${t} PRIVATE PDW_FUZZ_CONFIG_SOURCE="${PDW_SOURCE_ROOT}/assets/configs/fuzz.toml"
                                                PDW_SOURCE_ROOT="${PDW_SOURCE_ROOT}")
  # A folder per target: the driver leaves fuzz-crash-input and fuzz-slowest-input where it runs,
  # and the targets run at the same time.
  file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${t})
  add_test(NAME Fuzz.${t}
           COMMAND fuzz_${t} --runs ${pdw_fuzz_runs_${t}} --timeout 10 --dict ${PDW_FUZZ_DIR}/${t}.dict
                   ${PDW_FUZZ_DIR}/corpus/${t} ${pdw_fuzz_seeds_${t}}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/${t})
endforeach()
