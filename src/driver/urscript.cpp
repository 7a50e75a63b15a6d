#include "binpick/driver/urscript.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <regex>
#include <stdexcept>
#include <system_error>

namespace binpick::driver::urscript {
namespace {

constexpr double kCycle_s = 0.008;    // a CB3 control cycle (125 Hz): one speedl step
constexpr int kMaxRegister = 23;      // CB3 RTDE output registers 0..23

// The shortest round-trip text of v, for messages ("0.3", "nan").
std::string shortest(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

void check_positive(double value, std::string_view what) {
  if (!std::isfinite(value) || value <= 0.0)
    throw std::invalid_argument("urscript: " + std::string(what) + " must be finite and > 0, got " + shortest(value));
}

void check_range(double value, std::string_view what, double hi) {
  if (!std::isfinite(value) || value <= 0.0 || value > hi)
    throw std::invalid_argument("urscript: " + std::string(what) + " must be in (0, " + shortest(hi) + "], got " +
                                shortest(value));
}

void check_register(int value, std::string_view what) {
  if (value < 0 || value > kMaxRegister)
    throw std::invalid_argument("urscript: " + std::string(what) + " must be in [0, " + std::to_string(kMaxRegister) +
                                "], got " + std::to_string(value));
}

template <std::size_t N>
std::string list(const std::array<double, N>& values, std::string_view what) {
  std::string text = "[";
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) text += ", ";
    text += number(values[i], std::string(what) + "[" + std::to_string(i) + "]");
  }
  return text + "]";
}

bool is_identifier(const std::string& name) {
  const auto letter = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (name.empty() || !letter(name[0])) return false;
  for (const char c : name)
    if (!letter(c) && !(c >= '0' && c <= '9')) return false;
  return true;
}

}  // namespace

std::string number(double value, std::string_view what) {
  if (!std::isfinite(value))
    throw std::invalid_argument("urscript: " + std::string(what) + " must be finite, got " + shortest(value));
  char buffer[64];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed, 6);
  if (r.ec != std::errc())
    throw std::invalid_argument("urscript: " + std::string(what) + " is too large to write, got " + shortest(value));
  std::string text(buffer, r.ptr);
  if (text == "-0.000000") text.erase(0, 1);
  return text;
}

std::string movej(const Joints& q, double accel_rad_s2, double speed_rad_s) {
  const std::string joints = list(q, "movej: q");
  check_positive(accel_rad_s2, "movej: accel_rad_s2");
  check_positive(speed_rad_s, "movej: speed_rad_s");
  return "movej(" + joints + ", a=" + number(accel_rad_s2, "movej: a") + ", v=" + number(speed_rad_s, "movej: v") + ")";
}

std::string movel(const Pose& pose, double accel_m_s2, double speed_m_s) {
  const std::string p = list(pose, "movel: pose");
  check_positive(accel_m_s2, "movel: accel_m_s2");
  check_positive(speed_m_s, "movel: speed_m_s");
  return "movel(p" + p + ", a=" + number(accel_m_s2, "movel: a") + ", v=" + number(speed_m_s, "movel: v") + ")";
}

std::string stopj(double accel_rad_s2) {
  check_positive(accel_rad_s2, "stopj: accel_rad_s2");
  return "stopj(" + number(accel_rad_s2, "stopj: a") + ")";
}

std::string stopl(double accel_m_s2) {
  check_positive(accel_m_s2, "stopl: accel_m_s2");
  return "stopl(" + number(accel_m_s2, "stopl: a") + ")";
}

std::string program(const std::string& name, const std::vector<std::string>& lines) {
  if (!is_identifier(name))
    throw std::invalid_argument("urscript: a program name must be an identifier ([A-Za-z_][A-Za-z0-9_]*), got \"" +
                                name + "\"");
  std::string text = "def " + name + "():\n";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (lines[i].find_first_of("\r\n") != std::string::npos)
      throw std::invalid_argument("urscript: program line " + std::to_string(i) + " contains a line break");
    text += "  " + lines[i] + "\n";
  }
  return text + "end\n";
}

void GuardedDescent::validate() const {
  for (std::size_t i = 0; i < target_m.size(); ++i)
    number(target_m[i], "guarded descent: target_m[" + std::to_string(i) + "]");
  check_range(speed_m_s, "guarded descent: speed_m_s", 0.25);
  check_range(accel_m_s2, "guarded descent: accel_m_s2", 5.0);
  check_range(force_limit_n, "guarded descent: force_limit_n", 150.0);
  check_range(tolerance_m, "guarded descent: tolerance_m", 0.01);
  check_range(timeout_s, "guarded descent: timeout_s", 60.0);
  check_register(status_register, "guarded descent: status_register");
  check_register(force_register, "guarded descent: force_register");
}

std::string guarded_descent(const GuardedDescent& g, const std::string& name) {
  g.validate();
  const std::string status = std::to_string(g.status_register);
  const std::string accel = number(g.accel_m_s2, "accel_m_s2");
  const std::string speed = number(g.speed_m_s, "speed_m_s");
  const auto steps = static_cast<long>(std::ceil(g.timeout_s / kCycle_s - 1e-6));  // 10 s: 1250, not 1251
  // Direction to the target times the speed, per axis.
  std::string velocity = "[";
  for (int axis = 0; axis < 3; ++axis) {
    const std::string i = std::to_string(axis);
    velocity += "(target[" + i + "] - tcp[" + i + "]) / d * v, ";
  }
  velocity += "0, 0, 0]";
  return program(name, {
      "write_output_integer_register(" + status + ", " + std::to_string(int(GuardedOutcome::kRunning)) + ")",
      "target = p[" + number(g.target_m[0], "guarded_descent: target_m[0]") + ", " + number(g.target_m[1], "guarded_descent: target_m[1]") + ", " + number(g.target_m[2], "guarded_descent: target_m[2]") +
          ", 0, 0, 0]",
      "f0 = get_tcp_force()",
      "contact_force = 0.0",
      "steps = 0",
      "outcome = 0",
      "while outcome == 0:",
      "  tcp = get_actual_tcp_pose()",
      "  d = point_dist(tcp, target)",
      "  f = get_tcp_force()",
      "  contact_force = norm([f[0] - f0[0], f[1] - f0[1], f[2] - f0[2]])",
      "  if contact_force > " + number(g.force_limit_n, "guarded_descent: force_limit_n") + ":",
      "    outcome = " + std::to_string(int(GuardedOutcome::kContact)),
      "  elif d < " + number(g.tolerance_m, "guarded_descent: tolerance_m") + ":",
      "    outcome = " + std::to_string(int(GuardedOutcome::kArrived)),
      "  elif steps >= " + std::to_string(steps) + ":",
      "    outcome = " + std::to_string(int(GuardedOutcome::kTimedOut)),
      "  else:",
      "    v = " + speed,
      "    if d < " + number(g.speed_m_s * kDescentSlowdown_s, "guarded_descent: speed_m_s") + ":",
      "      v = d / " + number(kDescentSlowdown_s, "slowdown"),
      "    end",
      "    speedl(" + velocity + ", " + accel + ", " + number(kCycle_s, "cycle") + ")",
      "    steps = steps + 1",
      "  end",
      "end",
      "stopl(" + accel + ")",
      "write_output_float_register(" + std::to_string(g.force_register) + ", contact_force)",
      "write_output_integer_register(" + status + ", outcome)",
  });
}

// --- parse_script ---

namespace {

const char* const kNumber = R"(\s*(-?[0-9]+(?:\.[0-9]*)?(?:[eE][-+]?[0-9]+)?)\s*)";

// The numbers the patterns matched, refused as a script is when they do not
// fit (std::stod and std::stoi throw std::out_of_range for "1e999").
double to_double(const std::string& text) {
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  if (errno == ERANGE || !std::isfinite(v)) throw std::invalid_argument("urscript: number out of range: " + text);
  return v;
}

int to_int(const std::string& text) {
  errno = 0;
  const long v = std::strtol(text.c_str(), nullptr, 10);
  if (errno == ERANGE || v < std::numeric_limits<int>::min() || v > std::numeric_limits<int>::max())
    throw std::invalid_argument("urscript: number out of range: " + text);
  return static_cast<int>(v);
}

template <std::size_t N>
bool parse_list(const std::string& text, std::array<double, N>& out) {
  static const std::regex list = [] {
    std::string pattern = R"(^\[)";
    for (std::size_t i = 0; i < N; ++i) pattern += std::string(i ? "," : "") + kNumber;
    return std::regex(pattern + R"(\]$)");
  }();
  std::smatch m;
  if (!std::regex_match(text, m, list)) return false;
  for (std::size_t i = 0; i < N; ++i) out[i] = to_double(m[static_cast<int>(i) + 1]);
  return true;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// One motion command line, or false.
bool parse_command(const std::string& line, Script& out) {
  std::smatch m;
  static const std::regex move(R"(^(movej|movel)\((p?\[[^\]]*\])\s*,\s*a\s*=)" + std::string(kNumber) +
                               R"(,\s*v\s*=)" + kNumber + R"(\)$)");
  static const std::regex stop(R"(^(stopj|stopl)\()" + std::string(kNumber) + R"(\)$)");
  if (std::regex_match(line, m, move)) {
    const bool joint = m[1] == "movej";
    std::string list = m[2];
    if (joint == (list[0] == 'p')) return false;  // movej takes joints, movel a pose
    if (!joint) list.erase(0, 1);
    if (!(joint ? parse_list(list, out.q) : parse_list(list, out.pose))) return false;
    out.kind = joint ? Script::Kind::kMoveJ : Script::Kind::kMoveL;
    out.accel = to_double(m[3]);
    out.speed = to_double(m[4]);
    return out.accel > 0 && out.speed > 0;
  }
  if (std::regex_match(line, m, stop)) {
    out.kind = m[1] == "stopj" ? Script::Kind::kStopJ : Script::Kind::kStopL;
    out.accel = to_double(m[2]);
    return out.accel > 0;
  }
  return false;
}

}  // namespace

Script parse_script(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = text.find('\n', at);
    const std::string line = trim(text.substr(at, end == std::string::npos ? std::string::npos : end - at));
    if (!line.empty()) lines.push_back(line);
    if (end == std::string::npos) break;
    at = end + 1;
  }
  if (lines.empty()) throw std::invalid_argument("urscript: an empty script");
  Script out;
  std::smatch m;
  static const std::regex def(R"(^def\s+([A-Za-z_][A-Za-z0-9_]*)\(\)\s*:$)");
  if (std::regex_match(lines.front(), m, def)) {
    if (lines.size() < 2 || lines.back() != "end")
      throw std::invalid_argument("urscript: program '" + std::string(m[1]) + "' does not end with \"end\"");
    out.name = m[1];
    lines.erase(lines.begin());
    lines.pop_back();
  }
  if (lines.size() == 1) {
    if (parse_command(lines.front(), out)) return out;
    throw std::invalid_argument("urscript: not understood: '" + lines.front() + "'");
  }
  // A guarded descent, as guarded_descent() writes it.
  GuardedDescent& g = out.descent;
  bool seen[8] = {};
  // The eight lines a guarded descent is known by (built once: a std::regex
  // takes longer to build than to match).
  static const std::string n = kNumber;
  static const std::regex kLines[8] = {
      std::regex(R"(^write_output_integer_register\(([0-9]+), 1\)$)"),
      std::regex(R"(^target = p\[)" + n + "," + n + "," + n + R"(,\s*0,\s*0,\s*0\]$)"),
      std::regex(R"(^if contact_force >)" + n + ":$"),
      std::regex(R"(^elif d <)" + n + ":$"),
      std::regex(R"(^elif steps >= ([0-9]+):$)"),
      std::regex(R"(^v =)" + n + "$"),
      std::regex(R"(^stopl\()" + n + R"(\)$)"),
      std::regex(R"(^write_output_float_register\(([0-9]+), contact_force\)$)")};
  auto find = [&](int part, auto&& take) {
    for (const auto& line : lines)
      if (std::regex_match(line, m, kLines[part])) {
        take(m);
        seen[part] = true;
        return;
      }
  };
  find(0, [&](const std::smatch& x) { g.status_register = to_int(x[1]); });
  find(1, [&](const std::smatch& x) {
    for (int i = 0; i < 3; ++i) g.target_m[static_cast<std::size_t>(i)] = to_double(x[i + 1]);
  });
  find(2, [&](const std::smatch& x) { g.force_limit_n = to_double(x[1]); });
  find(3, [&](const std::smatch& x) { g.tolerance_m = to_double(x[1]); });
  find(4, [&](const std::smatch& x) { g.timeout_s = static_cast<double>(to_int(x[1])) * kCycle_s; });
  find(5, [&](const std::smatch& x) { g.speed_m_s = to_double(x[1]); });
  find(6, [&](const std::smatch& x) { g.accel_m_s2 = to_double(x[1]); });
  find(7, [&](const std::smatch& x) { g.force_register = to_int(x[1]); });
  static const char* const kParts[8] = {"the status register's start", "the target", "the force limit",
                                        "the tolerance", "the step limit", "the speed", "the stop",
                                        "the force register"};
  for (int i = 0; i < 8; ++i)
    if (!seen[i])
      throw std::invalid_argument("urscript: program '" + out.name + "' is not a motion the virtual cell knows: " +
                                  kParts[i] + " of a guarded descent is missing");
  g.validate();
  out.kind = Script::Kind::kGuardedDescent;
  return out;
}

// --- ScriptSender ---

ScriptSender ScriptSender::connect(const std::string& host, std::uint16_t port, Milliseconds timeout) {
  if (timeout.count() <= 0) throw std::invalid_argument("script sender: the timeout must be > 0 ms");
  ScriptSender sender;
  sender.stream_ = TcpStream::connect(host, port, timeout);
  sender.timeout_ = timeout;
  return sender;
}

ScriptSender::~ScriptSender() { close(); }

void ScriptSender::drain() {
  constexpr std::uint32_t kMaxPacket = 1u << 20;  // CB3 packets are a few KiB
  std::vector<unsigned char> body;
  while (stream_.readable(Milliseconds(0))) {
    unsigned char header[4];
    stream_.receive(header, sizeof header, timeout_);  // a packet that has begun arrives promptly
    const std::uint32_t size = std::uint32_t(header[0]) << 24 | std::uint32_t(header[1]) << 16 |
                               std::uint32_t(header[2]) << 8 | std::uint32_t(header[3]);
    if (size < 5 || size > kMaxPacket) {
      const std::string why = endpoint() + ": malformed state packet (length " + std::to_string(size) + ")";
      stream_.close();
      throw ConnectionError(why);
    }
    body.resize(size - 4);
    stream_.receive(body.data(), body.size(), timeout_);
    discarded_ += size;
  }
}

void ScriptSender::send(const std::string& script) {
  if (script.empty() || script.back() != '\n')
    throw std::invalid_argument("script sender: a script must be non-empty and end with \"\\n\"");
  try {
    drain();
    stream_.send(script, timeout_);
  } catch (const ConnectionError&) {
    stream_.close();
    throw;
  }
}

void ScriptSender::close() {
  if (!stream_.is_open()) return;
  try {
    drain();
  } catch (const ConnectionError&) {
    // closing anyway
  }
  stream_.close();
}

}  // namespace binpick::driver::urscript
