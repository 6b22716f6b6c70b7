# Whether pdw builds its Python module (python/, docs/python.md): when PDW_BUILD_PYTHON is on and
# Debian's python3 with its headers and pybind11 are found.  Included before the libraries, because
# a Python extension is a shared object and the static libraries it links must then be position
# independent (-fPIC; without it they are the compiler's default PIE, which no shared object takes).
#
# Debian's pybind11 and numpy are built for /usr/bin/python3, so that is the interpreter looked for
# first (a pyenv python may come first on PATH); -DPython3_EXECUTABLE=... chooses another.
option(PDW_BUILD_PYTHON "Build the Python module pdw (pybind11) when Python 3 and pybind11 are found" ON)
set(PDW_HAS_PYTHON OFF)
if(PDW_BUILD_PYTHON)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python 3 the pdw module is built for")
  endif()
  find_package(Python3 COMPONENTS Interpreter Development.Module QUIET)
  if(Python3_FOUND)
    set(PYBIND11_FINDPYTHON ON)  # pybind11 takes the Python3 found above
    find_package(pybind11 2.6 CONFIG QUIET)
  endif()
  if(Python3_FOUND AND pybind11_FOUND)
    set(PDW_HAS_PYTHON ON)
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    # Position-independent code may not inline a global function another library could replace;
    # pdw's libraries replace none of theirs, so they keep the inlining (and speed) of PIE code.
    add_compile_options(-fno-semantic-interposition)
    message(STATUS "pdw: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), pybind11 ${pybind11_VERSION}")
  else()
    message(STATUS "pdw: no Python module (needs python3-dev and pybind11-dev: scripts/packages.txt)")
  endif()
endif()
