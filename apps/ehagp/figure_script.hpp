#pragma once
// A figure script of tools/ run with Debian's python3 + matplotlib
// (child_process.hpp: an argument vector, no shell; a signal is forwarded and
// ends it). The scripts exit with kFigureScriptNoMatplotlib when matplotlib
// cannot be imported, so no separate probe runs first.

#include <atomic>
#include <ostream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "child_process.hpp"
#include "figure_columns.hpp"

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

// A figure script started before the files it draws exist: python3 imports matplotlib and draws a warm-up figure
// while the caller computes them, then waits for a byte on a pipe (the script's --wait-fd, the read end, which only
// it inherits). go() writes the byte and waits for the drawing: run_figure_script's result, messages and all.
// Destroyed without go() (the runs failed or were stopped) it closes the pipe unwritten, and the script, reading
// its end, exits drawing nothing and saying nothing; the destructor waits for that. The script runs under run_child
// on a thread of its own, so a stop (Ctrl-C) is forwarded to it meanwhile as to any figure script. Without a pipe
// or a thread (out of descriptors) go() runs the script then, as run_figure_script does.
// With columns, the script also gets --columns-fd N, an anonymous file (figure_columns.hpp) that go() fills with the
// runs given to keep_columns() before it writes the byte; without one (no memfd) the script reads the CSVs.
class StartedFigureScript {
 public:
  StartedFigureScript(const std::string& script, const std::vector<std::string>& args, const std::atomic<bool>& stop,
                      bool columns = false);
  ~StartedFigureScript();
  StartedFigureScript(const StartedFigureScript&) = delete;
  StartedFigureScript& operator=(const StartedFigureScript&) = delete;
  StartedFigureScript(StartedFigureScript&&) = delete;
  StartedFigureScript& operator=(StartedFigureScript&&) = delete;

  FigureResult go(std::ostream& log, const std::string& tag, int* exit_code = nullptr);

  // Whether the script takes the runs' values from its column file; keep_columns() adds a run's for go() to write.
  bool wants_columns() const noexcept { return columns_fd_ >= 0; }
  void keep_columns(RunColumns run) { columns_.push_back(std::move(run)); }

 private:
  void end();  // the pipe's write end closed, the script waited for, the read end closed

  std::vector<std::string> argv_;  // python3, the script, its arguments; empty when it cannot run
  std::string skipped_;            // then why (run_figure_script's message)
  const std::atomic<bool>& stop_;
  int go_fd_ = -1;    // the pipe's write end, ehagp's alone (close-on-exec)
  int wait_fd_ = -1;  // its read end, inherited by the script
  int columns_fd_ = -1;  // the column file, inherited by the script
  std::vector<RunColumns> columns_;
  ChildResult child_;
  std::thread waiter_;  // run_child of the script, started at construction
};

}  // namespace ehagp::cli
