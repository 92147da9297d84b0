# Tests of the gp piece: ehagp_add_test(<name> <sources>...).
ehagp_add_test(sliding_cholesky_test sliding_cholesky_test.cpp)
target_link_libraries(sliding_cholesky_test PRIVATE ehagp_gp)

ehagp_add_test(online_gp_test online_gp_test.cpp)
target_link_libraries(online_gp_test PRIVATE ehagp_gp)

ehagp_add_test(online_gp_oracle_test online_gp_oracle_test.cpp)
target_link_libraries(online_gp_oracle_test PRIVATE ehagp_gp)

# Replaces the global operator new to count allocations: a binary of its own.
ehagp_add_test(online_gp_allocation_test online_gp_allocation_test.cpp)
target_link_libraries(online_gp_allocation_test PRIVATE ehagp_gp)

ehagp_add_test(marginal_likelihood_test marginal_likelihood_test.cpp)
target_link_libraries(marginal_likelihood_test PRIVATE ehagp_gp)

ehagp_add_test(hyperparameter_fit_test hyperparameter_fit_test.cpp)
target_link_libraries(hyperparameter_fit_test PRIVATE ehagp_gp)

# Several threads on one SharedOnlineGp; also run under ThreadSanitizer (make test-threads).
ehagp_add_test(shared_online_gp_test shared_online_gp_test.cpp)
target_link_libraries(shared_online_gp_test PRIVATE ehagp_gp)

ehagp_add_test(basis_regression_test basis_regression_test.cpp)
target_link_libraries(basis_regression_test PRIVATE ehagp_gp)

ehagp_add_test(fast_exp_test fast_exp_test.cpp)
target_link_libraries(fast_exp_test PRIVATE ehagp_gp)

ehagp_add_test(mirrored_rows_test mirrored_rows_test.cpp)
target_link_libraries(mirrored_rows_test PRIVATE ehagp_gp)
