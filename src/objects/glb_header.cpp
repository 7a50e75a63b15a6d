#include "binpick/objects/glb_header.hpp"

#include <stdexcept>
#include <string>

#include "shown.hpp"

namespace binpick::objects {

namespace {

constexpr std::uint32_t kJson = 0x4E4F534A;  // "JSON", little-endian

std::uint32_t u32(std::string_view file, std::uint64_t at) {
  std::uint32_t v = 0;
  for (int i = 3; i >= 0; --i) v = (v << 8) | static_cast<unsigned char>(file[at + static_cast<std::uint64_t>(i)]);
  return v;
}

// A chunk type as its four characters (bytes outside printable ASCII as \xNN).
std::string type_name(std::uint32_t type) {
  std::string s;
  for (int i = 0; i < 4; ++i) s += static_cast<char>((type >> (8 * i)) & 0xffu);
  return detail::shown(s);
}

[[noreturn]] void bad(const std::string& what) { throw std::invalid_argument("GLB " + what); }

}  // namespace

GlbHeader read_glb_header(std::string_view file) {
  if (file.substr(0, kGlbMagic.size()) != kGlbMagic) bad("file: does not start with \"glTF\"");
  if (file.size() < 12) bad("file of " + std::to_string(file.size()) + " bytes: shorter than its 12-byte header");
  GlbHeader h;
  h.version = u32(file, 4);
  h.length = u32(file, 8);
  const std::uint64_t header = h.version == 1 ? 20 : 12;
  if (h.version != 1 && h.version != 2)
    bad("version " + std::to_string(h.version) + ": binpick reads binary glTF versions 1 and 2");
  if (h.length < header || h.length > file.size())
    bad("header claims " + std::to_string(h.length) + " bytes in all, but the file has " + std::to_string(file.size()) +
        (h.length < header ? " (and the header alone takes " + std::to_string(header) + ")" : std::string()));
  if (h.version == 1) {
    const GlbChunk content{u32(file, 16), header, u32(file, 12)};
    if (content.length > h.length - header)
      bad("content claims " + std::to_string(content.length) + " bytes, but only " +
          std::to_string(h.length - header) + " follow the header");
    if (content.type != 0) bad("content format " + std::to_string(content.type) + ": expected 0 (JSON)");
    h.chunks.push_back(content);
    return h;
  }
  for (std::uint64_t at = header; at < h.length;) {
    const std::string where = "chunk " + std::to_string(h.chunks.size()) + " at byte " + std::to_string(at);
    if (h.length - at < 8) bad(where + ": its 8-byte header runs past the file's " + std::to_string(h.length) + " bytes");
    GlbChunk c{u32(file, at + 4), at + 8, u32(file, at)};
    if (c.length > h.length - c.offset)
      bad(where + " ('" + type_name(c.type) + "') claims " + std::to_string(c.length) + " bytes, but only " +
          std::to_string(h.length - c.offset) + " follow it");
    if (h.chunks.empty() && c.type != kJson) bad("first chunk is '" + type_name(c.type) + "', not JSON");
    h.chunks.push_back(c);
    at = c.offset + c.length;
  }
  if (h.chunks.empty()) bad("file has no chunks: a glTF 2.0 binary needs its JSON chunk");
  return h;
}

}  // namespace binpick::objects
