# Tests of the scenario piece: ehagp_add_test(<name> <sources>...).
ehagp_add_test(scenario_metrics_test metrics_test.cpp)
target_link_libraries(scenario_metrics_test PRIVATE ehagp_io)
<<<<<<< HEAD
ehagp_add_test(scenario_modes_test modes_test.cpp)
target_link_libraries(scenario_modes_test PRIVATE ehagp_io)
=======

ehagp_add_test(rate_design_test rate_design_test.cpp)
target_link_libraries(rate_design_test PRIVATE ehagp)
>>>>>>> db9e35f (Rate-aware design (issue 13 part B): the bandwidth boundary layer phi_k = max(phi, kappa_k/omega_s); design_for_rate (high-gain observer at omega_h/6 lowered to a sensor-noise TV budget, held-input GP prior, omega_s = 4 omega_h omega_o Tc); built-in cobem2019-{100hz,500hz,1khz}[-noisy]; rate and rule tests)
