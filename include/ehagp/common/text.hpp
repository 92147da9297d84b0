#pragma once
// The one number-to-text formatter of the project, for messages, CSV, TOML and
// JSON: std::to_chars, so the text is locale-independent and the same on every
// standard library; equal runs give byte-identical files.

#include <string>
#include <string_view>

namespace ehagp {

// The shortest decimal that reads back as the same double; "nan", "inf", "-inf"
// for non-finite values. Allocates the returned string.
std::string shortest_double(double v);
// The same text appended to out (no allocation beyond out's growth): the
// per-tick log row uses it.
void append_shortest_double(std::string& out, double v);
// shortest_double, always a TOML float: "1" becomes "1.0"; nan, inf, -inf as TOML writes them.
std::string toml_float(double v);
// printf's %.<digits>g (significant digits), e.g. significant(0.0012345, 4) = "0.001234".
std::string significant(double v, int digits);
// printf's %.<decimals>f, e.g. fixed(3.14159, 2) = "3.14".
std::string fixed(double v, int decimals);
// s between double quotes, with ", \ and control characters escaped: a TOML
// basic string and a JSON string.
std::string quote(std::string_view s);

}  // namespace ehagp
