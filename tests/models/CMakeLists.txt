# The models behind models/model.hpp: one test file per model folder (tests/models/<name>_test.cpp,
# globbed, so a new model's test needs no line here) and the registry's.
file(GLOB PDW_MODELS_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
pdw_add_test(pdw_models_tests SOURCES ${PDW_MODELS_TESTS} LIBS pdw_models)
