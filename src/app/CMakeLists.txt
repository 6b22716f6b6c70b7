# The pdw command.  Each subcommand lives in its own cmd_*.cpp and registers itself with
# command_registry.hpp, so adding a subcommand touches no other file.
# pdw_cli: every .cpp here but main.cpp (the cmd_*.cpp subcommands and the little they share:
# flags, progress, evolve_into).  An object library, so each command's registration is linked in
# (a static archive would drop the cmd_*.o nothing refers to by name); pdw and tests/fuzz's
# command-line fuzzer link it and compile none of these files themselves.
file(GLOB PDW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PDW_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(pdw_cli OBJECT ${PDW_CLI_SOURCES})
target_include_directories(pdw_cli PUBLIC ${PDW_SOURCE_ROOT}/src)
target_link_libraries(pdw_cli PUBLIC CLI11::CLI11 pdw_core)
# Every library that exists is linked; subcommands use what they need.
foreach(lib pdw_io pdw_model pdw_sim pdw_ga pdw_evolve pdw_analysis pdw_render pdw_walker_video pdw_plot pdw_walker_mpi)
  if(TARGET ${lib})
    target_link_libraries(pdw_cli PUBLIC ${lib})
  endif()
endforeach()

add_executable(pdw main.cpp)
target_link_libraries(pdw PRIVATE pdw_cli)
set_target_properties(pdw PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS pdw RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
