# Installing pdw: `cmake --install build --prefix P` puts the pdw command in P/bin, the libraries in
# P/lib, their headers under P/include/pdw/, the shipped assets in P/share/pdw, a CMake package
# (find_package(pdw CONFIG) -> pdw::analysis, pdw::sim, ...) and pkg-config files (pdw, pdw-analysis).
#
# A library joins the package with one line in its CMakeLists.txt, after its target is complete:
#   pdw_install_library(pdw_NAME [EXCLUDE DIR ...] [EXPORT_SET SET])
# It becomes pdw::NAME; the headers of its directory are installed as P/include/pdw/MODULE/...
# (MODULE = the directory under src/, or under the top for analysis/ and render/), with the tree's
# includes ("ga/state.hpp") rewritten to the installed spelling ("pdw/ga/state.hpp"), so consumers
# write #include <pdw/analysis/gait_analysis.hpp> and put nothing but P/include on their path.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PDW_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/pdw)

# Before anything is installed: a prefix that cannot take the files is named, with why.
install(CODE [[
  set(_pdw_prefix "$ENV{DESTDIR}${CMAKE_INSTALL_PREFIX}")
  if(EXISTS "${_pdw_prefix}" AND NOT IS_DIRECTORY "${_pdw_prefix}")
    message(FATAL_ERROR "pdw: cannot install into prefix '${_pdw_prefix}': it is a file, not a directory")
  endif()
  execute_process(COMMAND "${CMAKE_COMMAND}" -E make_directory "${_pdw_prefix}" RESULT_VARIABLE _pdw_rc
                  ERROR_VARIABLE _pdw_err)
  if(NOT _pdw_rc EQUAL 0)
    string(STRIP "${_pdw_err}" _pdw_err)
    message(FATAL_ERROR "pdw: cannot install into prefix '${_pdw_prefix}': cannot create it (${_pdw_err})")
  endif()
  set(_pdw_probe "${_pdw_prefix}/.pdw-install-probe")
  execute_process(COMMAND "${CMAKE_COMMAND}" -E touch "${_pdw_probe}" RESULT_VARIABLE _pdw_rc
                  OUTPUT_QUIET ERROR_QUIET)
  if(NOT _pdw_rc EQUAL 0 OR NOT EXISTS "${_pdw_probe}")
    message(FATAL_ERROR "pdw: cannot install into prefix '${_pdw_prefix}': it is not writable; "
                        "choose one you can write (cmake --install build --prefix DIR) or get the rights to write it")
  endif()
  file(REMOVE "${_pdw_probe}")
]])

# The directory of a module's headers below P/include/pdw: src/ga -> ga, analysis -> analysis.
function(_pdw_module_of dir out)
  file(RELATIVE_PATH rel ${PDW_SOURCE_ROOT}/src ${dir})
  if(rel MATCHES "^\\.\\.")
    file(RELATIVE_PATH rel ${PDW_SOURCE_ROOT} ${dir})
  endif()
  set(${out} ${rel} PARENT_SCOPE)
endfunction()

# Installs the headers of `dir` as P/include/pdw/MODULE/, rewriting the tree's includes; MODULE is
# the directory's place in the tree unless given (generated headers).
function(pdw_install_headers dir)
  cmake_parse_arguments(ARG "" "MODULE" "EXCLUDE" ${ARGN})
  get_property(done GLOBAL PROPERTY PDW_INSTALLED_HEADER_DIRS)
  if(dir IN_LIST done)
    return()
  endif()
  set_property(GLOBAL APPEND PROPERTY PDW_INSTALLED_HEADER_DIRS ${dir})
  set(module ${ARG_MODULE})
  if(NOT module)
    _pdw_module_of(${dir} module)
  endif()
  install(CODE "include(\"${PDW_SOURCE_ROOT}/cmake/PdwInstallHeaders.cmake\")
pdw_rewrite_and_install_headers(\"${dir}\" \"${CMAKE_INSTALL_INCLUDEDIR}/pdw/${module}\" \"${ARG_EXCLUDE}\"
                                \"${CMAKE_BINARY_DIR}/pdw-installed-headers/${module}\")")
endfunction()

function(pdw_install_library target)
  cmake_parse_arguments(ARG "" "EXPORT_SET" "EXCLUDE" ${ARGN})
  if(NOT ARG_EXPORT_SET)
    set(ARG_EXPORT_SET pdwTargets)
  endif()
  string(REGEX REPLACE "^pdw_" "" name ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${name})
  # The tree's include directories hold for the build only; installed, it is P/include.
  get_property(dirs TARGET ${target} PROPERTY INTERFACE_INCLUDE_DIRECTORIES)
  set(interface "")
  foreach(d IN LISTS dirs)
    if(d MATCHES "^\\$<")
      list(APPEND interface "${d}")
    else()
      list(APPEND interface "$<BUILD_INTERFACE:${d}>")
    endif()
  endforeach()
  list(APPEND interface "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
  set_property(TARGET ${target} PROPERTY INTERFACE_INCLUDE_DIRECTORIES "${interface}")
  # A sanitizer build's libraries: whoever compiles against them and links them needs the same
  # -fsanitize flag (the tree's own programs have it from cmake/Sanitizers.cmake).
  if(PDW_SANITIZE_FLAGS)
    target_compile_options(${target} INTERFACE ${PDW_SANITIZE_FLAGS})
    target_link_options(${target} INTERFACE ${PDW_SANITIZE_FLAGS})
  endif()
  install(TARGETS ${target} EXPORT ${ARG_EXPORT_SET}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
          RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  set_property(GLOBAL APPEND PROPERTY PDW_INSTALLED_LIBRARIES ${target})
  pdw_install_headers(${CMAKE_CURRENT_SOURCE_DIR} EXCLUDE ${ARG_EXCLUDE})
endfunction()

# Depth first over the pdw libraries `target` links: each lands in PDW_LINK_ORDER after its dependencies.
function(_pdw_visit target libs)
  get_property(order GLOBAL PROPERTY PDW_LINK_ORDER)
  if(target IN_LIST order)
    return()
  endif()
  get_target_property(deps ${target} INTERFACE_LINK_LIBRARIES)
  foreach(d IN LISTS deps)
    string(REGEX REPLACE "^\\$<LINK_ONLY:(.*)>$" "\\1" d "${d}")
    if(d IN_LIST libs)
      _pdw_visit(${d} "${libs}")
    endif()
  endforeach()
  set_property(GLOBAL APPEND PROPERTY PDW_LINK_ORDER ${target})
endfunction()

# The -l flags of the installed static libraries, dependents first (the order static linking needs).
function(_pdw_link_flags out)
  get_property(libs GLOBAL PROPERTY PDW_INSTALLED_LIBRARIES)
  set_property(GLOBAL PROPERTY PDW_LINK_ORDER "")
  foreach(t IN LISTS libs)
    _pdw_visit(${t} "${libs}")
  endforeach()
  get_property(order GLOBAL PROPERTY PDW_LINK_ORDER)
  list(REVERSE order)
  set(flags "")
  foreach(t IN LISTS order)
    get_target_property(type ${t} TYPE)
    if(type STREQUAL "STATIC_LIBRARY" OR type STREQUAL "SHARED_LIBRARY")
      string(APPEND flags " -l${t}")
    endif()
  endforeach()
  set(${out} "${flags}" PARENT_SCOPE)
endfunction()

# Once every library is declared (the end of the top-level CMakeLists.txt): the package files.
function(pdw_install_package)
  get_property(libs GLOBAL PROPERTY PDW_INSTALLED_LIBRARIES)
  set(PDW_PACKAGE_HAS_MPI OFF)
  if(pdw_mpi IN_LIST libs)
    set(PDW_PACKAGE_HAS_MPI ON)
  endif()
  install(EXPORT pdwTargets NAMESPACE pdw:: DESTINATION ${PDW_INSTALL_CMAKEDIR} FILE pdwTargets.cmake)
  if(TARGET pdw_analysis_gtest)
    install(EXPORT pdwGTestTargets NAMESPACE pdw:: DESTINATION ${PDW_INSTALL_CMAKEDIR} FILE pdwGTestTargets.cmake)
  endif()
  configure_package_config_file(${PDW_SOURCE_ROOT}/cmake/pdwConfig.cmake.in ${CMAKE_BINARY_DIR}/pdwConfig.cmake
                                INSTALL_DESTINATION ${PDW_INSTALL_CMAKEDIR} PATH_VARS CMAKE_INSTALL_DATADIR)
  write_basic_package_version_file(${CMAKE_BINARY_DIR}/pdwConfigVersion.cmake COMPATIBILITY SameMinorVersion)
  install(FILES ${CMAKE_BINARY_DIR}/pdwConfig.cmake ${CMAKE_BINARY_DIR}/pdwConfigVersion.cmake
          DESTINATION ${PDW_INSTALL_CMAKEDIR})

  _pdw_link_flags(PDW_PC_LIBS)
  list(JOIN PDW_SANITIZE_FLAGS " " PDW_PC_SANITIZE)
  if(PDW_PC_SANITIZE)
    string(PREPEND PDW_PC_SANITIZE " ")
  endif()
  set(PDW_PC_REQUIRES "eigen3 ode nlohmann_json tomlplusplus")
  if(PDW_PACKAGE_HAS_MPI)
    set(PDW_PC_REQUIRES "${PDW_PC_REQUIRES} ompi-cxx")
  endif()
  # Relocatable: the prefix is found from the .pc file's own place (pkg-config's ${pcfiledir}).
  file(RELATIVE_PATH PDW_PC_TO_PREFIX /prefix/${CMAKE_INSTALL_LIBDIR}/pkgconfig /prefix)
  string(REGEX REPLACE "/$" "" PDW_PC_TO_PREFIX "${PDW_PC_TO_PREFIX}")
  foreach(pc pdw pdw-analysis)
    configure_file(${PDW_SOURCE_ROOT}/cmake/${pc}.pc.in ${CMAKE_BINARY_DIR}/${pc}.pc @ONLY)
    install(FILES ${CMAKE_BINARY_DIR}/${pc}.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  endforeach()

  install(DIRECTORY ${PDW_SOURCE_ROOT}/assets/ DESTINATION ${CMAKE_INSTALL_DATADIR}/pdw)
endfunction()
