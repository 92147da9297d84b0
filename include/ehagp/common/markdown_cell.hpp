#pragma once
// User text (a scenario name) made safe for one cell of a Markdown table:
// it can neither end the cell nor the row, nor carry raw control bytes or
// HTML into report.md or a terminal.

#include <string>
#include <string_view>

namespace ehagp {

// '|' -> "\|", '\' -> "\\", '<' '>' '`' escaped with '\', control bytes
// (newline, tab, ESC, DEL, ...) -> "\xNN". Allocates the result.
std::string markdown_cell(std::string_view text);

}  // namespace ehagp
