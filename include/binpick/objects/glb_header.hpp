// The header and chunk table of a binary glTF (.glb) file, read by binpick
// before assimp sees the file.
//
// Debian's assimp 5.2.5 allocates and clears whatever the JSON chunk's length
// claims (1.8 GB for a 618-byte file, found by fuzz_mesh_import) before it
// reads the chunk. import_mesh() therefore refuses a file starting with the
// GLB magic "glTF" (which assimp reads as binary glTF whatever its extension)
// whose header or chunks claim more bytes than the file has, before any
// allocation. The layout is Khronos's: glTF 2.0 (section "GLB File Format
// Specification") a 12-byte header (magic, version 2, total length; uint32
// little-endian) then chunks of (length, type, data), the first one JSON;
// glTF 1.0's binary extension (KHR_binary_glTF) a 20-byte header (magic,
// version 1, total length, content length, content format 0 = JSON).
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

namespace binpick::objects {

struct GlbChunk {
  std::uint32_t type = 0;    ///< 0x4E4F534A "JSON", 0x004E4942 "BIN\0"; in version 1, the content (0: JSON)
  std::uint64_t offset = 0;  ///< of the chunk's data in the file
  std::uint32_t length = 0;  ///< of the chunk's data
};

struct GlbHeader {
  std::uint32_t version = 2;
  std::uint32_t length = 0;       ///< the total length the header claims, at most the file's
  std::vector<GlbChunk> chunks;   ///< version 1: one, the content
};

/// The bytes a file must start with to be read as binary glTF.
inline constexpr std::string_view kGlbMagic = "glTF";

/// Reads the header and the chunks at the start of `file` (the whole file's
/// bytes) and checks that every length fits in the file. Throws
/// std::invalid_argument saying which length claims how much.
GlbHeader read_glb_header(std::string_view file);

}  // namespace binpick::objects
