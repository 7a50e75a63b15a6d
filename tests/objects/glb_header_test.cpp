// The binary glTF header check that runs before assimp (glb_header.hpp): a
// header or chunk claiming more bytes than the file has is refused, saying
// which and how many.
#include "binpick/objects/glb_header.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace bo = binpick::objects;

namespace {

std::string le32(std::uint32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[static_cast<std::size_t>(i)] = static_cast<char>((v >> (8 * i)) & 0xffu);
  return s;
}

// A glTF 2.0 binary: the header, then chunks of (type, data).
std::string glb(const std::string& json, const std::string& bin = "", std::uint32_t version = 2) {
  std::string chunks = le32(static_cast<std::uint32_t>(json.size())) + "JSON" + json;
  if (!bin.empty()) chunks += le32(static_cast<std::uint32_t>(bin.size())) + std::string("BIN\0", 4) + bin;
  return "glTF" + le32(version) + le32(static_cast<std::uint32_t>(12 + chunks.size())) + chunks;
}

std::string error_of(const std::string& file) {
  try {
    (void)bo::read_glb_header(file);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(GlbHeader, TheFuzzCorpusTetrahedronReadsAsAJsonAndABinChunk) {
  // tests/fuzz/corpus/mesh_import/tetra.glb: its first byte picks the extension.
  std::ifstream in(BINPICK_SOURCE_DIR "/tests/fuzz/corpus/mesh_import/tetra.glb", std::ios::binary);
  const std::string file = std::string(std::istreambuf_iterator<char>(in), {}).substr(1);
  ASSERT_EQ(file.size(), 596u);
  const bo::GlbHeader h = bo::read_glb_header(file);
  EXPECT_EQ(h.version, 2u);
  EXPECT_EQ(h.length, 596u);
  ASSERT_EQ(h.chunks.size(), 2u);
  EXPECT_EQ(h.chunks[0].type, 0x4E4F534Au);
  EXPECT_EQ(h.chunks[0].offset, 20u);
  EXPECT_EQ(file.substr(20, 9), "{\"asset\":");
  EXPECT_EQ(h.chunks[1].type, 0x004E4942u);
  EXPECT_EQ(h.chunks[1].offset + h.chunks[1].length, 596u);
}

// Found by fuzz_mesh_import (tests/fuzz/regressions/mesh_import/glb_chunk_length_allocates_1_8_GB):
// assimp allocated and cleared the 1.8 GB the JSON chunk's length claimed in a 618-byte file.
TEST(GlbHeader, ALengthThatCannotFitInTheFileIsRefusedBeforeAnyAllocation) {
  std::string huge = glb("{\"asset\":{\"version\":\"2.0\"}}");
  huge.replace(12, 4, le32(0x6d613c00));
  EXPECT_EQ(error_of(huge), "GLB chunk 0 at byte 12 ('JSON') claims 1835088896 bytes, but only 27 follow it");
  std::string total = glb("{}");
  total.replace(8, 4, le32(100000));
  EXPECT_EQ(error_of(total), "GLB header claims 100000 bytes in all, but the file has 22");
  // A BIN chunk as well; a chunk header cut short.
  EXPECT_EQ(error_of(glb("{}", std::string(8, '\0'))), "no error");
  std::string cut = glb("{}");
  cut.replace(8, 4, le32(26));
  EXPECT_EQ(error_of(cut + std::string("BIN\0", 4)), "GLB chunk 1 at byte 22: its 8-byte header runs past the file's 26 bytes");
  // glTF 1.0's binary header: the content's length must fit too.
  std::string v1 = "glTF" + le32(1) + le32(24) + le32(5) + le32(0) + "{}  ";
  EXPECT_EQ(error_of(v1), "GLB content claims 5 bytes, but only 4 follow the header");
}

TEST(GlbHeader, OtherMalformedHeadersAreRefusedSayingWhat) {
  EXPECT_EQ(error_of("glTF\x02"), "GLB file of 5 bytes: shorter than its 12-byte header");
  EXPECT_EQ(error_of(glb("{}", "", 3)), "GLB version 3: binpick reads binary glTF versions 1 and 2");
  std::string bin_first = glb("{}");
  bin_first.replace(16, 4, std::string("BIN\0", 4));
  EXPECT_EQ(error_of(bin_first), "GLB first chunk is 'BIN\\x00', not JSON");
  EXPECT_EQ(error_of("glTF" + le32(2) + le32(12)), "GLB file has no chunks: a glTF 2.0 binary needs its JSON chunk");
  EXPECT_EQ(error_of("solid cube\n"), "GLB file: does not start with \"glTF\"");
}
