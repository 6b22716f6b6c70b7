# Sanitizer builds (scripts/sanitize builds and tests them; docs/reliability.md).
#   -DPDW_SANITIZE=address  AddressSanitizer + UndefinedBehaviorSanitizer (and LeakSanitizer)
#   -DPDW_SANITIZE=thread   ThreadSanitizer (the evaluator's worker threads, render/encode threads)
# Every finding stops the process with a non-zero exit (no recovery), so a test that triggers one
# fails.  Third-party libraries (ODE, Mesa, libav) are not instrumented; what they do is not
# checked, what pdw does with their results is.
set(PDW_SANITIZE "" CACHE STRING "Sanitizer build: empty, address (ASan+UBSan) or thread (TSan)")
set_property(CACHE PDW_SANITIZE PROPERTY STRINGS "" address thread)

if(PDW_SANITIZE STREQUAL "address")
  # float-cast-overflow: a NaN or huge double converted to an integer is UB that
  # -fsanitize=undefined alone does not catch in GCC.
  set(_pdw_sanitize_flags -fsanitize=address,undefined,float-cast-overflow -fno-sanitize-recover=all)
elseif(PDW_SANITIZE STREQUAL "thread")
  set(_pdw_sanitize_flags -fsanitize=thread)
elseif(NOT PDW_SANITIZE STREQUAL "")
  message(FATAL_ERROR "PDW_SANITIZE is '${PDW_SANITIZE}': expected address, thread or empty")
endif()

if(_pdw_sanitize_flags)
  add_compile_options(${_pdw_sanitize_flags} -fno-omit-frame-pointer)
  add_link_options(${_pdw_sanitize_flags})
endif()
# What a program using the installed libraries of this build needs (cmake/PdwInstall.cmake): the
# sanitizer's runtime, and the same headers' code (Eigen allocates differently under
# -fsanitize=address, so a matrix made inside the library and freed in an unsanitized caller is a
# bad free).
set(PDW_SANITIZE_FLAGS ${_pdw_sanitize_flags})
list(FILTER PDW_SANITIZE_FLAGS INCLUDE REGEX "^-fsanitize=")

# The runtime options every sanitized process needs (halt on the first finding, the suppressions of
# tests/sanitizers/) are compiled into each executable as the sanitizer runtimes' default-options
# hooks (__asan_default_options, __lsan_default_suppressions, ...), not passed in the environment:
# ctest's ENVIRONMENT property does not survive gtest_discover_tests (its list is split into
# separate properties, so only the first variable arrived), and a pdw that a test, a script or
# mpirun starts, or a user runs by hand from the tree, gets them too.  ASAN_OPTIONS and the like
# in the environment still apply on top.  Called once at the end of the top CMakeLists.txt.
function(pdw_sanitizer_defaults_into_executables)
  if(NOT PDW_SANITIZE)
    return()
  endif()
  set(supp_dir ${PDW_SOURCE_ROOT}/tests/sanitizers)
  set_property(DIRECTORY ${PDW_SOURCE_ROOT} APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS
               ${supp_dir}/lsan.supp ${supp_dir}/tsan.supp ${PDW_SOURCE_ROOT}/cmake/sanitizer_defaults.cpp.in)
  file(READ ${supp_dir}/lsan.supp PDW_LSAN_SUPPRESSIONS)
  file(READ ${supp_dir}/tsan.supp PDW_TSAN_SUPPRESSIONS)
  set(out ${CMAKE_BINARY_DIR}/generated/sanitizer_defaults.cpp)
  configure_file(${PDW_SOURCE_ROOT}/cmake/sanitizer_defaults.cpp.in ${out} @ONLY)
  # Every executable target of the build, in every directory.
  set(dirs ${PDW_SOURCE_ROOT})
  while(dirs)
    list(POP_FRONT dirs dir)
    get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
    list(APPEND dirs ${subdirs})
    get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
    foreach(t ${targets})
      get_target_property(type ${t} TYPE)
      if(type STREQUAL "EXECUTABLE")
        target_sources(${t} PRIVATE ${out})
      endif()
    endforeach()
  endwhile()
endfunction()
