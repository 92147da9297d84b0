#pragma once
// A figure script of tools/ run with Debian's python3 + matplotlib
// (child_process.hpp: an argument vector, no shell; a signal is forwarded and
// ends it). The scripts exit with kFigureScriptNoMatplotlib when matplotlib
// cannot be imported, so no separate probe runs first.

#include <atomic>
#include <ostream>
#include <string>
#include <vector>

namespace ehagp::cli {

enum class FigureResult { kNotAsked, kDrawn, kSkipped, kFailed, kInterrupted };

// Which figures a command draws: none (--no-figures), PNG (the default) or PNG and PDF (--pdf); figure_flags.hpp.
enum class Figures { kNone, kPng, kPngPdf };

// The exit status of tools/plot_figures.py and tools/plot_runs.py without matplotlib.
inline constexpr int kFigureScriptNoMatplotlib = 3;

// Runs python3 tools/<script> args...; tag starts every line it writes on log
// ("figures", "plot"). kSkipped (with how to install what is missing) when the
// script, python3 or matplotlib is missing; kFailed when the script fails
// (its own message is on stderr; *exit_code, when given, gets its exit status). Allocates the argument vector.
FigureResult run_figure_script(const std::string& script, const std::vector<std::string>& args,
                               const std::atomic<bool>& stop, std::ostream& log, const std::string& tag,
                               int* exit_code = nullptr);

}  // namespace ehagp::cli
