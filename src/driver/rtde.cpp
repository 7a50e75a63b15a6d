#include "binpick/driver/rtde.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>
#include <utility>

#include "binpick/driver/ur_modes.hpp"

namespace binpick::driver::rtde {
namespace {

using Clock = std::chrono::steady_clock;

struct TypeInfo {
  ValueType type;
  const char* name;
  std::size_t size;
};

constexpr TypeInfo kTypes[] = {
    {ValueType::kBool, "BOOL", 1},          {ValueType::kUint8, "UINT8", 1},
    {ValueType::kUint32, "UINT32", 4},      {ValueType::kUint64, "UINT64", 8},
    {ValueType::kInt32, "INT32", 4},        {ValueType::kDouble, "DOUBLE", 8},
    {ValueType::kVector3d, "VECTOR3D", 24}, {ValueType::kVector6d, "VECTOR6D", 48},
    {ValueType::kVector6Int32, "VECTOR6INT32", 24}, {ValueType::kVector6Uint32, "VECTOR6UINT32", 24},
};

const TypeInfo& info(ValueType type) { return kTypes[static_cast<std::size_t>(type)]; }

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string message_name(MessageType type) {
  const auto c = static_cast<unsigned char>(type);
  if (c >= 0x20 && c < 0x7f) return std::string("'") + static_cast<char>(c) + "'";
  return "type " + std::to_string(c);
}

void check_names(const std::vector<std::string>& names, const char* what) {
  if (names.empty()) throw std::invalid_argument(std::string("rtde: ") + what + ": no variables");
  for (const std::string& n : names) {
    if (n.empty() || n.find(',') != std::string::npos)
      throw std::invalid_argument(std::string("rtde: ") + what + ": bad variable name '" + n + "'");
  }
}

}  // namespace

// ---- types -------------------------------------------------------------

std::optional<ValueType> parse_type(const std::string& name) {
  for (const TypeInfo& t : kTypes) {
    if (name == t.name) return t.type;
  }
  return std::nullopt;
}

const char* type_name(ValueType type) { return info(type).name; }

std::size_t size_of(ValueType type) { return info(type).size; }

Value zero_value(ValueType type) {
  switch (type) {
    case ValueType::kBool: return false;
    case ValueType::kUint8: return std::uint8_t{0};
    case ValueType::kUint32: return std::uint32_t{0};
    case ValueType::kUint64: return std::uint64_t{0};
    case ValueType::kInt32: return std::int32_t{0};
    case ValueType::kDouble: return 0.0;
    case ValueType::kVector3d: return std::array<double, 3>{};
    case ValueType::kVector6d: return std::array<double, 6>{};
    case ValueType::kVector6Int32: return std::array<std::int32_t, 6>{};
    case ValueType::kVector6Uint32: return std::array<std::uint32_t, 6>{};
  }
  throw std::invalid_argument("rtde: not a value type");
}

// ---- Writer and Reader -------------------------------------------------

Writer& Writer::u8(std::uint8_t v) {
  bytes_.push_back(v);
  return *this;
}

Writer& Writer::u16(std::uint16_t v) {
  bytes_.push_back(static_cast<std::uint8_t>(v >> 8));
  bytes_.push_back(static_cast<std::uint8_t>(v));
  return *this;
}

Writer& Writer::u32(std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8) bytes_.push_back(static_cast<std::uint8_t>(v >> shift));
  return *this;
}

Writer& Writer::u64(std::uint64_t v) {
  for (int shift = 56; shift >= 0; shift -= 8) bytes_.push_back(static_cast<std::uint8_t>(v >> shift));
  return *this;
}

Writer& Writer::i32(std::int32_t v) { return u32(static_cast<std::uint32_t>(v)); }

Writer& Writer::f64(double v) {
  std::uint64_t bits = 0;
  static_assert(sizeof bits == sizeof v);
  std::memcpy(&bits, &v, sizeof bits);
  return u64(bits);
}

Writer& Writer::text(const std::string& s) {
  bytes_.insert(bytes_.end(), s.begin(), s.end());
  return *this;
}

Writer& Writer::value(const Value& v) {
  std::visit(
      [this](const auto& x) {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>) {
          u8(x ? 1 : 0);
        } else if constexpr (std::is_same_v<T, std::uint8_t>) {
          u8(x);
        } else if constexpr (std::is_same_v<T, std::uint32_t>) {
          u32(x);
        } else if constexpr (std::is_same_v<T, std::uint64_t>) {
          u64(x);
        } else if constexpr (std::is_same_v<T, std::int32_t>) {
          i32(x);
        } else if constexpr (std::is_same_v<T, double>) {
          f64(x);
        } else {  // the vectors
          for (const auto& e : x) value(Value(e));
        }
      },
      v);
  return *this;
}

const std::uint8_t* Reader::take(std::size_t size) {
  if (size > remaining()) {
    throw RtdeError("rtde: " + what_ + ": " + std::to_string(size) + " more bytes wanted at byte " +
                    std::to_string(at_) + " of " + std::to_string(bytes_.size()));
  }
  const std::uint8_t* p = bytes_.data() + at_;
  at_ += size;
  return p;
}

std::uint8_t Reader::u8() { return *take(1); }

std::uint16_t Reader::u16() {
  const std::uint8_t* p = take(2);
  return static_cast<std::uint16_t>((p[0] << 8) | p[1]);
}

std::uint32_t Reader::u32() {
  const std::uint8_t* p = take(4);
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v = (v << 8) | p[i];
  return v;
}

std::uint64_t Reader::u64() {
  const std::uint8_t* p = take(8);
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v = (v << 8) | p[i];
  return v;
}

std::int32_t Reader::i32() { return static_cast<std::int32_t>(u32()); }

double Reader::f64() {
  const std::uint64_t bits = u64();
  double v = 0.0;
  std::memcpy(&v, &bits, sizeof v);
  return v;
}

std::string Reader::text(std::size_t size) {
  const std::uint8_t* p = take(size);
  return std::string(reinterpret_cast<const char*>(p), size);
}

std::string Reader::rest() { return text(remaining()); }

Value Reader::value(ValueType type) {
  switch (type) {
    case ValueType::kBool: {
      // The controller sends 0 or 1; anything else is a corrupt stream.
      const std::size_t at = at_;
      const std::uint8_t b = u8();
      if (b > 1)
        throw RtdeError("rtde: " + what_ + ": a BOOL of " + std::to_string(b) + " at byte " + std::to_string(at) +
                        ", not 0 or 1");
      return b == 1;
    }
    case ValueType::kUint8: return u8();
    case ValueType::kUint32: return u32();
    case ValueType::kUint64: return u64();
    case ValueType::kInt32: return i32();
    case ValueType::kDouble: return f64();
    case ValueType::kVector3d: {
      std::array<double, 3> a{};
      for (double& e : a) e = f64();
      return a;
    }
    case ValueType::kVector6d: {
      std::array<double, 6> a{};
      for (double& e : a) e = f64();
      return a;
    }
    case ValueType::kVector6Int32: {
      std::array<std::int32_t, 6> a{};
      for (std::int32_t& e : a) e = i32();
      return a;
    }
    case ValueType::kVector6Uint32: {
      std::array<std::uint32_t, 6> a{};
      for (std::uint32_t& e : a) e = u32();
      return a;
    }
  }
  throw std::invalid_argument("rtde: not a value type");
}

// ---- messages ----------------------------------------------------------

Bytes encode_message(MessageType type, const Bytes& payload) {
  if (payload.size() > kMaxPayloadSize) {
    throw std::invalid_argument("rtde: a payload of " + std::to_string(payload.size()) + " bytes is over the " +
                                std::to_string(kMaxPayloadSize) + " a message can hold");
  }
  Writer w;
  w.u16(static_cast<std::uint16_t>(payload.size() + kHeaderSize)).u8(static_cast<std::uint8_t>(type));
  Bytes out = w.bytes();
  out.insert(out.end(), payload.begin(), payload.end());
  return out;
}

std::vector<Message> split_messages(Bytes& buffer) {
  std::vector<Message> messages;
  std::size_t at = 0;
  while (buffer.size() - at >= kHeaderSize) {
    const std::size_t size = static_cast<std::size_t>((buffer[at] << 8) | buffer[at + 1]);
    if (size < kHeaderSize)
      throw RtdeError("rtde: a message header says " + std::to_string(size) + " bytes, under the 3-byte header");
    if (buffer.size() - at < size) break;
    Message m;
    m.type = static_cast<MessageType>(buffer[at + 2]);
    const auto begin = buffer.begin() + static_cast<std::ptrdiff_t>(at + kHeaderSize);
    m.payload.assign(begin, begin + static_cast<std::ptrdiff_t>(size - kHeaderSize));
    messages.push_back(std::move(m));
    at += size;
  }
  buffer.erase(buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(at));
  return messages;
}

Message read_message(TcpStream& stream, Milliseconds timeout) {
  const auto deadline = Clock::now() + timeout;
  std::uint8_t header[kHeaderSize];
  stream.receive(header, sizeof header, timeout);
  const std::size_t size = static_cast<std::size_t>((header[0] << 8) | header[1]);
  if (size < kHeaderSize) {
    throw RtdeError(stream.endpoint() + ": a message header says " + std::to_string(size) +
                    " bytes, under the 3-byte header");
  }
  Message m;
  m.type = static_cast<MessageType>(header[2]);
  m.payload.resize(size - kHeaderSize);
  if (!m.payload.empty()) {
    const auto left = std::max(Milliseconds(0), std::chrono::duration_cast<Milliseconds>(deadline - Clock::now()));
    stream.receive(m.payload.data(), m.payload.size(), left);
  }
  return m;
}

void write_message(TcpStream& stream, MessageType type, const Bytes& payload, Milliseconds timeout) {
  const Bytes bytes = encode_message(type, payload);
  stream.send(bytes.data(), bytes.size(), timeout);
}

std::string join_names(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += ',';
    out += names[i];
  }
  return out;
}

std::vector<std::string> split_names(const std::string& text) {
  std::vector<std::string> names;
  if (text.empty()) return names;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t comma = text.find(',', begin);
    names.push_back(text.substr(begin, comma - begin));
    if (comma == std::string::npos) return names;
    begin = comma + 1;
  }
}

// ---- data packages -----------------------------------------------------

std::size_t Recipe::payload_size() const {
  std::size_t size = 1;  // the recipe id
  for (ValueType t : types) size += size_of(t);
  return size;
}

Bytes encode_data(const Recipe& recipe, const std::vector<Value>& values) {
  if (values.size() != recipe.types.size()) {
    throw std::invalid_argument("rtde: recipe " + std::to_string(recipe.id) + " has " +
                                std::to_string(recipe.types.size()) + " variables, got " +
                                std::to_string(values.size()) + " values");
  }
  Writer w;
  w.u8(recipe.id);
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (type_of(values[i]) != recipe.types[i]) {
      const std::string name = i < recipe.names.size() ? recipe.names[i] : "#" + std::to_string(i);
      throw std::invalid_argument("rtde: '" + name + "' is a " + type_name(recipe.types[i]) + ", got a " +
                                  type_name(type_of(values[i])));
    }
    w.value(values[i]);
  }
  return w.bytes();
}

std::vector<Value> decode_data(const Recipe& recipe, const Bytes& payload) {
  const std::string what = "data package for recipe " + std::to_string(recipe.id);
  if (payload.size() != recipe.payload_size()) {
    throw RtdeError("rtde: " + what + ": expected " + std::to_string(recipe.payload_size()) + " bytes, got " +
                    std::to_string(payload.size()));
  }
  Reader r(payload, what);
  if (const std::uint8_t id = r.u8(); id != recipe.id)
    throw RtdeError("rtde: " + what + ": the package is of recipe " + std::to_string(id));
  std::vector<Value> values;
  values.reserve(recipe.types.size());
  for (ValueType t : recipe.types) values.push_back(r.value(t));
  return values;
}

// ---- text messages -----------------------------------------------------

Bytes encode_text_message(const TextMessage& text) {
  if (text.message.size() > 255 || text.source.size() > 255)
    throw std::invalid_argument("rtde: a text message's message and source are 255 bytes at most");
  Writer w;
  w.u8(static_cast<std::uint8_t>(text.message.size())).text(text.message);
  w.u8(static_cast<std::uint8_t>(text.source.size())).text(text.source);
  w.u8(static_cast<std::uint8_t>(text.level));
  return w.bytes();
}

TextMessage decode_text_message(const Bytes& payload) {
  Reader r(payload, "text message");
  TextMessage t;
  t.message = r.text(r.u8());
  t.source = r.text(r.u8());
  const std::uint8_t level = r.u8();
  if (level > 3) throw RtdeError("rtde: text message: warning level " + std::to_string(level) + " is not 0-3");
  t.level = static_cast<WarningLevel>(level);
  if (r.remaining() != 0)
    throw RtdeError("rtde: text message: " + std::to_string(r.remaining()) + " bytes after the warning level");
  return t;
}

const Value& DataPackage::at(const std::string& name) const {
  const auto it = values.find(name);
  if (it == values.end()) throw std::out_of_range("rtde: no output '" + name + "' in the data package");
  return it->second;
}

// ---- the client --------------------------------------------------------

void RtdeClient::connect(const std::string& host, std::uint16_t port, Milliseconds timeout) {
  close();
  endpoint_ = host + ":" + std::to_string(port);
  timeout_ = timeout;
  stream_ = TcpStream::connect(host, port, timeout);
}

void RtdeClient::close() {
  stream_.close();
  outputs_.clear();
  inputs_.clear();
}

void RtdeClient::fail(const std::string& what) { throw RtdeError(endpoint_ + ": " + what); }

void RtdeClient::fail_and_close(const std::string& what) {
  close();
  fail(what);
}

Message RtdeClient::read(Milliseconds timeout) {
  if (!stream_.is_open()) fail("not connected");
  try {
    return read_message(stream_, timeout);
  } catch (const ConnectionError&) {
    close();
    throw;
  }
}

void RtdeClient::write(MessageType type, const Bytes& payload) {
  if (!stream_.is_open()) fail("not connected");
  try {
    write_message(stream_, type, payload, timeout_);
  } catch (const ConnectionError&) {
    close();
    throw;
  }
}

void RtdeClient::keep(TextMessage text) {
  if (text.is_error()) last_error_ = text;
  ++texts_received_;
  texts_.push_back(std::move(text));
  while (texts_.size() > kKeptTextMessages) texts_.pop_front();
}

Bytes RtdeClient::request(MessageType type, const Bytes& payload) {
  write(type, payload);
  const auto deadline = Clock::now() + timeout_;
  for (;;) {
    // A stream of data packages must not keep the wait going past the deadline.
    if (Clock::now() >= deadline)
      fail_and_close("no reply to " + message_name(type) + " within " + std::to_string(timeout_.count()) + " ms");
    Message m = read(std::max(Milliseconds(1), std::chrono::duration_cast<Milliseconds>(deadline - Clock::now())));
    if (m.type == type) return std::move(m.payload);
    if (m.type == MessageType::kTextMessage) {
      try {
        keep(decode_text_message(m.payload));
      } catch (const RtdeError& e) {
        fail_and_close(e.what());
      }
    } else if (m.type != MessageType::kDataPackage) {  // data packages in flight are dropped
      fail_and_close("unexpected message " + message_name(m.type) + " waiting for the reply to " +
                     message_name(type));
    }
  }
}

bool RtdeClient::accepted(MessageType type, const Bytes& reply, const char* what) {
  if (reply.size() != 1) {
    fail_and_close(std::string("the reply to ") + what + " (" + message_name(type) + ") is " +
                   std::to_string(reply.size()) + " bytes, expected 1");
  }
  return reply[0] != 0;
}

void RtdeClient::negotiate_protocol(std::uint16_t version) {
  Writer w;
  w.u16(version);
  if (!accepted(MessageType::kRequestProtocolVersion, request(MessageType::kRequestProtocolVersion, w.bytes()),
                "the protocol version request"))
    fail("the controller refused RTDE protocol version " + std::to_string(version));
}

ControllerVersion RtdeClient::controller_version() {
  const Bytes reply = request(MessageType::kGetUrcontrolVersion, {});
  if (reply.size() != 16)
    fail_and_close("the controller version reply is " + std::to_string(reply.size()) + " bytes, expected 16");
  Reader r(reply, "controller version");
  ControllerVersion v;
  v.major = r.u32();
  v.minor = r.u32();
  v.bugfix = r.u32();
  v.build = r.u32();
  return v;
}

Recipe RtdeClient::parse_setup_reply(const std::vector<std::string>& names, const Bytes& reply, const char* what,
                                     std::size_t texts_before) {
  if (reply.empty()) fail_and_close(std::string("the ") + what + " setup reply is empty");
  Reader r(reply, what);
  Recipe recipe;
  recipe.id = r.u8();
  recipe.names = names;
  const std::vector<std::string> types = split_names(r.rest());
  if (types.size() != names.size()) {
    fail_and_close(std::string("the ") + what + " setup reply has " + std::to_string(types.size()) +
                   " types for " + std::to_string(names.size()) + " variables");
  }
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (types[i] == "NOT_FOUND") fail(std::string(what) + " variable '" + names[i] + "' is not known (NOT_FOUND)");
    if (types[i] == "IN_USE")
      fail(std::string(what) + " variable '" + names[i] + "' is in use by another client (IN_USE)");
    const std::optional<ValueType> t = parse_type(types[i]);
    if (!t) fail_and_close(std::string(what) + " variable '" + names[i] + "' has an unknown type '" + types[i] + "'");
    recipe.types.push_back(*t);
  }
  if (recipe.id == 0) {
    // A refusal with every variable known (a bad frequency, say): the
    // controller's text message, if one came with it, says why.
    std::string why;
    if (texts_received_ > texts_before && !texts_.empty()) why = ": " + texts_.back().message;
    fail(std::string("the controller refused the ") + what + " recipe (recipe id 0)" + why);
  }
  return recipe;
}

Recipe RtdeClient::setup_outputs(const std::vector<std::string>& names, double frequency_hz) {
  if (!(std::isfinite(frequency_hz) && frequency_hz > 0.0 && frequency_hz <= kMaxFrequencyHz)) {
    throw std::invalid_argument("rtde: output frequency_hz must be in (0, " + format_number(kMaxFrequencyHz) +
                                "], got " + format_number(frequency_hz));
  }
  check_names(names, "outputs");
  Writer w;
  w.f64(frequency_hz).text(join_names(names));
  const std::size_t texts_before = texts_received_;
  Recipe recipe = parse_setup_reply(names, request(MessageType::kSetupOutputs, w.bytes()), "output", texts_before);
  const std::uint8_t id = recipe.id;
  return outputs_[id] = std::move(recipe);
}

Recipe RtdeClient::setup_inputs(const std::vector<std::string>& names) {
  check_names(names, "inputs");
  Writer w;
  w.text(join_names(names));
  const std::size_t texts_before = texts_received_;
  Recipe recipe = parse_setup_reply(names, request(MessageType::kSetupInputs, w.bytes()), "input", texts_before);
  inputs_[recipe.id] = recipe;
  return recipe;
}

void RtdeClient::start() {
  if (!accepted(MessageType::kStart, request(MessageType::kStart, {}), "start"))
    fail("the controller refused to start the data synchronisation");
}

void RtdeClient::pause() {
  if (!accepted(MessageType::kPause, request(MessageType::kPause, {}), "pause"))
    fail("the controller refused to pause the data synchronisation");
}

DataPackage RtdeClient::receive(Milliseconds timeout) {
  if (!stream_.is_open()) fail("not connected");
  const auto deadline = Clock::now() + timeout;
  for (;;) {
    const auto left = std::max(Milliseconds(0), std::chrono::duration_cast<Milliseconds>(deadline - Clock::now()));
    // Nothing at all in time leaves the stream in step: stay connected.
    if (!stream_.readable(left))
      throw ConnectionError(endpoint_ + ": no data package within " + std::to_string(timeout.count()) + " ms");
    Message m = read(std::max(left, Milliseconds(1)));
    if (m.type == MessageType::kTextMessage) {
      try {
        keep(decode_text_message(m.payload));
      } catch (const RtdeError& e) {
        fail_and_close(e.what());
      }
      continue;
    }
    if (m.type != MessageType::kDataPackage)
      fail_and_close("unexpected message " + message_name(m.type) + " waiting for a data package");
    if (m.payload.empty()) fail_and_close("a data package without a recipe id");
    const auto recipe = outputs_.find(m.payload[0]);
    if (recipe == outputs_.end())
      fail_and_close("a data package of recipe " + std::to_string(m.payload[0]) + ", not an output recipe set up");
    std::vector<Value> values;
    try {
      values = decode_data(recipe->second, m.payload);
    } catch (const RtdeError& e) {
      fail_and_close(e.what());
    }
    DataPackage package;
    package.recipe_id = recipe->second.id;
    for (std::size_t i = 0; i < values.size(); ++i) package.values[recipe->second.names[i]] = std::move(values[i]);
    return package;
  }
}

DataPackage RtdeClient::receive_latest(Milliseconds timeout) {
  DataPackage latest = receive(timeout);
  while (stream_.is_open() && stream_.readable(Milliseconds(0))) latest = receive(timeout_);
  return latest;
}

void RtdeClient::send_inputs(const Recipe& recipe, const std::vector<Value>& values) {
  const auto known = inputs_.find(recipe.id);
  if (known == inputs_.end() || known->second.types != recipe.types)
    throw std::invalid_argument("rtde: recipe " + std::to_string(recipe.id) + " is not an input recipe of " + endpoint_);
  write(MessageType::kDataPackage, encode_data(recipe, values));
}

// ---- the robot's state -------------------------------------------------

RobotState robot_state(const DataPackage& package) {
  using Vector6 = std::array<double, 6>;
  RobotState s;
  s.timestamp_s = package.get<double>("timestamp");
  s.q_rad = package.get<Vector6>("actual_q");
  s.qd_rad_s = package.get<Vector6>("actual_qd");
  s.tcp_pose = package.get<Vector6>("actual_TCP_pose");
  s.tcp_force = package.get<Vector6>("actual_TCP_force");
  s.robot_mode = package.get<std::int32_t>("robot_mode");
  s.safety_mode = package.get<std::int32_t>("safety_mode");
  s.runtime_state = package.get<std::uint32_t>("runtime_state");
  s.speed_scaling = package.get<double>("speed_scaling");
  return s;
}

namespace {

std::string unknown(long long value) { return "UNKNOWN (" + std::to_string(value) + ")"; }

}  // namespace

std::string robot_mode_name(int mode) {
  if (mode < int(RobotMode::kNoController) || mode > int(RobotMode::kUpdatingFirmware)) return unknown(mode);
  return to_string(RobotMode(mode));
}

std::string safety_mode_name(int mode) {
  if (mode < int(SafetyMode::kNormal) || mode > int(SafetyMode::kFault)) return unknown(mode);
  return to_string(SafetyMode(mode));
}

std::string runtime_state_name(std::uint32_t state) {
  static const char* const kNames[] = {"STOPPING", "STOPPED", "PLAYING", "PAUSING", "PAUSED", "RESUMING"};
  return state < std::size(kNames) ? kNames[state] : unknown(state);
}

}  // namespace binpick::driver::rtde
