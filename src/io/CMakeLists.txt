ehagp_add_piece(io
  SOURCES atomic_file.cpp config_file.cpp csv_cells.cpp voltage_csv.cpp run_output.cpp toml_type_name.cpp log_table.cpp logged_training_set.cpp
  DEPS ehagp_scenario tomlplusplus::tomlplusplus)
