#include "binpick/io/depth_io.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <opencv2/core.hpp>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "binpick/io/error.hpp"
#include "io/image_codec.hpp"

namespace binpick::io {
namespace {

namespace fs = std::filesystem;

using Bytes = std::vector<std::uint8_t>;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

/// The whole file. Distinguishes a missing file, a directory and a file that
/// cannot be opened, because each needs a different fix.
Bytes read_file(const std::string& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw InputError(path, "file not found");
  if (fs::is_directory(status)) throw InputError(path, "is a directory, not a depth image file");
  // Not read whole when it is larger than any depth image binpick reads.
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxDepthFileBytes)
    throw InputError(path, std::to_string(size) + " bytes, larger than any depth image binpick reads (at most " +
                               std::to_string(kMaxDepthFileBytes >> 20) + " MiB: 2^26 px of float32 and headers)");
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    throw InputError(path,
                     "cannot open file for reading (" + std::string(std::strerror(errno)) + ")");
  }
  Bytes bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, "read error");
  if (bytes.empty()) throw InputError(path, "file is empty");
  return bytes;
}

bool starts_with(const Bytes& bytes, const char* magic, std::size_t n) {
  return bytes.size() >= n && std::memcmp(bytes.data(), magic, n) == 0;
}

/// "8-bit 3-channel" and the like, for "not a depth image" messages.
std::string describe_type(const cv::Mat& m) {
  std::string depth;
  switch (m.depth()) {
    case CV_8U:
      depth = "8-bit";
      break;
    case CV_8S:
      depth = "8-bit signed";
      break;
    case CV_16U:
      depth = "16-bit";
      break;
    case CV_16S:
      depth = "16-bit signed";
      break;
    case CV_32S:
      depth = "32-bit integer";
      break;
    case CV_32F:
      depth = "32-bit float";
      break;
    case CV_64F:
      depth = "64-bit float";
      break;
    default:
      depth = "unknown-depth";
      break;
  }
  if (m.channels() == 1) return depth;
  return depth + " " + std::to_string(m.channels()) + "-channel (colour)";
}

DepthImage counts_to_metres(const cv::Mat& counts, double unit_m) {
  DepthImage depth;
  // 0 counts stay 0 (invalid); others scale exactly as unit * count.
  counts.convertTo(depth, CV_32F, unit_m);
  return depth;
}

DepthImage read_png(const std::string& path, const Bytes& bytes, double unit_m) {
  static constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
  if (!starts_with(bytes, kSignature, 8)) {
    throw InputError(path, "not a PNG file: corrupt or wrong extension (no PNG signature)");
  }
  const cv::Mat image = detail::decode_png(path, bytes);
  if (image.type() != CV_16UC1) {
    throw InputError(path, "not a depth image: " + describe_type(image) +
                               " PNG, expected 16-bit single channel");
  }
  return counts_to_metres(image, unit_m);
}

DepthImage read_tiff(const std::string& path, const Bytes& bytes) {
  const bool tiff = starts_with(bytes, "II*\0", 4) || starts_with(bytes, "MM\0*", 4) ||
                    starts_with(bytes, "II+\0", 4) || starts_with(bytes, "MM\0+", 4);
  if (!tiff) throw InputError(path, "not a TIFF file: corrupt or wrong extension (no TIFF header)");
  const cv::Mat image = detail::decode_tiff(path, bytes);
  if (image.type() != CV_32FC1) {
    throw InputError(path, "not a depth image: " + describe_type(image) +
                               " TIFF, expected 32-bit float single channel (metres)");
  }
  return image;
}

// ---- .npy ----------------------------------------------------------------

constexpr char kNpyMagic[] = "\x93NUMPY";
constexpr std::size_t kNpyMagicSize = 6;

struct NpyHeader {
  std::string descr;
  bool fortran_order = false;
  std::vector<long long> shape;
  bool has_descr = false;
  bool has_fortran_order = false;
  bool has_shape = false;
};

/// Parses the header dictionary, a Python literal such as
/// {'descr': '<f4', 'fortran_order': False, 'shape': (480, 640), }.
/// Only strings, True/False and tuples of integers occur in it.
class NpyHeaderParser {
 public:
  NpyHeaderParser(const std::string& path, const std::string& text) : path_(path), text_(text) {}

  NpyHeader parse() {
    NpyHeader header;
    expect('{');
    while (true) {
      skip_space();
      if (peek() == '}') break;
      const std::string key = parse_string();
      expect(':');
      skip_space();
      if (key == "descr") {
        header.descr = parse_string();
        header.has_descr = true;
      } else if (key == "fortran_order") {
        header.fortran_order = parse_bool();
        header.has_fortran_order = true;
      } else if (key == "shape") {
        header.shape = parse_tuple();
        header.has_shape = true;
      } else {
        skip_value();  // unknown keys are tolerated, as numpy itself does
      }
      skip_space();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == '}') break;
      malformed("expected ',' or '}'");
    }
    ++pos_;
    if (!header.has_descr) malformed("no 'descr' key");
    if (!header.has_fortran_order) malformed("no 'fortran_order' key");
    if (!header.has_shape) malformed("no 'shape' key");
    return header;
  }

 private:
  [[noreturn]] void malformed(const std::string& what) const {
    throw InputError(path_,
                     "malformed .npy header: " + what + " at offset " + std::to_string(pos_));
  }
  char peek() const { return pos_ < text_.size() ? text_[pos_] : '\0'; }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }
  void expect(char c) {
    skip_space();
    if (peek() != c) malformed(std::string("expected '") + c + "'");
    ++pos_;
  }
  std::string parse_string() {
    skip_space();
    const char quote = peek();
    if (quote != '\'' && quote != '"') malformed("expected a quoted string");
    const std::size_t end = text_.find(quote, pos_ + 1);
    if (end == std::string::npos) malformed("unterminated string");
    std::string s = text_.substr(pos_ + 1, end - pos_ - 1);
    pos_ = end + 1;
    return s;
  }
  bool parse_bool() {
    if (text_.compare(pos_, 4, "True") == 0) {
      pos_ += 4;
      return true;
    }
    if (text_.compare(pos_, 5, "False") == 0) {
      pos_ += 5;
      return false;
    }
    malformed("expected True or False");
  }
  long long parse_int() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    if (pos_ == start) malformed("expected a non-negative integer");
    if (pos_ - start > 12) malformed("dimension too large");
    return std::stoll(text_.substr(start, pos_ - start));
  }
  std::vector<long long> parse_tuple() {
    expect('(');
    std::vector<long long> values;
    while (true) {
      skip_space();
      if (peek() == ')') break;
      values.push_back(parse_int());
      skip_space();
      if (peek() == ',') {
        ++pos_;
        continue;
      }
      if (peek() == ')') break;
      malformed("expected ',' or ')' in shape");
    }
    ++pos_;
    return values;
  }
  void skip_value() {
    const char c = peek();
    if (c == '\'' || c == '"') {
      parse_string();
    } else if (c == '(') {
      parse_tuple();
    } else if (c == 'T' || c == 'F') {
      parse_bool();
    } else {
      parse_int();
    }
  }

  const std::string& path_;
  const std::string& text_;
  std::size_t pos_ = 0;
};

std::string shape_string(const std::vector<long long>& shape) {
  std::string s = "(";
  for (std::size_t i = 0; i < shape.size(); ++i) {
    if (i > 0) s += ", ";
    s += std::to_string(shape[i]);
  }
  if (shape.size() == 1) s += ",";
  return s + ")";
}

std::uint64_t read_le(const Bytes& bytes, std::size_t offset, int size) {
  std::uint64_t v = 0;
  for (int i = size - 1; i >= 0; --i) v = (v << 8) | bytes[offset + static_cast<std::size_t>(i)];
  return v;
}

/// A .npy dtype binpick reads, and the matrix type it decodes to.
struct NpyType {
  const char* descr;
  int cv_type;
  std::size_t item_bytes;
};
constexpr NpyType kF4{"<f4", CV_32FC1, 4};
constexpr NpyType kF8{"<f8", CV_64FC1, 8};
constexpr NpyType kU2{"<u2", CV_16UC1, 2};
constexpr NpyType kU1{"|u1", CV_8UC1, 1};
constexpr NpyType kB1{"|b1", CV_8UC1, 1};

/// The array of a .npy file: shape (H, W) or (H, W, 1), C order, one of
/// `types` (`expected` describes them for the message).
cv::Mat decode_npy(const std::string& path, const Bytes& bytes, const std::vector<NpyType>& types,
                   const std::string& expected) {
  if (!starts_with(bytes, kNpyMagic, kNpyMagicSize)) {
    throw InputError(path, "not a .npy file: corrupt or wrong extension (no \\x93NUMPY magic)");
  }
  if (bytes.size() < 10) throw InputError(path, "truncated .npy file: incomplete header");
  const int major = bytes[6];
  const int minor = bytes[7];
  std::size_t header_length = 0;
  std::size_t data_offset = 0;
  if (major == 1) {
    header_length = read_le(bytes, 8, 2);
    data_offset = 10;
  } else if (major == 2) {
    if (bytes.size() < 12) throw InputError(path, "truncated .npy file: incomplete header");
    header_length = read_le(bytes, 8, 4);
    data_offset = 12;
  } else {
    throw InputError(path, "unsupported .npy format version " + std::to_string(major) + "." +
                               std::to_string(minor) + " (expected 1.0 or 2.0)");
  }
  if (bytes.size() - data_offset < header_length) {
    throw InputError(path, "truncated .npy file: header promises " + std::to_string(header_length) +
                               " bytes, file has " + std::to_string(bytes.size() - data_offset));
  }
  const std::string text(reinterpret_cast<const char*>(bytes.data()) + data_offset, header_length);
  data_offset += header_length;
  const NpyHeader header = NpyHeaderParser(path, text).parse();

  const NpyType* type = nullptr;
  for (const NpyType& t : types) {
    if (header.descr == t.descr) type = &t;
  }
  if (type == nullptr) {
    const bool big_endian = !header.descr.empty() && header.descr[0] == '>';
    throw InputError(path, std::string("unsupported dtype '") + header.descr + "'" +
                               (big_endian ? " (big-endian)" : "") + ", expected " + expected);
  }
  if (header.fortran_order) {
    throw InputError(path, "fortran_order True (column-major) is not supported, save in C order");
  }
  // (H, W, 1) is how data sets that keep a channel axis save one channel.
  const bool one_channel_axis = header.shape.size() == 3 && header.shape[2] == 1;
  if (header.shape.size() != 2 && !one_channel_axis) {
    const std::string channels =
        header.shape.size() == 3 ? " (" + std::to_string(header.shape[2]) + " channels; one is read)" : "";
    throw InputError(path, "expected a 2-D array (H, W) or (H, W, 1), got rank " +
                               std::to_string(header.shape.size()) + " shape " + shape_string(header.shape) +
                               channels);
  }
  const long long rows = header.shape[0];
  const long long cols = header.shape[1];
  if (rows == 0 || cols == 0) {
    throw InputError(path, "empty array, shape " + shape_string(header.shape));
  }
  if (const std::string big = detail::too_large(cols, rows); !big.empty())
    throw InputError(path, "shape " + shape_string(header.shape) + ": " + big);
  const std::size_t needed = static_cast<std::size_t>(rows * cols) * type->item_bytes;
  const std::size_t available = bytes.size() - data_offset;
  if (available < needed) {
    throw InputError(path, "truncated .npy file: shape " + shape_string(header.shape) + " needs " +
                               std::to_string(needed) + " bytes of data, found " +
                               std::to_string(available));
  }
  if (available > needed) {
    throw InputError(path, "corrupt .npy file: " + std::to_string(available - needed) +
                               " unexpected bytes after the data");
  }

  // Assembled byte by byte so the result does not depend on host endianness.
  cv::Mat m(static_cast<int>(rows), static_cast<int>(cols), type->cv_type);
  const int item = static_cast<int>(type->item_bytes);
  std::size_t at = data_offset;
  for (int y = 0; y < m.rows; ++y) {
    std::uint8_t* row = m.ptr<std::uint8_t>(y);
    for (int x = 0; x < m.cols; ++x, at += type->item_bytes) {
      const std::uint64_t bits = read_le(bytes, at, item);
      if (item == 8) {
        std::memcpy(row + 8 * x, &bits, 8);
      } else if (item == 4) {
        const auto v = static_cast<std::uint32_t>(bits);
        std::memcpy(row + 4 * x, &v, 4);
      } else if (item == 2) {
        const auto v = static_cast<std::uint16_t>(bits);
        std::memcpy(row + 2 * x, &v, 2);
      } else {
        row[x] = static_cast<std::uint8_t>(bits);
      }
    }
  }
  return m;
}

DepthImage read_npy(const std::string& path, const Bytes& bytes, double unit_m) {
  const cv::Mat m = decode_npy(path, bytes, {kF4, kF8, kU2},
                               "'<f4' or '<f8' (float32/float64 metres) or '<u2' (uint16 counts)");
  if (m.type() == CV_16UC1) return counts_to_metres(m, unit_m);
  if (m.type() == CV_32FC1) return m;
  DepthImage depth;
  m.convertTo(depth, CV_32F);  // metres; past float's range becomes inf, refused as infinite
  return depth;
}

}  // namespace

DepthImage read_depth(const std::string& path, const DepthReadOptions& options) {
  const double unit = options.integer_unit_m;
  if (!(std::isfinite(unit) && unit > 0.0 && unit <= 1.0)) {
    throw InputError(path, "integer depth unit must be in (0, 1] m, got " + std::to_string(unit));
  }
  const std::string extension = lower(fs::path(path).extension().string());
  const bool known =
      extension == ".png" || extension == ".tif" || extension == ".tiff" || extension == ".npy";
  const Bytes bytes = read_file(path);
  if (!known) {
    throw InputError(path, "unknown extension '" + extension +
                               "', expected .png (16-bit), .tif/.tiff (float) or .npy");
  }

  DepthImage depth;
  if (extension == ".png") {
    depth = read_png(path, bytes, unit);
  } else if (extension == ".npy") {
    depth = read_npy(path, bytes, unit);
  } else {
    depth = read_tiff(path, bytes);
  }

  const std::string problem = depth_problem(summarize_depth(depth));
  if (!problem.empty()) throw InputError(path, "not usable as depth: " + problem);
  return depth;
}

cv::Mat1b read_mask(const std::string& path) {
  const std::string extension = lower(fs::path(path).extension().string());
  const Bytes bytes = read_file(path);
  cv::Mat labels;
  if (extension == ".png") {
    static constexpr char kSignature[] = "\x89PNG\r\n\x1a\n";
    if (!starts_with(bytes, kSignature, 8)) {
      throw InputError(path, "not a PNG file: corrupt or wrong extension (no PNG signature)");
    }
    labels = detail::decode_png(path, bytes);
    if (labels.channels() != 1) {
      throw InputError(path, "not a mask: " + describe_type(labels) +
                                 " PNG, expected one channel (8- or 16-bit, non-zero = inside)");
    }
  } else if (extension == ".npy") {
    labels = decode_npy(path, bytes, {kB1, kU1, kU2}, "'|b1' (bool), '|u1' (uint8) or '<u2' (uint16 labels)");
  } else {
    throw InputError(path, "unknown extension '" + extension + "' for a mask, expected .png (8- or 16-bit) or .npy");
  }
  cv::Mat1b inside;
  cv::compare(labels, 0, inside, cv::CMP_NE);
  if (cv::countNonZero(inside) == 0) throw InputError(path, "mask has no non-zero pixel: nothing is inside");
  return inside;
}

std::vector<std::uint8_t> encode_depth_png(const DepthImage& depth, double unit_m) {
  if (!(std::isfinite(unit_m) && unit_m > 0.0)) {
    throw std::invalid_argument("encode_depth_png: unit must be a positive number of metres");
  }
  if (depth.empty()) throw std::invalid_argument("encode_depth_png: empty depth image");
  cv::Mat1w counts(depth.rows, depth.cols);
  for (int r = 0; r < depth.rows; ++r) {
    const float* in = depth[r];
    std::uint16_t* out = counts[r];
    for (int c = 0; c < depth.cols; ++c) {
      const float z = in[c];
      if (std::isnan(z) || z == 0.0f) {
        out[c] = 0;
        continue;
      }
      const double n = std::round(static_cast<double>(z) / unit_m);
      // A negative or infinite depth, or one that rounds to 0 (which would
      // read back as invalid) or past 65535, has no 16-bit representation.
      if (!std::isfinite(n) || n < 1.0 || n > 65535.0) {
        throw std::invalid_argument("encode_depth_png: depth " + std::to_string(z) + " m at (" +
                                    std::to_string(c) + ", " + std::to_string(r) +
                                    ") does not fit in 16-bit counts of " + std::to_string(unit_m) +
                                    " m");
      }
      out[c] = static_cast<std::uint16_t>(n);
    }
  }
  return detail::encode_png(counts);
}

std::vector<std::uint8_t> encode_npy(const cv::Mat& matrix) {
  const NpyType* type = nullptr;
  for (const NpyType* t : {&kF4, &kF8, &kU2, &kU1}) {
    if (matrix.type() == t->cv_type) type = t;
  }
  if (type == nullptr || matrix.dims != 2) {
    throw std::invalid_argument(
        "encode_npy: expected a 2-D float32, float64, uint16 or uint8 single-channel matrix");
  }
  std::string header = std::string("{'descr': '") + type->descr +
                       "', 'fortran_order': False, 'shape': (" + std::to_string(matrix.rows) +
                       ", " + std::to_string(matrix.cols) + "), }";
  // numpy pads with spaces and ends with '\n' so the data starts on a
  // 64-byte boundary (magic 6 + version 2 + length 2 = 10 bytes precede).
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';

  Bytes bytes;
  bytes.reserve(10 + header.size() + matrix.total() * type->item_bytes);
  bytes.insert(bytes.end(), kNpyMagic, kNpyMagic + kNpyMagicSize);
  bytes.push_back(1);  // format version 1.0: the header length fits in 16 bits
  bytes.push_back(0);
  bytes.push_back(static_cast<std::uint8_t>(header.size() & 0xff));
  bytes.push_back(static_cast<std::uint8_t>(header.size() >> 8));
  bytes.insert(bytes.end(), header.begin(), header.end());

  // Little-endian whatever the host: each item's bytes, least significant first.
  for (int r = 0; r < matrix.rows; ++r) {
    const std::uint8_t* row = matrix.ptr<std::uint8_t>(r);
    for (int c = 0; c < matrix.cols; ++c) {
      std::uint64_t v = 0;
      if (type->item_bytes == 8) {
        std::memcpy(&v, row + 8 * c, 8);
      } else if (type->item_bytes == 4) {
        std::uint32_t w = 0;
        std::memcpy(&w, row + 4 * c, 4);
        v = w;
      } else if (type->item_bytes == 2) {
        std::uint16_t w = 0;
        std::memcpy(&w, row + 2 * c, 2);
        v = w;
      } else {
        v = row[c];
      }
      for (std::size_t i = 0; i < type->item_bytes; ++i) bytes.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
    }
  }
  return bytes;
}

}  // namespace binpick::io
