// The virtual cell's RTDE server: what a CB3 UR5 controller's RTDE interface
// (TCP 30004) does, for clients of the simulated cell (binpick's own
// RtdeClient, recorders, URCaps-like tools) and for tests.
//
// It serves up to Config::max_clients connections at once, a thread each,
// every one with its own protocol version, recipes and start/pause state;
// variables and types come from the CB3 3.15 tables of
// binpick/driver/rtde_variables.hpp. The owner (the simulation) publishes
// the state; the server's threads send each started client its output
// recipe's values at its frequency, paced by a steady clock and scaled by
// Config::time_scale. Input packages from clients are stored, the latest
// value per variable, for the owner to read.
//
// The protocol, and the choices where the RTDE guide does not say:
//  - 'V': protocol 1 and 2 are accepted (a CB3 from 3.5 speaks both), any
//    other version is answered accepted = 0. Until a version is accepted the
//    connection speaks protocol 1.
//  - 'O': protocol 2 carries the frequency [Hz], which must be in
//    [0.001, 125] (the CB3's real-time loop; the guide gives no lower limit,
//    binpick's keeps the period in the clock's range); protocol 1 carries names only
//    and streams at 125 Hz, its reply without a recipe id. A refused recipe
//    (bad frequency, an unknown name, no names, names over the guide's 2048
//    bytes, a setup while started) is answered recipe id 0 (the types listed,
//    NOT_FOUND per unknown name) after a text message ('M', level error)
//    that says why. An accepted 'O' replaces the connection's output recipe.
//  - 'I': types from the input table, NOT_FOUND per unknown name, IN_USE
//    for an input another connected client's recipe holds (released when
//    that client disconnects); then recipe id 0.
//  - 'S' / 'P': answered accepted = 1 (a start without an output recipe
//    streams nothing: an inputs-only client).
//  - 'U' from a client: decoded against its input recipe, the values stored.
//    A package of no input recipe of its own, or of the wrong size, is
//    answered with a text message (level error) and ignored: the
//    connection stays, as its other recipes are still good.
//  - Text messages are sent to protocol-2 clients only (protocol 1's text
//    message layout differs and no client here speaks it).
//  - A client whose socket does not take a message within
//    Config::send_timeout is dropped, as the controller drops a client that
//    does not read; one over max_clients is accepted and closed at once.
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "binpick/driver/rtde.hpp"
#include "binpick/driver/tcp.hpp"

namespace binpick::serve {

namespace rtde = driver::rtde;
using driver::Milliseconds;

class RtdeServer {
 public:
  struct Config {
    std::uint16_t port = 0;               ///< 0: a free port (see port()); 30004 for the real one
    std::string address = "127.0.0.1";    ///< "0.0.0.0" to serve other machines
    /// Simulated seconds per real second, > 0 and finite: at 4 a client's
    /// 125 Hz recipe gets 500 packages per real second, each 8 ms of
    /// simulated time apart.
    double time_scale = 1.0;              ///< simulated seconds a wall second, [0.001, 1000]
    int max_clients = 8;                  ///< connections served at once, >= 1
    /// The 'v' reply; by default a CB3 3.15 build.
    rtde::ControllerVersion controller_version{3, 15, 8, 106339};
    /// How long one message may wait for a client's socket before the
    /// client is dropped, >= 1 ms.
    Milliseconds send_timeout{500};

    /// Throws std::invalid_argument naming the bad field.
    void validate() const;
  };

  /// Starts listening and serving. Throws std::invalid_argument for a bad
  /// config, driver::ConnectionError when the address cannot be listened on.
  explicit RtdeServer(const Config& config);
  RtdeServer() : RtdeServer(Config{}) {}
  /// Closes every connection and joins the threads: within about 50 ms,
  /// unless a send is waiting on a client (at most send_timeout more).
  ~RtdeServer();
  RtdeServer(const RtdeServer&) = delete;
  RtdeServer& operator=(const RtdeServer&) = delete;

  /// The port it listens on.
  std::uint16_t port() const { return port_; }
  /// "address:port".
  std::string endpoint() const;
  const Config& config() const { return config_; }

  /// Replaces the values of these outputs (the others keep theirs; outputs
  /// never published read as zero). One call is one consistent state: no
  /// package mixes two calls. Throws std::invalid_argument naming an
  /// unknown output or a value of the wrong type (nothing is changed then).
  void publish(const std::map<std::string, rtde::Value>& values);
  /// The latest value a client wrote to this input; nullopt if none did.
  /// Throws std::invalid_argument for a name that is not an input.
  std::optional<rtde::Value> input(const std::string& name) const;

  /// false: started clients get no data packages (a stale stream); true
  /// (the default) resumes them.
  void set_streaming(bool streaming);
  /// Sends this text message to every connected protocol-2 client.
  void send_text(const rtde::TextMessage& text);
  /// Closes every connection open now (a fault: the controller dropped its
  /// clients); later ones are served as usual.
  void disconnect_all();

  /// Connections served now.
  int clients() const;

 private:
  struct Connection;
  void accept_loop();
  void serve(Connection& connection);
  void handle(Connection& connection, const rtde::Message& message);
  void setup_outputs(Connection& connection, const rtde::Message& message, rtde::Writer& reply);
  void setup_inputs(Connection& connection, const rtde::Message& message, rtde::Writer& reply);
  void store_inputs(Connection& connection, const rtde::Message& message);
  void send_package(Connection& connection);
  void tell(Connection& connection, const std::string& text);
  void release_inputs(int connection_id);

  Config config_;
  driver::TcpListener listener_;
  std::uint16_t port_ = 0;

  mutable std::mutex mutex_;  ///< guards everything below but stop_
  std::map<std::string, rtde::Value> outputs_;
  std::map<std::string, rtde::Value> inputs_;
  std::map<std::string, int> input_owners_;  ///< input name -> connection id
  bool streaming_ = true;
  std::atomic<int> drops_{0};  ///< disconnect_all() calls so far
  std::vector<std::shared_ptr<Connection>> connections_;
  int next_connection_id_ = 1;

  std::atomic<bool> stop_{false};
  std::thread accept_thread_;  ///< last: starts after everything above exists
};

}  // namespace binpick::serve
