#include "binpick/driver/tcp.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <utility>

namespace binpick::driver {
namespace {

using Clock = std::chrono::steady_clock;

int remaining_ms(Clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<Milliseconds>(deadline - Clock::now()).count();
  return static_cast<int>(std::clamp<long long>(left, 0, 1 << 30));
}

// Waits for `events` on fd until the deadline; false on timeout.
bool wait_for(int fd, short events, Clock::time_point deadline) {
  for (;;) {
    pollfd p{fd, events, 0};
    const int r = ::poll(&p, 1, remaining_ms(deadline));
    if (r > 0) return true;
    if (r == 0) return false;
    if (errno != EINTR) return false;
  }
}

std::string errno_text() { return std::strerror(errno); }

}  // namespace

TcpStream TcpStream::connect(const std::string& host, std::uint16_t port, Milliseconds timeout) {
  const std::string endpoint = host + ":" + std::to_string(port);
  if (host.empty()) throw ConnectionError(endpoint + ": no host given");
  addrinfo hints{};
  hints.ai_family = AF_INET;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  if (const int r = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); r != 0)
    throw ConnectionError(endpoint + ": cannot resolve the address (" + ::gai_strerror(r) + ")");
  const int fd = ::socket(found->ai_family, found->ai_socktype | SOCK_CLOEXEC, found->ai_protocol);
  if (fd < 0) {
    ::freeaddrinfo(found);
    throw ConnectionError(endpoint + ": socket: " + errno_text());
  }
  TcpStream stream(fd, endpoint);
  ::fcntl(fd, F_SETFL, ::fcntl(fd, F_GETFL) | O_NONBLOCK);
  const int r = ::connect(fd, found->ai_addr, found->ai_addrlen);
  ::freeaddrinfo(found);
  if (r != 0) {
    if (errno != EINPROGRESS) stream.fail("cannot connect (" + errno_text() + ")");
    if (!wait_for(fd, POLLOUT, Clock::now() + timeout))
      stream.fail("no answer within " + std::to_string(timeout.count()) + " ms");
    int error = 0;
    socklen_t size = sizeof error;
    ::getsockopt(fd, SOL_SOCKET, SO_ERROR, &error, &size);
    if (error != 0) stream.fail(std::string("cannot connect (") + std::strerror(error) + ")");
  }
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  return stream;
}

TcpStream::TcpStream(TcpStream&& other) noexcept
    : fd_(std::exchange(other.fd_, -1)), endpoint_(std::move(other.endpoint_)), buffer_(std::move(other.buffer_)) {}

TcpStream& TcpStream::operator=(TcpStream&& other) noexcept {
  if (this != &other) {
    close();
    fd_ = std::exchange(other.fd_, -1);
    endpoint_ = std::move(other.endpoint_);
    buffer_ = std::move(other.buffer_);
  }
  return *this;
}

TcpStream::~TcpStream() { close(); }

void TcpStream::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  buffer_.clear();
}

void TcpStream::shutdown() {
  if (fd_ >= 0) ::shutdown(fd_, SHUT_RDWR);
}

void TcpStream::fail(const std::string& what) const { throw ConnectionError(endpoint_ + ": " + what); }

void TcpStream::send(const void* data, std::size_t size, Milliseconds timeout) {
  if (fd_ < 0) fail("not connected");
  const auto deadline = Clock::now() + timeout;
  const char* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::send(fd_, p, size, MSG_NOSIGNAL);
    if (n > 0) {
      p += n;
      size -= static_cast<std::size_t>(n);
      continue;
    }
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK)) {
      if (!wait_for(fd_, POLLOUT, deadline)) fail("timed out after " + std::to_string(timeout.count()) + " ms sending");
      continue;
    }
    if (errno == EPIPE || errno == ECONNRESET) fail("the peer closed the connection while sending (" + errno_text() + ")");
    fail("sending failed (" + errno_text() + ")");
  }
}

std::size_t TcpStream::read_some(void* data, std::size_t size, Clock::time_point deadline, Milliseconds timeout,
                                 const char* doing) {
  if (fd_ < 0) fail("not connected");
  for (;;) {
    const ssize_t n = ::recv(fd_, data, size, 0);
    if (n > 0) return static_cast<std::size_t>(n);
    if (n == 0) fail(std::string("the peer closed the connection while ") + doing);
    if (errno == EINTR) continue;
    // A peer that closes with our request still unread in its buffer resets
    // the connection instead (RFC 1122 4.2.2.13): the same hang-up.
    if (errno == ECONNRESET) fail(std::string("the peer closed the connection (reset) while ") + doing);
    if (errno != EAGAIN && errno != EWOULDBLOCK) fail(std::string(doing) + " failed (" + errno_text() + ")");
    if (!wait_for(fd_, POLLIN, deadline))
      fail("timed out after " + std::to_string(timeout.count()) + " ms " + doing);
  }
}

void TcpStream::receive(void* data, std::size_t size, Milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  char* p = static_cast<char*>(data);
  const std::size_t buffered = std::min(size, buffer_.size());
  std::copy_n(buffer_.data(), buffered, p);
  buffer_.erase(0, buffered);
  for (std::size_t got = buffered; got < size;) got += read_some(p + got, size - got, deadline, timeout, "receiving");
}

std::string TcpStream::read_line(Milliseconds timeout, std::size_t max_size) {
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const std::size_t end = buffer_.find('\n');
    if (end != std::string::npos) {
      if (end > max_size) fail("a line longer than " + std::to_string(max_size) + " bytes");
      std::string line = buffer_.substr(0, end);
      buffer_.erase(0, end + 1);
      if (!line.empty() && line.back() == '\r') line.pop_back();
      return line;
    }
    if (buffer_.size() > max_size) fail("a line longer than " + std::to_string(max_size) + " bytes");
    char chunk[512];
    buffer_.append(chunk, read_some(chunk, sizeof chunk, deadline, timeout, "reading a line"));
  }
}

bool TcpStream::readable(Milliseconds timeout) {
  if (!buffer_.empty()) return true;
  if (fd_ < 0) fail("not connected");
  return wait_for(fd_, POLLIN, Clock::now() + timeout);
}

TcpListener::TcpListener(std::uint16_t port, const std::string& address) : address_(address) {
  fd_ = ::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd_ < 0) throw ConnectionError(address + ":" + std::to_string(port) + ": socket: " + errno_text());
  const int one = 1;
  ::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  if (::inet_pton(AF_INET, address.c_str(), &a.sin_addr) != 1) {
    close();
    throw ConnectionError(address + ": not an IPv4 address");
  }
  if (::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0 || ::listen(fd_, 8) != 0) {
    const std::string why = errno_text();
    close();
    throw ConnectionError(address + ":" + std::to_string(port) + ": cannot listen (" + why + ")");
  }
  socklen_t size = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &size);
  port_ = ntohs(a.sin_port);
  ::fcntl(fd_, F_SETFL, ::fcntl(fd_, F_GETFL) | O_NONBLOCK);
}

TcpListener::~TcpListener() { close(); }

void TcpListener::close() {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

TcpStream TcpListener::accept(Milliseconds timeout) {
  const std::string endpoint = address_ + ":" + std::to_string(port_);
  if (fd_ < 0) throw ConnectionError(endpoint + ": not listening");
  if (!wait_for(fd_, POLLIN, Clock::now() + timeout))
    throw ConnectionError(endpoint + ": no connection within " + std::to_string(timeout.count()) + " ms");
  sockaddr_in peer{};
  socklen_t size = sizeof peer;
  const int fd = ::accept4(fd_, reinterpret_cast<sockaddr*>(&peer), &size, SOCK_CLOEXEC | SOCK_NONBLOCK);
  if (fd < 0) throw ConnectionError(endpoint + ": accept: " + errno_text());
  const int one = 1;
  ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &one, sizeof one);
  char text[INET_ADDRSTRLEN] = {};
  ::inet_ntop(AF_INET, &peer.sin_addr, text, sizeof text);
  return TcpStream(fd, std::string(text) + ":" + std::to_string(ntohs(peer.sin_port)));
}

}  // namespace binpick::driver
