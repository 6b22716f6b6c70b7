# One test file per source file of src/io.
pdw_add_test(pdw_io_tests
  SOURCES
    walker_file_test.cpp
    input_file_test.cpp
    atomic_file_test.cpp
    folder_lock_test.cpp
    video_tags_test.cpp
    ga_checkpoint_test.cpp
    evolution_csv_test.cpp
    experiment_config_toml_test.cpp
    experiment_config_json_test.cpp
    documented_config_test.cpp
    run_folder_test.cpp
    gait_files_test.cpp
    slope_range_test.cpp
    sweep_files_test.cpp
    walker_problem_bytes_test.cpp
    mechanism_file_test.cpp
    run_report_test.cpp
    data_table_file_test.cpp
  LIBS pdw_io)
