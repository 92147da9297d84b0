#include "ehagp/io/file_roles.hpp"

#include <sys/stat.h>

#include <filesystem>
#include <optional>
#include <utility>

#include "ehagp/io/errors.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

using FileId = std::pair<dev_t, ino_t>;

// Device and inode of what path names, symbolic links followed; none when it does not exist.
std::optional<FileId> file_id(const std::string& path) {
  struct stat st {};
  if (path.empty() || ::stat(path.c_str(), &st) != 0) return std::nullopt;
  return FileId{st.st_dev, st.st_ino};
}

std::string normal(const std::string& path) {
  std::error_code ec;
  const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  return ec ? fs::absolute(path).lexically_normal().string() : p.string();
}

bool is_folder(const std::string& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

}  // namespace

void refuse_outputs_over_inputs(const std::vector<RolePath>& outputs, const std::vector<RolePath>& inputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const RolePath& out = outputs[i];
    if (out.path.empty()) continue;
    const std::optional<FileId> id = file_id(out.path);
    if (id) {
      for (const RolePath& in : inputs) {
        if (in.path.empty() || file_id(in.path) != id) continue;
        const char* kind = is_folder(in.path) ? "folder" : "file";
        throw InputError(out.what + " " + out.path + " is the input " + kind + " " + in.path + " (" + in.what +
                         ": the same " + kind + " by device and inode): writing it would destroy the input; "
                         "choose another output");
      }
    }
    for (std::size_t j = 0; j < i; ++j) {
      const RolePath& other = outputs[j];
      if (other.path.empty()) continue;
      const bool same = id ? file_id(other.path) == id : normal(other.path) == normal(out.path);
      if (same) {
        throw InputError(out.what + " " + out.path + " and " + other.what + " " + other.path +
                         " are the same file: one output would replace the other; choose other names");
      }
    }
  }
}

}  // namespace ehagp
