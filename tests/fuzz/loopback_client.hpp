// For fuzz targets of the virtual cell's servers: one client's whole stream
// sent over loopback TCP to a server on 127.0.0.1, then the client hangs up
// for writing and reads what the server answers until it closes. A server
// that neither answers nor closes within 5 s is a hang: abort(), which
// libFuzzer reports with the input.
#pragma once

#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace binpick::fuzz {

inline void send_as_client(std::uint16_t port, const std::uint8_t* data, std::size_t size) {
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(port);
  // (libFuzzer's timer interrupts system calls with SIGALRM: EINTR is retried;
  // an interrupted connect goes on, and connect again says when it is done.)
  if (fd < 0) std::abort();
  int r = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
  while (r != 0 && (errno == EINTR || errno == EALREADY)) {
    r = ::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a);
    if (r != 0 && errno == EISCONN) r = 0;
  }
  if (r != 0) std::abort();
  for (std::size_t sent = 0; sent < size;) {
    const ssize_t n = ::send(fd, data + sent, size - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;  // the server dropped us
    sent += static_cast<std::size_t>(n);
  }
  ::shutdown(fd, SHUT_WR);
  // The server closes once it has read our end; 5 s without a byte from a
  // server that has not closed is a hang.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  char sink[4096];
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
    pollfd p{fd, POLLIN, 0};
    const int ready = ::poll(&p, 1, static_cast<int>(std::max<long long>(0, left.count())));
    if (ready < 0 && errno == EINTR) continue;
    if (ready != 1) std::abort();
    const ssize_t n = ::recv(fd, sink, sizeof sink, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
  }
  ::close(fd);
}

}  // namespace binpick::fuzz
