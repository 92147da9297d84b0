# Tests of the control piece: ehagp_add_test(<name> <sources>...).
ehagp_add_test(control_test envelope_design_test.cpp trajectory_test.cpp sampled_reference_test.cpp gp_features_test.cpp controller_test.cpp rig_api_test.cpp
               servo_controller_test.cpp label_alignment_test.cpp learning_label_test.cpp valve_basis_test.cpp
               error_gain_schedule_test.cpp)
# ehagp_plant: the controller now uses derived_quantities (nominal model); src/control/CMakeLists.txt
# does not list it in DEPS yet, so it is linked here too.
target_link_libraries(control_test PRIVATE ehagp_control ehagp_plant ehagp_sim ehagp_scenario)  # sim: SimulatedController (oracle); scenario: closed-loop runs

# Replaces the global operator new to count allocations: a binary of its own.
ehagp_add_test(controller_allocation_test controller_allocation_test.cpp)
target_link_libraries(controller_allocation_test PRIVATE ehagp_control ehagp_plant ehagp_sim)
