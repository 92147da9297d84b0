#pragma once
// The rig tests' processes: `ehagp rig-sim` and examples/rig_loop started with
// posix_spawn or fork + execv and an argument vector (no shell), stdout and
// stderr to files, on a free loopback port; rig-sim's rig.csv read back.

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "ehagp/rig/udp_socket.hpp"

extern char** environ;

namespace ehagp::test {

namespace fs = std::filesystem;

inline fs::path fresh_dir(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("ehagp_hil_" + name + "_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

// A port free on 127.0.0.1 now (the kernel's pick for port 0).
inline std::string free_endpoint() {
  sockaddr_in any{};
  any.sin_family = AF_INET;
  any.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  const rig::UdpSocket probe(any);
  return rig::endpoint_text(probe.local_address());
}

// Starts argv with stdout and stderr to files; no shell. With file_size_limit,
// the child's RLIMIT_FSIZE (SIGXFSZ ignored: a write beyond it fails).
inline pid_t spawn(const std::vector<std::string>& args, const fs::path& out, const fs::path& err,
                   rlim_t file_size_limit = RLIM_INFINITY) {
  std::vector<std::string> a = args;
  std::vector<char*> argv;
  for (std::string& s : a) argv.push_back(s.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid == 0) {
    const int o = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int e = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (o < 0 || e < 0) _exit(127);
    dup2(o, STDOUT_FILENO);
    dup2(e, STDERR_FILENO);
    if (file_size_limit != RLIM_INFINITY) {
      signal(SIGXFSZ, SIG_IGN);
      const rlimit lim{file_size_limit, file_size_limit};
      setrlimit(RLIMIT_FSIZE, &lim);
    }
    execve(argv[0], argv.data(), environ);
    _exit(127);
  }
  EXPECT_GT(pid, 0) << "cannot start " << args[0];
  return pid;
}

inline std::string read_text(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// rig.csv as columns by header name.
struct RigLog {
  std::vector<double> t, x, y, u, missed, watchdog;
};

inline RigLog read_rig_log(const fs::path& p) {
  std::ifstream f(p);
  std::string line;
  std::getline(f, line);
  EXPECT_EQ(line, "t,x,xdot,xddot,y,u,missed,watchdog,late_us");
  RigLog r;
  while (std::getline(f, line)) {
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) v.push_back(std::stod(cell));
    if (v.size() != 9) {
      ADD_FAILURE() << "bad row: " << line;
      continue;
    }
    r.t.push_back(v[0]);
    r.x.push_back(v[1]);
    r.y.push_back(v[4]);
    r.u.push_back(v[5]);
    r.missed.push_back(v[6]);
    r.watchdog.push_back(v[7]);
  }
  return r;
}

}  // namespace ehagp::test
