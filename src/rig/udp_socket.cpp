#include "ehagp/rig/udp_socket.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/uio.h>
#include <time.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>
#include <stdexcept>

#include "ehagp/rig/realtime.hpp"

namespace ehagp::rig {

sockaddr_in parse_endpoint(const std::string& text, const std::string& option) {
  const auto fail = [&](const std::string& why) {
    return std::invalid_argument(option + " = \"" + text + "\": " + why +
                                 "; allowed is A.B.C.D:PORT (an IPv4 address, a port 1..65535), e.g. 127.0.0.1:5600");
  };
  const std::size_t colon = text.rfind(':');
  if (colon == std::string::npos) throw fail("no :PORT");
  sockaddr_in a{};
  a.sin_family = AF_INET;
  const std::string host = text.substr(0, colon);
  if (inet_pton(AF_INET, host.c_str(), &a.sin_addr) != 1) throw fail("\"" + host + "\" is not an IPv4 address");
  const std::string port = text.substr(colon + 1);
  unsigned value = 0;
  const auto [end, ec] = std::from_chars(port.data(), port.data() + port.size(), value);
  if (ec != std::errc() || end != port.data() + port.size() || value < 1 || value > 65535) {
    throw fail("\"" + port + "\" is not a port");
  }
  a.sin_port = htons(static_cast<std::uint16_t>(value));
  return a;
}

std::string endpoint_text(const sockaddr_in& a) {
  char host[INET_ADDRSTRLEN] = {};
  inet_ntop(AF_INET, &a.sin_addr, host, sizeof host);
  return std::string(host) + ":" + std::to_string(ntohs(a.sin_port));
}

UdpSocket::UdpSocket(const sockaddr_in& local) : fd_(socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0)) {
  if (fd_ < 0) throw std::runtime_error(std::string("UDP socket: ") + std::strerror(errno));
  const int on = 1;
  setsockopt(fd_, SOL_SOCKET, SO_TIMESTAMPNS, &on, sizeof on);  // arrival times; without them, the read time
  if (bind(fd_, reinterpret_cast<const sockaddr*>(&local), sizeof local) != 0) {
    const std::string why = std::strerror(errno);
    close(fd_);
    throw std::runtime_error("cannot listen on " + endpoint_text(local) + ": " + why);
  }
}

UdpSocket::~UdpSocket() { close(fd_); }

sockaddr_in UdpSocket::local_address() const noexcept {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  return a;
}

bool UdpSocket::send_to(const Datagram& d, const sockaddr_in& to) const noexcept {
  const DatagramBytes bytes = encode(d);
  const ssize_t n = sendto(fd_, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&to), sizeof to);
  return n == static_cast<ssize_t>(bytes.size());
}

Received UdpSocket::receive_until(std::int64_t deadline_ns) const noexcept {
  Received r;
  const std::int64_t wait_ns = deadline_ns - now_ns();
  pollfd p{fd_, POLLIN, 0};
  const timespec timeout{static_cast<time_t>(wait_ns > 0 ? wait_ns / 1'000'000'000 : 0),
                         static_cast<long>(wait_ns > 0 ? wait_ns % 1'000'000'000 : 0)};
  const int ready = ppoll(&p, 1, &timeout, nullptr);
  if (ready < 0) {
    r.status = errno == EINTR ? Received::Status::kInterrupted : Received::Status::kError;
    return r;
  }
  if (ready == 0) return r;  // kTimeout
  std::byte buf[kDatagramSize + 1];  // one byte more: a long datagram is seen as such, not truncated to valid
  iovec iov{buf, sizeof buf};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timespec))];
  msghdr msg{};
  msg.msg_name = &r.from;
  msg.msg_namelen = sizeof r.from;
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof control;
  const ssize_t n = recvmsg(fd_, &msg, 0);
  r.at_ns = now_ns();
  r.arrived_ns = r.at_ns;
  if (n < 0) {
    r.status = errno == EINTR ? Received::Status::kInterrupted : Received::Status::kError;
    return r;
  }
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SCM_TIMESTAMPNS) {
      timespec stamp{};  // CLOCK_REALTIME: moved onto the monotonic clock by the offset between the two now
      std::memcpy(&stamp, CMSG_DATA(c), sizeof stamp);
      timespec real{};
      clock_gettime(CLOCK_REALTIME, &real);
      const std::int64_t age_ns = (static_cast<std::int64_t>(real.tv_sec) - stamp.tv_sec) * 1'000'000'000 +
                                  (real.tv_nsec - stamp.tv_nsec);
      if (age_ns >= 0) r.arrived_ns = now_ns() - age_ns;
    }
  }
  const Decoded dec = decode(std::span<const std::byte>(buf, static_cast<std::size_t>(n)));
  if (!dec.datagram) {
    r.status = Received::Status::kMalformed;
    r.error = dec.error;
    return r;
  }
  r.status = Received::Status::kDatagram;
  r.datagram = *dec.datagram;
  return r;
}

}  // namespace ehagp::rig
