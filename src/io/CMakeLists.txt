ehagp_add_piece(io
  SOURCES file_roles.cpp text_file.cpp config_file.cpp reference_csv.cpp csv_cells.cpp voltage_csv.cpp run_output.cpp toml_type_name.cpp log_table.cpp logged_training_set.cpp fit_warnings.cpp record_schema.cpp
  DEPS ehagp_scenario ehagp_record tomlplusplus::tomlplusplus)
# nlohmann-json is header-only and used in .cpp files only: its headers, not a link dependency
# (the installed package needs no nlohmann-json).
target_include_directories(ehagp_io PRIVATE
  $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
