add_library(pdw_core INTERFACE)
# core/version.hpp is generated from version.hpp.in into the build tree.
configure_file(version.hpp.in ${CMAKE_BINARY_DIR}/generated/core/version.hpp @ONLY)
target_include_directories(pdw_core INTERFACE ${PDW_SOURCE_ROOT}/src ${CMAKE_BINARY_DIR}/generated)
target_link_libraries(pdw_core INTERFACE Eigen3::Eigen Threads::Threads)
pdw_install_library(pdw_core)
pdw_install_headers(${CMAKE_BINARY_DIR}/generated/core MODULE core)
