#pragma once
// The flags --no-figures and --pdf of the commands that draw the paper's
// figures (compare, reproduce): PNG by default, PDF only on request. Inline, so
// that no translation unit of its own includes CLI11 (each costs lint about
// 20 CPU-seconds): only the commands that already do include this.

#include <CLI/CLI.hpp>

#include "figure_script.hpp"

namespace ehagp::cli {

// Adds --no-figures and --pdf (which exclude each other) to cmd.
inline void add_figure_flags(CLI::App& cmd, bool& no_figures, bool& pdf) {
  CLI::Option* none = cmd.add_flag("--no-figures", no_figures, "skip the figures");
  cmd.add_flag("--pdf", pdf, "also write each figure as PDF (default: PNG only)")->excludes(none);
}

// The formats those flags ask for.
inline Figures figure_formats(bool no_figures, bool pdf) {
  if (no_figures) return Figures::kNone;
  return pdf ? Figures::kPngPdf : Figures::kPng;
}

}  // namespace ehagp::cli
