// libFuzzer target: the virtual cell's RTDE server (binpick serve's port
// 30004) reading what a client sends: protocol version requests, output and
// input recipe setups, start and pause, input data packages, and anything
// else. One server for the whole run; each input is one client's whole
// stream over loopback TCP, after which the client hangs up and reads what
// the server answered until it closes. The server must answer or drop the
// client, never crash, leak or hang (a timeout is a finding).
#include <cstddef>
#include <cstdint>

#include "binpick/serve/rtde_server.hpp"
#include "loopback_client.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static binpick::serve::RtdeServer server([] {
    binpick::serve::RtdeServer::Config config;
    config.time_scale = 8.0;  // started clients get packages at 1 kHz
    return config;
  }());
  binpick::fuzz::send_as_client(server.port(), data, size);
  return 0;
}
