#pragma once
// An exclusive flock(2) on DIR/.lock, held for the life of the object: two
// sweeps into one folder would each append to runs.csv and resume from it, so
// the second one is refused at once (SweepFolderBusy) instead of corrupting it.
// The lock goes with the process: a killed sweep never leaves the folder locked.

#include <stdexcept>
#include <string>

namespace ehagp {

class SweepFolderBusy : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class FolderLock {
 public:
  // Creates DIR/.lock if needed and locks it without waiting. Throws
  // SweepFolderBusy when another process holds it, std::runtime_error when the
  // lock file cannot be opened.
  explicit FolderLock(const std::string& dir);
  ~FolderLock();
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

 private:
  int fd_ = -1;
};

}  // namespace ehagp
