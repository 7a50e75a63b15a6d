// URScript text generation, and the sender against the loopback fake of the
// secondary interface.
#include <gtest/gtest.h>

#include <clocale>
#include <cmath>
#include <cstdio>
#include <locale>
#include <sstream>
#include <string>
#include <thread>

#include "binpick/driver/urscript.hpp"
#include "driver/fake_ur.hpp"

namespace binpick::driver {
namespace {

using namespace std::chrono_literals;
namespace us = urscript;

bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The message of the std::invalid_argument `call` throws ("" if none).
template <typename Call>
std::string rejection(Call call) {
  try {
    call();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

const us::Joints kHome = {0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0};
const us::Pose kAbove = {0.4, -0.1, 0.3, 0.0, 3.14159265, 0.0};

TEST(UrScript, MovejText) {
  EXPECT_EQ(us::movej(kHome),
            "movej([0.000000, -1.570800, 1.570800, -1.570800, -1.570800, 0.000000], a=1.400000, v=1.050000)");
  EXPECT_EQ(us::movej(kHome, 0.5, 0.25),
            "movej([0.000000, -1.570800, 1.570800, -1.570800, -1.570800, 0.000000], a=0.500000, v=0.250000)");
}

TEST(UrScript, MovelAndStopText) {
  EXPECT_EQ(us::movel(kAbove),
            "movel(p[0.400000, -0.100000, 0.300000, 0.000000, 3.141593, 0.000000], a=1.200000, v=0.250000)");
  EXPECT_EQ(us::stopj(2.0), "stopj(2.000000)");
  EXPECT_EQ(us::stopl(1.5), "stopl(1.500000)");
}

TEST(UrScript, ProgramText) {
  EXPECT_EQ(us::program("pick", {us::movej(kHome), us::movel(kAbove), "stopl(1.000000)"}),
            "def pick():\n"
            "  movej([0.000000, -1.570800, 1.570800, -1.570800, -1.570800, 0.000000], a=1.400000, v=1.050000)\n"
            "  movel(p[0.400000, -0.100000, 0.300000, 0.000000, 3.141593, 0.000000], a=1.200000, v=0.250000)\n"
            "  stopl(1.000000)\n"
            "end\n");
  EXPECT_EQ(us::program("_p2", {}), "def _p2():\nend\n");
  for (const char* bad : {"", "2pick", "pick me", "pick()", "pïck"})
    EXPECT_TRUE(contains(rejection([&] { us::program(bad, {}); }), "identifier")) << bad;
  EXPECT_TRUE(contains(rejection([] { us::program("p", {"movej(...)\nend"}); }), "line 0"));
}

TEST(UrScript, NumbersAreFixedWithSixDecimals) {
  EXPECT_EQ(us::number(0.25, "x"), "0.250000");
  EXPECT_EQ(us::number(-1.23456789, "x"), "-1.234568");
  EXPECT_EQ(us::number(1234.5, "x"), "1234.500000");
  EXPECT_EQ(us::number(1e-9, "x"), "0.000000");
  EXPECT_EQ(us::number(-1e-9, "x"), "0.000000");  // no "-0.000000"
  EXPECT_EQ(us::number(-0.0, "x"), "0.000000");
  EXPECT_EQ(us::number(1e20, "x"), "100000000000000000000.000000");
}

TEST(UrScript, NonFiniteAndNonPositiveValuesAreRejectedNamingTheArgument) {
  us::Joints q = kHome;
  q[3] = std::nan("");
  EXPECT_TRUE(contains(rejection([&] { us::movej(q); }), "movej: q[3]"));
  us::Pose pose = kAbove;
  pose[2] = HUGE_VAL;
  EXPECT_TRUE(contains(rejection([&] { us::movel(pose); }), "movel: pose[2]"));
  EXPECT_TRUE(contains(rejection([] { us::movel(kAbove, 1.2, std::nan("")); }), "speed_m_s"));
  EXPECT_TRUE(contains(rejection([] { us::movej(kHome, 0.0, 1.0); }), "accel_rad_s2"));
  EXPECT_TRUE(contains(rejection([] { us::movej(kHome, 1.0, -HUGE_VAL); }), "speed_rad_s"));
  EXPECT_TRUE(contains(rejection([] { us::stopl(-1.0); }), "stopl: accel_m_s2"));
  EXPECT_TRUE(contains(rejection([] { us::number(std::nan(""), "the thing"); }), "the thing must be finite, got nan"));
}

us::GuardedDescent a_descent() {
  us::GuardedDescent g;
  g.target_m = {0.45, -0.05, 0.12};
  g.speed_m_s = 0.03;
  g.force_limit_n = 20.0;
  g.timeout_s = 5.0;
  g.status_register = 2;
  g.force_register = 3;
  return g;
}

TEST(UrScript, GuardedDescentText) {
  EXPECT_EQ(us::guarded_descent(a_descent(), "descend"),
            "def descend():\n"
            "  write_output_integer_register(2, 1)\n"
            "  target = p[0.450000, -0.050000, 0.120000, 0, 0, 0]\n"
            "  f0 = get_tcp_force()\n"
            "  contact_force = 0.0\n"
            "  steps = 0\n"
            "  outcome = 0\n"
            "  while outcome == 0:\n"
            "    tcp = get_actual_tcp_pose()\n"
            "    d = point_dist(tcp, target)\n"
            "    f = get_tcp_force()\n"
            "    contact_force = norm([f[0] - f0[0], f[1] - f0[1], f[2] - f0[2]])\n"
            "    if contact_force > 20.000000:\n"
            "      outcome = 2\n"
            "    elif d < 0.000500:\n"
            "      outcome = 3\n"
            "    elif steps >= 625:\n"  // 5 s of 8 ms cycles
            "      outcome = 4\n"
            "    else:\n"
            "      v = 0.030000\n"
            "      if d < 0.003000:\n"  // the last 0.1 s of travel: slow down
            "        v = d / 0.100000\n"
            "      end\n"
            "      speedl([(target[0] - tcp[0]) / d * v, (target[1] - tcp[1]) / d * v, (target[2] - tcp[2]) / d * v, "
            "0, 0, 0], 0.500000, 0.008000)\n"
            "      steps = steps + 1\n"
            "    end\n"
            "  end\n"
            "  stopl(0.500000)\n"
            "  write_output_float_register(3, contact_force)\n"
            "  write_output_integer_register(2, outcome)\n"
            "end\n");
  EXPECT_EQ(int(us::GuardedOutcome::kContact), 2);
  EXPECT_EQ(int(us::GuardedOutcome::kArrived), 3);
  EXPECT_EQ(int(us::GuardedOutcome::kTimedOut), 4);
}

TEST(UrScript, GuardedDescentIsValidated) {
  EXPECT_NO_THROW(us::GuardedDescent().validate());
  const auto rejected = [](void (*change)(us::GuardedDescent&)) {
    us::GuardedDescent g = a_descent();
    change(g);
    return rejection([&] { us::guarded_descent(g); });
  };
  EXPECT_TRUE(contains(rejected([](us::GuardedDescent& g) { g.target_m[1] = std::nan(""); }), "target_m[1]"));
  EXPECT_TRUE(contains(rejected([](us::GuardedDescent& g) { g.speed_m_s = 0.3; }), "speed_m_s must be in (0, 0.25]"));
  EXPECT_TRUE(contains(rejected([](us::GuardedDescent& g) { g.speed_m_s = 0.0; }), "speed_m_s"));
  EXPECT_TRUE(contains(rejected([](us::GuardedDescent& g) { g.accel_m_s2 = std::nan(""); }), "accel_m_s2"));
  EXPECT_TRUE(contains(rejected([](us::GuardedDescent& g) { g.force_limit_n = 0.0; }), "force_limit_n"));
  EXPECT_TRUE(contains(rejected([](us::GuardedDescent& g) { g.tolerance_m = 0.02; }), "tolerance_m"));
  EXPECT_TRUE(contains(rejected([](us::GuardedDescent& g) { g.timeout_s = HUGE_VAL; }), "timeout_s"));
  EXPECT_TRUE(contains(rejected([](us::GuardedDescent& g) { g.status_register = 24; }), "status_register"));
  EXPECT_TRUE(contains(rejected([](us::GuardedDescent& g) { g.force_register = -1; }), "force_register"));
}

// Puts the global C++ locale (and the C one, when named) back on scope exit.
class LocaleGuard {
 public:
  LocaleGuard() : cpp_(std::locale()), c_(std::setlocale(LC_ALL, nullptr)) {}
  ~LocaleGuard() {
    std::locale::global(cpp_);
    std::setlocale(LC_ALL, c_.c_str());
  }
 private:
  std::locale cpp_;
  std::string c_;
};

struct DecimalComma : std::numpunct<char> {
  char do_decimal_point() const override { return ','; }
};

std::string some_script() {
  return us::program("p", {us::movej(kHome, 0.5, 0.25), us::movel(kAbove)}) + us::guarded_descent(a_descent());
}

TEST(UrScript, TextDoesNotFollowAGlobalLocaleWithADecimalComma) {
  const std::string expected = some_script();
  LocaleGuard guard;
  std::locale::global(std::locale(std::locale::classic(), new DecimalComma));
  std::ostringstream probe;
  probe << 0.5;
  ASSERT_EQ(probe.str(), "0,5");  // the locale is in force for streams
  EXPECT_EQ(some_script(), expected);
}

TEST(UrScript, TextDoesNotFollowAnInstalledCommaLocale) {
  const std::string expected = some_script();
  LocaleGuard guard;
  const char* found = nullptr;
  for (const char* name : {"de_DE.UTF-8", "de_DE.utf8", "fr_FR.UTF-8", "fr_FR.utf8", "nl_NL.UTF-8", "ru_RU.UTF-8"}) {
    if (std::setlocale(LC_ALL, name) != nullptr) {
      found = name;
      break;
    }
  }
  if (found == nullptr) GTEST_SKIP() << "no locale with a decimal comma is installed (de_DE, fr_FR, nl_NL, ru_RU)";
  std::locale::global(std::locale(found));
  char printed[16];
  std::snprintf(printed, sizeof printed, "%.1f", 0.5);
  ASSERT_EQ(std::string(printed), "0,5") << found;
  EXPECT_EQ(some_script(), expected) << found;
}

// Waits (bounded) until `fake` has sent at least `count` state packets.
void wait_for_packets(const testing::FakeSecondary& fake, std::uint64_t count) {
  for (int i = 0; i < 200 && fake.packets_sent() < count; ++i) std::this_thread::sleep_for(5ms);
  ASSERT_GE(fake.packets_sent(), count);
}

TEST(UrScript, ScriptSenderDeliversTheExactText) {
  testing::FakeSecondary fake;
  us::ScriptSender sender = us::ScriptSender::connect("127.0.0.1", fake.port(), 1000ms);
  wait_for_packets(fake, 3);  // state packets are waiting in the socket
  const std::string first = us::program("first", {us::movej(kHome)});
  const std::string second = us::guarded_descent(a_descent());
  sender.send(first);
  sender.send(second);
  EXPECT_EQ(fake.wait_for_text(first.size() + second.size(), 2000ms), first + second);
  EXPECT_GT(sender.discarded_bytes(), 0u);  // it drained them
  sender.close();
  EXPECT_FALSE(sender.is_open());
}

TEST(UrScript, ScriptSenderRejectsAMalformedStateStream) {
  testing::FakeSecondary fake;
  us::ScriptSender sender = us::ScriptSender::connect("127.0.0.1", fake.port(), 1000ms);
  wait_for_packets(fake, 1);
  fake.send_malformed_packet();
  wait_for_packets(fake, fake.packets_sent() + 2);
  try {
    sender.send(us::program("p", {}));
    FAIL() << "no error";
  } catch (const ConnectionError& e) {
    EXPECT_TRUE(contains(e.what(), "malformed")) << e.what();
  }
  EXPECT_FALSE(sender.is_open());
}

TEST(UrScript, ScriptSenderChecksItsInputAndItsPeer) {
  std::uint16_t port = 0;
  {
    TcpListener listener;
    port = listener.port();
  }
  EXPECT_THROW(us::ScriptSender::connect("127.0.0.1", port, 300ms), ConnectionError);
  testing::FakeSecondary fake;
  us::ScriptSender sender = us::ScriptSender::connect("127.0.0.1", fake.port(), 1000ms);
  EXPECT_THROW(sender.send("movej([0,0,0,0,0,0])"), std::invalid_argument);  // no "\n"
  EXPECT_THROW(sender.send(""), std::invalid_argument);
  EXPECT_EQ(fake.wait_for_text(1, 20ms), "");
}

}  // namespace
}  // namespace binpick::driver

namespace binpick::driver::urscript {
namespace {

TEST(UrScript, ParseReadsBackEveryMotionTheGeneratorsWrite) {
  const Joints q{3.14159, -1.5708, 1.5708, -1.5708, -1.5708, 0.25};
  Script s = parse_script(program("binpick_move", {movej(q, 1.4, 1.05)}));
  EXPECT_EQ(s.kind, Script::Kind::kMoveJ);
  EXPECT_EQ(s.name, "binpick_move");
  for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(s.q[i], q[i], 1e-6);
  EXPECT_DOUBLE_EQ(s.accel, 1.4);
  EXPECT_DOUBLE_EQ(s.speed, 1.05);

  const Pose p{0.4, -0.1, 0.3, 0.0, 3.14159, 0.0};
  s = parse_script(movel(p, 1.2, 0.25) + "\n");
  EXPECT_EQ(s.kind, Script::Kind::kMoveL);
  EXPECT_EQ(s.name, "");
  for (std::size_t i = 0; i < 6; ++i) EXPECT_NEAR(s.pose[i], p[i], 1e-6);
  EXPECT_EQ(parse_script(stopj(2.0) + "\n").kind, Script::Kind::kStopJ);
  EXPECT_DOUBLE_EQ(parse_script(program("s", {stopl(3.0)})).accel, 3.0);

  GuardedDescent g;
  g.target_m = {0.45, -0.05, 0.032};
  g.speed_m_s = 0.1;
  g.accel_m_s2 = 0.5;
  g.force_limit_n = 60;
  g.tolerance_m = 0.0005;
  g.timeout_s = 30;
  g.status_register = 3;
  g.force_register = 7;
  s = parse_script(guarded_descent(g));
  ASSERT_EQ(s.kind, Script::Kind::kGuardedDescent);
  EXPECT_EQ(s.name, "binpick_guarded_descent");
  for (std::size_t i = 0; i < 3; ++i) EXPECT_NEAR(s.descent.target_m[i], g.target_m[i], 1e-6);
  EXPECT_DOUBLE_EQ(s.descent.speed_m_s, 0.1);
  EXPECT_DOUBLE_EQ(s.descent.accel_m_s2, 0.5);
  EXPECT_DOUBLE_EQ(s.descent.force_limit_n, 60);
  EXPECT_DOUBLE_EQ(s.descent.tolerance_m, 0.0005);
  EXPECT_NEAR(s.descent.timeout_s, 30, 0.008);
  EXPECT_EQ(s.descent.status_register, 3);
  EXPECT_EQ(s.descent.force_register, 7);
}

TEST(UrScript, ParseRefusesWhatItDoesNotKnowSayingWhat) {
  auto message = [](const std::string& text) {
    try {
      parse_script(text);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message("").find("empty"), std::string::npos);
  EXPECT_NE(message("set_digital_out(1, True)\n").find("not understood: 'set_digital_out(1, True)'"), std::string::npos);
  EXPECT_NE(message("def p():\n  movej([0, 0, 0, 0, 0, 0], a=1, v=1)\n").find("does not end"), std::string::npos);
  EXPECT_NE(message("movej(p[0, 0, 0, 0, 0, 0], a=1, v=1)\n").find("not understood"), std::string::npos);
  EXPECT_NE(message("movej([0, 0, 0, 0, 0], a=1, v=1)\n").find("not understood"), std::string::npos);
  EXPECT_NE(message("movej([0, 0, 0, 0, 0, 0], a=0, v=1)\n").find("not understood"), std::string::npos);
  GuardedDescent g;
  std::string text = guarded_descent(g);
  text.replace(text.find("stopl("), 5, "stopj");
  EXPECT_NE(message(text).find("the stop of a guarded descent is missing"), std::string::npos) << message(text);
  // Found by fuzzing (tests/fuzz/regressions/urscript/): numbers that do not
  // fit were std::out_of_range from std::stod and std::stoi, which the
  // virtual cell, catching std::invalid_argument, did not catch.
  EXPECT_NE(message("stopj(1e999)\n").find("number out of range: 1e999"), std::string::npos) << message("stopj(1e999)\n");
  EXPECT_NE(message("movej([0, 0, 0, 0, 0, 1e400], a=1, v=1)\n").find("out of range"), std::string::npos);
  text = guarded_descent(g);
  text.replace(text.find("write_output_integer_register(") + 30, 1, "99999999999");
  EXPECT_NE(message(text).find("number out of range: 99999999999"), std::string::npos) << message(text);
}

}  // namespace
}  // namespace binpick::driver::urscript
