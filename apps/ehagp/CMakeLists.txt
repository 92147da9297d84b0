add_executable(ehagp_cli
  main.cpp interrupt.cpp child_process.cpp output_size.cpp scenario_options.cpp experiment.cpp figure_script.cpp
  figure_columns.cpp cmd_simulate.cpp cmd_params.cpp cmd_config.cpp cmd_run.cpp cmd_reproduce.cpp cmd_sweep.cpp cmd_fit_gp.cpp fit_check.cpp cmd_rig_sim.cpp
  cmd_rig_control.cpp rig_ticks.cpp rig_session_summary.cpp
  cmd_excite.cpp cmd_identify.cpp cmd_schema.cpp cmd_plot.cpp cmd_tune.cpp tune_report.cpp cmd_envelope.cpp)
set_target_properties(ehagp_cli PROPERTIES OUTPUT_NAME ehagp)
target_link_libraries(ehagp_cli PRIVATE ehagp CLI11::CLI11 nlohmann_json::nlohmann_json)
target_compile_definitions(ehagp_cli PRIVATE EHAGP_TOOLS_DIR="${PROJECT_SOURCE_DIR}/tools")
target_compile_options(ehagp_cli PRIVATE -Wall -Wextra -Wpedantic -Wshadow)
