// Blocking TCP with deadlines, on loopback.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <thread>

#include "binpick/driver/tcp.hpp"

namespace binpick::driver {
namespace {

using namespace std::chrono_literals;

// The other end on a thread of its own. An exception there is kept and
// reported by join() (it would otherwise end the whole test program), and a
// test that fails before join() still joins the thread.
class Peer {
 public:
  explicit Peer(std::function<void()> body)
      : thread_([this, body = std::move(body)] {
          try {
            body();
          } catch (const std::exception& e) {
            error_ = e.what();
          }
        }) {}
  ~Peer() {
    if (thread_.joinable()) thread_.join();
  }
  /// Joins; "" if the peer's side went through.
  std::string join() {
    thread_.join();
    return error_;
  }

 private:
  std::string error_;
  std::thread thread_;
};

TEST(Tcp, BytesAndLinesGoBothWays) {
  TcpListener listener;
  Peer peer([&] {
    TcpStream s = listener.accept(2000ms);
    s.send("hello\r\nworld\npartial", 1000ms);
    char four[4];
    s.receive(four, 4, 1000ms);
    s.send(std::string(four, 4), 1000ms);
  });
  TcpStream c = TcpStream::connect("127.0.0.1", listener.port(), 1000ms);
  EXPECT_EQ(c.read_line(1000ms), "hello");
  EXPECT_EQ(c.read_line(1000ms), "world");
  char rest[7];
  c.receive(rest, 7, 1000ms);  // the bytes after the last line come from the buffer
  EXPECT_EQ(std::string(rest, 7), "partial");
  c.send("ping", 1000ms);
  char back[4];
  c.receive(back, 4, 1000ms);
  EXPECT_EQ(std::string(back, 4), "ping");
  EXPECT_EQ(peer.join(), "");
}

TEST(Tcp, ASilentPeerIsATimeoutNamingTheEndpoint) {
  TcpListener listener;
  TcpStream c = TcpStream::connect("127.0.0.1", listener.port(), 1000ms);
  TcpStream s = listener.accept(1000ms);
  char byte;
  try {
    c.receive(&byte, 1, 50ms);
    FAIL() << "no timeout";
  } catch (const ConnectionError& e) {
    EXPECT_NE(std::string(e.what()).find("127.0.0.1:" + std::to_string(listener.port())), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("timed out after 50 ms receiving"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(c.readable(10ms));
}

// (Not in the README's bad-input table: the resolver's own words differ
// between machines.) A .invalid name never resolves (RFC 2606).
TEST(Tcp, AHostNameThatDoesNotResolveIsAnErrorNamingIt) {
  try {
    (void)TcpStream::connect("no-such-host.invalid", 29999, 1000ms);
    FAIL() << "connected";
  } catch (const ConnectionError& e) {
    EXPECT_NE(std::string(e.what()).find("no-such-host.invalid:29999: cannot resolve the address ("), std::string::npos)
        << e.what();
  }
}

TEST(Tcp, APeerThatClosesMidMessageIsAnError) {
  TcpListener listener;
  Peer peer([&] {
    TcpStream s = listener.accept(2000ms);
    s.send("ab", 1000ms);
  });  // closes
  TcpStream c = TcpStream::connect("127.0.0.1", listener.port(), 1000ms);
  ASSERT_EQ(peer.join(), "");
  char four[4];
  try {
    c.receive(four, 4, 1000ms);
    FAIL() << "no error";
  } catch (const ConnectionError& e) {
    EXPECT_NE(std::string(e.what()).find("closed"), std::string::npos) << e.what();
  }
}

TEST(Tcp, NobodyListeningIsAConnectionError) {
  std::uint16_t port = 0;
  {
    TcpListener listener;
    port = listener.port();
  }  // closed: the port refuses
  EXPECT_THROW(TcpStream::connect("127.0.0.1", port, 500ms), ConnectionError);
  EXPECT_THROW(TcpStream::connect("", 30004, 500ms), ConnectionError);  // no address (and no DNS query)
}

TEST(Tcp, AnOverlongLineIsAnError) {
  TcpListener listener;
  Peer peer([&] {
    TcpStream s = listener.accept(2000ms);
    s.send(std::string(100, 'x'), 1000ms);
    s.readable(1000ms);
  });
  TcpStream c = TcpStream::connect("127.0.0.1", listener.port(), 1000ms);
  EXPECT_THROW(c.read_line(1000ms, 10), ConnectionError);
  c.close();
  EXPECT_EQ(peer.join(), "");
}

// A peer that trickles a byte every 5 ms and never ends the line is cut off
// at the reply's deadline, not kept waiting byte after byte (a timeout per
// read would wait for its 2 s, then say it closed).
TEST(Tcp, APeerThatTricklesIsCutOffAtTheDeadline) {
  TcpListener listener;
  Peer peer([&] {
    TcpStream s = listener.accept(2000ms);
    for (int i = 0; i < 400; ++i) {
      try {
        s.send("x", 100ms);
      } catch (const ConnectionError&) {
        return;  // the client gave up and closed
      }
      std::this_thread::sleep_for(5ms);
    }
  });
  TcpStream c = TcpStream::connect("127.0.0.1", listener.port(), 1000ms);
  try {
    c.read_line(100ms);
    FAIL() << "read a line";
  } catch (const ConnectionError& e) {
    EXPECT_NE(std::string(e.what()).find("timed out after 100 ms reading a line"), std::string::npos) << e.what();
  }
  c.close();
  EXPECT_EQ(peer.join(), "");
}

}  // namespace
}  // namespace binpick::driver
