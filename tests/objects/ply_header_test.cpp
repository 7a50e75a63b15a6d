// The PLY header check that runs before assimp (ply_header.hpp): a header
// assimp would loop on or allocate for without bound is refused, saying why.
#include "binpick/objects/ply_header.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace bo = binpick::objects;

namespace {

const std::string kTriangleAscii =
    "ply\nformat ascii 1.0\ncomment made by hand\nelement vertex 3\nproperty float x\nproperty float y\n"
    "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n3 0 1 2";

std::string error_of(const std::string& file) {
  try {
    (void)bo::read_ply_header(file);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(PlyHeader, AWellFormedHeaderIsReadWithItsElements) {
  const bo::PlyHeader h = bo::read_ply_header(kTriangleAscii);
  EXPECT_EQ(h.format, bo::PlyFormat::kAscii);
  ASSERT_EQ(h.elements.size(), 2u);
  EXPECT_EQ(h.elements[0].name, "vertex");
  EXPECT_EQ(h.elements[0].count, 3u);
  EXPECT_EQ(h.elements[0].min_bytes, 6u);  // three values of "0 "
  EXPECT_EQ(h.elements[1].name, "face");
  EXPECT_EQ(h.elements[1].min_bytes, 2u);
  EXPECT_EQ(kTriangleAscii.substr(h.size_bytes, 5), "0 0 0");

  // Binary, CRLF line ends: 3 vertices of 3 floats, 1 face of a uchar count and 3 ints.
  const std::string binary_header =
      "ply\r\nformat binary_little_endian 1.0\r\nelement vertex 3\r\nproperty float32 x\r\nproperty float32 y\r\n"
      "property float32 z\r\nelement face 1\r\nproperty list uint8 int32 vertex_indices\r\nend_header\r\n";
  const bo::PlyHeader b = bo::read_ply_header(binary_header + std::string(3 * 12 + 1 + 12, '\0'));
  EXPECT_EQ(b.format, bo::PlyFormat::kBinaryLittleEndian);
  EXPECT_EQ(b.elements[0].min_bytes, 12u);
  EXPECT_EQ(b.elements[1].min_bytes, 1u);  // the list's count; its items may be none
  EXPECT_EQ(b.size_bytes, binary_header.size());
}

// Found by fuzz_mesh_import: without end_header, Debian's assimp 5.2.5 seeks
// forever (tests/fuzz/regressions/mesh_import/ply_no_end_header_loops_forever and ply_in_a_gltf_loops_forever).
TEST(PlyHeader, AHeaderWithoutEndHeaderIsRefused) {
  std::string file = kTriangleAscii;
  file.replace(file.find("end_header"), 10, "end_headar");
  EXPECT_EQ(error_of(file), "PLY header line 10: unknown keyword 'end_headar'");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 0\n"), "PLY header has no end_header line");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n0.5\n"),
            "PLY header line 5: data before end_header (the header has no end_header line?)");
  EXPECT_EQ(error_of("solid cube"), "not a PLY file: no line ends");
}

// Found by fuzz_mesh_import: assimp allocates what the count claims (4.8 GB for
// 400 million vertices in a 200-byte file).
TEST(PlyHeader, AnElementThatCannotFitInTheFileIsRefusedBeforeAnyAllocation) {
  const std::string head =
      "ply\nformat binary_little_endian 1.0\nelement vertex 400000000\nproperty float x\nproperty float y\n"
      "property float z\nend_header\n";
  EXPECT_EQ(error_of(head + std::string(40, '\0')),
            "PLY element 'vertex' claims 400000000 entries of at least 12 bytes, but only 40 bytes follow the header");
  // Exactly enough bytes is fine; one short is not.
  const std::string three = "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty double x\nend_header\n";
  EXPECT_EQ(error_of(three + std::string(24, '\0')), "no error");
  EXPECT_NE(error_of(three + std::string(23, '\0')).find("claims 3 entries of at least 8 bytes"), std::string::npos);
  // ASCII: two characters a value at least (the last one needs no separator).
  std::string ascii = kTriangleAscii;
  ascii.replace(ascii.find("vertex 3"), 8, "vertex 5");  // 5 x 6 + 1 x 2 > 26
  EXPECT_NE(error_of(ascii).find("'vertex' claims 5 entries"), std::string::npos);
  // The counts of all elements add up.
  std::string faces = kTriangleAscii;
  faces.replace(faces.find("face 1"), 6, "face 5");  // 3 x 6 + 5 x 2 > 26
  EXPECT_NE(error_of(faces).find("'face' claims 5 entries"), std::string::npos);
  EXPECT_NE(error_of("ply\nformat ascii 1.0\nelement vertex 99999999999999999999\nend_header\n").find("too large"),
            std::string::npos);
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement empty 5\nend_header\n"), "PLY element 'empty' has no properties");
}

TEST(PlyHeader, EveryMalformedLineIsNamedWithWhatIsWrong) {
  EXPECT_EQ(error_of("PLY\nformat ascii 1.0\nend_header\n"), "not a PLY file: the first line is not 'ply'");
  EXPECT_EQ(error_of("ply\nformat ascii 2.0\nend_header\n"), "PLY header line 2: expected 'format FORMAT 1.0'");
  EXPECT_EQ(error_of("ply\nformat utf8 1.0\nend_header\n"),
            "PLY header line 2: unknown format 'utf8' (ascii, binary_little_endian or binary_big_endian)");
  EXPECT_EQ(error_of("ply\nelement vertex 1\nformat ascii 1.0\nend_header\n"),
            "PLY header line 2: 'element' before the format line");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nformat ascii 1.0\nend_header\n"), "PLY header line 3: a second format line");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nproperty float x\nend_header\n"),
            "PLY header line 3: a property before any element");
  // The misspelt type fuzz_mesh_import found, its byte shown escaped.
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex 1\nproperty floa\xf4 z\nend_header\n0\n"),
            "PLY header line 4: unknown property type 'floa\\xf4'");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement face 1\nproperty list float int v\nend_header\n0\n"),
            "PLY header line 4: list count type 'float' is not an integer type");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nelement vertex -1\nend_header\n"),
            "PLY header line 3: element count '-1' is not a whole number");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\n\nend_header\n"), "PLY header line 3: empty line");
  EXPECT_EQ(error_of("ply\nformat ascii 1.0\nend_header please\n"), "PLY header line 3: words after end_header");
}
