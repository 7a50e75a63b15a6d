// A loopback fake of the UR controller's RTDE server (protocol version 2),
// for the RtdeClient tests. It listens on 127.0.0.1 (a free port) and serves
// one client at a time from a thread of its own: it answers V, v, O, I, S
// and P honestly from a table of known variables, streams data packages of
// the (latest) output recipe at its frequency after S, from a state the test
// sets, and records the input packages it receives. Switches inject the
// faults users of the real controller meet. Every wait is bounded: the
// destructor stops and joins the thread within about 20 ms.
#pragma once

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "binpick/driver/rtde.hpp"
#include "binpick/driver/tcp.hpp"

namespace binpick::driver {

class FakeRtdeServer {
 public:
  struct Variable {
    rtde::ValueType type;
    bool input;  ///< an input register the client may write (setup_inputs)
  };
  /// The variables the fake knows: the outputs of rtde::kStateOutputs and
  /// actual_digital_input_bits, input_double_register_0..23,
  /// input_int_register_0..23, input_bit_registers0_to_31,
  /// speed_slider_mask, speed_slider_fraction, and the outputs
  /// output_int_register_0..23 (INT32) and output_double_register_0..23
  /// (DOUBLE), which a URScript program writes on the real controller.
  static const std::map<std::string, Variable>& variables();

  FakeRtdeServer();
  ~FakeRtdeServer();
  FakeRtdeServer(const FakeRtdeServer&) = delete;
  FakeRtdeServer& operator=(const FakeRtdeServer&) = delete;

  std::uint16_t port() const { return listener_.port(); }

  // The state it streams (thread-safe; every output starts at zero).
  /// Throws std::invalid_argument for an unknown name or a value of the
  /// wrong type.
  void set_output(const std::string& name, const rtde::Value& value);
  void set_state(const rtde::RobotState& state);
  void set_controller_version(const rtde::ControllerVersion& version);

  // Faults (thread-safe; set them before the client gets that far).
  /// Answers every protocol version request with "refused".
  void refuse_protocol(bool refuse = true);
  /// Another client holds this input register: setup_inputs gets IN_USE.
  void mark_in_use(const std::string& name);
  /// Sends this text message ('M') before the next data package.
  void send_text_before_next_package(const rtde::TextMessage& text);
  /// Closes the connection after `count` (>= 1) more data packages (once;
  /// the next connection is served normally).
  void close_after_packages(int count);
  /// Sends the next data package one byte short (its header agrees with
  /// its size, its size does not agree with the recipe).
  void truncate_next_package();

  // What it saw (thread-safe).
  /// The input packages received so far, values keyed by name.
  std::vector<std::map<std::string, rtde::Value>> received_inputs() const;
  /// Waits at most `timeout` until at least `count` input packages came.
  bool wait_for_inputs(std::size_t count, Milliseconds timeout) const;
  /// Connections accepted so far.
  int connections() const { return connections_; }
  /// What the client sent that the fake could not make sense of.
  std::vector<std::string> errors() const;

 private:
  struct Session;
  void run();
  void serve(TcpStream& client);
  void handle(TcpStream& client, Session& session, const rtde::Message& message);
  rtde::Recipe setup(const std::vector<std::string>& names, bool inputs, std::uint8_t id, std::string* types);
  /// False when the connection is to be closed.
  bool send_package(TcpStream& client, Session& session);
  void error(const std::string& what);

  TcpListener listener_;
  mutable std::mutex mutex_;
  mutable std::condition_variable inputs_arrived_;
  std::map<std::string, rtde::Value> state_;
  rtde::ControllerVersion version_{5, 11, 3, 12345};
  bool refuse_protocol_ = false;
  std::vector<std::string> in_use_;
  std::vector<rtde::TextMessage> texts_;
  std::optional<int> close_after_;
  bool truncate_next_ = false;
  std::vector<std::map<std::string, rtde::Value>> inputs_;
  std::vector<std::string> errors_;
  std::atomic<int> connections_{0};
  std::atomic<bool> stop_{false};
  std::thread thread_;  ///< last: starts after everything above exists
};

}  // namespace binpick::driver
