#pragma once
// An output file that appears under its final name only when complete: it is
// written to "<path>.partial" and renamed by commit(). An interrupted run or a
// full disk never leaves a truncated file under the final name.
//
// What is already at the path decides how it is written:
// - nothing or a regular file: the write-then-rename above;
// - a symbolic link: the same, on the file it points to (the link stays);
// - a FIFO or a character device (/dev/null, a terminal), or a path through
//   /proc or /dev/fd (/dev/stdout): written directly, appended, never replaced;
// - a directory, a socket or a block device: refused (InputError).
// Every write error is reported by commit() (/dev/full fails).

#include <fstream>
#include <string>

namespace ehagp {

class AtomicFile {
 public:
  // Throws InputError for an empty path or one that cannot be an output file,
  // std::runtime_error if the file cannot be created.
  explicit AtomicFile(std::string path);
  ~AtomicFile();  // removes the partial file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // True when the output is written in place (a FIFO, a device, /dev/stdout).
  bool direct() const { return partial_.empty(); }
  // Flushes, checks every write succeeded, and renames; throws std::runtime_error otherwise.
  void commit();

 private:
  std::string path_;     // as given, for messages
  std::string target_;   // the file renamed over (symbolic links followed)
  std::string partial_;  // empty when written directly
  std::ofstream out_;
  bool committed_ = false;
};

// Writes text to path atomically.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace ehagp
