// The RTDE codec against hand-written bytes, and RtdeClient against the
// loopback fake of the controller's RTDE server.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "binpick/driver/rtde.hpp"
#include "driver/fake_rtde.hpp"

namespace binpick::driver {
namespace {

using namespace std::chrono_literals;
using rtde::Bytes;
using rtde::MessageType;
using rtde::Value;
using rtde::ValueType;

constexpr Milliseconds kTimeout = 2000ms;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The what() of the exception `statement` throws, "" if none.
#define WHAT_OF(exception, statement)      \
  [&]() -> std::string {                   \
    try {                                  \
      statement;                           \
    } catch (const exception& e) {         \
      return e.what();                     \
    }                                      \
    ADD_FAILURE() << "no " #exception;     \
    return "";                             \
  }()

Bytes encoded(const Value& v) {
  rtde::Writer w;
  w.value(v);
  return w.bytes();
}

Value decoded(ValueType type, const Bytes& bytes) {
  rtde::Reader r(bytes);
  Value v = r.value(type);
  EXPECT_EQ(r.remaining(), 0u);
  return v;
}

// ---- the codec ---------------------------------------------------------

TEST(RtdeCodec, AHeaderIsTheWholeSizeThenTheType) {
  EXPECT_EQ(rtde::encode_message(MessageType::kDataPackage, {1, 2, 3, 4, 5}),
            (Bytes{0x00, 0x08, 'U', 1, 2, 3, 4, 5}));
  EXPECT_EQ(rtde::encode_message(MessageType::kStart, {}), (Bytes{0x00, 0x03, 'S'}));
  const Bytes big(300, 0xAA);
  const Bytes message = rtde::encode_message(MessageType::kTextMessage, big);
  EXPECT_EQ(message[0], 0x01);  // 303 = 0x012F
  EXPECT_EQ(message[1], 0x2F);
  EXPECT_EQ(message.size(), 303u);
  EXPECT_NO_THROW(rtde::encode_message(MessageType::kDataPackage, Bytes(rtde::kMaxPayloadSize)));
  EXPECT_THROW(rtde::encode_message(MessageType::kDataPackage, Bytes(rtde::kMaxPayloadSize + 1)),
               std::invalid_argument);
}

TEST(RtdeCodec, EveryValueTypeIsBigEndianAndRoundTrips) {
  const Bytes one_and_a_half = {0x3F, 0xF8, 0, 0, 0, 0, 0, 0};
  const Bytes minus_two = {0xC0, 0x00, 0, 0, 0, 0, 0, 0};
  const Bytes zero8(8, 0);
  auto cat = [](std::initializer_list<Bytes> parts) {
    Bytes out;
    for (const Bytes& p : parts) out.insert(out.end(), p.begin(), p.end());
    return out;
  };
  const struct {
    Value value;
    Bytes bytes;
  } cases[] = {
      {true, {0x01}},
      {false, {0x00}},
      {std::uint8_t{0xAB}, {0xAB}},
      {std::uint32_t{0x01020304}, {0x01, 0x02, 0x03, 0x04}},
      {std::uint64_t{0x0102030405060708}, {1, 2, 3, 4, 5, 6, 7, 8}},
      {std::int32_t{-2}, {0xFF, 0xFF, 0xFF, 0xFE}},
      {std::int32_t{0x12345678}, {0x12, 0x34, 0x56, 0x78}},
      {1.5, one_and_a_half},
      {-2.0, minus_two},
      {std::array<double, 3>{1.5, -2.0, 0.0}, cat({one_and_a_half, minus_two, zero8})},
      {std::array<double, 6>{1.5, -2.0, 0.0, 0.0, 1.5, -2.0},
       cat({one_and_a_half, minus_two, zero8, zero8, one_and_a_half, minus_two})},
      {std::array<std::int32_t, 6>{1, -1, 0, 256, -256, 0x7FFFFFFF},
       {0, 0, 0, 1, 0xFF, 0xFF, 0xFF, 0xFF, 0, 0, 0, 0, 0, 0, 1, 0, 0xFF, 0xFF, 0xFF, 0x00, 0x7F, 0xFF, 0xFF, 0xFF}},
      {std::array<std::uint32_t, 6>{1, 2, 3, 0xFFFFFFFF, 0x100, 0x80000000},
       {0, 0, 0, 1, 0, 0, 0, 2, 0, 0, 0, 3, 0xFF, 0xFF, 0xFF, 0xFF, 0, 0, 1, 0, 0x80, 0, 0, 0}},
  };
  for (const auto& c : cases) {
    const ValueType type = rtde::type_of(c.value);
    SCOPED_TRACE(rtde::type_name(type));
    EXPECT_EQ(encoded(c.value), c.bytes);
    EXPECT_EQ(c.bytes.size(), rtde::size_of(type));
    EXPECT_EQ(decoded(type, c.bytes), c.value);
  }
  // Doubles go through bytes unchanged, whatever their bits.
  for (double d : {0.1, -1e-300, std::numeric_limits<double>::max(), std::numeric_limits<double>::denorm_min()})
    EXPECT_EQ(std::get<double>(decoded(ValueType::kDouble, encoded(d))), d);
  EXPECT_TRUE(std::isnan(std::get<double>(decoded(ValueType::kDouble, encoded(std::nan(""))))));
}

TEST(RtdeCodec, TypeNamesParseBackAndTheControllersMarkersAreNotTypes) {
  for (int i = 0; i <= static_cast<int>(ValueType::kVector6Uint32); ++i) {
    const auto type = static_cast<ValueType>(i);
    EXPECT_EQ(rtde::parse_type(rtde::type_name(type)), type) << rtde::type_name(type);
    EXPECT_EQ(rtde::type_of(rtde::zero_value(type)), type);
  }
  EXPECT_EQ(rtde::parse_type("VECTOR6D"), ValueType::kVector6d);
  EXPECT_EQ(rtde::parse_type("NOT_FOUND"), std::nullopt);
  EXPECT_EQ(rtde::parse_type("IN_USE"), std::nullopt);
  EXPECT_EQ(rtde::parse_type("double"), std::nullopt);
  EXPECT_EQ(rtde::size_of(ValueType::kVector6d), 48u);
}

TEST(RtdeCodec, NamesJoinAndSplit) {
  EXPECT_EQ(rtde::join_names({"timestamp", "actual_q"}), "timestamp,actual_q");
  EXPECT_EQ(rtde::split_names("DOUBLE,VECTOR6D,NOT_FOUND"), (std::vector<std::string>{"DOUBLE", "VECTOR6D", "NOT_FOUND"}));
  EXPECT_EQ(rtde::split_names("INT32"), (std::vector<std::string>{"INT32"}));
  EXPECT_TRUE(rtde::split_names("").empty());
}

rtde::Recipe every_type_recipe() {
  rtde::Recipe recipe;
  recipe.id = 7;
  for (int i = 0; i <= static_cast<int>(ValueType::kVector6Uint32); ++i) {
    recipe.types.push_back(static_cast<ValueType>(i));
    recipe.names.push_back("v" + std::to_string(i));
  }
  return recipe;
}

TEST(RtdeCodec, DataPackagesRoundTripInRecipeOrder) {
  const rtde::Recipe recipe = every_type_recipe();
  const std::vector<Value> values = {true,
                                     std::uint8_t{200},
                                     std::uint32_t{4000000000u},
                                     std::uint64_t{0xFEDCBA9876543210},
                                     std::int32_t{-123456},
                                     0.1,
                                     std::array<double, 3>{0.1, 0.2, 0.3},
                                     std::array<double, 6>{-0.1, 1.0, 2.0, 3.0, 4.0, 5.5},
                                     std::array<std::int32_t, 6>{-1, -2, -3, 4, 5, 6},
                                     std::array<std::uint32_t, 6>{6, 5, 4, 3, 2, 1}};
  const Bytes payload = rtde::encode_data(recipe, values);
  ASSERT_EQ(payload.size(), recipe.payload_size());
  EXPECT_EQ(payload.size(), 1u + 1 + 1 + 4 + 8 + 4 + 8 + 24 + 48 + 24 + 24);
  EXPECT_EQ(payload[0], 7);
  EXPECT_EQ(payload[1], 1);    // the bool
  EXPECT_EQ(payload[2], 200);  // the uint8
  EXPECT_EQ(rtde::decode_data(recipe, payload), values);
}

TEST(RtdeCodec, AMisSizedPackageIsAnErrorSayingExpectedAndGot) {
  const rtde::Recipe recipe = every_type_recipe();
  std::vector<Value> values;
  for (ValueType t : recipe.types) values.push_back(rtde::zero_value(t));
  Bytes payload = rtde::encode_data(recipe, values);
  const std::size_t size = payload.size();
  payload.pop_back();
  std::string what = WHAT_OF(RtdeError, rtde::decode_data(recipe, payload));
  EXPECT_TRUE(contains(what, "expected " + std::to_string(size) + " bytes, got " + std::to_string(size - 1))) << what;
  payload.push_back(0);
  payload.push_back(0);
  what = WHAT_OF(RtdeError, rtde::decode_data(recipe, payload));
  EXPECT_TRUE(contains(what, "got " + std::to_string(size + 1))) << what;
  payload.pop_back();
  payload[0] = 8;  // another recipe's id
  what = WHAT_OF(RtdeError, rtde::decode_data(recipe, payload));
  EXPECT_TRUE(contains(what, "recipe 8")) << what;
  // Values that do not match the recipe are the caller's mistake.
  values[5] = std::int32_t{1};
  what = WHAT_OF(std::invalid_argument, rtde::encode_data(recipe, values));
  EXPECT_TRUE(contains(what, "'v5' is a DOUBLE, got a INT32")) << what;
  values.pop_back();
  EXPECT_THROW(rtde::encode_data(recipe, values), std::invalid_argument);
}

// Found by fuzz_rtde (tests/fuzz/regressions/rtde/bool_of_4): a BOOL byte of 4
// was taken for true, so the package did not encode back to its bytes.
TEST(RtdeCodec, ABoolOtherThanZeroOrOneIsACorruptPackage) {
  rtde::Recipe recipe;
  recipe.id = 1;
  recipe.names = {"a", "b"};
  recipe.types = {ValueType::kBool, ValueType::kUint8};
  EXPECT_EQ(rtde::decode_data(recipe, Bytes{1, 1, 0x40}), (std::vector<Value>{true, std::uint8_t{0x40}}));
  const std::string what = WHAT_OF(RtdeError, rtde::decode_data(recipe, Bytes{1, 4, 0x40}));
  EXPECT_TRUE(contains(what, "a BOOL of 4 at byte 1, not 0 or 1")) << what;
}

TEST(RtdeCodec, SplittingABufferLeavesAPartialMessage) {
  Bytes buffer = rtde::encode_message(MessageType::kStart, {1});
  const Bytes second = rtde::encode_message(MessageType::kTextMessage, {1, 'a', 1, 'b', 3});
  buffer.insert(buffer.end(), second.begin(), second.end());
  buffer.insert(buffer.end(), {0x00, 0x05, 'U', 9});  // 4 of its 5 bytes
  const std::vector<rtde::Message> messages = rtde::split_messages(buffer);
  ASSERT_EQ(messages.size(), 2u);
  EXPECT_EQ(messages[0].type, MessageType::kStart);
  EXPECT_EQ(messages[0].payload, Bytes{1});
  EXPECT_EQ(messages[1].type, MessageType::kTextMessage);
  EXPECT_EQ(rtde::decode_text_message(messages[1].payload).source, "b");
  EXPECT_EQ(buffer, (Bytes{0x00, 0x05, 'U', 9}));
  buffer.push_back(10);
  const std::vector<rtde::Message> last = rtde::split_messages(buffer);
  ASSERT_EQ(last.size(), 1u);
  EXPECT_EQ(last[0].payload, (Bytes{9, 10}));
  EXPECT_TRUE(buffer.empty());
  Bytes bad = {0x00, 0x02, 'U'};
  const std::string what = WHAT_OF(RtdeError, rtde::split_messages(bad));
  EXPECT_TRUE(contains(what, "says 2 bytes")) << what;
}

TEST(RtdeCodec, TextMessagesRoundTrip) {
  const rtde::TextMessage text{"hi", "me", rtde::WarningLevel::kWarning};
  const Bytes payload = rtde::encode_text_message(text);
  EXPECT_EQ(payload, (Bytes{2, 'h', 'i', 2, 'm', 'e', 2}));
  const rtde::TextMessage back = rtde::decode_text_message(payload);
  EXPECT_EQ(back.message, "hi");
  EXPECT_EQ(back.source, "me");
  EXPECT_EQ(back.level, rtde::WarningLevel::kWarning);
  EXPECT_FALSE(back.is_error());
  EXPECT_THROW(rtde::decode_text_message({5, 'h', 'i'}), RtdeError);          // shorter than it says
  EXPECT_THROW(rtde::decode_text_message({0, 0, 7}), RtdeError);              // no such level
  EXPECT_THROW(rtde::decode_text_message({0, 0, 1, 0}), RtdeError);           // a byte too many
  EXPECT_THROW(rtde::encode_text_message({std::string(256, 'x'), "", {}}), std::invalid_argument);
}

TEST(RtdeCodec, ModesHaveReadableNames) {
  EXPECT_EQ(rtde::robot_mode_name(-1), "NO_CONTROLLER");
  EXPECT_EQ(rtde::robot_mode_name(7), "RUNNING");
  EXPECT_EQ(rtde::robot_mode_name(8), "UPDATING_FIRMWARE");
  EXPECT_EQ(rtde::robot_mode_name(9), "UNKNOWN (9)");
  EXPECT_EQ(rtde::safety_mode_name(1), "NORMAL");
  EXPECT_EQ(rtde::safety_mode_name(3), "PROTECTIVE_STOP");
  EXPECT_EQ(rtde::safety_mode_name(9), "FAULT");
  EXPECT_EQ(rtde::safety_mode_name(0), "UNKNOWN (0)");
  EXPECT_EQ(rtde::runtime_state_name(2), "PLAYING");
  EXPECT_EQ(rtde::runtime_state_name(5), "RESUMING");
  EXPECT_EQ(rtde::runtime_state_name(6), "UNKNOWN (6)");
}

TEST(RtdeCodec, RobotStateNamesWhatThePackageLacks) {
  rtde::DataPackage package;
  package.values["timestamp"] = 1.0;
  std::string what = WHAT_OF(std::out_of_range, rtde::robot_state(package));
  EXPECT_TRUE(contains(what, "'actual_q'")) << what;
  package.values["timestamp"] = std::int32_t{1};
  what = WHAT_OF(std::invalid_argument, rtde::robot_state(package));
  EXPECT_TRUE(contains(what, "'timestamp' is a INT32")) << what;
}

// ---- the client against the fake ----------------------------------------

rtde::RobotState some_state(double t) {
  rtde::RobotState s;
  s.timestamp_s = t;
  s.q_rad = {0.1, -1.5707963267948966, 1.2, -0.3, 1e-9, 3.141592653589793};
  s.qd_rad_s = {0.01, 0.02, -0.03, 0.0, 0.0, -1e-300};
  s.tcp_pose = {0.45, -0.1, 0.3, 3.1, 0.05, -0.02};
  s.tcp_force = {1.25, -0.5, 20.0, 0.1, 0.2, 0.3};
  s.robot_mode = 7;
  s.safety_mode = 1;
  s.runtime_state = 2;
  s.speed_scaling = 0.7;
  return s;
}

void expect_same(const rtde::RobotState& got, const rtde::RobotState& want) {
  EXPECT_EQ(got.timestamp_s, want.timestamp_s);
  EXPECT_EQ(got.q_rad, want.q_rad);
  EXPECT_EQ(got.qd_rad_s, want.qd_rad_s);
  EXPECT_EQ(got.tcp_pose, want.tcp_pose);
  EXPECT_EQ(got.tcp_force, want.tcp_force);
  EXPECT_EQ(got.robot_mode, want.robot_mode);
  EXPECT_EQ(got.safety_mode, want.safety_mode);
  EXPECT_EQ(got.runtime_state, want.runtime_state);
  EXPECT_EQ(got.speed_scaling, want.speed_scaling);
}

// Connected, version 2, the state outputs at 500 Hz, started; the recipe.
rtde::Recipe stream_state(RtdeClient& client, const FakeRtdeServer& fake) {
  client.connect("127.0.0.1", fake.port(), kTimeout);
  client.negotiate_protocol();
  rtde::Recipe recipe = client.setup_outputs(rtde::kStateOutputs, 500.0);
  client.start();
  return recipe;
}

TEST(Rtde, TheHandshakeThenTheStateTheFakeWasTold) {
  FakeRtdeServer fake;
  fake.set_controller_version({5, 12, 4, 1101534});
  const rtde::RobotState first = some_state(12.5);
  fake.set_state(first);

  RtdeClient client;
  client.connect("127.0.0.1", fake.port(), kTimeout);
  EXPECT_TRUE(client.is_connected());
  EXPECT_EQ(client.endpoint(), "127.0.0.1:" + std::to_string(fake.port()));
  client.negotiate_protocol(2);
  const rtde::ControllerVersion version = client.controller_version();
  EXPECT_EQ(version.major, 5u);
  EXPECT_EQ(version.minor, 12u);
  EXPECT_EQ(version.bugfix, 4u);
  EXPECT_EQ(version.build, 1101534u);

  const rtde::Recipe& recipe = client.setup_outputs(rtde::kStateOutputs, 500.0);
  EXPECT_NE(recipe.id, 0);
  EXPECT_EQ(recipe.names, rtde::kStateOutputs);
  EXPECT_EQ(recipe.types, (std::vector<ValueType>{ValueType::kDouble, ValueType::kVector6d, ValueType::kVector6d,
                                                  ValueType::kVector6d, ValueType::kVector6d, ValueType::kInt32,
                                                  ValueType::kInt32, ValueType::kUint32, ValueType::kDouble}));
  client.start();
  for (int i = 0; i < 3; ++i) {
    const rtde::DataPackage package = client.receive(kTimeout);
    EXPECT_EQ(package.recipe_id, recipe.id);
    expect_same(rtde::robot_state(package), first);
    EXPECT_EQ(package.get<std::int32_t>("robot_mode"), 7);
  }

  // A new state shows in a later package.
  const rtde::RobotState second = some_state(12.75);
  fake.set_state(second);
  rtde::RobotState got;
  for (int i = 0; i < 1000 && got.timestamp_s != second.timestamp_s; ++i) got = rtde::robot_state(client.receive(kTimeout));
  expect_same(got, second);
  EXPECT_EQ(rtde::robot_mode_name(got.robot_mode), "RUNNING");

  client.pause();
  EXPECT_TRUE(client.is_connected());
  EXPECT_TRUE(fake.errors().empty()) << fake.errors().front();
}

TEST(Rtde, AfterPauseNoPackageComesAndTheClientStaysConnected) {
  FakeRtdeServer fake;
  RtdeClient client;
  stream_state(client, fake);
  client.receive(kTimeout);
  client.pause();  // packages sent before the reply are dropped
  const std::string what = WHAT_OF(ConnectionError, client.receive(50ms));
  EXPECT_TRUE(contains(what, "no data package within 50 ms")) << what;
  EXPECT_TRUE(client.is_connected());
  client.start();
  EXPECT_EQ(client.receive(kTimeout).get<double>("timestamp"), 0.0);
}

TEST(Rtde, AnUnknownOutputIsNotFoundNamingIt) {
  FakeRtdeServer fake;
  RtdeClient client;
  client.connect("127.0.0.1", fake.port(), kTimeout);
  client.negotiate_protocol();
  const std::string what = WHAT_OF(RtdeError, client.setup_outputs({"timestamp", "actual_qq"}, 125.0));
  EXPECT_TRUE(contains(what, "'actual_qq'")) << what;
  EXPECT_TRUE(contains(what, "NOT_FOUND")) << what;
  EXPECT_TRUE(contains(what, client.endpoint())) << what;
  EXPECT_TRUE(client.is_connected());
  EXPECT_NO_THROW(client.setup_outputs({"timestamp"}, 125.0));
}

TEST(Rtde, AnInputRegisterHeldByAnotherClientIsInUseNamingIt) {
  FakeRtdeServer fake;
  fake.mark_in_use("input_double_register_3");
  RtdeClient client;
  client.connect("127.0.0.1", fake.port(), kTimeout);
  client.negotiate_protocol();
  std::string what = WHAT_OF(RtdeError, client.setup_inputs({"input_double_register_2", "input_double_register_3"}));
  EXPECT_TRUE(contains(what, "'input_double_register_3'")) << what;
  EXPECT_TRUE(contains(what, "IN_USE")) << what;
  what = WHAT_OF(RtdeError, client.setup_inputs({"input_double_register_24"}));
  EXPECT_TRUE(contains(what, "'input_double_register_24'")) << what;
  EXPECT_TRUE(contains(what, "NOT_FOUND")) << what;
  EXPECT_NO_THROW(client.setup_inputs({"input_double_register_2"}));
}

TEST(Rtde, ARefusedProtocolVersionIsAnError) {
  FakeRtdeServer fake;
  RtdeClient client;
  client.connect("127.0.0.1", fake.port(), kTimeout);
  std::string what = WHAT_OF(RtdeError, client.negotiate_protocol(3));  // the fake speaks 2
  EXPECT_TRUE(contains(what, "refused RTDE protocol version 3")) << what;
  fake.refuse_protocol();
  what = WHAT_OF(RtdeError, client.negotiate_protocol());
  EXPECT_TRUE(contains(what, "refused RTDE protocol version 2")) << what;
  EXPECT_TRUE(contains(what, client.endpoint())) << what;
}

TEST(Rtde, TextMessagesBetweenPackagesAreKept) {
  FakeRtdeServer fake;
  fake.set_state(some_state(3.0));
  fake.send_text_before_next_package({"Protective stop: collision", "Controller", rtde::WarningLevel::kError});
  RtdeClient client;
  stream_state(client, fake);
  EXPECT_EQ(client.receive(kTimeout).get<double>("timestamp"), 3.0);
  ASSERT_EQ(client.text_messages().size(), 1u);
  EXPECT_EQ(client.text_messages().back().message, "Protective stop: collision");
  EXPECT_EQ(client.text_messages().back().source, "Controller");
  ASSERT_TRUE(client.last_error().has_value());
  EXPECT_EQ(client.last_error()->level, rtde::WarningLevel::kError);
  fake.send_text_before_next_package({"just saying", "RTDE", rtde::WarningLevel::kInfo});
  for (int i = 0; i < 1000 && client.text_messages().size() < 2; ++i) client.receive(kTimeout);
  ASSERT_EQ(client.text_messages().size(), 2u);
  EXPECT_EQ(client.text_messages().back().message, "just saying");
  EXPECT_EQ(client.last_error()->message, "Protective stop: collision");  // still the last error
}

TEST(Rtde, ADisconnectMidStreamIsAConnectionErrorNamingTheEndpointAndAReconnectWorks) {
  FakeRtdeServer fake;
  fake.close_after_packages(3);
  RtdeClient client;
  stream_state(client, fake);
  for (int i = 0; i < 3; ++i) client.receive(kTimeout);
  const std::string what = WHAT_OF(ConnectionError, client.receive(kTimeout));
  EXPECT_TRUE(contains(what, "127.0.0.1:" + std::to_string(fake.port()))) << what;
  EXPECT_TRUE(contains(what, "closed")) << what;
  EXPECT_FALSE(client.is_connected());
  EXPECT_THROW(client.receive(kTimeout), ConnectionError);  // not connected

  stream_state(client, fake);  // the recipes are set up again
  EXPECT_NO_THROW(client.receive(kTimeout));
  EXPECT_EQ(fake.connections(), 2);
}

TEST(Rtde, ATruncatedPackageIsAnError) {
  FakeRtdeServer fake;
  RtdeClient client;
  const std::size_t size = stream_state(client, fake).payload_size();
  client.receive(kTimeout);
  fake.truncate_next_package();
  std::string what;
  for (int i = 0; i < 1000 && what.empty(); ++i) {
    try {
      client.receive(kTimeout);
    } catch (const RtdeError& e) {
      what = e.what();
    }
  }
  EXPECT_TRUE(contains(what, "expected " + std::to_string(size) + " bytes, got " + std::to_string(size - 1))) << what;
  EXPECT_TRUE(contains(what, client.endpoint())) << what;
  EXPECT_FALSE(client.is_connected());
}

TEST(Rtde, InputRegistersArriveAtTheFake) {
  FakeRtdeServer fake;
  RtdeClient client;
  client.connect("127.0.0.1", fake.port(), kTimeout);
  client.negotiate_protocol();
  const rtde::Recipe slider = client.setup_inputs({"speed_slider_mask", "speed_slider_fraction"});
  EXPECT_EQ(slider.types, (std::vector<ValueType>{ValueType::kUint32, ValueType::kDouble}));
  const rtde::Recipe registers =
      client.setup_inputs({"input_double_register_0", "input_int_register_23", "input_bit_registers0_to_31"});
  EXPECT_NE(slider.id, registers.id);
  client.start();
  client.send_inputs(slider, {std::uint32_t{1}, 0.35});
  client.send_inputs(registers, {-0.123, std::int32_t{-42}, std::uint32_t{0x80000001}});
  ASSERT_TRUE(fake.wait_for_inputs(2, kTimeout));
  const auto inputs = fake.received_inputs();
  ASSERT_EQ(inputs.size(), 2u);
  EXPECT_EQ(inputs[0].at("speed_slider_mask"), Value(std::uint32_t{1}));
  EXPECT_EQ(inputs[0].at("speed_slider_fraction"), Value(0.35));
  EXPECT_EQ(inputs[1].at("input_double_register_0"), Value(-0.123));
  EXPECT_EQ(inputs[1].at("input_int_register_23"), Value(std::int32_t{-42}));
  EXPECT_EQ(inputs[1].at("input_bit_registers0_to_31"), Value(std::uint32_t{0x80000001}));
  EXPECT_TRUE(fake.errors().empty()) << fake.errors().front();

  // Values of the wrong type, or a recipe of no input setup, are refused here.
  EXPECT_THROW(client.send_inputs(slider, {std::int32_t{1}, 0.35}), std::invalid_argument);
  rtde::Recipe made_up = slider;
  made_up.id = 99;
  EXPECT_THROW(client.send_inputs(made_up, {std::uint32_t{1}, 0.35}), std::invalid_argument);
}

TEST(Rtde, BadSetupArgumentsAreRefusedBeforeAnythingIsSent) {
  RtdeClient client;  // not connected: the checks come first
  for (double hz : {0.0, -1.0, 500.5, std::nan("")}) {
    const std::string what = WHAT_OF(std::invalid_argument, client.setup_outputs(rtde::kStateOutputs, hz));
    EXPECT_TRUE(contains(what, "(0, 500]")) << what;
  }
  EXPECT_THROW(client.setup_outputs({}, 125.0), std::invalid_argument);
  EXPECT_THROW(client.setup_outputs({"timestamp,actual_q"}, 125.0), std::invalid_argument);
  EXPECT_THROW(client.setup_inputs({""}), std::invalid_argument);
  EXPECT_THROW(client.negotiate_protocol(), RtdeError);  // not connected
}

}  // namespace
}  // namespace binpick::driver
