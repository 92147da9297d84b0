#include "output_size.hpp"

#include <cstdio>

#include "ehagp/io/errors.hpp"

namespace ehagp::cli {

void add_force_flag(CLI::App& cmd, bool& force) {
  char limit[32];
  std::snprintf(limit, sizeof limit, "%.0f GB", kOutputLimitBytes / 1e9);
  cmd.add_flag("--force", force, std::string("write the output even when it is estimated above ") + limit);
}

void check_output_size(double rows, double row_bytes, bool force, const std::string& what) {
  const double bytes = rows * row_bytes;
  if (force || !(bytes > kOutputLimitBytes)) return;
  char buf[160];
  std::snprintf(buf, sizeof buf, " would write about %.3g GB (%.3g rows of about %.0f bytes), above the %.0f GB limit",
                bytes / 1e9, rows, row_bytes, kOutputLimitBytes / 1e9);
  throw ConfigError(what + buf + ": shorten the run or lower its rate, or pass --force to write it anyway");
}

}  // namespace ehagp::cli
