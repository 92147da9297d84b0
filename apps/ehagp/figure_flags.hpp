#pragma once
// The flags --no-figures and --pdf of the commands that draw the paper's
// figures (compare, reproduce): PNG by default, PDF only on request.

#include <CLI/CLI.hpp>

#include "figure_script.hpp"

namespace ehagp::cli {

// Adds --no-figures and --pdf (which exclude each other) to cmd.
void add_figure_flags(CLI::App& cmd, bool& no_figures, bool& pdf);

// The formats those flags ask for.
Figures figure_formats(bool no_figures, bool pdf);

}  // namespace ehagp::cli
