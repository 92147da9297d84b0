ehagp_add_piece(scenario
  SOURCES scenario.cpp run_scenario.cpp metrics.cpp rate_design.cpp
  DEPS ehagp_sim)
