#pragma once
// An estimate of what a command will write (rows x bytes per row), refused
// above a limit unless --force: a typo in duration_s or sim_rate_hz must not
// fill the disk with hundreds of GB.

#include <CLI/CLI.hpp>
#include <string>

namespace ehagp::cli {

// Average bytes of one row, measured on `ehagp run` / `ehagp simulate` output
// of cobem2019-tuned, 90 s, and a 2 s sine voltage (docs/reliability.md).
inline constexpr double kLogRowBytes = 390.0;       // log.csv, 21 columns (smc-gp: 392, smc: 322)
inline constexpr double kSimulateRowBytes = 136.0;  // simulate's CSV, 8 columns (136.2, docs/reliability.md)
inline constexpr double kOutputLimitBytes = 20e9;   // without --force

// Adds --force (write above the limit) to cmd.
void add_force_flag(CLI::App& cmd, bool& force);

// ConfigError when rows * row_bytes exceeds the limit and force is false;
// what names the output and how its size is made ("log.csv: 9000 s at 100 Hz").
void check_output_size(double rows, double row_bytes, bool force, const std::string& what);

}  // namespace ehagp::cli
