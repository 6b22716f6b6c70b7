# pdw_commands: one function per pdw command (commands/<name>.hpp).  Each takes a plain request
# (the settings the command's flags set) and returns what was computed, which files were written
# and the verdict; it knows no command line and no terminal.  This is where a command chooses its
# model from a walker file, builds the echo its outputs carry and checks what the libraries below
# cannot (a slope range for the model, a start inside the slopes), and where `pdw run` chains the
# stages.  Above pdw_models (the walker file's model), pdw_evolve, pdw_io, the renderers and
# pdw_walker_mpi; only src/app links it.
file(GLOB PDW_COMMANDS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pdw_commands STATIC ${PDW_COMMANDS_SOURCES})
target_include_directories(pdw_commands PUBLIC ${PDW_SOURCE_ROOT}/src)
target_link_libraries(pdw_commands PUBLIC pdw_models pdw_search pdw_evolve pdw_io pdw_analysis pdw_walker_mpi nlohmann_json::nlohmann_json)
foreach(lib pdw_walker_video pdw_plot)
  if(TARGET ${lib})
    target_link_libraries(pdw_commands PUBLIC ${lib})
  endif()
endforeach()
