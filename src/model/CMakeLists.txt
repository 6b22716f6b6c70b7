add_library(pdw_model STATIC genes.cpp walker_genes.cpp leg_pose.cpp initial_pose.cpp gene_check.cpp)
target_include_directories(pdw_model PUBLIC ${PDW_SOURCE_ROOT}/src)
target_link_libraries(pdw_model PUBLIC pdw_core)
pdw_install_library(pdw_model)
