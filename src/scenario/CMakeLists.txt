ehagp_add_piece(scenario
  SOURCES scenario.cpp run_scenario.cpp metrics.cpp rate_design.cpp simulation_check.cpp
  DEPS ehagp_sim)
# nlohmann-json is header-only and used in .cpp files only: its headers, not a link dependency
# (the installed package needs no nlohmann-json).
target_include_directories(ehagp_scenario PRIVATE
  $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
