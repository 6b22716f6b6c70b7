# The layers of docs/evolve.md ("Where to change things") as the #includes have them: the check on
# the tree, and the check on a fixture with an include that climbs, which must fail.
add_test(NAME Layers.NoIncludeClimbsALayer
         COMMAND ${CMAKE_COMMAND} -DROOT=${PDW_SOURCE_ROOT} -DALLOWED=${CMAKE_CURRENT_SOURCE_DIR}/allowed.txt
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
add_test(NAME Layers.AClimbingIncludeFailsTheCheck
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixture -P ${CMAKE_CURRENT_SOURCE_DIR}/check_layers.cmake)
set_tests_properties(Layers.AClimbingIncludeFailsTheCheck PROPERTIES
                     PASS_REGULAR_EXPRESSION "src/core/climbs.hpp -> models/model.hpp  \\('core' may not include 'models'\\)")

# No message below src/app names a flag (docs/reliability.md, "Errors about a field"): the check on
# the tree, and on a fixture whose command names one, which must fail.
add_test(NAME Layers.NoMessageBelowTheCliNamesAFlag
         COMMAND ${CMAKE_COMMAND} -DROOT=${PDW_SOURCE_ROOT} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_flag_messages.cmake)
add_test(NAME Layers.AMessageNamingAFlagFailsTheCheck
         COMMAND ${CMAKE_COMMAND} -DROOT=${CMAKE_CURRENT_SOURCE_DIR}/fixture -P ${CMAKE_CURRENT_SOURCE_DIR}/check_flag_messages.cmake)
set_tests_properties(Layers.AMessageNamingAFlagFailsTheCheck PROPERTIES
                     PASS_REGULAR_EXPRESSION "src/commands/names_a_flag.cpp: const char\\* message = \"pdw sweep: --slopes")
