# The record of a run or a rig session: the tick row and its schema, the sinks,
# atomic output files and the CSV writers (log.csv). No file format beyond CSV,
# no TOML: a rig controller process links control + rig + record only.
ehagp_add_piece(record
  SOURCES atomic_file.cpp csv_writer.cpp log_csv_writer.cpp
  DEPS ehagp_control)
