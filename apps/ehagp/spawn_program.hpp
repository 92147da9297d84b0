#pragma once
// Runs a program with an argument vector (posix_spawn, no shell: no argument
// is ever interpreted) and waits for it.

#include <string>
#include <vector>

namespace ehagp::cli {

// argv[0] is the program's path. Returns its exit code, or -1 when it could
// not be started or did not exit normally. Allocates the argument array.
int spawn_and_wait(const std::vector<std::string>& argv);

}  // namespace ehagp::cli
