# The Python module pdw (docs/python.md): pdw/_pdw, a pybind11 extension thin over src/commands
# and the libraries (one binding file per area in python/src/), and the pure-Python part of the
# package (python/pdw/: keyword handling, pdw.testing).  Built as build/python/pdw/, so
# PYTHONPATH=build/python python3 -c "import pdw" works from the tree; installed into Debian's
# python3 site directory (docs/install.md).
file(GLOB PDW_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
pybind11_add_module(pdw_python MODULE NO_EXTRAS ${PDW_PYTHON_SOURCES})  # NO_EXTRAS: no LTO (minutes of linking)
target_link_libraries(pdw_python PRIVATE pdw_commands)
set(PDW_PYTHON_PACKAGE_DIR ${CMAKE_BINARY_DIR}/python/pdw)
set_target_properties(pdw_python PROPERTIES OUTPUT_NAME _pdw LIBRARY_OUTPUT_DIRECTORY ${PDW_PYTHON_PACKAGE_DIR})

# The package's Python files beside the extension, copied again whenever one changes.
file(GLOB PDW_PYTHON_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/pdw/*.py)
set(copied "")
foreach(f IN LISTS PDW_PYTHON_FILES)
  get_filename_component(name ${f} NAME)
  add_custom_command(OUTPUT ${PDW_PYTHON_PACKAGE_DIR}/${name} COMMAND ${CMAKE_COMMAND} -E copy ${f} ${PDW_PYTHON_PACKAGE_DIR}/${name}
                     DEPENDS ${f} COMMENT "python/pdw/${name}")
  list(APPEND copied ${PDW_PYTHON_PACKAGE_DIR}/${name})
endforeach()
add_custom_target(pdw_python_files ALL DEPENDS ${copied})
add_dependencies(pdw_python pdw_python_files)

# Debian's python3 searches P/lib/python3.X/dist-packages for P = /usr/local (the default prefix)
# and /usr (its site.py); for another prefix that folder goes on PYTHONPATH (docs/install.md).
# -DPDW_PYTHON_INSTALL_DIR=... puts the package elsewhere below the prefix.
set(PDW_PYTHON_INSTALL_DIR lib/python${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}/dist-packages
    CACHE STRING "Where, below the prefix, the pdw Python package is installed")
install(TARGETS pdw_python LIBRARY DESTINATION ${PDW_PYTHON_INSTALL_DIR}/pdw)
install(FILES ${PDW_PYTHON_FILES} DESTINATION ${PDW_PYTHON_INSTALL_DIR}/pdw)

# The pytest tests (python/tests/), one ctest test per file, with this build's module and pdw
# command; the examples' test runs examples/python.  pytest exits 5 when it collected nothing:
# that fails the test too, as a file whose tests all vanished should.
if(PDW_BUILD_TESTS)
  file(GLOB PDW_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test IN LISTS PDW_PYTHON_TESTS)
    get_filename_component(name ${test} NAME_WE)
    add_test(NAME python.${name}
             COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/tests)
    set_tests_properties(python.${name} PROPERTIES
                         ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PDW_SOURCE_DIR=${PDW_SOURCE_ROOT};PDW_BUILD_DIR=${CMAKE_BINARY_DIR};PDW_CLI=$<TARGET_FILE:pdw>;MPLBACKEND=Agg"
                         LABELS python)
  endforeach()
endif()

# The benchmark's C++ side (python/bench/bench_pdw.py runs it beside the same calls from Python).
if(PDW_BUILD_BENCHMARKS)
  add_executable(pdw_python_bench_baseline bench/baseline.cpp)
  target_link_libraries(pdw_python_bench_baseline PRIVATE pdw_commands)
endif()
