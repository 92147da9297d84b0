#include "ehagp/io/text_file.hpp"

#include <filesystem>
#include <fstream>

#include "ehagp/io/errors.hpp"

namespace ehagp {

std::string read_config_text(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw ConfigError(path + ": is a directory: it must be " + what);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path + ": cannot open the file: it must be " + what);
  std::string text(kMaxConfigBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ConfigError(path + ": reading failed: it must be " + what);
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxConfigBytes) {
    throw ConfigError(path + ": is larger than " + std::to_string(kMaxConfigBytes >> 20) +
                      " MiB, which is not allowed: it must be " + what + " (a few kB)");
  }
  return text;
}

void refuse_directory(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw InputError(path + ": is a directory: it must be " + what);
}

}  // namespace ehagp
