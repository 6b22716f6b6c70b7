# pdw_models: one home per walking model (src/models/<name>/), all behind models/model.hpp, and the
# registry that opens a walker file as its model.  The adapters wrap the models that predate the
# interface (analysis/simplest_walker, src/kneed with io/mechanism_file, src/sim with src/evolve),
# so this library sits above src/evolve and src/io and below src/commands.  A new model is a new
# folder here and one row in registry.cpp: the sources are globbed.
file(GLOB_RECURSE PDW_MODELS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pdw_models STATIC ${PDW_MODELS_SOURCES})
target_include_directories(pdw_models PUBLIC ${PDW_SOURCE_ROOT}/src)
target_link_libraries(pdw_models PUBLIC pdw_evolve pdw_io pdw_sim pdw_kneed pdw_analysis pdw_core
                      nlohmann_json::nlohmann_json Boost::headers)
