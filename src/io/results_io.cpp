#include "binpick/io/results_io.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>

#include "binpick/io/config_io.hpp"
#include "binpick/io/error.hpp"
#include "io/image_codec.hpp"

namespace binpick::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kPi = 3.14159265358979323846;

/// JSON has no NaN or infinity: such values are written as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(); }

/// JSON strings must be UTF-8, and dump() throws on anything else. A command
/// line or file name need not be, so invalid bytes become U+FFFD here.
json text(const std::string& s) {
  return json::parse(json(s).dump(-1, ' ', false, json::error_handler_t::replace));
}

json vector3(const Eigen::Vector3d& v) {
  return json::array({number(v.x()), number(v.y()), number(v.z())});
}

/// Row-major nested array [[r0], [r1], [r2], [r3]].
json matrix4(const Eigen::Isometry3d& X) {
  const Eigen::Matrix4d& M = X.matrix();
  json rows = json::array();
  for (int r = 0; r < 4; ++r) {
    json row = json::array();
    for (int c = 0; c < 4; ++c) row.push_back(number(M(r, c)));
    rows.push_back(row);
  }
  return rows;
}

/// The task-space polygon in pixels and the size of its mask, or "whole_image".
json roi_json(const RegionOfInterest& roi) {
  if (roi.is_whole_image()) return "whole_image";
  json out = json::object();
  if (!roi.polygon.empty()) {
    json polygon = json::array();
    for (const auto& p : roi.polygon) polygon.push_back(json::array({number(p.x), number(p.y)}));
    out["polygon"] = polygon;
  }
  if (!roi.mask.empty()) out["mask_pixels_inside"] = cv::countNonZero(roi.mask);
  return out;
}

json grasp_json(const Grasp& g) {
  return {
      {"rank", g.rank},
      {"centre_px", json::array({number(g.centre_px.x), number(g.centre_px.y)})},
      {"theta_deg", number(g.theta_rad * 180.0 / kPi)},
      {"opening_px", number(g.opening_px)},
      {"score", number(g.score)},
      {"cluster_size", g.cluster_size},
      {"centre_camera_m", vector3(g.centre_camera_m)},
      {"centre_world_m", vector3(g.centre_world_m)},
      {"approach_world", vector3(g.approach_world)},
      {"closing_world", vector3(g.closing_world)},
      {"opening_m", number(g.opening_m)},
      {"finger_depth_m", number(g.finger_depth_m)},
      {"X_world_grasp", matrix4(g.X_world_grasp)},
      {"gdi",
       {{"z_centre_m", number(g.gdi.z_centre_m)},
        {"max_deviation_m", number(g.gdi.max_deviation_m)},
        {"free_fraction", number(g.gdi.free_fraction)},
        {"valid_samples", g.gdi.valid_samples},
        {"clearance_px", number(g.gdi.rect.clearance_px)},
        {"finger_width_px", number(g.gdi.rect.width_px)}}},
  };
}

/// A path inside the output directory: relative, without "." or ".."
/// components, naming a file. Anything else is a programming error.
void check_relative_path(const std::string& relative_path) {
  const fs::path p(relative_path);
  bool ok = !relative_path.empty() && p.is_relative() && p.has_filename();
  for (const fs::path& part : p) {
    if (part == "." || part == "..") ok = false;
  }
  if (!ok) {
    throw std::invalid_argument("OutputSet: '" + relative_path +
                                "' must be a relative file path without . or ..");
  }
}

/// What commit() has done so far, so that a failure can undo it.
class Transaction {
 public:
  ~Transaction() {
    if (!done_) rollback();
  }

  /// Creates `dir` and any missing parents, recording each one it creates.
  void ensure_directory(const fs::path& dir) {
    fs::path prefix;
    for (const fs::path& part : dir) {
      prefix /= part;
      std::error_code ec;
      const fs::file_status status = fs::status(prefix, ec);
      if (fs::exists(status)) {
        if (!fs::is_directory(status)) fail(prefix, "exists and is not a directory");
        continue;
      }
      if (!fs::create_directory(prefix, ec) || ec) {
        fail(prefix, "cannot create directory: " + (ec ? ec.message() : std::string("failed")));
      }
      created_directories_.push_back(prefix);
    }
  }

  void write_temp(const fs::path& final_path, const fs::path& temp_path,
                  const std::vector<std::uint8_t>& bytes) {
    std::error_code ec;
    const fs::file_status status = fs::status(final_path, ec);
    if (fs::exists(status) && fs::is_directory(status)) {
      fail(final_path, "exists and is a directory");
    }
    existed_before_.push_back(fs::exists(status));

    std::FILE* file = std::fopen(temp_path.c_str(), "wb");
    if (!file) {
      fail(final_path,
           "cannot write " + temp_path.filename().string() + ": " + std::strerror(errno));
    }
    temps_.push_back(temp_path);
    const bool written =
        bytes.empty() || std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
    // On disk before the rename makes it visible: a crash leaves the old
    // file or the new one, never a part.
    const bool synced = written && std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
    const int write_errno = errno;
    const bool closed = std::fclose(file) == 0 && synced;
    if (!written || !closed) {
      fail(final_path, "cannot write " + temp_path.filename().string() + ": " +
                           std::strerror(written ? errno : write_errno));
    }
  }

  /// Renames every temporary file into place.
  void publish(const std::vector<fs::path>& finals) {
    finals_ = finals;
    for (std::size_t i = 0; i < temps_.size(); ++i) {
      std::error_code ec;
      fs::rename(temps_[i], finals[i], ec);
      if (ec) fail(finals[i], "cannot rename into place: " + ec.message());
      published_.push_back(i);
    }
    done_ = true;
  }

  [[noreturn]] void fail(const fs::path& path, const std::string& reason) {
    rollback();
    throw InputError(path.string(), reason);
  }

 private:
  void rollback() {
    std::error_code ec;
    for (const fs::path& temp : temps_) fs::remove(temp, ec);
    // A file already renamed over an older one cannot be restored; one that
    // is new is removed. (Renames fail only in rare races: every target was
    // checked before any rename.)
    for (std::size_t i : published_) {
      if (!existed_before_[i]) fs::remove(finals_[i], ec);
    }
    // Innermost first; remove() only removes empty directories, so nothing
    // someone else put there meanwhile is lost.
    for (auto it = created_directories_.rbegin(); it != created_directories_.rend(); ++it) {
      fs::remove(*it, ec);
    }
    temps_.clear();
    published_.clear();
    created_directories_.clear();
    done_ = true;
  }

  std::vector<fs::path> created_directories_;
  std::vector<fs::path> temps_;
  std::vector<bool> existed_before_;
  std::vector<std::size_t> published_;
  std::vector<fs::path> finals_;
  bool done_ = false;
};

}  // namespace

std::vector<std::uint8_t> encode_png(const cv::Mat& image) {
  return detail::encode_png(image);
}

json plan_result_json(const Provenance& provenance, const PlanConfig& config,
                      const PlanInput& input, const PlanResult& result) {
  const Intrinsics& K = input.camera.intrinsics;
  const StageCounts& n = result.counts;
  json grasps = json::array();
  for (const Grasp& g : result.grasps) grasps.push_back(grasp_json(g));
  json out = {
      {"provenance",
       {{"tool", text(provenance.tool)},
        {"version", text(provenance.version)},
        {"git_commit", text(provenance.git_commit)},
        {"command", text(provenance.command)},
        {"seed", provenance.seed},
        {"depth_source", text(provenance.depth_source)},
        {"camera_source", text(provenance.camera_source)}}},
      {"config", plan_config_json(config)},
      {"camera",
       {{"fx", number(K.fx)},
        {"fy", number(K.fy)},
        {"cx", number(K.cx)},
        {"cy", number(K.cy)},
        {"width", K.width},
        {"height", K.height},
        {"X_world_camera", matrix4(input.camera.X_world_camera)}}},
      {"roi", roi_json(input.roi)},
      {"status", to_string(result.status)},
      {"reason", text(result.reason)},
      {"counts",
       {{"sampled", n.sampled},
        {"removed_level1", n.removed_level1},
        {"removed_level2", n.removed_level2},
        {"survivors", n.survivors},
        {"clusters", n.clusters},
        {"candidates", n.candidates},
        {"rejected_candidates", n.rejected_candidates}}},
      {"grasps", grasps},
  };
  if (!provenance.mask_source.empty()) out["provenance"]["mask_source"] = text(provenance.mask_source);
  return out;
}

void OutputSet::add(const std::string& relative_path, std::vector<std::uint8_t> bytes) {
  check_relative_path(relative_path);
  for (const auto& file : files_) {
    if (fs::path(file.first).lexically_normal() == fs::path(relative_path).lexically_normal()) {
      throw std::invalid_argument("OutputSet: '" + relative_path + "' added twice");
    }
  }
  files_.emplace_back(relative_path, std::move(bytes));
}

void OutputSet::add(const std::string& relative_path, const std::string& text) {
  add(relative_path, std::vector<std::uint8_t>(text.begin(), text.end()));
}

void OutputSet::commit(const std::string& directory) const {
  if (directory.empty()) throw InputError("(output directory)", "path is empty");
  const fs::path root(directory);
  Transaction transaction;
  transaction.ensure_directory(root);
  std::vector<fs::path> finals;
  for (const auto& [relative, bytes] : files_) {
    const fs::path final_path = root / relative;
    transaction.ensure_directory(final_path.parent_path());
    fs::path temp_path = final_path;
    temp_path += ".tmp-binpick";
    transaction.write_temp(final_path, temp_path, bytes);
    finals.push_back(final_path);
  }
  transaction.publish(finals);
}

}  // namespace binpick::io
