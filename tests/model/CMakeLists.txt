pdw_add_test(pdw_model_tests SOURCES initial_pose_test.cpp gene_check_test.cpp walker_genes_test.cpp LIBS pdw_model)
