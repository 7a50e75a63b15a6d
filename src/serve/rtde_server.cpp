#include "binpick/serve/rtde_server.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "binpick/driver/rtde_variables.hpp"

namespace binpick::serve {

using namespace std::chrono_literals;
using driver::ConnectionError;
using driver::RtdeError;
using driver::TcpStream;
using rtde::MessageType;
using Clock = std::chrono::steady_clock;

namespace {

constexpr Milliseconds kPoll = 10ms;            // the longest a thread waits before looking at stop_
constexpr Milliseconds kReadTimeout = 1000ms;   // for the rest of a message once it has begun
constexpr std::size_t kMaxNamesBytes = 2048;    // the guide's limit on a recipe's name list
constexpr double kMinFrequencyHz = 1e-3;        // binpick's (the guide gives no lower limit)
constexpr std::uint16_t kLowestProtocol = 1;
constexpr std::uint16_t kHighestProtocol = 2;

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

}  // namespace

/// One client's connection: its thread's own state, and what other threads
/// hand it (outbox, under the server's mutex).
struct RtdeServer::Connection {
  int id = 0;
  TcpStream stream;
  std::thread thread;
  std::atomic<bool> done{false};
  int drops = 0;  ///< RtdeServer::drops_ when it connected

  // Only the connection's thread touches these.
  std::uint16_t protocol = kLowestProtocol;
  int next_recipe_id = 1;
  std::optional<rtde::Recipe> output;
  Clock::duration period{};
  bool started = false;
  Clock::time_point next_send{};
  std::map<std::uint8_t, rtde::Recipe> inputs;

  std::vector<rtde::TextMessage> outbox;  ///< under RtdeServer::mutex_
};

void RtdeServer::Config::validate() const {
  if (!(time_scale >= 1e-3 && time_scale <= 1e3))
    throw std::invalid_argument("RtdeServer::Config::time_scale must be in [0.001, 1000], got " + format_number(time_scale));
  if (max_clients < 1)
    throw std::invalid_argument("RtdeServer::Config::max_clients must be >= 1, got " + std::to_string(max_clients));
  if (send_timeout < 1ms)
    throw std::invalid_argument("RtdeServer::Config::send_timeout must be >= 1 ms, got " +
                                std::to_string(send_timeout.count()) + " ms");
}

static const RtdeServer::Config& validated(const RtdeServer::Config& config) {
  config.validate();
  return config;
}

RtdeServer::RtdeServer(const Config& config)
    : config_(validated(config)), listener_(config.port, config.address), port_(listener_.port()) {
  accept_thread_ = std::thread([this] { accept_loop(); });
}

RtdeServer::~RtdeServer() {
  stop_ = true;
  accept_thread_.join();
  std::vector<std::shared_ptr<Connection>> connections;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    connections.swap(connections_);
  }
  for (const auto& c : connections) c->thread.join();
}

std::string RtdeServer::endpoint() const { return config_.address + ":" + std::to_string(port_); }

// ---- the owner's side --------------------------------------------------

void RtdeServer::publish(const std::map<std::string, rtde::Value>& values) {
  for (const auto& [name, value] : values) {
    const rtde::Variable* v = rtde::find_output(name);
    if (!v) throw std::invalid_argument("RtdeServer::publish: '" + name + "' is not an RTDE output");
    if (rtde::type_of(value) != v->type) {
      throw std::invalid_argument("RtdeServer::publish: output '" + name + "' is a " + rtde::type_name(v->type) +
                                  ", got a " + rtde::type_name(rtde::type_of(value)));
    }
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& [name, value] : values) outputs_[name] = value;
}

std::optional<rtde::Value> RtdeServer::input(const std::string& name) const {
  if (!rtde::find_input(name)) throw std::invalid_argument("RtdeServer::input: '" + name + "' is not an RTDE input");
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = inputs_.find(name);
  if (it == inputs_.end()) return std::nullopt;
  return it->second;
}

void RtdeServer::set_streaming(bool streaming) {
  std::lock_guard<std::mutex> lock(mutex_);
  streaming_ = streaming;
}

void RtdeServer::disconnect_all() { ++drops_; }

void RtdeServer::send_text(const rtde::TextMessage& text) {
  rtde::encode_text_message(text);  // throws std::invalid_argument for a text too long, here rather than later
  std::lock_guard<std::mutex> lock(mutex_);
  for (const auto& c : connections_) c->outbox.push_back(text);
}

int RtdeServer::clients() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return static_cast<int>(std::count_if(connections_.begin(), connections_.end(),
                                        [](const auto& c) { return !c->done; }));
}

// ---- the threads -------------------------------------------------------

void RtdeServer::accept_loop() {
  while (!stop_) {
    TcpStream stream;
    try {
      stream = listener_.accept(kPoll);
    } catch (const ConnectionError&) {
      stream = TcpStream();  // nobody yet
    }
    // Join the connections that ended.
    std::vector<std::shared_ptr<Connection>> ended;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      const auto first_ended =
          std::stable_partition(connections_.begin(), connections_.end(), [](const auto& c) { return !c->done; });
      ended.assign(first_ended, connections_.end());
      connections_.erase(first_ended, connections_.end());
    }
    for (const auto& c : ended) c->thread.join();
    if (!stream.is_open()) continue;

    std::lock_guard<std::mutex> lock(mutex_);
    if (static_cast<int>(connections_.size()) >= config_.max_clients) continue;  // closed on leaving the scope
    auto c = std::make_shared<Connection>();
    c->id = next_connection_id_++;
    c->drops = drops_;
    c->stream = std::move(stream);
    Connection& ref = *c;
    connections_.push_back(c);
    ref.thread = std::thread([this, &ref] { serve(ref); });
  }
}

void RtdeServer::serve(Connection& c) {
  try {
    while (!stop_ && drops_ == c.drops) {
      Milliseconds wait = kPoll;
      if (c.started && c.output) {
        // Rounded up: a wait truncated to 0 ms would spin for the last
        // fraction of every period.
        wait = std::clamp(std::chrono::ceil<Milliseconds>(c.next_send - Clock::now()), 0ms, kPoll);
      }
      std::vector<rtde::TextMessage> texts;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        texts.swap(c.outbox);
      }
      if (c.protocol >= 2) {
        for (const rtde::TextMessage& t : texts)
          rtde::write_message(c.stream, MessageType::kTextMessage, rtde::encode_text_message(t), config_.send_timeout);
      }
      if (c.stream.readable(wait)) handle(c, rtde::read_message(c.stream, kReadTimeout));
      if (c.started && c.output && Clock::now() >= c.next_send) {
        send_package(c);
        c.next_send += c.period;
        // Behind by more than a period (a slow machine): skip, as the
        // controller does, rather than send a burst.
        if (Clock::now() - c.next_send > c.period) c.next_send = Clock::now() + c.period;
      }
    }
  } catch (const ConnectionError&) {
    // closed, silent mid-message, malformed, or not reading: the client is dropped
  }
  c.stream.close();
  release_inputs(c.id);
  c.done = true;
}

void RtdeServer::release_inputs(int connection_id) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = input_owners_.begin(); it != input_owners_.end();) {
    if (it->second == connection_id) {
      it = input_owners_.erase(it);
    } else {
      ++it;
    }
  }
}

void RtdeServer::tell(Connection& c, const std::string& text) {
  if (c.protocol < 2) return;
  rtde::TextMessage m;
  m.message = text.substr(0, 255);
  m.source = "RTDE";
  m.level = rtde::WarningLevel::kError;
  rtde::write_message(c.stream, MessageType::kTextMessage, rtde::encode_text_message(m), config_.send_timeout);
}

void RtdeServer::handle(Connection& c, const rtde::Message& message) {
  rtde::Reader in(message.payload, "request from " + c.stream.endpoint());
  rtde::Writer reply;
  switch (message.type) {
    case MessageType::kRequestProtocolVersion: {
      const std::uint16_t version = in.u16();
      const bool accepted = version >= kLowestProtocol && version <= kHighestProtocol;
      if (accepted) c.protocol = version;
      reply.u8(accepted ? 1 : 0);
      break;
    }
    case MessageType::kGetUrcontrolVersion: {
      const rtde::ControllerVersion& v = config_.controller_version;
      reply.u32(v.major).u32(v.minor).u32(v.bugfix).u32(v.build);
      break;
    }
    case MessageType::kSetupOutputs:
      setup_outputs(c, message, reply);
      break;
    case MessageType::kSetupInputs:
      setup_inputs(c, message, reply);
      break;
    case MessageType::kStart:
      c.started = true;
      c.next_send = Clock::now();
      reply.u8(1);
      break;
    case MessageType::kPause:
      c.started = false;
      reply.u8(1);
      break;
    case MessageType::kDataPackage:
      store_inputs(c, message);
      return;  // no reply
    default:
      tell(c, "RTDE: message type " + std::to_string(static_cast<int>(message.type)) + " is not a request; ignored");
      return;
  }
  rtde::write_message(c.stream, message.type, reply.bytes(), config_.send_timeout);
}

void RtdeServer::setup_outputs(Connection& c, const rtde::Message& message, rtde::Writer& reply) {
  rtde::Reader in(message.payload, "output setup from " + c.stream.endpoint());
  const double frequency_hz = c.protocol >= 2 ? in.f64() : rtde::kMaxFrequencyCb3Hz;
  const std::string names_text = in.rest();
  const std::vector<std::string> names = names_text.empty() ? std::vector<std::string>{} : rtde::split_names(names_text);

  std::string refusal;
  std::vector<std::string> types;
  rtde::Recipe recipe;
  recipe.names = names;
  for (const std::string& name : names) {
    if (const rtde::Variable* v = rtde::find_output(name)) {
      types.push_back(rtde::type_name(v->type));
      recipe.types.push_back(v->type);
    } else {
      types.push_back("NOT_FOUND");
      if (refusal.empty()) refusal = "unknown output variable '" + name + "'";
    }
  }
  if (c.started) refusal = "setup of outputs while synchronising: pause first";
  if (names.empty()) refusal = "an output recipe needs at least one variable";
  if (names_text.size() > kMaxNamesBytes)
    refusal = "the output names are " + std::to_string(names_text.size()) + " bytes, at most 2048";
  // Not below one package in about 17 minutes: a smaller frequency (found by
  // fuzz_rtde_server: 1.5e-310 Hz) made the period overflow the clock.
  if (!(frequency_hz >= kMinFrequencyHz && frequency_hz <= rtde::kMaxFrequencyCb3Hz))
    refusal = "output frequency " + format_number(frequency_hz) + " Hz is not in [0.001, 125]";
  if (refusal.empty() && c.next_recipe_id > 255) refusal = "no recipe ids left on this connection";

  if (refusal.empty()) {
    recipe.id = static_cast<std::uint8_t>(c.next_recipe_id++);
    c.output = recipe;
    c.period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(1.0 / (frequency_hz * config_.time_scale)));
  } else {
    tell(c, "RTDE: output recipe refused: " + refusal);
  }
  if (c.protocol >= 2) reply.u8(recipe.id);  // 0 when refused
  reply.text(rtde::join_names(types));
}

void RtdeServer::setup_inputs(Connection& c, const rtde::Message& message, rtde::Writer& reply) {
  rtde::Reader in(message.payload, "input setup from " + c.stream.endpoint());
  const std::string names_text = in.rest();
  const std::vector<std::string> names = names_text.empty() ? std::vector<std::string>{} : rtde::split_names(names_text);

  std::string refusal;
  std::vector<std::string> types;
  rtde::Recipe recipe;
  recipe.names = names;
  {
    // Checked and claimed under one lock: two clients asking at once do not both get an input.
    std::lock_guard<std::mutex> lock(mutex_);
    for (const std::string& name : names) {
      const rtde::Variable* v = rtde::find_input(name);
      const auto owner = input_owners_.find(name);
      if (!v) {
        types.push_back("NOT_FOUND");
        if (refusal.empty()) refusal = "unknown input variable '" + name + "'";
      } else if (owner != input_owners_.end() && owner->second != c.id) {
        types.push_back("IN_USE");
        if (refusal.empty()) refusal = "input variable '" + name + "' is in use by another client";
      } else {
        types.push_back(rtde::type_name(v->type));
        recipe.types.push_back(v->type);
      }
    }
    if (names.empty()) refusal = "an input recipe needs at least one variable";
    if (names_text.size() > kMaxNamesBytes)
      refusal = "the input names are " + std::to_string(names_text.size()) + " bytes, at most 2048";
    if (refusal.empty() && c.next_recipe_id > 255) refusal = "no recipe ids left on this connection";
    if (refusal.empty()) {
      for (const std::string& name : names) input_owners_[name] = c.id;
    }
  }
  if (refusal.empty()) {
    recipe.id = static_cast<std::uint8_t>(c.next_recipe_id++);
    c.inputs[recipe.id] = recipe;
  } else {
    tell(c, "RTDE: input recipe refused: " + refusal);
  }
  reply.u8(recipe.id).text(rtde::join_names(types));
}

void RtdeServer::store_inputs(Connection& c, const rtde::Message& message) {
  const auto recipe = message.payload.empty() ? c.inputs.end() : c.inputs.find(message.payload[0]);
  if (recipe == c.inputs.end()) {
    tell(c, "RTDE: input package of recipe " +
                (message.payload.empty() ? std::string("(none)") : std::to_string(message.payload[0])) +
                ", which is not one of this client's input recipes; ignored");
    return;
  }
  std::vector<rtde::Value> values;
  try {
    values = rtde::decode_data(recipe->second, message.payload);
  } catch (const RtdeError& e) {
    tell(c, std::string(e.what()) + "; ignored");
    return;
  }
  std::lock_guard<std::mutex> lock(mutex_);
  for (std::size_t i = 0; i < values.size(); ++i) inputs_[recipe->second.names[i]] = values[i];
}

void RtdeServer::send_package(Connection& c) {
  std::vector<rtde::Value> values;
  values.reserve(c.output->names.size());
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!streaming_) return;
    for (std::size_t i = 0; i < c.output->names.size(); ++i) {
      const std::string& name = c.output->names[i];
      // The input registers read as outputs show what the clients wrote.
      if (const auto in = inputs_.find(name); in != inputs_.end()) {
        values.push_back(in->second);
      } else if (const auto out = outputs_.find(name); out != outputs_.end()) {
        values.push_back(out->second);
      } else {
        values.push_back(rtde::zero_value(c.output->types[i]));
      }
    }
  }
  rtde::write_message(c.stream, MessageType::kDataPackage, rtde::encode_data(*c.output, values),
                      config_.send_timeout);
}

}  // namespace binpick::serve
