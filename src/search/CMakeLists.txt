# pdw_search: the optimiser searches over the genes in the exact model, with pagmo2 (Debian's
# libpagmo-dev; required).  `pdw frontier`'s (docs/frontier.md): its objective (the steepest slope a
# walker's gait is stable on and reached from its start) and the multi-start CMA-ES over the genes.
# `pdw pareto`'s (docs/pareto.md): NSGA-II over the genes for the mass distribution (cost of
# transport against max |λ|) and the low end of a branch in the slope.  No files: the commands
# write what they hand back.
find_package(Pagmo REQUIRED)
add_library(pdw_search STATIC frontier_objective.cpp frontier_search.cpp mass_pareto.cpp near_zero_slope.cpp)
target_include_directories(pdw_search PUBLIC ${PDW_SOURCE_ROOT}/src)
target_link_libraries(pdw_search PUBLIC pdw_evolve pdw_kneed pdw_analysis pdw_model pdw_core PRIVATE Pagmo::pagmo)
