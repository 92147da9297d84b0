#include "ehagp/common/text.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <system_error>

namespace ehagp {
namespace {

// 1e308 in fixed notation with decimals: 309 digits, a sign, a point and the decimals.
constexpr std::size_t kBuffer = 400;

template <class... Format>
std::string to_text(double v, Format... format) {
  std::array<char, kBuffer> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v, format...);
  if (res.ec != std::errc()) return shortest_double(v);  // more decimals than the buffer holds
  return {buf.data(), res.ptr};
}

}  // namespace

std::string shortest_double(double v) {
  std::array<char, 32> buf{};  // the longest shortest form is 24 characters
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  return {buf.data(), res.ptr};
}

void append_shortest_double(std::string& out, double v) {
  std::array<char, 32> buf{};
  const auto res = std::to_chars(buf.data(), buf.data() + buf.size(), v);
  out.append(buf.data(), res.ptr);
}

std::string toml_float(double v) {
  std::string s = shortest_double(v);
  if (s.find_first_of(".en") == std::string::npos) s += ".0";
  return s;
}

std::string significant(double v, int digits) { return to_text(v, std::chars_format::general, digits); }

std::string fixed(double v, int decimals) { return to_text(v, std::chars_format::fixed, decimals); }

std::string quote(std::string_view s) {
  static constexpr char kHex[] = "0123456789abcdef";
  std::string out = "\"";
  for (const char ch : s) {
    const auto byte = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (byte < 0x20) {
      out += "\\u00";
      out += kHex[byte >> 4];
      out += kHex[byte & 0xF];
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

}  // namespace ehagp
