#include "figure_script.hpp"

#include <filesystem>
#include <optional>

#include "child_process.hpp"

namespace ehagp::cli {
namespace fs = std::filesystem;

FigureResult run_figure_script(const std::string& script, const std::vector<std::string>& args,
                               const std::atomic<bool>& stop, std::ostream& log, const std::string& tag,
                               int* exit_code) {
  const fs::path path = tools_dir() / script;
  if (!fs::exists(path)) {
    log << tag << ": " << path.string() << " not found; set EHAGP_TOOLS_DIR to the repository's tools/\n";
    return FigureResult::kSkipped;
  }
  const std::optional<std::string> python = find_python();
  const char* install = "install it with `apt-get install python3-matplotlib` (or run `make deps`)";
  if (!python) {
    log << tag << ": skipped: no python3 (looked for /usr/bin/python3, then PATH); " << install << "\n";
    return FigureResult::kSkipped;
  }
  std::vector<std::string> argv{*python, path.string()};
  argv.insert(argv.end(), args.begin(), args.end());
  const ChildResult r = run_child(argv, stop);
  if (r.interrupted) {
    log << tag << ": interrupted; the figures are incomplete\n";
    return FigureResult::kInterrupted;
  }
  if (r.started && r.exit_code == kFigureScriptNoMatplotlib) {
    log << tag << ": skipped: " << *python << " has no matplotlib; " << install << "\n";
    return FigureResult::kSkipped;
  }
  if (exit_code != nullptr) *exit_code = r.exit_code;
  if (!r.started || r.exit_code != 0) {
    log << tag << ": " << *python << " " << path.string() << " failed"
        << (r.started ? " with exit code " + std::to_string(r.exit_code) : ": " + r.error) << "\n";
    return FigureResult::kFailed;
  }
  return FigureResult::kDrawn;
}

}  // namespace ehagp::cli
