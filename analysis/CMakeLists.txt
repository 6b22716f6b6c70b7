# pdw_analysis: the gait analyser (periods, transients, return maps, fixed points, Floquet
# multipliers, verdicts) and the reference simplest walking model.  Eigen and Boost headers
# (odeint, math roots) and pdw_core only: no ODE, no files.
file(GLOB PDW_ANALYSIS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(pdw_analysis STATIC ${PDW_ANALYSIS_SOURCES})
target_include_directories(pdw_analysis PUBLIC ${PDW_SOURCE_ROOT})
target_link_libraries(pdw_analysis PUBLIC pdw_core Eigen3::Eigen Boost::headers)
# nanoflann (header-only, Debian's libnanoflann-dev, no CMake package) is the k-d tree of
# lyapunov.cpp only: private, so neither the installed headers nor their users need it.
find_path(NANOFLANN_INCLUDE_DIR nanoflann.hpp REQUIRED)
target_include_directories(pdw_analysis PRIVATE ${NANOFLANN_INCLUDE_DIR})
pdw_install_library(pdw_analysis)

# pdw_analysis_gtest: the GoogleTest assertions on a gait (gtest_periodicity.hpp), for users' own
# tests; a target of its own so that the analyser does not need GoogleTest.
find_package(GTest QUIET)
if(TARGET GTest::gtest)
  add_library(pdw_analysis_gtest INTERFACE)
  target_link_libraries(pdw_analysis_gtest INTERFACE pdw_analysis GTest::gtest)
  pdw_install_library(pdw_analysis_gtest EXPORT_SET pdwGTestTargets)
endif()
