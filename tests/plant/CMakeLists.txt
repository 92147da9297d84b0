# Tests of the plant piece: ehagp_add_test(<name> <sources>...).
ehagp_add_test(plant_test eha_plant_test.cpp eha_params_test.cpp linearized_poles_test.cpp hoisted_divisions_test.cpp envelope_test.cpp)
target_link_libraries(plant_test PRIVATE ehagp_plant)
