#include "figure_script.hpp"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <filesystem>
#include <optional>
#include <system_error>

namespace ehagp::cli {
namespace fs = std::filesystem;

namespace {

constexpr const char* kInstall = "install it with `apt-get install python3-matplotlib` (or run `make deps`)";

// The argument vector of python3 tools/<script> args..., or empty with the reason it cannot run in *skipped.
std::vector<std::string> script_argv(const std::string& script, const std::vector<std::string>& args,
                                     std::string* skipped) {
  const fs::path path = tools_dir() / script;
  if (!fs::exists(path)) {
    *skipped = path.string() + " not found; set EHAGP_TOOLS_DIR to the repository's tools/";
    return {};
  }
  const std::optional<std::string> python = find_python();
  if (!python) {
    *skipped = std::string("skipped: no python3 (looked for /usr/bin/python3, then PATH); ") + kInstall;
    return {};
  }
  std::vector<std::string> argv{*python, path.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  return argv;
}

// What the script's run means, said on log: argv[0] is python3, argv[1] the script.
FigureResult outcome(const std::vector<std::string>& argv, const ChildResult& r, std::ostream& log,
                     const std::string& tag, int* exit_code) {
  if (r.interrupted) {
    log << tag << ": interrupted; the figures are incomplete\n";
    return FigureResult::kInterrupted;
  }
  if (r.started && r.exit_code == kFigureScriptNoMatplotlib) {
    log << tag << ": skipped: " << argv[0] << " has no matplotlib; " << kInstall << "\n";
    return FigureResult::kSkipped;
  }
  if (exit_code != nullptr) *exit_code = r.exit_code;
  if (!r.started || r.exit_code != 0) {
    log << tag << ": " << argv[0] << " " << argv[1] << " failed"
        << (r.started ? " with exit code " + std::to_string(r.exit_code) : ": " + r.error) << "\n";
    return FigureResult::kFailed;
  }
  return FigureResult::kDrawn;
}

}  // namespace

FigureResult run_figure_script(const std::string& script, const std::vector<std::string>& args,
                               const std::atomic<bool>& stop, std::ostream& log, const std::string& tag,
                               int* exit_code) {
  std::string skipped;
  const std::vector<std::string> argv = script_argv(script, args, &skipped);
  if (argv.empty()) {
    log << tag << ": " << skipped << "\n";
    return FigureResult::kSkipped;
  }
  return outcome(argv, run_child(argv, stop), log, tag, exit_code);
}

StartedFigureScript::StartedFigureScript(const std::string& script, const std::vector<std::string>& args,
                                         const std::atomic<bool>& stop, bool columns)
    : argv_(script_argv(script, args, &skipped_)), stop_(stop) {
  if (argv_.empty()) return;
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return;  // go() runs the script then
  go_fd_ = fds[1];
  wait_fd_ = fds[0];
  std::vector<std::string> argv = argv_;
  argv.insert(argv.end(), {"--wait-fd", std::to_string(wait_fd_)});
  if (columns) {
    columns_fd_ = ::memfd_create("ehagp-figure-columns", MFD_CLOEXEC);  // none: the script reads the CSVs
    if (columns_fd_ >= 0 && ::fcntl(columns_fd_, F_SETFD, 0) == 0) {
      argv.insert(argv.end(), {"--columns-fd", std::to_string(columns_fd_)});
    } else if (columns_fd_ >= 0) {
      ::close(columns_fd_);
      columns_fd_ = -1;
    }
  }
  try {
    if (::fcntl(wait_fd_, F_SETFD, 0) != 0) throw std::system_error(errno, std::generic_category());
    waiter_ = std::thread([this, argv] { child_ = run_child(argv, stop_); });
  } catch (const std::system_error&) {  // no thread: go() runs the script then
    end();
  }
}

StartedFigureScript::~StartedFigureScript() { end(); }

void StartedFigureScript::end() {
  if (go_fd_ >= 0) ::close(go_fd_);  // the script reads the pipe's end: nothing to draw
  go_fd_ = -1;
  if (waiter_.joinable()) waiter_.join();
  if (wait_fd_ >= 0) ::close(wait_fd_);
  wait_fd_ = -1;
  if (columns_fd_ >= 0) ::close(columns_fd_);
  columns_fd_ = -1;
}

FigureResult StartedFigureScript::go(std::ostream& log, const std::string& tag, int* exit_code) {
  if (argv_.empty()) {
    log << tag << ": " << skipped_ << "\n";
    return FigureResult::kSkipped;
  }
  if (!waiter_.joinable()) return outcome(argv_, run_child(argv_, stop_), log, tag, exit_code);
  if (columns_fd_ >= 0) write_column_file(columns_fd_, columns_);  // a failed write leaves it empty: the CSVs
  columns_.clear();
  // ehagp holds the read end until end(): the write cannot meet a closed pipe, whenever the script ended.
  const char byte = '1';
  while (::write(go_fd_, &byte, 1) < 0 && errno == EINTR) {
  }
  end();
  return outcome(argv_, child_, log, tag, exit_code);
}

}  // namespace ehagp::cli
