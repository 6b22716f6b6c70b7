# The frontier search (src/search): its objective on a shipped walker, determinism over threads,
# bad settings.
pdw_add_test(pdw_search_tests SOURCES frontier_objective_test.cpp frontier_search_test.cpp LIBS pdw_search pdw_io)
