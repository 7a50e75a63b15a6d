// libbinpick_video.so: the plugin side of video_plugin.hpp.
#include "cli/video_plugin.hpp"

#include <cstdio>

#include <opencv2/videoio.hpp>

extern "C" {

void* binpick_video_open(const char* path, double fps, int width, int height, char* error, int error_size) {
  auto* writer = new cv::VideoWriter();
  try {
    if (writer->open(path, cv::VideoWriter::fourcc('m', 'p', '4', 'v'), fps, cv::Size(width, height))) return writer;
    std::snprintf(error, static_cast<std::size_t>(error_size), "cannot open an MP4 writer (OpenCV videoio without an MPEG-4 encoder?)");
  } catch (const cv::Exception& e) {
    std::snprintf(error, static_cast<std::size_t>(error_size), "cannot open an MP4 writer: %s", e.what());
  }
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
