// Blocking TCP with deadlines, on loopback.
#include <gtest/gtest.h>

#include <thread>

#include "binpick/driver/tcp.hpp"

namespace binpick::driver {
namespace {

using namespace std::chrono_literals;

TEST(Tcp, BytesAndLinesGoBothWays) {
  TcpListener listener;
  std::thread peer([&] {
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
  peer.join();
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
    EXPECT_NE(std::string(e.what()).find("timed out"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(c.readable(10ms));
}

TEST(Tcp, APeerThatClosesMidMessageIsAnError) {
  TcpListener listener;
  std::thread peer([&] {
    TcpStream s = listener.accept(2000ms);
    s.send("ab", 1000ms);
  });  // closes
  TcpStream c = TcpStream::connect("127.0.0.1", listener.port(), 1000ms);
  peer.join();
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
  EXPECT_THROW(TcpStream::connect("no-such-host.invalid", 30004, 500ms), ConnectionError);
}

TEST(Tcp, AnOverlongLineIsAnError) {
  TcpListener listener;
  std::thread peer([&] {
    TcpStream s = listener.accept(2000ms);
    s.send(std::string(100, 'x'), 1000ms);
    s.readable(1000ms);
  });
  TcpStream c = TcpStream::connect("127.0.0.1", listener.port(), 1000ms);
  EXPECT_THROW(c.read_line(1000ms, 10), ConnectionError);
  c.close();
  peer.join();
}

}  // namespace
}  // namespace binpick::driver
