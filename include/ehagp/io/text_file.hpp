#pragma once
// Reading a whole text input safely: a directory, a device that never ends
// (/dev/zero) or a file too large to be a configuration is refused with a
// message instead of "file is empty" or an out-of-memory failure.

#include <cstddef>
#include <string>

namespace ehagp {

// Scenario files and sweep specs are hand-written TOML: a few kB.
inline constexpr std::size_t kMaxConfigBytes = std::size_t{1} << 20;

// The file's text (at most kMaxConfigBytes are read). ConfigError naming the
// path when it is a directory, cannot be opened or is larger; what says what
// it must be ("a readable TOML scenario file").
std::string read_config_text(const std::string& path, const std::string& what);

// InputError when path is a directory (a data file is expected: what).
void refuse_directory(const std::string& path, const std::string& what);

}  // namespace ehagp
