#include "ehagp/record/atomic_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>

#include "ehagp/common/errors.hpp"

namespace ehagp {
namespace {

namespace fs = std::filesystem;

enum class Placement { kAtomic, kDirect };

bool through_proc(const fs::path& p) {
  const std::string s = p.lexically_normal().string();
  return s.rfind("/proc/", 0) == 0 || s.rfind("/dev/fd/", 0) == 0;
}

// Follows the symbolic links at path (at most 40, like the kernel); sets
// target to the last one's destination and says how to write it.
Placement place(const std::string& path, std::string& target) {
  if (path.empty()) throw InputError("the output path is empty: give a file name");
  fs::path p = path;
  std::error_code ec;
  for (int hop = 0; hop < 40; ++hop) {
    if (through_proc(p)) {
      target = path;
      return Placement::kDirect;
    }
    const fs::file_status st = fs::symlink_status(p, ec);
    if (st.type() != fs::file_type::symlink) break;
    const fs::path link = fs::read_symlink(p, ec);
    if (ec) break;
    p = link.is_absolute() ? link : p.parent_path() / link;
  }
  target = p.string();
  const fs::file_status st = fs::status(p, ec);
  switch (st.type()) {
    case fs::file_type::not_found:
    case fs::file_type::regular:
      return Placement::kAtomic;
    case fs::file_type::fifo:
    case fs::file_type::character:
      return Placement::kDirect;
    case fs::file_type::directory:
      throw InputError(path + ": is a directory: the output must be a file name");
    case fs::file_type::symlink:
      throw InputError(path + ": is a loop of symbolic links: the output must be a file name");
    default:
      throw InputError(path + ": is a socket, block device or other special file: the output must be a regular "
                       "file, a FIFO or a character device such as /dev/null");
  }
}

}  // namespace

AtomicFile::AtomicFile(std::string path) : path_(std::move(path)) {
  if (place(path_, target_) == Placement::kDirect) {
    out_.open(target_, std::ios::binary | std::ios::app);
    if (!out_) throw std::runtime_error(path_ + ": cannot open it for writing: " + std::strerror(errno));
    return;
  }
  partial_ = target_ + ".partial";
  out_.open(partial_, std::ios::binary | std::ios::trunc);
  if (!out_) throw std::runtime_error(partial_ + ": cannot create the file: " + std::strerror(errno));
}

AtomicFile::~AtomicFile() {
  if (!committed_ && !direct()) {
    out_.close();
    std::remove(partial_.c_str());
  }
}

void AtomicFile::commit() {
  out_.flush();
  const bool ok = out_.good();
  const int flush_errno = errno;
  out_.close();
  if (direct()) {
    if (!ok || out_.fail()) {
      throw std::runtime_error(path_ + ": writing failed: " + std::strerror(flush_errno));
    }
    committed_ = true;
    return;
  }
  if (!ok || out_.fail()) {
    throw std::runtime_error(partial_ + ": writing failed (disk full?); " + path_ + " was not written");
  }
  if (std::rename(partial_.c_str(), target_.c_str()) != 0) {
    throw std::runtime_error(path_ + ": cannot rename " + partial_ + " to it: " + std::strerror(errno));
  }
  committed_ = true;
}

void write_file_atomically(const std::string& path, const std::string& text) {
  AtomicFile f(path);
  f.stream() << text;
  f.commit();
}

}  // namespace ehagp
