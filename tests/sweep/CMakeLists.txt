# Tests of the sweep piece: ehagp_add_test(<name> <sources>...).
ehagp_add_test(sweep_spec_test sweep_spec_test.cpp)
target_link_libraries(sweep_spec_test PRIVATE ehagp_sweep)
ehagp_add_test(sweep_table_test csv_test.cpp random_draw_test.cpp summary_test.cpp)
target_link_libraries(sweep_table_test PRIVATE ehagp_sweep)
ehagp_add_test(sweep_runner_test sweep_runner_test.cpp)
target_link_libraries(sweep_runner_test PRIVATE ehagp_sweep)
# Issue 12: every output carries exactly its record's schema (visit_metrics, visit_log_row).
ehagp_add_test(record_schema_test record_schema_test.cpp)
target_link_libraries(record_schema_test PRIVATE ehagp_sweep nlohmann_json::nlohmann_json)
