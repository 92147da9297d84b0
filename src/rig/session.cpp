#include "ehagp/rig/session.hpp"

#include <sys/random.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <string>

namespace ehagp::rig {

std::uint64_t new_session_nonce() {
  for (;;) {
    std::uint64_t n = 0;
    const ssize_t got = getrandom(&n, sizeof n, 0);
    if (got < 0 && errno == EINTR) continue;
    if (got != static_cast<ssize_t>(sizeof n)) {
      throw std::runtime_error(std::string("no session nonce: getrandom failed: ") + std::strerror(errno));
    }
    if (n != 0) return n;
  }
}

}  // namespace ehagp::rig
