// Blocking TCP with deadlines: what the real cell's protocol clients (UR RTDE,
// dashboard, secondary interface, the Robotiq URCap socket) and their
// loopback fakes in the tests are written on. POSIX sockets and poll():
// every read and write waits at most its timeout, and a peer that closes
// or goes silent is a ConnectionError naming the endpoint, never a hang.
// (Standalone asio was the library candidate; its synchronous calls have no
// timeouts, and its asynchronous ones with run_for need more code than this.)
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace binpick::driver {

using Milliseconds = std::chrono::milliseconds;

/// A connection failed, closed, timed out or carried something malformed.
/// what() names the endpoint ("192.168.1.10:30004") and the problem.
class ConnectionError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// One connected TCP stream (move-only; closes on destruction).
class TcpStream {
 public:
  TcpStream() = default;
  /// Connects to host:port (a name or a dotted address), waiting at most
  /// `timeout` for the connection (looking a name up waits as long as the
  /// system's resolver does: give cells addresses). Nagle is off: the
  /// protocols send small requests.
  static TcpStream connect(const std::string& host, std::uint16_t port, Milliseconds timeout);
  TcpStream(TcpStream&& other) noexcept;
  TcpStream& operator=(TcpStream&& other) noexcept;
  TcpStream(const TcpStream&) = delete;
  TcpStream& operator=(const TcpStream&) = delete;
  ~TcpStream();

  bool is_open() const { return fd_ >= 0; }
  void close();
  /// Ends the connection both ways but keeps the descriptor until close():
  /// the peer sees the end of the stream, and a call waiting on this stream
  /// fails at once. The one call that may come from another thread while
  /// the owner is inside a call (servers use it to stop their connections).
  void shutdown();
  /// "host:port" of the peer, for messages.
  const std::string& endpoint() const { return endpoint_; }

  /// Sends all of it within `timeout`.
  void send(const void* data, std::size_t size, Milliseconds timeout);
  void send(const std::string& text, Milliseconds timeout) { send(text.data(), text.size(), timeout); }
  /// Reads exactly `size` bytes within `timeout` (all of them).
  void receive(void* data, std::size_t size, Milliseconds timeout);
  /// Reads up to and without the next "\n" (a "\r" before it is dropped),
  /// within `timeout`; a line longer than `max_size` is an error.
  std::string read_line(Milliseconds timeout, std::size_t max_size = 4096);
  /// Whether a byte can be read now or within `timeout` (or the peer closed).
  bool readable(Milliseconds timeout);

 private:
  TcpStream(int fd, std::string endpoint) : fd_(fd), endpoint_(std::move(endpoint)) {}
  friend class TcpListener;
  [[noreturn]] void fail(const std::string& what) const;
  /// `timeout` is what `deadline` was set from, for the message.
  std::size_t read_some(void* data, std::size_t size, std::chrono::steady_clock::time_point deadline,
                        Milliseconds timeout, const char* doing);
  int fd_ = -1;
  std::string endpoint_;
  std::string buffer_;  ///< bytes read past a line's end
};

/// A listening socket on 127.0.0.1 (or any address), for the loopback fakes
/// of the robot's servers. Port 0 picks a free port: see port().
class TcpListener {
 public:
  explicit TcpListener(std::uint16_t port = 0, const std::string& address = "127.0.0.1");
  TcpListener(const TcpListener&) = delete;
  TcpListener& operator=(const TcpListener&) = delete;
  ~TcpListener();
  std::uint16_t port() const { return port_; }
  /// The next connection, waiting at most `timeout`.
  TcpStream accept(Milliseconds timeout);
  /// Stops listening (a pending accept() then fails).
  void close();

 private:
  int fd_ = -1;
  std::uint16_t port_ = 0;
  std::string address_;
};

}  // namespace binpick::driver
