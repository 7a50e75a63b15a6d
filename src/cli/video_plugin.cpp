// libbinpick_video.so: the plugin side of video_plugin.hpp.
#include "cli/video_plugin.hpp"

#include <cstdio>
#include <string>

#include <opencv2/videoio.hpp>

extern "C" {

void* binpick_video_open(const char* path, double fps, int width, int height, char* codec, int codec_size,
                         char* error, int error_size) {
  // H.264 plays in every browser; MPEG-4 part 2 (mp4v) where OpenCV's FFmpeg
  // has no H.264 encoder. The first that opens is used.
  const struct {
    int fourcc;
    const char* name;
  } codecs[] = {{cv::VideoWriter::fourcc('a', 'v', 'c', '1'), "H.264"},
                {cv::VideoWriter::fourcc('m', 'p', '4', 'v'), "MPEG-4 part 2"}};
  auto* writer = new cv::VideoWriter();
  std::string reasons;
  for (const auto& c : codecs) {
    try {
      if (writer->open(path, cv::CAP_FFMPEG, c.fourcc, fps, cv::Size(width, height))) {
        std::snprintf(codec, static_cast<std::size_t>(codec_size), "%s", c.name);
        return writer;
      }
      reasons += std::string(reasons.empty() ? "" : ", ") + "no " + c.name + " encoder";
    } catch (const cv::Exception& e) {
      reasons += std::string(reasons.empty() ? "" : ", ") + c.name + ": " + e.what();
    }
  }
  std::snprintf(error, static_cast<std::size_t>(error_size), "cannot open an MP4 writer (OpenCV's FFmpeg: %s)",
                reasons.c_str());
  delete writer;
  return nullptr;
}

void binpick_video_write(void* writer, const unsigned char* bgr, int width, int height, int step) {
  const cv::Mat frame(height, width, CV_8UC3, const_cast<unsigned char*>(bgr), static_cast<std::size_t>(step));
  static_cast<cv::VideoWriter*>(writer)->write(frame);
}

void binpick_video_close(void* writer) {
  auto* w = static_cast<cv::VideoWriter*>(writer);
  w->release();
  delete w;
}

}  // extern "C"
