# Tests of the scenario piece: ehagp_add_test(<name> <sources>...).
ehagp_add_test(scenario_metrics_test metrics_test.cpp)
target_link_libraries(scenario_metrics_test PRIVATE ehagp_io)
ehagp_add_test(scenario_modes_test modes_test.cpp)
target_link_libraries(scenario_modes_test PRIVATE ehagp_io)

ehagp_add_test(rate_design_test rate_design_test.cpp)
target_link_libraries(rate_design_test PRIVATE ehagp)

# Issue 14: ControllerParams{} = cobem2019-tuned, ControllerParams::paper() = cobem2019.
ehagp_add_test(controller_defaults_test controller_defaults_test.cpp)
target_link_libraries(controller_defaults_test PRIVATE ehagp_io)

# Issue 17: the closed loop tracks each new reference kind.
ehagp_add_test(reference_tracking_test reference_tracking_test.cpp)
target_link_libraries(reference_tracking_test PRIVATE ehagp_io)

# Issue 22: the reference against the actuator's envelope; the run status vocabulary.
ehagp_add_test(envelope_check_test envelope_check_test.cpp envelope_grid_test.cpp)
target_link_libraries(envelope_check_test PRIVATE ehagp_scenario)
