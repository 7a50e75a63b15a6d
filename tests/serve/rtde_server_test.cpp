// The virtual cell's RTDE server against binpick's RtdeClient and against a
// minimal client written here from the RTDE guide's byte layout (its own
// big-endian bytes, not driver/rtde.hpp's codec).
#include "binpick/serve/rtde_server.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstring>
#include <limits>
#include <thread>

#include "binpick/driver/rtde.hpp"

namespace binpick::serve {
namespace {

using namespace std::chrono_literals;
using driver::ConnectionError;
using driver::RtdeClient;
using driver::RtdeError;
using driver::TcpStream;
using Clock = std::chrono::steady_clock;
using Bytes = std::vector<std::uint8_t>;

constexpr Milliseconds kTimeout = 2000ms;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// Waits at most 2 s for `condition`.
template <class F>
bool eventually(F condition) {
  const auto deadline = Clock::now() + 2s;
  while (Clock::now() < deadline) {
    if (condition()) return true;
    std::this_thread::sleep_for(5ms);
  }
  return condition();
}

// ---- a client from the guide's byte layout -------------------------------

void put16(Bytes& b, std::uint16_t v) {
  b.push_back(static_cast<std::uint8_t>(v >> 8));
  b.push_back(static_cast<std::uint8_t>(v & 0xff));
}
void put64(Bytes& b, std::uint64_t v) {
  for (int i = 7; i >= 0; --i) b.push_back(static_cast<std::uint8_t>((v >> (8 * i)) & 0xff));
}
void put_double(Bytes& b, double d) {
  std::uint64_t bits;
  std::memcpy(&bits, &d, 8);
  put64(b, bits);
}
std::uint64_t get_be(const Bytes& b, std::size_t at, int size) {
  std::uint64_t v = 0;
  for (int i = 0; i < size; ++i) v = (v << 8) | b.at(at + i);
  return v;
}
double get_double(const Bytes& b, std::size_t at) {
  const std::uint64_t bits = get_be(b, at, 8);
  double d;
  std::memcpy(&d, &bits, 8);
  return d;
}
std::int32_t get_int32(const Bytes& b, std::size_t at) {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(get_be(b, at, 4)));
}

struct RawMessage {
  char type = 0;
  Bytes payload;
};

class RawClient {
 public:
  explicit RawClient(std::uint16_t port) : stream_(TcpStream::connect("127.0.0.1", port, kTimeout)) {}

  // Header: uint16 size (header included), uint8 type; then the payload.
  void send(char type, const Bytes& payload) {
    Bytes m;
    put16(m, static_cast<std::uint16_t>(payload.size() + 3));
    m.push_back(static_cast<std::uint8_t>(type));
    m.insert(m.end(), payload.begin(), payload.end());
    stream_.send(m.data(), m.size(), kTimeout);
  }
  RawMessage receive() {
    std::uint8_t header[3];
    stream_.receive(header, 3, kTimeout);
    const std::size_t size = (static_cast<std::size_t>(header[0]) << 8) | header[1];
    RawMessage m;
    m.type = static_cast<char>(header[2]);
    m.payload.resize(size - 3);
    if (!m.payload.empty()) stream_.receive(m.payload.data(), m.payload.size(), kTimeout);
    return m;
  }
  // The next message of this type; text messages before it are kept, data
  // packages dropped.
  RawMessage receive(char type) {
    for (;;) {
      RawMessage m = receive();
      if (m.type == type) return m;
      if (m.type == 'M') texts.push_back(text_of(m));
    }
  }
  // A text message's payload: uint8 length, message, uint8 length, source, uint8 level.
  static std::string text_of(const RawMessage& m) {
    const std::size_t n = m.payload.at(0);
    return std::string(m.payload.begin() + 1, m.payload.begin() + 1 + static_cast<long>(n));
  }
  // 'O' with a protocol-2 frequency: the reply's recipe id and type list.
  std::pair<int, std::string> setup_outputs(double frequency_hz, const std::string& names) {
    Bytes p;
    put_double(p, frequency_hz);
    p.insert(p.end(), names.begin(), names.end());
    send('O', p);
    const RawMessage reply = receive('O');
    return {reply.payload.at(0), std::string(reply.payload.begin() + 1, reply.payload.end())};
  }

  std::vector<std::string> texts;

 private:
  TcpStream stream_;
};

// ---- (a) binpick's own client --------------------------------------------

TEST(RtdeServer, RtdeClientReadsThePublishedStateAndWritesInputs) {
  RtdeServer server;
  rtde::RobotState state;
  state.timestamp_s = 12.5;
  state.q_rad = {0.1, -1.2, 1.3, -1.4, -1.5, 0.6};
  state.tcp_pose = {0.4, -0.1, 0.3, 3.1, 0.0, 0.1};
  state.robot_mode = 7;
  state.safety_mode = 1;
  state.runtime_state = 2;
  state.speed_scaling = 0.75;
  server.publish({{"timestamp", state.timestamp_s}, {"actual_q", state.q_rad}, {"actual_TCP_pose", state.tcp_pose},
                  {"robot_mode", state.robot_mode}, {"safety_mode", state.safety_mode},
                  {"runtime_state", state.runtime_state}, {"speed_scaling", state.speed_scaling}});

  RtdeClient client;
  client.connect("127.0.0.1", server.port(), kTimeout);
  client.negotiate_protocol();
  const rtde::ControllerVersion v = client.controller_version();
  EXPECT_EQ(v.major, 3u);
  EXPECT_EQ(v.minor, 15u);
  client.setup_outputs(rtde::kStateOutputs, 125.0);
  const rtde::Recipe inputs = client.setup_inputs({"input_double_register_0", "speed_slider_fraction"});
  client.start();
  ASSERT_TRUE(eventually([&] { return server.clients() == 1; }));

  const rtde::RobotState got = rtde::robot_state(client.receive(kTimeout));
  EXPECT_EQ(got.timestamp_s, 12.5);
  EXPECT_EQ(got.q_rad, state.q_rad);
  EXPECT_EQ(got.tcp_pose, state.tcp_pose);
  EXPECT_EQ(got.qd_rad_s, (std::array<double, 6>{}));  // never published: zero
  EXPECT_EQ(got.robot_mode, 7);
  EXPECT_EQ(got.safety_mode, 1);
  EXPECT_EQ(got.runtime_state, 2u);
  EXPECT_EQ(got.speed_scaling, 0.75);

  // A new state reaches the client.
  server.publish({{"timestamp", 13.0}});
  EXPECT_TRUE(eventually([&] { return client.receive(kTimeout).get<double>("timestamp") == 13.0; }));

  EXPECT_FALSE(server.input("input_double_register_0").has_value());
  client.send_inputs(inputs, {rtde::Value(2.5), rtde::Value(0.3)});
  ASSERT_TRUE(eventually([&] { return server.input("speed_slider_fraction").has_value(); }));
  EXPECT_EQ(std::get<double>(*server.input("input_double_register_0")), 2.5);
  EXPECT_EQ(std::get<double>(*server.input("speed_slider_fraction")), 0.3);
}

TEST(RtdeServer, MisuseOfTheOwnersSideThrowsNamingTheArgument) {
  RtdeServer server;
  EXPECT_THROW(server.publish({{"no_such_output", 1.0}}), std::invalid_argument);
  try {
    server.publish({{"actual_q", 1.0}});
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), "actual_q")) << e.what();
    EXPECT_TRUE(contains(e.what(), "VECTOR6D")) << e.what();
  }
  EXPECT_THROW(server.input("actual_q"), std::invalid_argument);
  RtdeServer::Config config;
  for (const double scale : {0.0, 1e-300, 1e300}) {  // the period of 1 Hz must stay in the clock's range
    config.time_scale = scale;
    EXPECT_THROW(RtdeServer{config}, std::invalid_argument) << scale;
  }
  config.time_scale = 1.0;
  config.max_clients = 0;
  EXPECT_THROW(RtdeServer{config}, std::invalid_argument);
}

// ---- (b) a client from the guide's bytes ---------------------------------

TEST(RtdeServer, AClientFromTheGuidesBytesRecordsSaneValues) {
  RtdeServer server;
  const std::array<double, 6> q = {0.5, -1.0, 1.5, -2.0, 0.25, 3.0};
  server.publish({{"timestamp", 4.25}, {"actual_q", q}, {"robot_mode", std::int32_t{7}},
                  {"safety_status", std::int32_t{1}}, {"output_int_register_0", std::int32_t{-3}}});

  RawClient raw(server.port());
  Bytes version;
  put16(version, 2);
  raw.send('V', version);
  EXPECT_EQ(raw.receive('V').payload, Bytes{1});

  const std::string names =
      "timestamp,target_q,actual_q,actual_current,actual_TCP_pose,safety_status,joint_temperatures,robot_mode,"
      "output_int_register_0,runtime_state,actual_digital_input_bits";
  const auto [id, types] = raw.setup_outputs(125.0, names);
  EXPECT_GE(id, 1);
  EXPECT_EQ(types,
            "DOUBLE,VECTOR6D,VECTOR6D,VECTOR6D,VECTOR6D,INT32,VECTOR6D,INT32,INT32,UINT32,UINT64");

  raw.send('S', {});
  EXPECT_EQ(raw.receive('S').payload, Bytes{1});
  const RawMessage data = raw.receive('U');
  // id, double, 5 x 6 doubles, int32, 6 doubles... laid out in recipe order.
  const std::size_t expected_size = 1 + 8 + 4 * 48 + 4 + 48 + 4 + 4 + 4 + 8;
  ASSERT_EQ(data.payload.size(), expected_size);
  EXPECT_EQ(data.payload[0], id);
  std::size_t at = 1;
  EXPECT_EQ(get_double(data.payload, at), 4.25);
  at += 8;
  for (int j = 0; j < 6; ++j) EXPECT_EQ(get_double(data.payload, at + 8 * j), 0.0);  // target_q: unpublished
  at += 48;
  for (int j = 0; j < 6; ++j) EXPECT_EQ(get_double(data.payload, at + 8 * j), q[j]);  // actual_q
  at += 48 * 3;  // actual_q, actual_current, actual_TCP_pose
  EXPECT_EQ(get_int32(data.payload, at), 1);  // safety_status
  at += 4 + 48;                               // joint_temperatures
  EXPECT_EQ(get_int32(data.payload, at), 7);  // robot_mode
  at += 4;
  EXPECT_EQ(get_int32(data.payload, at), -3);  // output_int_register_0
  at += 4;
  EXPECT_EQ(get_be(data.payload, at, 4), 0u);  // runtime_state
  at += 4;
  EXPECT_EQ(get_be(data.payload, at, 8), 0u);  // actual_digital_input_bits

  raw.send('P', {});
  EXPECT_EQ(raw.receive('P').payload, Bytes{1});
}

TEST(RtdeServer, ProtocolVersionsOtherThanOneAndTwoAreRefused) {
  RtdeServer server;
  RawClient raw(server.port());
  for (const std::uint16_t v : {std::uint16_t{0}, std::uint16_t{3}, std::uint16_t{0xffff}}) {
    Bytes p;
    put16(p, v);
    raw.send('V', p);
    EXPECT_EQ(raw.receive('V').payload, Bytes{0}) << v;
  }
  Bytes p;
  put16(p, 1);
  raw.send('V', p);
  EXPECT_EQ(raw.receive('V').payload, Bytes{1});

  RtdeClient client;
  client.connect("127.0.0.1", server.port(), kTimeout);
  EXPECT_THROW(client.negotiate_protocol(3), RtdeError);
  EXPECT_TRUE(client.is_connected());
}

// ---- (c) several clients -------------------------------------------------

TEST(RtdeServer, TwoClientsStreamAtTheirOwnFrequenciesAndInputsAreHeldByOne) {
  RtdeServer server;
  RtdeClient fast;
  RtdeClient slow;
  fast.connect("127.0.0.1", server.port(), kTimeout);
  slow.connect("127.0.0.1", server.port(), kTimeout);
  fast.negotiate_protocol();
  slow.negotiate_protocol();
  fast.setup_outputs({"timestamp"}, 125.0);
  slow.setup_outputs({"timestamp", "actual_q"}, 25.0);
  fast.setup_inputs({"input_int_register_3", "speed_slider_mask"});
  fast.start();
  slow.start();
  ASSERT_TRUE(eventually([&] { return server.clients() == 2; }));

  // Count each client's packages over the same 800 ms window.
  std::atomic<int> fast_count{0};
  std::atomic<int> slow_count{0};
  const auto end = Clock::now() + 800ms;
  auto count = [end](RtdeClient& c, std::atomic<int>& n) {
    while (Clock::now() < end) {
      c.receive(kTimeout);
      ++n;
    }
  };
  std::thread a([&] { count(fast, fast_count); });
  std::thread b([&] { count(slow, slow_count); });
  a.join();
  b.join();
  ASSERT_GT(slow_count, 0);
  const double ratio = static_cast<double>(fast_count) / slow_count;  // 5 nominally
  EXPECT_GT(ratio, 2.0) << fast_count << " / " << slow_count;
  EXPECT_LT(ratio, 12.0) << fast_count << " / " << slow_count;

  // The slow client may not take what the fast one holds ...
  try {
    slow.setup_inputs({"input_int_register_3"});
    FAIL() << "no exception";
  } catch (const RtdeError& e) {
    EXPECT_TRUE(contains(e.what(), "IN_USE")) << e.what();
    EXPECT_TRUE(contains(e.what(), "input_int_register_3")) << e.what();
  }
  EXPECT_TRUE(slow.is_connected());
  // ... but what nobody holds, and what the fast one held once it has gone.
  EXPECT_NO_THROW(slow.setup_inputs({"input_int_register_4"}));
  fast.close();
  ASSERT_TRUE(eventually([&] { return server.clients() == 1; }));
  const rtde::Recipe taken = slow.setup_inputs({"input_int_register_3"});
  slow.send_inputs(taken, {rtde::Value(std::int32_t{42})});
  ASSERT_TRUE(eventually([&] { return server.input("input_int_register_3").has_value(); }));
  EXPECT_EQ(std::get<std::int32_t>(*server.input("input_int_register_3")), 42);
}

TEST(RtdeServer, TimeScaleSpeedsThePackagesUp) {
  RtdeServer::Config config;
  config.time_scale = 4.0;
  RtdeServer server(config);
  RtdeClient client;
  client.connect("127.0.0.1", server.port(), kTimeout);
  client.negotiate_protocol();
  client.setup_outputs({"timestamp"}, 25.0);  // 100 packages per real second at 4x
  client.start();
  int n = 0;
  const auto end = Clock::now() + 500ms;
  while (Clock::now() < end) {
    client.receive(kTimeout);
    ++n;
  }
  EXPECT_GT(n, 25);  // 12.5 in real time, 50 nominally
}

// ---- (d) refusals --------------------------------------------------------

TEST(RtdeServer, BadFrequenciesAreRefusedWithATextMessage) {
  RtdeServer server;
  RawClient raw(server.port());
  Bytes version;
  put16(version, 2);
  raw.send('V', version);
  ASSERT_EQ(raw.receive('V').payload, Bytes{1});
  // 1.5e-310 Hz (a denormal, found by fuzz_rtde_server) was taken, and its
  // period overflowed the clock: undefined behaviour, then a server that
  // never answered again on that connection.
  for (const double f : {0.0, -1.0, std::numeric_limits<double>::quiet_NaN(),
                         std::numeric_limits<double>::infinity(), 125.5, 500.0, 1.5e-310, 0.0009}) {
    raw.texts.clear();
    const auto [id, types] = raw.setup_outputs(f, "timestamp,actual_q");
    EXPECT_EQ(id, 0) << f;
    EXPECT_EQ(types, "DOUBLE,VECTOR6D") << f;
    ASSERT_EQ(raw.texts.size(), 1u) << f;
    EXPECT_TRUE(contains(raw.texts[0], "frequency")) << raw.texts[0];
  }
  // Still served: good recipes after the bad ones, the slowest allowed too.
  EXPECT_GE(raw.setup_outputs(0.001, "timestamp").first, 1);
  EXPECT_GE(raw.setup_outputs(125.0, "timestamp").first, 1);

  RtdeClient client;
  client.connect("127.0.0.1", server.port(), kTimeout);
  client.negotiate_protocol();
  try {
    client.setup_outputs({"timestamp"}, 200.0);  // the client allows 500 Hz (e-Series); a CB3 does not
    FAIL() << "no exception";
  } catch (const RtdeError& e) {
    EXPECT_TRUE(contains(e.what(), "refused")) << e.what();
    EXPECT_TRUE(contains(e.what(), "125")) << e.what();
  }
  EXPECT_TRUE(client.is_connected());
}

TEST(RtdeServer, UnknownNamesAreNotFound) {
  RtdeServer server;
  RtdeClient client;
  client.connect("127.0.0.1", server.port(), kTimeout);
  client.negotiate_protocol();
  for (const char* name : {"no_such_variable", "joint_position_deviation_ratio", "speed_slider_mask"}) {
    try {
      client.setup_outputs({"timestamp", name}, 125.0);
      FAIL() << name;
    } catch (const RtdeError& e) {
      EXPECT_TRUE(contains(e.what(), name)) << e.what();
      EXPECT_TRUE(contains(e.what(), "NOT_FOUND")) << e.what();
    }
  }
  try {
    client.setup_inputs({"actual_q"});  // an output, not an input
    FAIL() << "no exception";
  } catch (const RtdeError& e) {
    EXPECT_TRUE(contains(e.what(), "NOT_FOUND")) << e.what();
  }
  EXPECT_TRUE(client.is_connected());
  EXPECT_NO_THROW(client.setup_outputs({"timestamp"}, 125.0));
}

TEST(RtdeServer, InputPackagesOfNoRecipeGetATextMessageAndAreIgnored) {
  RtdeServer server;
  RawClient raw(server.port());
  Bytes version;
  put16(version, 2);
  raw.send('V', version);
  ASSERT_EQ(raw.receive('V').payload, Bytes{1});
  raw.send('U', {7, 0, 0, 0, 1});  // recipe 7: none set up
  const RawMessage text = raw.receive('M');
  EXPECT_TRUE(contains(RawClient::text_of(text), "recipe 7")) << RawClient::text_of(text);
  // The connection is still served.
  raw.send('V', version);
  EXPECT_EQ(raw.receive('V').payload, Bytes{1});
}

// ---- (e) faults ----------------------------------------------------------

TEST(RtdeServer, AStaleStreamMakesReceiveTimeOut) {
  RtdeServer server;
  RtdeClient client;
  client.connect("127.0.0.1", server.port(), kTimeout);
  client.negotiate_protocol();
  client.setup_outputs({"timestamp"}, 125.0);
  client.start();
  client.receive(kTimeout);
  server.set_streaming(false);
  // Packages already on the way are read first.
  EXPECT_THROW(
      {
        for (int i = 0; i < 1000; ++i) client.receive(200ms);
      },
      ConnectionError);
  server.set_streaming(true);
  if (!client.is_connected()) {  // receive closed it only if a package was cut in two
    client.connect("127.0.0.1", server.port(), kTimeout);
    client.negotiate_protocol();
    client.setup_outputs({"timestamp"}, 125.0);
    client.start();
  }
  EXPECT_NO_THROW(client.receive(kTimeout));
}

TEST(RtdeServer, TextMessagesReachEveryClient) {
  RtdeServer server;
  RtdeClient a;
  RtdeClient b;
  for (RtdeClient* c : {&a, &b}) {
    c->connect("127.0.0.1", server.port(), kTimeout);
    c->negotiate_protocol();
    c->setup_outputs({"timestamp"}, 125.0);
    c->start();
  }
  ASSERT_TRUE(eventually([&] { return server.clients() == 2; }));
  server.send_text({"protective stop", "safety", rtde::WarningLevel::kError});
  for (RtdeClient* c : {&a, &b}) {
    ASSERT_TRUE(eventually([&] {
      c->receive(kTimeout);
      return c->last_error().has_value();
    }));
    EXPECT_EQ(c->last_error()->message, "protective stop");
  }
}

TEST(RtdeServer, ClientsOverTheLimitAreClosedAndTheDestructorClosesTheRest) {
  RtdeServer::Config config;
  config.max_clients = 2;
  std::vector<RtdeClient> clients(3);
  auto server = std::make_unique<RtdeServer>(config);
  for (RtdeClient& c : clients) c.connect("127.0.0.1", server->port(), kTimeout);
  ASSERT_TRUE(eventually([&] { return server->clients() == 2; }));
  // The third was closed: its request gets no reply.
  EXPECT_THROW(clients[2].negotiate_protocol(), ConnectionError);
  EXPECT_NO_THROW(clients[0].negotiate_protocol());
  server.reset();  // joins with two clients connected
  EXPECT_THROW(clients[0].negotiate_protocol(), ConnectionError);
}

}  // namespace
}  // namespace binpick::serve
