#include <dlfcn.h>

#include <filesystem>
#include <vector>

#include "binpick/io/error.hpp"
#include "cli/video_plugin.hpp"

namespace binpick::cli {
namespace {

namespace fs = std::filesystem;

// The plugin: beside the executable (the build tree), else where it is
// installed. Loaded once; null with the loader's message when missing.
void* plugin(std::string* error) {
  static std::string message;
  static void* handle = [] {
    std::vector<fs::path> candidates;
    std::error_code ec;
    const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) candidates.push_back(exe.parent_path() / "libbinpick_video.so");
    candidates.push_back(fs::path(BINPICK_PLUGIN_DIR) / "libbinpick_video.so");
    for (const auto& c : candidates) {
      if (!fs::exists(c)) continue;
      if (void* h = ::dlopen(c.c_str(), RTLD_NOW | RTLD_LOCAL)) return h;
      message = ::dlerror();
      return static_cast<void*>(nullptr);
    }
    message = "libbinpick_video.so is neither beside the executable nor in " + std::string(BINPICK_PLUGIN_DIR);
    return static_cast<void*>(nullptr);
  }();
  *error = message;
  return handle;
}

}  // namespace

VideoFile::VideoFile(const std::string& path, double fps, int width, int height) {
  std::string error;
  void* h = plugin(&error);
  if (!h) throw io::InputError(path, "cannot write videos: " + error);
  auto open = reinterpret_cast<void* (*)(const char*, double, int, int, char*, int, char*, int)>(
      ::dlsym(h, "binpick_video_open"));
  write_ = reinterpret_cast<void (*)(void*, const unsigned char*, int, int, int)>(::dlsym(h, "binpick_video_write"));
  close_ = reinterpret_cast<void (*)(void*)>(::dlsym(h, "binpick_video_close"));
  if (!open || !write_ || !close_) throw io::InputError(path, "cannot write videos: libbinpick_video.so lacks its functions");
  char codec[64] = "";
  char message[512] = "";
  writer_ = open(path.c_str(), fps, width, height, codec, sizeof codec, message, sizeof message);
  if (!writer_) throw io::InputError(path, message);
  codec_ = codec;
}

VideoFile::~VideoFile() { close(); }

void VideoFile::write(const cv::Mat& bgr) {
  if (writer_) write_(writer_, bgr.data, bgr.cols, bgr.rows, static_cast<int>(bgr.step));
}

void VideoFile::close() {
  if (writer_) close_(writer_);
  writer_ = nullptr;
}

}  // namespace binpick::cli
