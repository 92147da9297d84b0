#pragma once
// A UDP socket speaking the rig datagram (datagram.hpp), IPv4, POSIX only.
// Construction and parse_endpoint may throw and allocate; send and receive
// allocate nothing and throw nothing.

#include <netinet/in.h>

#include <cstdint>
#include <string>

#include "ehagp/rig/datagram.hpp"

namespace ehagp::rig {

// "A.B.C.D:PORT" (a dotted IPv4 address, a port 1..65535); throws
// std::invalid_argument naming `option` and what is allowed.
sockaddr_in parse_endpoint(const std::string& text, const std::string& option);
std::string endpoint_text(const sockaddr_in& a);  // "A.B.C.D:PORT"

struct Received {
  enum class Status : std::uint8_t { kDatagram, kTimeout, kMalformed, kInterrupted, kError };
  Status status = Status::kTimeout;
  Datagram datagram;                    // kDatagram
  DecodeError error = DecodeError::kSize;  // kMalformed
  sockaddr_in from{};
  std::int64_t at_ns = 0;               // CLOCK_MONOTONIC when it was read
  std::int64_t arrived_ns = 0;          // CLOCK_MONOTONIC when the kernel received it (SO_TIMESTAMPNS)
};

class UdpSocket {
 public:
  // Bound to local (port 0: any free port); throws std::runtime_error with the errno text.
  explicit UdpSocket(const sockaddr_in& local);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  sockaddr_in local_address() const noexcept;
  // false if the datagram could not be sent (errno says why).
  bool send_to(const Datagram& d, const sockaddr_in& to) const noexcept;
  // The next datagram, waiting until deadline_ns (CLOCK_MONOTONIC); kTimeout
  // when none came by then, kInterrupted when a signal arrived first.
  Received receive_until(std::int64_t deadline_ns) const noexcept;

 private:
  int fd_ = -1;
};

}  // namespace ehagp::rig
