#pragma once
// An output file that appears under its final name only when complete: it is
// written to "<path>.partial" and renamed by commit(). An interrupted run or a
// full disk never leaves a truncated file under the final name.

#include <fstream>
#include <string>

namespace ehagp {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path);  // throws std::runtime_error if it cannot be created
  ~AtomicFile();                           // removes the partial file unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }
  // Flushes, checks every write succeeded, and renames; throws std::runtime_error otherwise.
  void commit();

 private:
  std::string path_;
  std::string partial_;
  std::ofstream out_;
  bool committed_ = false;
};

// Writes text to path atomically.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace ehagp
