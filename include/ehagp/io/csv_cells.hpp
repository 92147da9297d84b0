#pragma once
// What the project's CSV readers (the voltage input, the run log) share: a
// cell is trimmed of spaces, tabs and a carriage return; a file may start with
// a UTF-8 byte-order mark; a number is the whole cell in std::from_chars form
// (decimal or scientific, nan, inf).

#include <string>
#include <string_view>

namespace ehagp {

std::string_view trim_cell(std::string_view text);
// Removes a leading UTF-8 byte-order mark from the first line of a file.
void strip_byte_order_mark(std::string& first_line);
// True if the whole, non-empty cell is a number (then stored in out).
bool parse_number(std::string_view cell, double& out);

}  // namespace ehagp
