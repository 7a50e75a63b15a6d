#include "io/image_codec.hpp"

#include <png.h>
#include <tiffio.h>

#include <csetjmp>
#include <cstring>
#include <stdexcept>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "binpick/io/error.hpp"

namespace binpick::io::detail {

std::string too_large(long long width, long long height) {
  if (width <= kMaxImageSide_px && height <= kMaxImageSide_px && width * height <= kMaxImagePixels) return "";
  return std::to_string(width) + " x " + std::to_string(height) + " px is over the " +
         std::to_string(kMaxImageSide_px) + " px a side and " + std::to_string(kMaxImagePixels) +
         " px in all that binpick reads";
}

namespace {

using Bytes = std::vector<std::uint8_t>;

// ---- PNG ---------------------------------------------------------------

struct PngRead {
  const Bytes* bytes = nullptr;
  std::size_t at = 0;
  std::string error;
};

void png_read_bytes(png_structp png, png_bytep out, png_size_t n) {
  auto* r = static_cast<PngRead*>(png_get_io_ptr(png));
  if (r->at + n > r->bytes->size()) png_error(png, "truncated");
  std::memcpy(out, r->bytes->data() + r->at, n);
  r->at += n;
}

void png_on_error(png_structp png, png_const_charp message) {
  auto* r = static_cast<PngRead*>(png_get_error_ptr(png));
  if (r) r->error = message;
  png_longjmp(png, 1);
}

void png_on_warning(png_structp, png_const_charp) {}

// The libpng calls of decode_png, apart so that no C++ object with a
// destructor lives in a frame that longjmp leaves: the header (and the
// transforms) first, then the pixels into rows the caller owns.
struct PngLayout {
  int width = 0, height = 0, channels = 0, depth = CV_8U;
};

bool png_decode_header(png_structp png, png_infop info, PngLayout* layout) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_info(png, info);
  const int colour = png_get_color_type(png, info);
  const int bits = png_get_bit_depth(png, info);
  if (colour == PNG_COLOR_TYPE_PALETTE) png_set_palette_to_rgb(png);
  if (colour == PNG_COLOR_TYPE_GRAY && bits < 8) png_set_expand_gray_1_2_4_to_8(png);
  if (png_get_valid(png, info, PNG_INFO_tRNS)) png_set_tRNS_to_alpha(png);
  if (bits == 16) png_set_swap(png);  // PNG is big-endian
  png_set_bgr(png);
  png_read_update_info(png, info);
  layout->channels = png_get_channels(png, info);
  layout->depth = png_get_bit_depth(png, info) == 16 ? CV_16U : CV_8U;
  layout->width = static_cast<int>(png_get_image_width(png, info));
  layout->height = static_cast<int>(png_get_image_height(png, info));
  return true;
}

bool png_decode_pixels(png_structp png, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_read_image(png, rows);
  png_read_end(png, nullptr);
  return true;
}

struct PngWrite {
  Bytes bytes;
};

void png_write_bytes(png_structp png, png_bytep data, png_size_t n) {
  auto* w = static_cast<PngWrite*>(png_get_io_ptr(png));
  w->bytes.insert(w->bytes.end(), data, data + n);
}

void png_flush_nothing(png_structp) {}

bool png_encode(png_structp png, png_infop info, const cv::Mat& image) {
  if (setjmp(png_jmpbuf(png))) return false;
  const int channels = image.channels();
  const int colour = channels == 1 ? PNG_COLOR_TYPE_GRAY : channels == 3 ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA;
  png_set_IHDR(png, info, static_cast<png_uint_32>(image.cols), static_cast<png_uint_32>(image.rows),
               image.depth() == CV_16U ? 16 : 8, colour, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  png_set_compression_level(png, 1);
  png_write_info(png, info);
  if (image.depth() == CV_16U) png_set_swap(png);
  if (channels >= 3) png_set_bgr(png);
  for (int r = 0; r < image.rows; ++r) png_write_row(png, const_cast<png_bytep>(image.ptr(r)));
  png_write_end(png, nullptr);
  return true;
}

// ---- TIFF --------------------------------------------------------------

struct TiffMemory {
  const Bytes* bytes = nullptr;
  toff_t at = 0;
};

tsize_t tiff_read(thandle_t h, tdata_t out, tsize_t n) {
  auto* m = static_cast<TiffMemory*>(h);
  const auto size = static_cast<toff_t>(m->bytes->size());
  const toff_t count = m->at >= size ? 0 : std::min<toff_t>(static_cast<toff_t>(n), size - m->at);
  std::memcpy(out, m->bytes->data() + m->at, count);
  m->at += count;
  return static_cast<tsize_t>(count);
}
tsize_t tiff_write(thandle_t, tdata_t, tsize_t) { return 0; }
toff_t tiff_seek(thandle_t h, toff_t offset, int whence) {
  auto* m = static_cast<TiffMemory*>(h);
  const auto size = static_cast<toff_t>(m->bytes->size());
  if (whence == SEEK_SET) m->at = offset;
  else if (whence == SEEK_CUR) m->at += offset;
  else if (whence == SEEK_END) m->at = size + offset;
  return m->at;
}
int tiff_close(thandle_t) { return 0; }
toff_t tiff_size(thandle_t h) { return static_cast<toff_t>(static_cast<TiffMemory*>(h)->bytes->size()); }
int tiff_map(thandle_t, tdata_t*, toff_t*) { return 0; }
void tiff_unmap(thandle_t, tdata_t, toff_t) {}

thread_local std::string tiff_error;  // libtiff reports through a global handler
void tiff_on_error(const char*, const char* format, va_list args) {
  char text[512];
  std::vsnprintf(text, sizeof text, format, args);
  tiff_error = text;
}

}  // namespace

cv::Mat decode_png(const std::string& path, const Bytes& bytes) {
  PngRead reader;
  reader.bytes = &bytes;
  png_structp png = png_create_read_struct(PNG_LIBPNG_VER_STRING, &reader, png_on_error, png_on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) throw std::runtime_error("libpng: out of memory");
  png_set_read_fn(png, &reader, png_read_bytes);
  const auto fail = [&](const std::string& why) {
    png_destroy_read_struct(&png, &info, nullptr);
    return InputError(path, "cannot decode PNG: " + why);
  };
  PngLayout layout;
  if (!png_decode_header(png, info, &layout)) throw fail("corrupt or truncated image (" + reader.error + ")");
  if (const std::string big = too_large(layout.width, layout.height); !big.empty()) throw fail(big);
  cv::Mat image(layout.height, layout.width, CV_MAKETYPE(layout.depth, layout.channels));
  std::vector<png_bytep> rows(static_cast<std::size_t>(layout.height));
  for (int r = 0; r < layout.height; ++r) rows[static_cast<std::size_t>(r)] = image.ptr(r);
  if (!png_decode_pixels(png, rows.data())) throw fail("corrupt or truncated image (" + reader.error + ")");
  png_destroy_read_struct(&png, &info, nullptr);
  return image;
}

cv::Mat decode_tiff(const std::string& path, const Bytes& bytes) {
  TiffMemory memory{&bytes, 0};
  tiff_error.clear();
  TIFFSetErrorHandler(tiff_on_error);
  TIFFSetWarningHandler(nullptr);
  TIFF* tiff = TIFFClientOpen(path.c_str(), "rm", &memory, tiff_read, tiff_write, tiff_seek, tiff_close, tiff_size,
                              tiff_map, tiff_unmap);
  const auto fail = [&](const std::string& why) {
    if (tiff) TIFFClose(tiff);
    return InputError(path, "cannot decode TIFF: corrupt or truncated image (" +
                                (tiff_error.empty() ? why : tiff_error) + ")");
  };
  if (!tiff) throw fail("no image");
  uint32_t width = 0, height = 0;
  uint16_t samples = 1, bits = 8, format = SAMPLEFORMAT_UINT, planar = PLANARCONFIG_CONTIG;
  TIFFGetField(tiff, TIFFTAG_IMAGEWIDTH, &width);
  TIFFGetField(tiff, TIFFTAG_IMAGELENGTH, &height);
  TIFFGetFieldDefaulted(tiff, TIFFTAG_SAMPLESPERPIXEL, &samples);
  TIFFGetFieldDefaulted(tiff, TIFFTAG_BITSPERSAMPLE, &bits);
  TIFFGetFieldDefaulted(tiff, TIFFTAG_SAMPLEFORMAT, &format);
  TIFFGetFieldDefaulted(tiff, TIFFTAG_PLANARCONFIG, &planar);
  int depth = -1;
  if (bits == 8 && format == SAMPLEFORMAT_UINT) depth = CV_8U;
  if (bits == 16 && format == SAMPLEFORMAT_UINT) depth = CV_16U;
  if (bits == 16 && format == SAMPLEFORMAT_INT) depth = CV_16S;
  if (bits == 32 && format == SAMPLEFORMAT_IEEEFP) depth = CV_32F;
  if (bits == 32 && format == SAMPLEFORMAT_INT) depth = CV_32S;
  if (bits == 64 && format == SAMPLEFORMAT_IEEEFP) depth = CV_64F;
  if (depth < 0 || samples < 1 || samples > 4 || planar != PLANARCONFIG_CONTIG || width == 0 || height == 0)
    throw fail(std::to_string(bits) + "-bit samples of format " + std::to_string(format) + ", " +
               std::to_string(samples) + " per pixel: not a layout binpick reads");
  if (const std::string big = too_large(width, height); !big.empty()) {
    tiff_error.clear();
    throw fail(big);
  }
  cv::Mat image(static_cast<int>(height), static_cast<int>(width), CV_MAKETYPE(depth, samples));
  const tsize_t line = TIFFScanlineSize(tiff);
  if (line != static_cast<tsize_t>(image.cols * image.elemSize())) throw fail("unexpected scanline size");
  for (uint32_t r = 0; r < height; ++r)
    if (TIFFReadScanline(tiff, image.ptr(static_cast<int>(r)), r, 0) < 0) throw fail("cannot read row " + std::to_string(r));
  TIFFClose(tiff);
  if (samples >= 3) cv::cvtColor(image, image, samples == 3 ? cv::COLOR_RGB2BGR : cv::COLOR_RGBA2BGRA);
  return image;
}

Bytes encode_png(const cv::Mat& image) {
  if ((image.depth() != CV_8U && image.depth() != CV_16U) ||
      (image.channels() != 1 && image.channels() != 3 && image.channels() != 4) || image.dims != 2)
    throw std::invalid_argument("encode_png: expected an 8- or 16-bit image of 1, 3 or 4 channels");
  PngWrite writer;
  PngRead errors;  // the error message
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, png_on_error, png_on_warning);
  png_infop info = png ? png_create_info_struct(png) : nullptr;
  if (!info) throw std::runtime_error("libpng: out of memory");
  png_set_write_fn(png, &writer, png_write_bytes, png_flush_nothing);
  const bool ok = png_encode(png, info, image);
  png_destroy_write_struct(&png, &info);
  if (!ok) throw std::runtime_error("PNG encoding failed: " + errors.error);
  return writer.bytes;
}

}  // namespace binpick::io::detail
