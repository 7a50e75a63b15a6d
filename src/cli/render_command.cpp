// binpick render: the cell's Kinect V1 image set, ready for binpick plan.
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include "binpick/core/visualize.hpp"
#include "binpick/io/camera_io.hpp"
#include "binpick/io/config_io.hpp"
#include "binpick/io/error.hpp"
#include "binpick/io/results_io.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/sim/kinect_noise.hpp"
#include "binpick/sim/renderer.hpp"
#include "binpick/version.hpp"
#include "cli/commands.hpp"

namespace binpick::cli {
namespace {

constexpr int kWidth = 640;
constexpr int kHeight = 480;

// A colour per body, stable across runs (body id hashed to a hue).
cv::Mat3b colour_labels(const cv::Mat1i& labels) {
  cv::Mat3b out(labels.size(), cv::Vec3b(0, 0, 0));
  for (int r = 0; r < labels.rows; ++r) {
    for (int c = 0; c < labels.cols; ++c) {
      const int id = labels(r, c);
      if (id < 0) continue;
      const unsigned h = static_cast<unsigned>(id) * 2654435761u;
      out(r, c) = cv::Vec3b(static_cast<uchar>(64 + (h >> 8) % 192), static_cast<uchar>(64 + (h >> 16) % 192),
                            static_cast<uchar>(64 + (h >> 24) % 192));
    }
  }
  return out;
}

struct RenderOptions {
  std::string scene = "bin";
  std::string noise = "kinect_v1";
  std::uint64_t seed = 0;
  std::string camera = "kinect";  // or kinect_tilted (the bin's tote camera at 40 deg)
  std::string out;
};

int run_render(const RenderOptions& o, const std::string& command) {
  const std::string path = sim::scene_path(o.scene);
  try {
    sim::ModelPtr model = sim::load_model(path);
    sim::set_clip_planes(model.get(), 0.05, 6.0);
    sim::DataPtr data = sim::make_data(model.get());
    mj_forward(model.get(), data.get());
    const int camera = sim::camera_id(model.get(), o.camera);

    auto renderer = sim::make_renderer(sim::RenderBackend::kOsmesa, kWidth, kHeight);
    spdlog::info("renderer: {}", renderer->description());
    const sim::Frame frame = renderer->render(model.get(), data.get(), camera, {true, true, true});
    const CameraModel camera_model = sim::camera_model(model.get(), data.get(), camera, kWidth, kHeight);
    const RegionOfInterest roi = sim::task_space_roi(model.get(), data.get(), camera_model);

    synth::KinectNoiseConfig noise;
    noise.model = *synth::noise_model_from_string(o.noise);
    const DepthImage depth = synth::apply_depth_noise(noise, frame.depth, camera_model.intrinsics, o.seed);

    io::OutputSet out;
    out.add("depth.png", io::encode_png(synth::to_freenect_mm(depth)));
    out.add("depth_preview.png", io::encode_png(colorize_depth(depth)));
    out.add("rgb.png", io::encode_png(frame.rgb));
    cv::Mat1w labels;
    frame.segmentation.convertTo(labels, CV_16U, 1.0, 1.0);  // body id + 1, 0 = nothing
    out.add("labels.png", io::encode_png(labels));
    out.add("segmentation.png", io::encode_png(colour_labels(frame.segmentation)));
    out.add("camera.yaml", io::camera_yaml(camera_model, o.camera == "kinect" ? "kinect_v1" : o.camera));
    if (o.camera == "kinect") {
      out.add("plan.yaml", io::roi_config_yaml(roi, "Task-space of " + path + " in image pixels (the site task_space)."));
    } else {
      // At an angle the walls and rims fall inside any image polygon: the
      // task-space is the tote's inner floor in the world instead.
      out.add("plan.yaml", io::tote_config_yaml(sim::task_space_corners(model.get(), data.get()),
                                                TaskSpaceBox::kToteHeight_m, TaskSpaceBox::kToteInset_m,
                                                "Task-space of " + path +
                                                    " in the world: the site task_space's corners (the tote's inner "
                                                    "floor), for the camera " + o.camera + " at an angle."));
    }
    nlohmann::json bodies = nlohmann::json::object();
    for (int b = 0; b < model->nbody; ++b) bodies[std::to_string(b + 1)] = mj_id2name(model.get(), mjOBJ_BODY, b) ? mj_id2name(model.get(), mjOBJ_BODY, b) : "";
    const nlohmann::json info = {{"provenance",
                                  {{"tool", "binpick"},
                                   {"version", kVersion},
                                   {"git_commit", kGitCommit},
                                   {"command", command},
                                   {"seed", o.seed},
                                   {"scene", path},
                                   {"camera", o.camera},
                                   {"renderer", renderer->description()}}},
                                 {"noise", synth::to_string(noise.model)},
                                 {"labels_png", "body id + 1 per pixel, 0 = nothing"},
                                 {"bodies", bodies}};
    out.add("render.json", info.dump(2) + "\n");
    out.commit(o.out);
    std::cout << "wrote " << o.out << "/depth.png (mm), rgb.png, segmentation.png, labels.png, camera.yaml, plan.yaml\n"
              << "plan on it: binpick plan --depth " << o.out << "/depth.png --intrinsics " << o.out
              << "/camera.yaml --config " << o.out << "/plan.yaml\n";
    return kExitOk;
  } catch (const sim::ModelError& e) {
    const std::string what = e.what();
    std::cerr << "binpick render: error: " << (what.rfind(path, 0) == 0 ? what : path + ": " + what) << "\n";
  } catch (const sim::RenderError& e) {
    std::cerr << "binpick render: error: " << e.what() << "\n";
  } catch (const io::InputError& e) {
    std::cerr << "binpick render: error: " << e.what() << "\n";
  }
  return kExitBadInput;
}

}  // namespace

void add_render_command(CLI::App& app, const std::string& command, std::function<int()>& run) {
  auto o = std::make_shared<RenderOptions>();
  CLI::App* sub = app.add_subcommand(
      "render", "Render the cell's Kinect V1 (off-screen, OSMesa): depth PNG in mm, RGB, segmentation, camera "
                "YAML and the task-space, ready for `binpick plan`");
  sub->set_version_flag("--version", std::string("binpick ") + kVersion);
  std::string names;
  for (const auto& n : sim::scene_names()) names += (names.empty() ? "" : ", ") + n;
  sub->add_option("--scene", o->scene, "Cell: " + names + ", or an MJCF file with a camera 'kinect' and a site 'task_space'")
      ->capture_default_str();
  sub->add_option("--noise", o->noise, "Depth noise: none, gaussian, kinect_v1")
      ->check([](const std::string& v) {
        return synth::noise_model_from_string(v) ? std::string() : "unknown noise model '" + v + "'";
      })
      ->capture_default_str();
  sub->add_option("--camera", o->camera,
                  "The cell's camera: kinect (1.3 m overhead) or, in the bin cell, kinect_tilted (40 deg off "
                  "vertical, the walls in view; plan on it with a world box task-space, README)")
      ->capture_default_str();
  sub->add_option("--seed", o->seed, "Noise seed")->check(CLI::NonNegativeNumber)->capture_default_str();
  sub->add_option("--out", o->out, "Output folder")->required();
  sub->callback([&run, o, command] { run = [o, command] { return run_render(*o, command); }; });
}

}  // namespace binpick::cli
