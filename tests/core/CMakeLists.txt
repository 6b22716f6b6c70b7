pdw_add_test(pdw_core_tests SOURCES thread_pool_test.cpp number_text_test.cpp planar_shapes_test.cpp LIBS pdw_core)
