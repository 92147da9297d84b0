ehagp_add_piece(scenario
  SOURCES scenario.cpp run_scenario.cpp metrics.cpp
  DEPS ehagp_sim)
