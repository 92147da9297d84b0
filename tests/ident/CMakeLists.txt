# Tests of the ident piece: ehagp_add_test(<name> <sources>...).
ehagp_add_test(ident_test excitation_test.cpp identified_model_test.cpp experiment_test.cpp recovery_test.cpp)
target_link_libraries(ident_test PRIVATE ehagp_ident)
