ehagp_add_piece(sweep
  SOURCES csv.cpp random_draw.cpp scenario_field.cpp sweep_spec.cpp run_plan.cpp runs_table.cpp resume.cpp
          merge.cpp summary.cpp progress.cpp sweep_journal.cpp sweep_runner.cpp folder_lock.cpp plan_record.cpp
  DEPS ehagp_io)
# nlohmann-json is header-only and used in .cpp files only: its headers, not a link dependency
# (the installed package needs no nlohmann-json).
target_include_directories(ehagp_sweep PRIVATE
  $<TARGET_PROPERTY:nlohmann_json::nlohmann_json,INTERFACE_INCLUDE_DIRECTORIES>)
