#include "figure_flags.hpp"

namespace ehagp::cli {

void add_figure_flags(CLI::App& cmd, bool& no_figures, bool& pdf) {
  CLI::Option* none = cmd.add_flag("--no-figures", no_figures, "skip the figures");
  cmd.add_flag("--pdf", pdf, "also write each figure as PDF (default: PNG only)")->excludes(none);
}

Figures figure_formats(bool no_figures, bool pdf) {
  if (no_figures) return Figures::kNone;
  return pdf ? Figures::kPngPdf : Figures::kPng;
}

}  // namespace ehagp::cli
