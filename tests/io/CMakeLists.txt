# Tests of the io piece: ehagp_add_test(<name> <sources>...).
ehagp_add_test(io_config_test config_file_test.cpp)
target_link_libraries(io_config_test PRIVATE ehagp_io)

ehagp_add_test(io_voltage_csv_test voltage_csv_test.cpp)
target_link_libraries(io_voltage_csv_test PRIVATE ehagp_io)

ehagp_add_test(io_output_test atomic_file_test.cpp file_roles_test.cpp)
target_link_libraries(io_output_test PRIVATE ehagp_io)

# Issue 6: every committed fuzz corpus and regression input, replayed (fuzz/fuzz_entry.hpp).
ehagp_add_test(io_fuzz_regression_test fuzz_regression_test.cpp)
target_link_libraries(io_fuzz_regression_test PRIVATE ehagp)

ehagp_add_test(io_log_table_test log_table_test.cpp)
target_link_libraries(io_log_table_test PRIVATE ehagp_io)

# Issue 17: trajectory.kind = "csv".
ehagp_add_test(io_reference_csv_test reference_csv_test.cpp)
target_link_libraries(io_reference_csv_test PRIVATE ehagp_io)
