# The suite's run of the core libraries under AddressSanitizer + UndefinedBehaviorSanitizer: a build
# of its own (BUILD/sanitize-address-core, -O0, a unity build: the tree `scripts/sanitize address
# --core` uses by default, so a run by hand reuses it) of the libraries that need neither ODE nor
# the renderer, the tests of core, model, ga and io and the file parsers' fuzz short runs
# (`scripts/sanitize address --core`), so `ctest` and CI catch memory errors and undefined
# behaviour in every file reader and writer.  Cold it costs about 5 CPU-minutes, 2.5 minutes of
# wall on two free cores (docs/reliability.md).  The whole suite sanitized is `scripts/sanitize
# address`.  Not inside a sanitizer build itself.
option(PDW_SANITIZER_TESTS "Add the test that builds and runs the core libraries' tests under ASan+UBSan" ON)
if(PDW_SANITIZE OR NOT PDW_SANITIZER_TESTS)
  return()
endif()
add_test(NAME Sanitizers.AddressUndefinedCore COMMAND ${PDW_SOURCE_ROOT}/scripts/sanitize address --core)
# It builds on every core (scripts/sanitize runs nproc jobs), so ctest runs nothing beside it.
set_tests_properties(Sanitizers.AddressUndefinedCore PROPERTIES
  ENVIRONMENT "PDW_SANITIZE_TREE=${CMAKE_BINARY_DIR}/sanitize-address-core"
  PROCESSORS 2
  TIMEOUT 1800)
