// The header of a PLY file, read by binpick before assimp sees the file.
//
// Debian's assimp 5.2.5 loops forever on a PLY header without an end_header
// line and allocates whatever an element count claims (400 million vertices:
// a 4.8 GB allocation for a 200-byte file), both found by fuzz_mesh_import.
// import_mesh() therefore refuses a file starting with "ply" (which assimp
// reads as PLY whatever its extension) whose header is not well formed, or
// whose elements could not fit in the bytes after it, before any allocation.
// The grammar is the PLY format's (G. Turk, 1994): "ply", one "format" line,
// then "comment", "obj_info", "element NAME COUNT" and "property TYPE NAME" /
// "property list COUNT_TYPE ITEM_TYPE NAME" lines, then "end_header".
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace binpick::objects {

enum class PlyFormat { kAscii, kBinaryLittleEndian, kBinaryBigEndian };

struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  /// The fewest bytes one element can take: the scalar properties' sizes plus
  /// each list's count (binary), or two characters a value (ASCII: a digit
  /// and a separator).
  std::uint64_t min_bytes = 0;
};

struct PlyHeader {
  PlyFormat format = PlyFormat::kAscii;
  std::vector<PlyElement> elements;
  std::size_t size_bytes = 0;  ///< the header's length, end_header's line end included
};

/// Reads the header at the start of `file` (the whole file's bytes) and
/// checks that every element fits in what follows it. Throws
/// std::invalid_argument saying what is wrong (the line, the word, or the
/// element and its claimed count). Reads nothing past end_header.
PlyHeader read_ply_header(std::string_view file);

}  // namespace binpick::objects
