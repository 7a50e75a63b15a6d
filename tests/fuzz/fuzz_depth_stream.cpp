// libFuzzer target: the depth stream's text lines and frame bytes as the
// driver reads them from the depth server. The first line is taken for a
// greeting and a frame header; the rest for the frame's bytes at the
// header's size. A refusal is std::invalid_argument (documented); what
// parses must format back to a line that parses the same.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "binpick/driver/depth_stream.hpp"

namespace ds = binpick::driver::depth_stream;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view all(reinterpret_cast<const char*>(data), size);
  const std::size_t end = all.find('\n');
  const std::string_view line = all.substr(0, end);
  const std::string_view rest = end == std::string_view::npos ? std::string_view() : all.substr(end + 1);
  try {
    const ds::Greeting g = ds::parse_greeting(line);
    (void)ds::format_greeting(g.width, g.height);
  } catch (const std::invalid_argument&) {
  }
  try {
    const ds::FrameHeader h = ds::parse_frame_header(line);
    const ds::FrameHeader again = ds::parse_frame_header(ds::format_frame_header(h));
    if (again.sequence != h.sequence || again.width != h.width || again.height != h.height || again.bytes != h.bytes)
      std::abort();
    if (rest.size() == h.bytes) (void)ds::decode_millimetres(rest.data(), rest.size(), h.width, h.height);
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
