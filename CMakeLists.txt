cmake_minimum_required(VERSION 3.25)
project(pdw VERSION 0.1.0 LANGUAGES CXX)

# pdw: evolve, simulate, render and analyse passive dynamic walkers.
# Module map (dependencies point one way):
#   src/app (pdw's command line) -> src/commands (one function per command) -> src/models (one
#   home per walking model), src/mpi, render/ -> src/io -> src/evolve (experiment layer) -> src/sim,
#   src/ga, src/kneed -> analysis, src/model -> src/core (docs/evolve.md, "Where to change things").
#   render/video knows src/core scene snapshots only.  src/io holds files (JSON, TOML, CSV, atomic writes).

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

# Bit-for-bit replay: no fused multiply-add contraction, no fast-math.
add_compile_options(-Wall -Wextra -Wpedantic -ffp-contract=off)
# CI builds with warnings as errors (scripts/setup turns this on when CI=true), so a warning fails
# CI instead of piling up in a log nobody reads.
option(PDW_WARNINGS_AS_ERRORS "Treat compiler warnings as errors (-Werror)" OFF)
if(PDW_WARNINGS_AS_ERRORS)
  add_compile_options(-Werror)
endif()

include(cmake/Sanitizers.cmake)

option(PDW_BUILD_TESTS "Build the test suite" ON)
option(PDW_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(PDW_WITH_MPI "Evaluate over MPI ranks when MPI is found (mpirun -n N pdw evolve ...)" ON)

find_package(PkgConfig REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
pkg_check_modules(OSMESA IMPORTED_TARGET osmesa)
pkg_check_modules(LIBAV IMPORTED_TARGET libavcodec libavformat libswscale libavutil)
# libyuv converts the video's RGBA frames to yuv420p (render/video/video_encoder.cpp); no .pc file.
find_path(LIBYUV_INCLUDE_DIR libyuv/convert.h)
find_library(LIBYUV_LIBRARY yuv)
if(LIBYUV_INCLUDE_DIR AND LIBYUV_LIBRARY)
  add_library(pdw_libyuv UNKNOWN IMPORTED)
  set_target_properties(pdw_libyuv PROPERTIES IMPORTED_LOCATION ${LIBYUV_LIBRARY}
                                              INTERFACE_INCLUDE_DIRECTORIES ${LIBYUV_INCLUDE_DIR})
endif()
find_package(Boost 1.74 REQUIRED)
if(PDW_WITH_MPI)
  find_package(MPI COMPONENTS CXX)  # optional: without it pdw evaluates on threads only (src/mpi)
endif()

set(PDW_SOURCE_ROOT ${CMAKE_CURRENT_SOURCE_DIR})
include(cmake/PdwInstall.cmake)
include(cmake/PdwPython.cmake)

add_subdirectory(src)
add_subdirectory(analysis)
add_subdirectory(render)
add_subdirectory(src/commands)  # above every library; below src/app only
add_subdirectory(src/app)
pdw_install_package()

if(PDW_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(PDW_HAS_PYTHON)
  add_subdirectory(python)  # the Python module pdw over src/commands and the libraries, its pytest tests
endif()

# In a sanitizer build every executable carries the runtime options (cmake/Sanitizers.cmake).
pdw_sanitizer_defaults_into_executables()
