// Depth images from and to files.
//
//   .png          16-bit single channel, integer units (default 1 mm, the
//                 Kinect / libfreenect convention; 0 = invalid)
//   .tif / .tiff  32-bit float single channel, metres (0 or NaN = invalid)
//   .npy          2-D float32 (metres) or uint16 (units as for PNG),
//                 little-endian, C order
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "binpick/core/depth_image.hpp"

namespace binpick::io {

/// The largest depth file read_depth() reads (larger ones are refused before
/// they are read): 2^26 px of float32, the most pixels any reader decodes,
/// and room for headers [bytes].
constexpr std::uintmax_t kMaxDepthFileBytes = (std::uintmax_t(4) << 26) + (std::uintmax_t(16) << 20);

struct DepthReadOptions {
  double integer_unit_m = 0.001;  ///< metres per count in 16-bit PNG and uint16 .npy, (0, 1]
};

/// Reads a depth image, choosing the format by extension. Throws InputError
/// naming the file when it is missing, unreadable, not a depth image (8-bit,
/// colour, wrong dtype or rank), larger than kMaxDepthFileBytes or than the
/// 16384 px a side and 2^26 px the readers decode, holds negative or infinite
/// values, or holds no valid pixel.
DepthImage read_depth(const std::string& path, const DepthReadOptions& options = {});

/// 16-bit PNG bytes of `depth` in `unit_m` counts (invalid -> 0). Throws
/// std::invalid_argument when a depth does not fit in 16 bits.
std::vector<std::uint8_t> encode_depth_png(const DepthImage& depth, double unit_m = 0.001);

/// .npy bytes of a float32 or uint16 single-channel matrix.
std::vector<std::uint8_t> encode_npy(const cv::Mat& matrix);

}  // namespace binpick::io
