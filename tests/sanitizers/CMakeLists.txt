# The suite's run of the core libraries under AddressSanitizer + UndefinedBehaviorSanitizer: a build
# of its own (BUILD/sanitize-core) of the libraries that need neither ODE nor the renderer, their
# tests and the file parsers' fuzz short runs (`scripts/sanitize address --core`), so `ctest`
# catches memory errors and undefined behaviour there.  Off by default: its cold build and -O0 tests
# cost about 15 CPU-minutes, which would take CI past its 20-minute budget (docs/reliability.md).
# The whole suite sanitized is `scripts/sanitize address`.  Not inside a sanitizer build itself.
option(PDW_SANITIZER_TESTS "Add the test that builds and runs the core libraries' tests under ASan+UBSan" OFF)
if(PDW_SANITIZE OR NOT PDW_SANITIZER_TESTS)
  return()
endif()
add_test(NAME Sanitizers.AddressUndefinedCore COMMAND ${PDW_SOURCE_ROOT}/scripts/sanitize address --core)
# It builds on every core (scripts/sanitize runs nproc jobs), so ctest runs nothing beside it.
set_tests_properties(Sanitizers.AddressUndefinedCore PROPERTIES
  ENVIRONMENT "PDW_SANITIZE_TREE=${CMAKE_BINARY_DIR}/sanitize-core"
  PROCESSORS 2
  TIMEOUT 1800)
