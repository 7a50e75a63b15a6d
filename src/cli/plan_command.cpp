// binpick plan: grasps on one depth image (a file or a built-in scene), and
// binpick scene: write a built-in scene as files that plan reads.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <spdlog/spdlog.h>

#include "binpick/core/planner.hpp"
#include "binpick/core/task_space.hpp"
#include "binpick/core/visualize.hpp"
#include "binpick/io/camera_io.hpp"
#include "binpick/io/config_io.hpp"
#include "binpick/io/depth_io.hpp"
#include "binpick/io/error.hpp"
#include "binpick/io/results_io.hpp"
#include "binpick/sim/synthetic_scene.hpp"
#include "binpick/version.hpp"
#include "cli/commands.hpp"

namespace binpick::cli {
namespace {

std::string format(const char* fmt, double a, double b = 0, double c = 0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, fmt, a, b, c);
  return buf;
}

std::string describe(const Grasp& g, PlannerKind planner) {
  std::ostringstream s;
  s << "rank " << g.rank << ": pixel " << format("(%.1f, %.1f)", g.centre_px.x, g.centre_px.y)
    << " closing " << format("%.1f", g.theta_rad * 180.0 / M_PI) << " deg, "
    << (planner == PlannerKind::kGdi ? "GDI " : planner == PlannerKind::kGdiPlus ? "GDI+ " : "score ")
    << format("%.4g", g.score) << "; world "
    << format("(%.3f, %.3f, %.3f)", g.centre_world_m.x(), g.centre_world_m.y(), g.centre_world_m.z())
    << " m, opening " << format("%.3f", g.opening_m) << " m, finger depth "
    << format("%.3f", g.finger_depth_m) << " m";
  return s.str();
}

// A built-in scene rendered to a depth image, with optional noise.
struct SceneInput {
  synth::Scene scene;
  DepthImage depth;
};

SceneInput render_builtin(const std::string& name, double noise_sigma_m, std::uint64_t seed) {
  SceneInput in{synth::builtin_scene(name), {}};
  in.depth = synth::render(in.scene).depth;
  if (noise_sigma_m > 0) synth::add_gaussian_noise(in.depth, noise_sigma_m, seed);
  return in;
}

std::string scene_names() {
  std::string s;
  for (const auto& n : synth::builtin_scene_names()) s += (s.empty() ? "" : ", ") + n;
  return s;
}

struct PlanOptions {
  std::string depth_file;
  std::string intrinsics_file;
  std::string config_file;
  std::string scene = "clutter";
  std::string planner;
  std::string gdi_score;  // "", max_deviation or free_fraction
  std::uint64_t seed = 0;
  double depth_unit_m = 0.001;
  double noise_sigma_m = 0.0;
  std::string mask_file;  // task-space mask or segmentation image ("" = none)
  int mask_grow_px = 0;
  std::string out = "out/plan";
  bool no_pictures = false;  // grasps.json only: a script planning frame after frame
};

int run_plan(const PlanOptions& o, const std::string& command) {
  try {
    // Inputs, all read and checked before anything is written.
    io::PlanFile file;
    if (!o.config_file.empty()) file = io::read_plan_config(o.config_file);
    PlanConfig& config = file.config;
    if (!o.planner.empty()) config.planner = *planner_from_string(o.planner);
    if (!o.gdi_score.empty())
      config.gdi.score = o.gdi_score == "free_fraction" ? GdiScore::kFreeFraction : GdiScore::kMaxDeviation;

    PlanInput input;
    io::Provenance prov{"binpick", kVersion, kGitCommit, command, o.seed, "", "", ""};
    std::optional<SceneInput> builtin;
    std::string camera_note;
    bool camera_has_pose = true;  // a built-in scene's camera has its pose
    if (!o.depth_file.empty()) {
      input.depth = io::read_depth(o.depth_file, io::DepthReadOptions{o.depth_unit_m});
      const io::CameraFile camera = io::read_camera(o.intrinsics_file, input.depth.size());
      input.camera = camera.camera;
      camera_has_pose = camera.has_pose;
      // Logged once every input has been read: bad input gets one line.
      camera_note = "read " + o.intrinsics_file + " as " + io::to_string(camera.layout) +
                    (camera.layout == io::CameraLayout::kMatrixText ? " (image size from the depth image)" : "");
      prov.depth_source = o.depth_file;
      prov.camera_source = o.intrinsics_file + " (" + io::to_string(camera.layout) + ")";
    } else {
      builtin = render_builtin(o.scene, o.noise_sigma_m, o.seed);
      input.camera = builtin->scene.camera;
      input.depth = builtin->depth;
      input.roi = builtin->scene.roi;
      prov.depth_source = "built-in scene '" + o.scene + "'";
      prov.camera_source = "built-in (Kinect V1 1.3 m overhead)";
      spdlog::info("planning on built-in scene '{}' ({} shapes, noise sigma {} m)", o.scene,
                   builtin->scene.shapes.size(), o.noise_sigma_m);
    }
    if (file.roi) input.roi = *file.roi;
    if (!o.mask_file.empty()) {
      input.roi.mask = io::read_mask(o.mask_file);
      if (o.mask_grow_px > 0) {
        const int d = 2 * o.mask_grow_px + 1;
        cv::dilate(input.roi.mask, input.roi.mask, cv::getStructuringElement(cv::MORPH_ELLIPSE, {d, d}));
      }
      prov.mask_source = o.mask_file;
    }
    if (file.task_space_box) {
      // A world box: the pixels whose depth point lies in it (with a mask,
      // where both are).
      const std::string key = "roi." + file.roi_form;
      if (!camera_has_pose) {
        throw io::InputError(o.intrinsics_file, "has no X_world_camera, and " + key + " in " + o.config_file +
                                                    " is in the world frame: give the camera's pose as a "
                                                    "camera_info YAML's X_world_camera (4 x 4, row-major)");
      }
      cv::Mat1b box_mask = task_space_box_mask(*file.task_space_box, input.camera, input.depth);
      if (!input.roi.mask.empty()) {
        if (input.roi.mask.size() != box_mask.size()) {
          throw io::InputError(o.depth_file + " and " + o.intrinsics_file + " (mask " + o.mask_file + ")",
                               "roi mask is " + std::to_string(input.roi.mask.cols) + " x " +
                                   std::to_string(input.roi.mask.rows) + " px, the image " +
                                   std::to_string(box_mask.cols) + " x " + std::to_string(box_mask.rows));
        }
        cv::Mat1b other;
        cv::compare(input.roi.mask, 0, other, cv::CMP_NE);
        cv::bitwise_and(box_mask, other, box_mask);
      }
      if (cv::countNonZero(box_mask) == 0) {
        throw io::InputError(o.config_file, key + ": no pixel of " +
                                                (o.depth_file.empty() ? std::string("the built-in scene") : o.depth_file) +
                                                " has its depth point inside it (check it against X_world_camera in " +
                                                (o.intrinsics_file.empty() ? std::string("the camera") : o.intrinsics_file) +
                                                ")");
      }
      input.roi.mask = box_mask;
      spdlog::info("task-space: {} from {}, {} pixels inside", key, o.config_file, cv::countNonZero(box_mask));
    }

    PlanResult result;
    try {
      result = plan(config, input, o.seed);
    } catch (const std::invalid_argument& e) {
      // The size check and the region check involve more than one file.
      std::string files = o.depth_file.empty() ? "built-in scene" : o.depth_file + " and " + o.intrinsics_file;
      if (file.roi || file.task_space_box) files += " (roi from " + o.config_file + ")";
      if (!o.mask_file.empty()) files += " (mask " + o.mask_file + ")";
      throw io::InputError(files, e.what());
    }
    if (result.status == PlanStatus::kInvalidInput) {
      throw io::InputError(o.depth_file.empty() ? "built-in scene" : o.depth_file, result.reason);
    }
    if (!camera_note.empty()) spdlog::info("{}", camera_note);

    // Outputs, written together.
    io::OutputSet out;
    nlohmann::json record = io::plan_result_json(prov, config, input, result);
    if (file.task_space_box) {
      // The world box the mask came from, as the core holds it.
      const TaskSpaceBox& box = *file.task_space_box;
      nlohmann::json X = nlohmann::json::array();
      for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) X.push_back(box.X_world_box.matrix()(r, c));
      record["roi"]["world_box"] = {{"form", file.roi_form},
                                    {"X_world_box", X},
                                    {"half_size_m", {box.half_size_m.x(), box.half_size_m.y(), box.half_size_m.z()}}};
    }
    out.add("grasps.json", record.dump(2) + "\n");
    std::size_t panels = 0;
    if (!o.no_pictures) {
      const StagePictures pictures = draw_stages(config, input, result);
      out.add("fig7.png", io::encode_png(pictures.overview));
      for (const auto& [stem, image] : pictures.panels) out.add("stages/" + stem + ".png", io::encode_png(image));
      panels = pictures.panels.size();
    }
    if (builtin) {
      // The built-in input as files, so the same plan can be rerun from them.
      out.add("input/depth.png", io::encode_depth_png(input.depth, 0.001));
      out.add("input/camera.yaml", io::camera_yaml(input.camera, "kinect_v1"));
    }
    out.commit(o.out);
    spdlog::info("{}", result.reason);
    if (o.no_pictures)
      spdlog::info("wrote {}/grasps.json", o.out);
    else
      spdlog::info("wrote {}/grasps.json, {}/fig7.png and {} stage pictures", o.out, o.out, panels);

    if (!result.ok()) {
      std::cout << "no grasp: " << to_string(result.status) << ": " << result.reason << "\n";
      return kExitNoGrasp;
    }
    std::cout << describe(result.grasps.front(), config.planner) << "\n";
    return kExitOk;
  } catch (const io::InputError& e) {
    std::cerr << "binpick plan: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::cerr << "binpick plan: error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

struct SceneOptions {
  std::string name = "clutter";
  double noise_sigma_m = 0.0;
  std::uint64_t seed = 0;
  std::string out;
};

int run_scene(const SceneOptions& o) {
  try {
    const SceneInput in = render_builtin(o.name, o.noise_sigma_m, o.seed);
    io::OutputSet out;
    out.add("depth.png", io::encode_depth_png(in.depth, 0.001));
    out.add("camera.yaml", io::camera_yaml(in.scene.camera, "kinect_v1"));
    out.add("depth_preview.png", io::encode_png(colorize_depth(in.depth)));
    // The task-space as a plan config, so `binpick plan --config` uses it.
    out.add("plan.yaml", io::roi_config_yaml(in.scene.roi, "Task-space of built-in scene '" + o.name +
                                                               "' in image pixels."));
    out.commit(o.out);
    std::cout << "wrote " << o.out << "/depth.png, camera.yaml, plan.yaml and depth_preview.png\n"
              << "plan on it: binpick plan --depth " << o.out << "/depth.png --intrinsics " << o.out
              << "/camera.yaml --config " << o.out << "/plan.yaml\n";
    return kExitOk;
  } catch (const io::InputError& e) {
    std::cerr << "binpick scene: error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace

void add_plan_command(CLI::App& app, const std::string& command, std::function<int()>& run) {
  auto o = std::make_shared<PlanOptions>();
  CLI::App* sub = app.add_subcommand(
      "plan",
      "Plan grasps on one depth image: writes grasps.json and Fig. 7-style stage pictures, and prints "
      "the chosen grasp.\nWithout --depth it plans on a built-in synthetic scene.");
  sub->set_version_flag("--version", std::string("binpick ") + kVersion);
  auto* depth = sub->add_option("--depth", o->depth_file,
                                "Depth image: 16-bit PNG (integer units, see --depth-unit), 32-bit float "
                                "TIFF (metres) or .npy of shape (H, W) or (H, W, 1): float32/float64 metres "
                                "or uint16 units");
  depth->check(CLI::ExistingFile);
  auto* intr = sub->add_option("--intrinsics", o->intrinsics_file,
                               "Camera intrinsics: ROS camera_info YAML (.yaml; optional X_world_camera), "
                               "perception/gqcnn JSON (.json, .intr: fx, fy, cx, cy, width, height) or a "
                               "3 x 3 matrix as text (.txt; the image size is the depth's)");
  intr->check(CLI::ExistingFile);
  depth->needs(intr);
  intr->needs(depth);
  sub->add_option("--config", o->config_file, "Planner configuration YAML (see README)")
      ->check(CLI::ExistingFile);
  std::string planners;
  for (PlannerKind k : all_planners()) planners += (planners.empty() ? "" : ", ") + std::string(to_string(k));
  sub->add_option("--planner", o->planner, "Planner: " + planners + " (default: gdi, or the config's)")
      ->check([](const std::string& v) {
        return planner_from_string(v) ? std::string() : "unknown planner '" + v + "'";
      });
  sub->add_option("--gdi-score", o->gdi_score,
                  "GDI's reading of equation 2: max_deviation (as printed) or free_fraction (the text's share of "
                  "positive deviations); default: the config's (gdi.score)")
      ->check(CLI::IsMember({"max_deviation", "free_fraction"}));
  sub->add_option("--seed", o->seed, "Seed for every random choice")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  sub->add_option("--depth-unit", o->depth_unit_m,
                  "Metres per count in 16-bit PNG / uint16 .npy depth (Kinect: 0.001; 0.1 mm: 0.0001)")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  auto* mask = sub->add_option("--mask", o->mask_file,
                               "Task-space mask or segmentation image, the depth's size: 8/16-bit PNG or "
                               ".npy (bool, uint8, uint16); non-zero pixels are inside (with the config's "
                               "roi polygon, where both are)");
  mask->check(CLI::ExistingFile)->needs(depth);
  sub->add_option("--mask-grow", o->mask_grow_px,
                  "Grow the mask by this many pixels: a segmentation image marks only the objects, and the "
                  "background is fitted inside the region, so let in the floor around them [px]")
      ->check(CLI::Range(0, 1000))
      ->needs(mask)
      ->capture_default_str();
  sub->add_option("--scene", o->scene, "Built-in synthetic scene when no --depth is given: " + scene_names())
      ->check(CLI::IsMember(synth::builtin_scene_names()))
      ->capture_default_str()
      ->excludes(depth);
  sub->add_option("--noise-sigma", o->noise_sigma_m,
                  "Gaussian depth noise added to the built-in scene [m]")
      ->check(CLI::Range(0.0, 0.1))
      ->capture_default_str()
      ->excludes(depth);
  sub->add_option("--out", o->out, "Output folder")->capture_default_str();
  sub->add_flag("--no-pictures", o->no_pictures,
                "Write grasps.json only, without fig7.png and the stage pictures (about 0.1 s less a frame)");
  sub->callback([&run, o, command] { run = [o, command] { return run_plan(*o, command); }; });
}

void add_scene_command(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<SceneOptions>();
  CLI::App* sub = app.add_subcommand(
      "scene", "Write a built-in synthetic scene (depth PNG in mm, camera YAML, task-space config) for "
               "`binpick plan`");
  sub->set_version_flag("--version", std::string("binpick ") + kVersion);
  sub->add_option("--name", o->name, "Scene: " + scene_names())
      ->check(CLI::IsMember(synth::builtin_scene_names()))
      ->capture_default_str();
  sub->add_option("--noise-sigma", o->noise_sigma_m, "Gaussian depth noise [m]")
      ->check(CLI::Range(0.0, 0.1))
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "Noise seed")->check(CLI::NonNegativeNumber)->capture_default_str();
  sub->add_option("--out", o->out, "Output folder")->required();
  sub->callback([&run, o] { run = [o] { return run_scene(*o); }; });
}

}  // namespace binpick::cli
