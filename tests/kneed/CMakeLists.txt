# The exact model: its mapping of the genes (against ODE's own mass functions), physics invariants,
# the exact Jacobian against central differences, and the classic models it contains.
pdw_add_test(pdw_kneed_tests
  SOURCES mechanism_test.cpp physics_test.cpp jacobian_test.cpp classic_models_test.cpp start_test.cpp hsu_chen_test.cpp
          scene_clip_test.cpp
  LIBS pdw_kneed pdw_sim pdw_io)
