// Depth images from and to files.
//
//   .png          16-bit single channel, integer units (default 1 mm, the
//                 Kinect / libfreenect convention; 0 = invalid)
//   .tif / .tiff  32-bit float single channel, metres (0 or NaN = invalid)
//   .npy          float32 or float64 (metres) or uint16 (units as for PNG),
//                 shape (H, W) or (H, W, 1), little-endian, C order
//
// and masks (a task-space drawn or segmented by the user) as 8- or 16-bit
// single-channel PNG or .npy of bool, uint8 or uint16: non-zero is inside.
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

/// Reads a mask: 255 where the file's pixel is non-zero, 0 elsewhere. Throws
/// InputError naming the file when it is missing, unreadable, colour, of
/// another dtype or rank, too large, or has no non-zero pixel. Its size is
/// checked against the depth image's by the planner (RegionOfInterest).
cv::Mat1b read_mask(const std::string& path);

/// 16-bit PNG bytes of `depth` in `unit_m` counts (invalid -> 0). Throws
/// std::invalid_argument when a depth does not fit in 16 bits.
std::vector<std::uint8_t> encode_depth_png(const DepthImage& depth, double unit_m = 0.001);

/// .npy bytes (shape (H, W)) of a float32, float64, uint16 or uint8
/// single-channel matrix; throws std::invalid_argument for other types.
std::vector<std::uint8_t> encode_npy(const cv::Mat& matrix);

}  // namespace binpick::io
