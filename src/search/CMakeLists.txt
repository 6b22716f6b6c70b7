# pdw_search: `pdw frontier`'s optimiser search (docs/frontier.md).  Its objective (the steepest
# slope a walker's gait is stable on and reached from its start, in the exact model) and the
# multi-start CMA-ES over the genes, from pagmo2 (Debian's libpagmo-dev; required).  No files: the
# command checkpoints what it hands back.
find_package(Pagmo REQUIRED)
add_library(pdw_search STATIC frontier_objective.cpp frontier_search.cpp)
target_include_directories(pdw_search PUBLIC ${PDW_SOURCE_ROOT}/src)
target_link_libraries(pdw_search PUBLIC pdw_evolve pdw_kneed pdw_analysis pdw_model pdw_core PRIVATE Pagmo::pagmo)
