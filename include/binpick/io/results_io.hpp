// grasps.json, and writing a set of output files all or nothing.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core/mat.hpp>

#include "binpick/core/planner.hpp"

namespace binpick::io {

/// Where a result came from: recorded in every results file.
struct Provenance {
  std::string tool = "binpick";
  std::string version;
  std::string git_commit;
  std::string command;  ///< the command line
  std::uint64_t seed = 0;
  std::string depth_source;   ///< file or built-in scene name
  std::string camera_source;  ///< file or built-in
  std::string mask_source;    ///< the task-space mask's file; "" (and not written) when none
};

/// The plan as JSON: provenance, configuration, status and reason, per-stage
/// counts, and every ranked grasp (pixel pose, score, cluster size, 3D pose).
nlohmann::json plan_result_json(const Provenance& provenance, const PlanConfig& config,
                                const PlanInput& input, const PlanResult& result);

/// PNG bytes (libpng, zlib's fastest level) of an 8- or 16-bit image of 1,
/// 3 (BGR) or 4 (BGRA) channels. Throws std::invalid_argument for other
/// types.
std::vector<std::uint8_t> encode_png(const cv::Mat& image);

/// Files collected in memory and written together: commit() writes each to a
/// temporary name in `directory` (created if needed) and renames them into
/// place only when every write succeeded; on failure it removes what it wrote
/// and throws InputError naming the file.
class OutputSet {
 public:
  void add(const std::string& relative_path, std::vector<std::uint8_t> bytes);
  void add(const std::string& relative_path, const std::string& text);
  void commit(const std::string& directory) const;
  const std::vector<std::pair<std::string, std::vector<std::uint8_t>>>& files() const {
    return files_;
  }

 private:
  std::vector<std::pair<std::string, std::vector<std::uint8_t>>> files_;
};

}  // namespace binpick::io
