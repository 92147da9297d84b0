// `ehagp plot DIR...`: any runs in one figure (`run` folders, `compare`
// folders, a mix), overlaid or stacked, by tools/plot_runs.py.

#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "ehagp/io/errors.hpp"
#include "ehagp/io/file_roles.hpp"
#include "experiment.hpp"
#include "figure_script.hpp"
#include "interrupt.hpp"

namespace ehagp::cli {
namespace {

struct PlotOptions {
  std::vector<std::string> dirs;
  std::string out = "plot.png";
  std::vector<std::string> labels;
  std::vector<std::string> columns;
  bool stacked = false;
};

std::string joined(const std::vector<std::string>& items) {
  std::string out;
  for (const std::string& item : items) out += (out.empty() ? "" : ",") + item;
  return out;
}

int plot(const PlotOptions& o) {
  const bool png = o.out.ends_with(".png");
  if (!png && !o.out.ends_with(".pdf")) {
    throw InputError("--out " + o.out + ": the figure's file must end in .png or .pdf");
  }
  std::vector<RolePath> inputs;
  for (const std::string& dir : o.dirs) {
    inputs.push_back({dir, "a run folder"});
    for (const auto& files : {run_folder_files(dir), compare_folder_files(dir)}) {
      for (const RolePath& f : files) inputs.push_back({f.path, "a run's file"});
    }
  }
  refuse_outputs_over_inputs({{o.out, "--out"}}, inputs);
  std::vector<std::string> args{"--out", o.out};
  if (!o.labels.empty()) args.insert(args.end(), {"--labels", joined(o.labels)});
  if (!o.columns.empty()) args.insert(args.end(), {"--columns", joined(o.columns)});
  if (o.stacked) args.emplace_back("--stacked");
  args.emplace_back("--");  // the folders after it: a folder named -h is a folder, not an option
  args.insert(args.end(), o.dirs.begin(), o.dirs.end());
  const auto& stop = install_interrupt_handler();
  int script_exit = -1;
  switch (run_figure_script("plot_runs.py", args, stop, std::cerr, "plot", &script_exit)) {
    case FigureResult::kDrawn: {
      std::error_code ec;
      if (!std::filesystem::exists(o.out, ec)) {
        std::cerr << "plot: tools/plot_runs.py ended without writing " << o.out << "\n";
        return kExitFailure;
      }
      std::cerr << "plot: wrote " << o.out << "\n";
      return kExitOk;
    }
    case FigureResult::kInterrupted:
      return kExitInterrupted;
    case FigureResult::kFailed:  // plot_runs.py exits 2 for a folder without runs, an unknown column, wrong labels
      return script_exit == kExitUsage ? kExitUsage : kExitFailure;
    default:
      return kExitFailure;
  }
}

}  // namespace

void add_plot_command(CLI::App& app, Action& action) {
  auto opts = std::make_shared<PlotOptions>();
  CLI::App* cmd = app.add_subcommand("plot", "any run or compare folders in one figure, overlaid or stacked");
  cmd->add_option("dirs", opts->dirs, "folders of `ehagp run` (DIR/log.csv) or `ehagp compare` (DIR/<controller>/)")
      ->required();
  cmd->add_option("--out", opts->out, "the figure, FILE.png (1050 px wide, 150 dpi) or FILE.pdf")->capture_default_str();
  cmd->add_option("--labels", opts->labels, "one label per run, comma-separated (default: the controllers, with "
                                            "their folder when there are several)")
      ->delimiter(',');
  cmd->add_option("--columns", opts->columns,
                  "log.csv columns, one panel each, comma-separated (default: x,u,e,d_hat, the paper's four)")
      ->delimiter(',');
  cmd->add_flag("--stacked", opts->stacked, "one column of panels per run instead of every run overlaid");
  cmd->callback([opts, &action] { action = [opts] { return plot(*opts); }; });
}

}  // namespace ehagp::cli
