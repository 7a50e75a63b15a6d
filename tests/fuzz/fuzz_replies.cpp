// libFuzzer target: the replies binpick-driver reads from the controller's
// dashboard server and from the gripper's URCap socket, read by their real
// clients over loopback TCP. The input's first byte picks the peer (even: the
// dashboard server, odd: the Robotiq URCap); the rest is everything that peer
// sends before it hangs up (it reads what the client sends and ignores it).
// The client goes through its questions until the replies run out. A refusal
// is a ConnectionError (DashboardError and RobotiqError are ones); any other
// exception escapes and is a finding.
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <thread>

#include "binpick/driver/dashboard.hpp"
#include "binpick/driver/robotiq.hpp"

namespace {

using binpick::driver::ConnectionError;
using namespace std::chrono_literals;

// One listening socket on 127.0.0.1 for the whole run.
int listener(std::uint16_t* port) {
  static int fd = -1;
  static std::uint16_t bound = 0;
  if (fd < 0) {
    fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof a;
    if (fd < 0 || ::bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd, 4) != 0 ||
        ::getsockname(fd, reinterpret_cast<sockaddr*>(&a), &len) != 0)
      std::abort();
    bound = ntohs(a.sin_port);
  }
  *port = bound;
  return fd;
}

// The peer: accepts one connection, sends `size` bytes, closes its side for
// writing, and reads until the client closes (so no reset loses its bytes).
void serve(int listen_fd, const std::uint8_t* data, std::size_t size) {
  // (libFuzzer's timer interrupts system calls with SIGALRM: EINTR is retried.)
  int c = -1;
  do c = ::accept(listen_fd, nullptr, nullptr);
  while (c < 0 && errno == EINTR);
  if (c < 0) std::abort();  // the client connected: there is one to accept
  while (size > 0) {
    const ssize_t n = ::send(c, data, size, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
  ::shutdown(c, SHUT_WR);
  char sink[512];
  for (;;) {
    const ssize_t n = ::recv(c, sink, sizeof sink, 0);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
  }
  ::close(c);
}

void dashboard(std::uint16_t port) {
  auto d = binpick::driver::DashboardClient::connect("127.0.0.1", port, 200ms);
  (void)d.robot_mode();
  (void)d.safety_mode();
  (void)d.program_state();
  (void)d.polyscope_version();
  d.power_on();
  d.brake_release();
  d.wait_for_mode(binpick::driver::RobotMode::kRunning, 2ms, 1ms);
  d.load("binpick.urp");
  d.play();
  d.stop();
}

void robotiq(std::uint16_t port) {
  auto g = binpick::driver::RobotiqGripper::connect("127.0.0.1", port, 200ms);
  g.activate(3ms, 1ms);
  g.move(0.04, 0.1, 50.0);
  (void)g.wait_until_stopped(3ms, 1ms);
  (void)g.position_counts();
  (void)g.opening_m();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  std::uint16_t port = 0;
  const int fd = listener(&port);
  std::thread peer(serve, fd, data + 1, size - 1);
  try {
    if (data[0] % 2 == 0) {
      dashboard(port);
    } else {
      robotiq(port);
    }
  } catch (const ConnectionError&) {
  }
  peer.join();
  return 0;
}
