// PNG (libpng) and TIFF (libtiff) in memory, for depth files and pictures:
// the two formats binpick reads and writes, without OpenCV's imgcodecs and
// the hundred libraries it brings (GDAL among them), which made every
// binpick process take 0.2 s to start.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <opencv2/core/mat.hpp>

namespace binpick::io::detail {

/// The largest image decoded: 16384 px a side and 2^26 px (8192 x 8192) in
/// all. A header that claims more is refused before pixel memory is
/// allocated (a 100-byte PNG can claim a 16 GB image).
constexpr int kMaxImageSide_px = 16384;
constexpr long long kMaxImagePixels = 1LL << 26;
/// "" for a size binpick decodes, else why not, naming the size (before any
/// pixel is allocated).
std::string too_large(long long width, long long height);

/// A PNG as OpenCV's imdecode(IMREAD_UNCHANGED) gives it: 8- or 16-bit,
/// 1 (grey), 2 (grey and alpha), 3 (BGR; palettes too) or 4 (BGRA)
/// channels. Throws InputError(path, "cannot decode PNG: ...").
cv::Mat decode_png(const std::string& path, const std::vector<std::uint8_t>& bytes);
/// A TIFF's first image: 8-, 16-bit or 32-bit float samples, 1 to 4
/// channels (colour as BGR(A)). Throws InputError(path, "cannot decode TIFF: ...").
cv::Mat decode_tiff(const std::string& path, const std::vector<std::uint8_t>& bytes);
/// PNG bytes of an 8- or 16-bit, 1-, 3- (BGR) or 4-channel (BGRA) image, at
/// zlib's fastest level. Throws std::invalid_argument for other types.
std::vector<std::uint8_t> encode_png(const cv::Mat& image);

}  // namespace binpick::io::detail
