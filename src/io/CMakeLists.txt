ehagp_add_piece(io
  SOURCES atomic_file.cpp scenario.cpp config_file.cpp csv_cells.cpp voltage_csv.cpp metrics.cpp run_output.cpp run_scenario.cpp toml_type_name.cpp log_table.cpp
  DEPS ehagp_sim tomlplusplus::tomlplusplus)
