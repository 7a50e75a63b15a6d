#include "binpick/io/depth_io.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <cstdint>
#include <cstring>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "binpick/io/error.hpp"
#include "io/io_test_util.hpp"

namespace binpick::io {
namespace {

using test::expect_input_error;
using test::TempDir;
using Bytes = std::vector<std::uint8_t>;

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
constexpr float kInf = std::numeric_limits<float>::infinity();

/// A small depth image with a ramp of valid depths and a few invalid pixels.
DepthImage ramp(int rows = 6, int cols = 8) {
  DepthImage depth(rows, cols);
  for (int r = 0; r < rows; ++r) {
    for (int c = 0; c < cols; ++c) depth(r, c) = 0.5f + 0.123f * static_cast<float>(r * cols + c);
  }
  depth(0, 0) = 0.0f;
  depth(2, 3) = kNaN;
  return depth;
}

Bytes encode(const std::string& extension, const cv::Mat& image) {
  Bytes bytes;
  EXPECT_TRUE(cv::imencode(extension, image, bytes));
  return bytes;
}

/// A .npy file from its header dictionary text and raw data.
Bytes npy(const std::string& dict, const Bytes& data, int major = 1) {
  std::string header = dict;
  const std::size_t prefix = major == 1 ? 10 : 12;
  header.append((64 - (prefix + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  Bytes out = {0x93, 'N', 'U', 'M', 'P', 'Y', static_cast<std::uint8_t>(major), 0};
  const std::size_t n = header.size();
  out.push_back(static_cast<std::uint8_t>(n & 0xff));
  out.push_back(static_cast<std::uint8_t>((n >> 8) & 0xff));
  if (major != 1) {
    out.push_back(static_cast<std::uint8_t>((n >> 16) & 0xff));
    out.push_back(static_cast<std::uint8_t>((n >> 24) & 0xff));
  }
  out.insert(out.end(), header.begin(), header.end());
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

Bytes float_data(const std::vector<float>& values) {
  Bytes out(values.size() * 4);
  std::memcpy(out.data(), values.data(), out.size());  // the test host is little-endian
  return out;
}

TEST(DepthIo, Png16RoundTripInMillimetres) {
  TempDir dir;
  const DepthImage depth = ramp();
  const std::string path = dir.write("depth.png", encode_depth_png(depth));
  const DepthImage read = read_depth(path);
  ASSERT_EQ(read.size(), depth.size());
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      if (!is_valid_depth(depth(r, c))) {
        EXPECT_EQ(read(r, c), 0.0f) << r << "," << c;  // NaN is written as 0 counts
      } else {
        const float expected = static_cast<float>(std::round(depth(r, c) / 0.001) * 0.001);
        EXPECT_FLOAT_EQ(read(r, c), expected) << r << "," << c;
        EXPECT_NEAR(read(r, c), depth(r, c), 0.0005 + 1e-6);
      }
    }
  }
}

TEST(DepthIo, Png16RoundTripInTenthsOfMillimetres) {
  TempDir dir;
  DepthImage depth = ramp();
  depth(5, 7) = 6.5f;  // 65000 counts of 0.1 mm: still fits
  const std::string path = dir.write("depth.png", encode_depth_png(depth, 0.0001));
  const DepthImage read = read_depth(path, DepthReadOptions{0.0001});
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      if (is_valid_depth(depth(r, c))) {
        EXPECT_NEAR(read(r, c), depth(r, c), 0.00005 + 1e-6) << r << "," << c;
      } else {
        EXPECT_EQ(read(r, c), 0.0f);
      }
    }
  }
  // Read with the default 1 mm unit, the same counts are 10x too deep.
  EXPECT_NEAR(read_depth(path)(5, 7), 65.0f, 1e-3);
}

TEST(DepthIo, PngHandWrittenCountsAreScaled) {
  TempDir dir;
  cv::Mat1w counts(2, 3, std::uint16_t{0});
  counts(0, 1) = 1234;
  counts(1, 2) = 65535;
  const DepthImage read = read_depth(dir.write("counts.PNG", encode(".png", counts)));
  EXPECT_EQ(read(0, 0), 0.0f);
  EXPECT_FLOAT_EQ(read(0, 1), 1.234f);
  EXPECT_FLOAT_EQ(read(1, 2), 65.535f);
}

TEST(DepthIo, EncodeDepthPngRejectsWhatDoesNotFit) {
  DepthImage depth(2, 2, 1.0f);
  depth(1, 1) = 70.0f;  // 70000 mm
  EXPECT_THROW(encode_depth_png(depth), std::invalid_argument);
  depth(1, 1) = -1.0f;
  EXPECT_THROW(encode_depth_png(depth), std::invalid_argument);
  depth(1, 1) = kInf;
  EXPECT_THROW(encode_depth_png(depth), std::invalid_argument);
  depth(1, 1) = 1.0f;
  EXPECT_THROW(encode_depth_png(depth, 0.0), std::invalid_argument);
  EXPECT_THROW(encode_depth_png(DepthImage()), std::invalid_argument);
}

TEST(DepthIo, TiffFloatRoundTripKeepsNaNAsInvalid) {
  TempDir dir;
  const DepthImage depth = ramp();
  for (const std::string name : {"depth.tif", "depth.tiff"}) {
    const std::string path = dir.file(name);
    ASSERT_TRUE(cv::imwrite(path, depth));
    const DepthImage read = read_depth(path);
    ASSERT_EQ(read.size(), depth.size());
    for (int r = 0; r < depth.rows; ++r) {
      for (int c = 0; c < depth.cols; ++c) {
        if (std::isnan(depth(r, c))) {
          EXPECT_TRUE(std::isnan(read(r, c)));
          EXPECT_FALSE(is_valid_depth(read(r, c)));
        } else {
          EXPECT_EQ(read(r, c), depth(r, c)) << r << "," << c;  // bit exact
        }
      }
    }
  }
}

TEST(DepthIo, NpyFloat32RoundTrip) {
  TempDir dir;
  const DepthImage depth = ramp(5, 7);
  const std::string path = dir.write("depth.npy", encode_npy(depth));
  const DepthImage read = read_depth(path);
  ASSERT_EQ(read.rows, 5);
  ASSERT_EQ(read.cols, 7);
  for (int r = 0; r < depth.rows; ++r) {
    for (int c = 0; c < depth.cols; ++c) {
      if (std::isnan(depth(r, c))) {
        EXPECT_TRUE(std::isnan(read(r, c)));
      } else {
        EXPECT_EQ(read(r, c), depth(r, c));
      }
    }
  }
}

TEST(DepthIo, NpyUint16RoundTripWithUnit) {
  TempDir dir;
  cv::Mat1w counts(3, 4);
  for (int i = 0; i < 12; ++i) counts(i / 4, i % 4) = static_cast<std::uint16_t>(i * 5000);
  const std::string path = dir.write("counts.npy", encode_npy(counts));
  const DepthImage mm = read_depth(path);
  const DepthImage tenth = read_depth(path, DepthReadOptions{0.0001});
  for (int i = 0; i < 12; ++i) {
    EXPECT_FLOAT_EQ(mm(i / 4, i % 4), static_cast<float>(i * 5000 * 0.001));
    EXPECT_FLOAT_EQ(tenth(i / 4, i % 4), static_cast<float>(i * 5000 * 0.0001));
  }
}

/// The data bytes of a little-endian array of `T` (the test hosts are little-endian,
/// checked below).
template <typename T>
Bytes raw(const std::vector<T>& values) {
  Bytes out(values.size() * sizeof(T));
  std::memcpy(out.data(), values.data(), out.size());
  return out;
}

TEST(DepthIo, NpyWithAChannelAxisAndFloat64AreRead) {
  ASSERT_EQ(raw(std::vector<std::uint16_t>{1})[0], 1) << "these .npy fixtures assume a little-endian host";
  TempDir dir;
  // (H, W, 1) float32: as a data set that keeps a channel axis writes it.
  const std::string hw1 = dir.write(
      "hw1.npy", npy("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3, 1), }",
                     raw(std::vector<float>{0.5f, 0.6f, 0.7f, 0.8f, 0.0f, 1.0f})));
  const DepthImage a = read_depth(hw1);
  ASSERT_EQ(a.rows, 2);
  ASSERT_EQ(a.cols, 3);
  EXPECT_EQ(a(0, 1), 0.6f);
  EXPECT_EQ(a(1, 2), 1.0f);
  // float64 metres, (H, W) and (H, W, 1).
  const std::vector<double> metres = {0.5, 0.25, 0.0, 1.125};
  for (const std::string shape : {"(2, 2)", "(2, 2, 1)"}) {
    const std::string f8 = dir.write(
        "f8.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': " + shape + ", }", raw(metres)));
    const DepthImage b = read_depth(f8);
    ASSERT_EQ(b.rows, 2) << shape;
    EXPECT_EQ(b(0, 0), 0.5f);
    EXPECT_EQ(b(0, 1), 0.25f);
    EXPECT_EQ(b(1, 0), 0.0f);
    EXPECT_EQ(b(1, 1), 1.125f);
  }
  EXPECT_EQ(read_depth(dir.write("f8_encoded.npy", encode_npy(cv::Mat1d(1, 2, 0.75))))(0, 1), 0.75f);
  // uint16 counts (H, W, 1) in 0.1 mm.
  const std::string u2 = dir.write(
      "u2.npy", npy("{'descr': '<u2', 'fortran_order': False, 'shape': (1, 2, 1), }",
                    raw(std::vector<std::uint16_t>{12345, 0})));
  EXPECT_FLOAT_EQ(read_depth(u2, DepthReadOptions{0.0001})(0, 0), 1.2345f);
  // A float64 past float's range is refused as infinite, not read as a wrong number.
  const std::string huge = dir.write(
      "huge.npy", npy("{'descr': '<f8', 'fortran_order': False, 'shape': (1, 2), }", raw(std::vector<double>{1e300, 1})));
  expect_input_error([&] { read_depth(huge); }, huge, "infinite");
}

TEST(DepthIo, MasksFromPngAndNpyAreNonZeroInside) {
  TempDir dir;
  cv::Mat1b mask8(3, 4, uchar{0});
  mask8(1, 2) = 1;
  mask8(2, 3) = 200;
  cv::Mat1w labels16(3, 4, std::uint16_t{0});
  labels16(0, 0) = 7;
  labels16(2, 1) = 60000;
  const auto inside = [](const cv::Mat1b& m) {
    std::vector<int> at;
    for (int i = 0; i < m.rows * m.cols; ++i) {
      if (m(i / m.cols, i % m.cols) != 0) {
        EXPECT_EQ(m(i / m.cols, i % m.cols), 255);
        at.push_back(i);
      }
    }
    return at;
  };
  EXPECT_EQ(inside(read_mask(dir.write("m8.png", encode(".png", mask8)))), (std::vector<int>{6, 11}));
  EXPECT_EQ(inside(read_mask(dir.write("m16.png", encode(".png", labels16)))), (std::vector<int>{0, 9}));
  EXPECT_EQ(inside(read_mask(dir.write("m.npy", encode_npy(mask8)))), (std::vector<int>{6, 11}));
  const std::string bools = dir.write(
      "b1.npy", npy("{'descr': '|b1', 'fortran_order': False, 'shape': (1, 3, 1), }", Bytes{0, 1, 1}));
  EXPECT_EQ(inside(read_mask(bools)), (std::vector<int>{1, 2}));
  const std::string u2 = dir.write("u2.npy", encode_npy(labels16));
  EXPECT_EQ(inside(read_mask(u2)), (std::vector<int>{0, 9}));
}

TEST(DepthIo, BadMasksAreRefusedNamingTheFile) {
  TempDir dir;
  const std::string colour = dir.write("colour.png", encode(".png", cv::Mat3b(2, 2, cv::Vec3b(1, 2, 3))));
  expect_input_error([&] { read_mask(colour); }, colour, "expected one channel");
  const std::string empty = dir.write("empty.png", encode(".png", cv::Mat1b(2, 2, uchar{0})));
  expect_input_error([&] { read_mask(empty); }, empty, "no non-zero pixel");
  const std::string f4 = dir.write("f4.npy", encode_npy(cv::Mat1f(2, 2, 1.0f)));
  expect_input_error([&] { read_mask(f4); }, f4, "dtype '<f4'");
  const std::string tiff = dir.write("mask.tiff", encode(".tiff", cv::Mat1b(2, 2, uchar{1})));
  expect_input_error([&] { read_mask(tiff); }, tiff, "unknown extension '.tiff'");
  const std::string missing = dir.file("missing.png");
  expect_input_error([&] { read_mask(missing); }, missing, "file not found");
  const std::string junk = dir.write("junk.png", std::string("not a png"));
  expect_input_error([&] { read_mask(junk); }, junk, "no PNG signature");
}

TEST(DepthIo, EncodeNpyHeaderIsAlignedAndC) {
  const Bytes bytes = encode_npy(cv::Mat1f(2, 3, 1.0f));
  ASSERT_GT(bytes.size(), 10u);
  const std::size_t header = bytes[8] | (bytes[9] << 8);
  EXPECT_EQ((10 + header) % 64, 0u);
  EXPECT_EQ(bytes.size(), 10 + header + 2 * 3 * 4);
  const std::string text(bytes.begin() + 10, bytes.begin() + 10 + static_cast<long>(header));
  EXPECT_NE(text.find("'descr': '<f4'"), std::string::npos) << text;
  EXPECT_NE(text.find("'fortran_order': False"), std::string::npos) << text;
  EXPECT_NE(text.find("'shape': (2, 3)"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
  EXPECT_THROW(encode_npy(cv::Mat1s(2, 2)), std::invalid_argument);
  EXPECT_THROW(encode_npy(cv::Mat2f(2, 2)), std::invalid_argument);
}

TEST(DepthIo, NpyVersion2AndDoubleQuotedHeaderAreRead) {
  TempDir dir;
  const std::string path =
      dir.write("v2.npy", npy("{\"descr\": \"<f4\", \"shape\": (1, 2), \"fortran_order\": False}",
                              float_data({1.5f, 2.5f}), 2));
  const DepthImage read = read_depth(path);
  ASSERT_EQ(read.size(), cv::Size(2, 1));
  EXPECT_EQ(read(0, 0), 1.5f);
  EXPECT_EQ(read(0, 1), 2.5f);
}

std::uint32_t crc32(const std::uint8_t* p, std::size_t n) {
  std::uint32_t c = 0xffffffffu;
  for (std::size_t i = 0; i < n; ++i) {
    c ^= p[i];
    for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xedb88320u & (0u - (c & 1u)));
  }
  return ~c;
}

void put_be32(Bytes& b, std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) b[at + static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(v >> (24 - 8 * i));
}

/// A little-endian TIFF of one strip of 32-bit float samples whose header
/// says width x height, with `data` as its pixels.
Bytes float_tiff(std::uint32_t width, std::uint32_t height, const Bytes& data) {
  const std::vector<std::array<std::uint32_t, 4>> entries = {
      {256, 4, 1, width}, {257, 4, 1, height}, {258, 3, 1, 32},  {259, 3, 1, 1},
      {262, 3, 1, 1},     {273, 4, 1, 0},      {277, 3, 1, 1},   {278, 4, 1, height},
      {279, 4, 1, static_cast<std::uint32_t>(data.size())},     {339, 3, 1, 3}};
  Bytes out = {'I', 'I', 42, 0, 8, 0, 0, 0};
  auto le = [&](std::uint32_t v, int n) {
    for (int i = 0; i < n; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  };
  const auto data_at = static_cast<std::uint32_t>(8 + 2 + 12 * entries.size() + 4);
  le(static_cast<std::uint32_t>(entries.size()), 2);
  for (const auto& e : entries) {
    le(e[0], 2);
    le(e[1], 2);
    le(e[2], 4);
    le(e[0] == 273 ? data_at : e[3], 4);
  }
  le(0, 4);
  out.insert(out.end(), data.begin(), data.end());
  return out;
}

// A 100-byte file can claim a 16 GB image (seen while fixing the leak that
// fuzz_depth_file found in the PNG decoder): the size is refused from the
// header, before pixel memory is allocated.
TEST(DepthIo, AHeaderClaimingAHugeImageIsRefusedBeforeItsPixelsAreAllocated) {
  TempDir dir;
  Bytes png = encode(".png", cv::Mat1w(3, 4, std::uint16_t{1000}));
  ASSERT_EQ(std::string(png.begin() + 12, png.begin() + 16), "IHDR");
  put_be32(png, 16, 60000);  // width
  put_be32(png, 20, 60000);  // height
  put_be32(png, 29, crc32(png.data() + 12, 17));
  const std::string big_png = dir.write("big.png", png);
  expect_input_error([&] { read_depth(big_png); }, big_png, "60000 x 60000 px is over the 16384 px a side");
  const std::string wide_png = dir.write("wide.png", [&] {
    Bytes b = png;
    put_be32(b, 16, 10000);
    put_be32(b, 20, 10000);  // under 16384 a side, over 2^26 px in all
    put_be32(b, 29, crc32(b.data() + 12, 17));
    return b;
  }());
  expect_input_error([&] { read_depth(wide_png); }, wide_png, "10000 x 10000 px is over");
  const std::string big_tiff = dir.write("big.tiff", float_tiff(40000, 40000, float_data({0.5f, 0.6f})));
  expect_input_error([&] { read_depth(big_tiff); }, big_tiff, "40000 x 40000 px is over");
  // A .npy's shape is held to the same limits (it was only checked against
  // the bytes the file holds, after reading them all).
  const std::string big_npy =
      dir.write("big.npy", npy("{'descr': '<f4', 'fortran_order': False, 'shape': (100000, 100000), }", Bytes(8, 0)));
  expect_input_error([&] { read_depth(big_npy); }, big_npy, "shape (100000, 100000): 100000 x 100000 px is over");
  // The same files at their true size still read.
  const std::string small_tiff = dir.write("small.tiff", float_tiff(2, 1, float_data({0.5f, 0.6f})));
  EXPECT_EQ(read_depth(small_tiff).cols, 2);
}

// A file larger than any depth image binpick reads is refused before it is
// read (a sparse file: it takes no disk).
TEST(DepthIo, AFileLargerThanAnyDepthImageIsNotRead) {
  TempDir dir;
  const std::string path = dir.write("huge.npy", Bytes{0x93, 'N', 'U', 'M', 'P', 'Y'});
  std::filesystem::resize_file(path, kMaxDepthFileBytes + 1);
  expect_input_error([&] { read_depth(path); }, path, "285212673 bytes, larger than any depth image binpick reads (at most 272 MiB");
  std::filesystem::resize_file(path, 6);
  expect_input_error([&] { read_depth(path); }, path, "npy");  // read, and refused for what it holds
}

TEST(DepthIo, MissingFileAndUnknownExtension) {
  TempDir dir;
  const std::string missing = dir.file("nope.png");
  expect_input_error([&] { read_depth(missing); }, missing, "not found");
  const std::string jpg =
      dir.write("depth.jpg", encode(".png", cv::Mat1w(2, 2, std::uint16_t{1000})));
  expect_input_error([&] { read_depth(jpg); }, jpg, "unknown extension");
  const std::string none = dir.write("depth", Bytes{1, 2, 3});
  expect_input_error([&] { read_depth(none); }, none, "unknown extension");
  expect_input_error([&] { read_depth(dir.path().string()); }, dir.path().string(), "directory");
}

TEST(DepthIo, InvalidUnitOption) {
  TempDir dir;
  const std::string path = dir.write("d.png", encode(".png", cv::Mat1w(2, 2, std::uint16_t{1000})));
  expect_input_error([&] { read_depth(path, DepthReadOptions{0.0}); }, path, "unit");
  expect_input_error([&] { read_depth(path, DepthReadOptions{2.0}); }, path, "unit");
}

TEST(DepthIo, CorruptAndMislabelledImages) {
  TempDir dir;
  const std::string garbage = dir.write("garbage.png", std::string("this is not an image"));
  expect_input_error([&] { read_depth(garbage); }, garbage, "not a PNG");

  Bytes png = encode(".png", cv::Mat1w(40, 40, std::uint16_t{1000}));
  png.resize(png.size() / 2);  // keeps the signature, loses the data
  const std::string truncated = dir.write("truncated.png", png);
  expect_input_error([&] { read_depth(truncated); }, truncated, "corrupt");

  const std::string empty = dir.write("empty.tif", Bytes{});
  expect_input_error([&] { read_depth(empty); }, empty, "empty");

  Bytes tiff = encode(".tif", cv::Mat1f(50, 50, 1.0f));
  tiff.resize(tiff.size() / 2);
  const std::string truncated_tiff = dir.write("truncated.tif", tiff);
  expect_input_error([&] { read_depth(truncated_tiff); }, truncated_tiff, "corrupt");

  const std::string png_as_tiff =
      dir.write("png.tif", encode(".png", cv::Mat1w(2, 2, std::uint16_t{1})));
  expect_input_error([&] { read_depth(png_as_tiff); }, png_as_tiff, "not a TIFF");
}

TEST(DepthIo, EightBitAndColourPngAreNotDepth) {
  TempDir dir;
  const std::string gray8 = dir.write("gray8.png", encode(".png", cv::Mat1b(4, 4, uchar{100})));
  expect_input_error([&] { read_depth(gray8); }, gray8, "not a depth image: 8-bit PNG");
  const std::string rgb8 =
      dir.write("rgb8.png", encode(".png", cv::Mat3b(4, 4, cv::Vec3b(1, 2, 3))));
  expect_input_error([&] { read_depth(rgb8); }, rgb8, "8-bit 3-channel (colour) PNG");
  const std::string rgb16 =
      dir.write("rgb16.png", encode(".png", cv::Mat3w(4, 4, cv::Vec3w(1000, 1000, 1000))));
  expect_input_error([&] { read_depth(rgb16); }, rgb16, "16-bit 3-channel (colour) PNG");
}

TEST(DepthIo, IntegerTiffIsNotDepth) {
  TempDir dir;
  const std::string path = dir.file("counts.tif");
  ASSERT_TRUE(cv::imwrite(path, cv::Mat1w(4, 4, std::uint16_t{1000})));
  expect_input_error([&] { read_depth(path); }, path, "16-bit TIFF, expected 32-bit float");
}

TEST(DepthIo, ImpossibleAndAllInvalidDepth) {
  TempDir dir;
  DepthImage negative = ramp();
  negative(1, 1) = -0.5f;
  const std::string neg_tif = dir.file("negative.tif");
  ASSERT_TRUE(cv::imwrite(neg_tif, negative));
  expect_input_error([&] { read_depth(neg_tif); }, neg_tif, "negative");
  const std::string neg_npy = dir.write("negative.npy", encode_npy(negative));
  expect_input_error([&] { read_depth(neg_npy); }, neg_npy, "negative");

  DepthImage infinite = ramp();
  infinite(3, 3) = kInf;
  const std::string inf_npy = dir.write("infinite.npy", encode_npy(infinite));
  expect_input_error([&] { read_depth(inf_npy); }, inf_npy, "infinite");

  const std::string zeros =
      dir.write("zeros.png", encode(".png", cv::Mat1w(4, 4, std::uint16_t{0})));
  expect_input_error([&] { read_depth(zeros); }, zeros, "invalid");
  const std::string nans = dir.write("nans.npy", encode_npy(DepthImage(3, 3, kNaN)));
  expect_input_error([&] { read_depth(nans); }, nans, "invalid");
}

TEST(DepthIo, NpyWrongDtypeRankOrder) {
  TempDir dir;
  const std::string i4 = dir.write(
      "i4.npy", npy("{'descr': '<i4', 'fortran_order': False, 'shape': (2, 2), }", Bytes(16, 0)));
  expect_input_error([&] { read_depth(i4); }, i4, "dtype '<i4'");
  const std::string be = dir.write(
      "be.npy", npy("{'descr': '>f4', 'fortran_order': False, 'shape': (2, 2), }", Bytes(16, 0)));
  expect_input_error([&] { read_depth(be); }, be, "big-endian");
  const std::string u1 = dir.write(
      "u1.npy", npy("{'descr': '|u1', 'fortran_order': False, 'shape': (2, 2), }", Bytes(4, 1)));
  expect_input_error([&] { read_depth(u1); }, u1, "dtype");
  const std::string rank3 = dir.write(
      "rank3.npy",
      npy("{'descr': '<f4', 'fortran_order': False, 'shape': (1, 2, 2), }", Bytes(16, 0)));
  expect_input_error([&] { read_depth(rank3); }, rank3, "rank 3");
  const std::string rgb = dir.write(
      "rgb.npy", npy("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2, 3), }", Bytes(48, 0)));
  expect_input_error([&] { read_depth(rgb); }, rgb, "3 channels");
  const std::string rank1 = dir.write(
      "rank1.npy", npy("{'descr': '<f4', 'fortran_order': False, 'shape': (4,), }", Bytes(16, 0)));
  expect_input_error([&] { read_depth(rank1); }, rank1, "rank 1");
  const std::string fortran = dir.write(
      "f.npy", npy("{'descr': '<f4', 'fortran_order': True, 'shape': (2, 2), }", Bytes(16, 0)));
  expect_input_error([&] { read_depth(fortran); }, fortran, "fortran_order");
  const std::string empty = dir.write(
      "e.npy", npy("{'descr': '<f4', 'fortran_order': False, 'shape': (0, 3), }", Bytes{}));
  expect_input_error([&] { read_depth(empty); }, empty, "empty array");
}

TEST(DepthIo, NpyTruncatedOrCorrupt) {
  TempDir dir;
  Bytes whole = encode_npy(ramp(4, 4));
  Bytes short_data(whole.begin(), whole.end() - 3);
  const std::string data = dir.write("short.npy", short_data);
  expect_input_error([&] { read_depth(data); }, data, "truncated");
  Bytes short_header(whole.begin(), whole.begin() + 40);
  const std::string header = dir.write("header.npy", short_header);
  expect_input_error([&] { read_depth(header); }, header, "truncated");
  const std::string tiny = dir.write("tiny.npy", Bytes{0x93, 'N', 'U', 'M', 'P', 'Y', 1});
  expect_input_error([&] { read_depth(tiny); }, tiny, "truncated");
  Bytes extra = whole;
  extra.push_back(0);
  const std::string trailing = dir.write("trailing.npy", extra);
  expect_input_error([&] { read_depth(trailing); }, trailing, "unexpected bytes");
  const std::string magic = dir.write("magic.npy", std::string("NUMPY but not really"));
  expect_input_error([&] { read_depth(magic); }, magic, "magic");
  Bytes v3 = whole;
  v3[6] = 3;
  const std::string version = dir.write("v3.npy", v3);
  expect_input_error([&] { read_depth(version); }, version, "version 3.0");
  const std::string malformed =
      dir.write("m.npy", npy("{'descr': '<f4', 'shape': [2, 2]}", Bytes(16, 0)));
  expect_input_error([&] { read_depth(malformed); }, malformed, "malformed .npy header");
  const std::string no_shape =
      dir.write("ns.npy", npy("{'descr': '<f4', 'fortran_order': False}", Bytes(16, 0)));
  expect_input_error([&] { read_depth(no_shape); }, no_shape, "'shape'");
}

}  // namespace
}  // namespace binpick::io
