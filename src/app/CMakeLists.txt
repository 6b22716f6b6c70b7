# The pdw command line.  Each subcommand lives in its own cmd_*.cpp: its flags (bound to the
# request of its function in src/commands), the call, and the printing of the result; it
# registers itself with command_registry.hpp, so adding a subcommand touches no other file here.
# pdw_cli: every .cpp here but main.cpp (the cmd_*.cpp subcommands and the little they share:
# flags, terminal output).  An object library, so each command's registration is linked in
# (a static archive would drop the cmd_*.o nothing refers to by name); pdw and tests/fuzz's
# command-line fuzzer link it and compile none of these files themselves.
file(GLOB PDW_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM PDW_CLI_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
add_library(pdw_cli OBJECT ${PDW_CLI_SOURCES})
target_include_directories(pdw_cli PUBLIC ${PDW_SOURCE_ROOT}/src)
target_link_libraries(pdw_cli PUBLIC CLI11::CLI11 pdw_commands)

add_executable(pdw main.cpp)
target_link_libraries(pdw PRIVATE pdw_cli)
set_target_properties(pdw PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
install(TARGETS pdw RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
