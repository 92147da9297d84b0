ehagp_add_piece(sweep
  SOURCES csv.cpp random_draw.cpp scenario_field.cpp sweep_spec.cpp run_plan.cpp runs_table.cpp resume.cpp
          merge.cpp summary.cpp progress.cpp sweep_journal.cpp sweep_runner.cpp
  DEPS ehagp_io)
