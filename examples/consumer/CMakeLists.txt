# A project of its own that uses an installed pdw, as a user's would:
#   cmake -S examples/consumer -B build-consumer -DCMAKE_PREFIX_PATH=P && cmake --build build-consumer
#   ctest --test-dir build-consumer
# where P is the prefix pdw was installed into (cmake --install build --prefix P).
cmake_minimum_required(VERSION 3.25)
project(pdw_consumer LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(pdw 0.1 CONFIG REQUIRED)
find_package(GTest REQUIRED)

add_executable(walker_periodicity_test walker_periodicity_test.cpp)
# pdw::evolve: the walker's stride map; pdw::io: walker files; pdw::analysis_gtest: the assertions
# (pdw::analysis and pdw::sim come with them).
target_link_libraries(walker_periodicity_test PRIVATE pdw::evolve pdw::io pdw::analysis_gtest GTest::gtest_main)
target_compile_definitions(walker_periodicity_test PRIVATE
  PDW_WALKERS_DIR="${pdw_ASSETS_DIR}/walkers" PDW_PACKAGE_VERSION="${pdw_VERSION}")

enable_testing()
include(GoogleTest)
gtest_discover_tests(walker_periodicity_test)

# Measured data: sections from a file, judged on their own noise floor (pdw::io reads the table).
add_executable(data_periodicity_test data_periodicity_test.cpp)
target_link_libraries(data_periodicity_test PRIVATE pdw::io pdw::analysis_gtest GTest::gtest_main)
target_compile_definitions(data_periodicity_test PRIVATE PDW_EXAMPLE_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
gtest_discover_tests(data_periodicity_test)
