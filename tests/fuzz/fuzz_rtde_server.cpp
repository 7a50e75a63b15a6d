// libFuzzer target: the virtual cell's RTDE server (binpick serve's port
// 30004) reading what a client sends: protocol version requests, output and
// input recipe setups, start and pause, input data packages, and anything
// else. One server for the whole run; each input is one client's whole
// stream over loopback TCP, after which the client hangs up and reads what
// the server answered until it closes. The server must answer or drop the
// client, never crash, leak or hang (a timeout is a finding).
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

#include "binpick/serve/rtde_server.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static binpick::serve::RtdeServer server([] {
    binpick::serve::RtdeServer::Config config;
    config.time_scale = 8.0;  // started clients get packages at 1 kHz
    return config;
  }());
  const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  a.sin_port = htons(server.port());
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
  return 0;
}
