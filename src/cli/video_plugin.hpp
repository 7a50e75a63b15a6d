// MP4 files of a run (`binpick trial --video`) through OpenCV's videoio,
// which brings about 240 shared libraries (FFmpeg's codecs, GStreamer) that
// every binpick process would load at start-up, 0.15 s of a `binpick plan`
// that needs none of them. So videoio lives in a plugin,
// libbinpick_video.so, beside the executable (or in
// <libdir>/binpick/ once installed), loaded only when a video is asked for.
#pragma once

#include <string>

#include <opencv2/core/mat.hpp>

// The plugin's C interface (video_plugin.cpp).
extern "C" {
/// An MP4 writer of `width` x `height` BGR frames at `fps`, H.264 where
/// OpenCV's FFmpeg has an encoder for it and MPEG-4 part 2 otherwise (the
/// one chosen in `codec`), or null with the reason in `error`.
void* binpick_video_open(const char* path, double fps, int width, int height, char* codec, int codec_size,
                         char* error, int error_size);
/// Appends one frame (8-bit BGR, rows `step` bytes apart).
void binpick_video_write(void* writer, const unsigned char* bgr, int width, int height, int step);
/// Finishes the file and frees the writer.
void binpick_video_close(void* writer);
}

namespace binpick::cli {

/// An MP4 file, written through the plugin. Throws io::InputError naming
/// `path` when the plugin or both encoders are missing.
class VideoFile {
 public:
  VideoFile(const std::string& path, double fps, int width, int height);
  ~VideoFile();
  VideoFile(const VideoFile&) = delete;
  VideoFile& operator=(const VideoFile&) = delete;
  void write(const cv::Mat& bgr);
  void close();
  /// "H.264" or "MPEG-4 part 2".
  const std::string& codec() const { return codec_; }

 private:
  void* writer_ = nullptr;
  void (*write_)(void*, const unsigned char*, int, int, int) = nullptr;
  void (*close_)(void*) = nullptr;
  std::string codec_;
};

}  // namespace binpick::cli
