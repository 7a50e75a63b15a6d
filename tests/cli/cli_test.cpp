// The binpick executable as a user runs it: exit codes 0 / 1 / 2, one clear
// message naming the file, and no output left behind on bad input.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "binpick/core/roi.hpp"
#include "binpick/io/camera_io.hpp"
#include "binpick/io/depth_io.hpp"
#include "binpick/io/results_io.hpp"
#include "binpick/objects/catalog.hpp"
#include "binpick/sim/synthetic_scene.hpp"
#include "cli/cli_fixture.hpp"
#include "objects/test_meshes.hpp"

TEST_F(Cli, HelpAndVersion) {
  Outcome r = run("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("plan"), std::string::npos);
  EXPECT_NE(r.out.find("Exit codes"), std::string::npos);
  r = run("plan --help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("--depth"), std::string::npos);
  EXPECT_NE(r.out.find("--intrinsics"), std::string::npos);
  r = run("scene --help");
  EXPECT_EQ(r.code, 0);
  r = run("--version");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("binpick 0."), std::string::npos);
  EXPECT_EQ(run("plan --version").code, 0);
}

TEST_F(Cli, UsageErrorsExitTwo) {
  EXPECT_EQ(run("").code, 2);
  EXPECT_EQ(run("plan --bogus").code, 2);
  EXPECT_EQ(run("plan --planner gpd").code, 2);
  EXPECT_EQ(run("plan --seed -3").code, 2);
  EXPECT_EQ(run("plan --depth-unit 0").code, 2);
  EXPECT_EQ(run("render --scene bin --noise perlin --out " + path("out")).code, 2);
  EXPECT_FALSE(fs::exists(path("out")));
}

TEST_F(Cli, PlansOnTheBuiltInSceneAndWritesEverything) {
  const Outcome r = run("plan --out " + path("out"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("rank 1:"), std::string::npos) << r.out;
  for (const char* f : {"grasps.json", "fig7.png", "stages/1_sampling.png", "stages/5_gdi.png",
                        "input/depth.png", "input/camera.yaml"}) {
    EXPECT_TRUE(fs::exists(path("out") + "/" + f)) << f;
  }
  const auto json = nlohmann::json::parse(slurp(path("out/grasps.json")));
  EXPECT_EQ(json["status"], "ok");
  EXPECT_EQ(json["provenance"]["seed"], 0);
  EXPECT_FALSE(json["grasps"].empty());
  EXPECT_EQ(json["grasps"][0]["rank"], 1);
  EXPECT_EQ(json["roi"]["polygon"].size(), 4u);
  EXPECT_GT(json["grasps"][0]["gdi"]["z_centre_m"].get<double>(), 1.0);
  EXPECT_EQ(json["config"]["sampling"]["count"], 40000);
  EXPECT_EQ(cv::imread(path("out/fig7.png")).cols, 3 * cv::imread(path("out/stages/5_gdi.png")).cols);
  // No temporary file is left in the folder.
  for (const auto& e : fs::recursive_directory_iterator(path("out"))) {
    EXPECT_EQ(e.path().string().find(".tmp"), std::string::npos) << e.path();
  }
}

TEST_F(Cli, NoPicturesWritesTheSameGraspsAlone) {
  ASSERT_EQ(run("plan --seed 4 --out " + path("with")).code, 0);
  const Outcome r = run("plan --seed 4 --no-pictures --out " + path("without"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote " + path("without") + "/grasps.json\n"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("without/fig7.png")));
  EXPECT_FALSE(fs::exists(path("without/stages")));
  EXPECT_TRUE(fs::exists(path("without/input/depth.png")));  // the built-in input, to plan on again
  auto grasps = [&](const std::string& d) { return nlohmann::json::parse(slurp(path(d + "/grasps.json")))["grasps"].dump(); };
  EXPECT_EQ(grasps("with"), grasps("without"));
}

TEST_F(Cli, SceneFilesPlanLikeTheBuiltInScene) {
  ASSERT_EQ(run("scene --name box --out " + path("box")).code, 0);
  const Outcome r = run("plan --depth " + path("box/depth.png") + " --intrinsics " + path("box/camera.yaml") +
                    " --config " + path("box/plan.yaml") + " --out " + path("out"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("rank 1:"), std::string::npos);
  const auto json = nlohmann::json::parse(slurp(path("out/grasps.json")));
  EXPECT_EQ(json["provenance"]["depth_source"], path("box/depth.png"));
  // The box stands 3 cm tall at the world origin.
  EXPECT_NEAR(json["grasps"][0]["centre_world_m"][2].get<double>(), 0.03, 0.006);
}

/// A .npy of `m` with shape (H, W, 1), as data sets that keep a channel axis
/// write one channel (encode_npy writes (H, W)).
std::vector<std::uint8_t> npy_with_channel_axis(const cv::Mat& m, const std::string& descr) {
  std::string header = "{'descr': '" + descr + "', 'fortran_order': False, 'shape': (" + std::to_string(m.rows) +
                       ", " + std::to_string(m.cols) + ", 1), }";
  header.append((64 - (10 + header.size() + 1) % 64) % 64, ' ');
  header += '\n';
  std::vector<std::uint8_t> out = {0x93, 'N', 'U', 'M', 'P', 'Y', 1, 0, static_cast<std::uint8_t>(header.size()), 0};
  // back_inserter: GCC 12 misreads vector::insert of a range here (-Warray-bounds).
  std::copy(header.begin(), header.end(), std::back_inserter(out));
  const auto* data = m.ptr<std::uint8_t>(0);  // continuous; the test hosts are little-endian
  std::copy(data, data + m.total() * m.elemSize(), std::back_inserter(out));
  return out;
}

/// What a grasp is in the image and the camera frame (the world frame
/// depends on whether the intrinsics file carries a pose).
nlohmann::json grasps_in_camera(const std::string& grasps_json) {
  nlohmann::json out = nlohmann::json::array();
  const nlohmann::json result = nlohmann::json::parse(grasps_json);
  for (const auto& g : result["grasps"]) {
    out.push_back({g["centre_px"], g["theta_deg"], g["score"], g["centre_camera_m"]});
  }
  return out;
}

// Issue 14: the depth, intrinsics and mask formats users bring, each planned
// on the same box scene as its 16-bit PNG + camera_info + polygon config:
// the same grasps.
TEST_F(Cli, PlansOnEveryDepthIntrinsicsAndMaskFormat) {
  ASSERT_EQ(run("scene --name box --out " + path("box")).code, 0);
  const std::string reference_args =
      " --config " + path("box/plan.yaml") + " --seed 3 --no-pictures --out ";
  const Outcome ref = run("plan --depth " + path("box/depth.png") + " --intrinsics " + path("box/camera.yaml") +
                          reference_args + path("ref"));
  ASSERT_EQ(ref.code, 0) << ref.err;
  const nlohmann::json expected = grasps_in_camera(slurp(path("ref/grasps.json")));
  ASSERT_FALSE(expected.empty());

  const binpick::DepthImage depth = binpick::io::read_depth(path("box/depth.png"));
  cv::Mat1w mm;
  depth.convertTo(mm, CV_16U, 1000.0);
  cv::Mat1w tenth_mm;
  depth.convertTo(tenth_mm, CV_16U, 10000.0);
  cv::Mat1d metres64;
  depth.convertTo(metres64, CV_64F);
  write("tenth_mm.png", binpick::io::encode_depth_png(depth, 0.0001));
  std::vector<std::uint8_t> tiff;
  ASSERT_TRUE(cv::imencode(".tiff", depth, tiff));
  write("metres.tiff", tiff);
  write("f4.npy", binpick::io::encode_npy(depth));
  write("f8_hw1.npy", npy_with_channel_axis(metres64, "<f8"));
  write("u2_hw1.npy", npy_with_channel_axis(mm, "<u2"));
  const binpick::Intrinsics& K = binpick::io::read_camera_yaml(path("box/camera.yaml")).intrinsics;
  write("camera.intr", "{\"_fx\": " + std::to_string(K.fx) + ", \"_fy\": " + std::to_string(K.fy) +
                           ", \"_cx\": " + std::to_string(K.cx) + ", \"_cy\": " + std::to_string(K.cy) +
                           ", \"_width\": " + std::to_string(K.width) + ", \"_height\": " +
                           std::to_string(K.height) + ", \"_skew\": 0.0, \"_K\": 0, \"_frame\": \"kinect\"}\n");
  write("K.txt", std::to_string(K.fx) + " 0 " + std::to_string(K.cx) + "\n0 " + std::to_string(K.fy) + " " +
                     std::to_string(K.cy) + "\n0 0 1\n");

  const struct {
    const char* name;
    std::string args;
    const char* layout;  ///< what the log says it read the intrinsics as
  } variants[] = {
      {"png_tenth_mm", "--depth " + path("tenth_mm.png") + " --depth-unit 0.0001 --intrinsics " + path("box/camera.yaml"),
       "ROS camera_info YAML"},
      {"tiff_metres", "--depth " + path("metres.tiff") + " --intrinsics " + path("box/camera.yaml"), "ROS camera_info"},
      {"npy_f4", "--depth " + path("f4.npy") + " --intrinsics " + path("box/camera.yaml"), "ROS camera_info"},
      {"npy_f8_hw1", "--depth " + path("f8_hw1.npy") + " --intrinsics " + path("box/camera.yaml"), "ROS camera_info"},
      {"npy_u2_hw1", "--depth " + path("u2_hw1.npy") + " --intrinsics " + path("box/camera.yaml"), "ROS camera_info"},
      {"intr_json", "--depth " + path("box/depth.png") + " --intrinsics " + path("camera.intr"),
       "perception/gqcnn intrinsics JSON"},
      {"matrix_text", "--depth " + path("box/depth.png") + " --intrinsics " + path("K.txt"),
       "3 x 3 matrix text (image size from the depth image)"},
  };
  for (const auto& v : variants) {
    SCOPED_TRACE(v.name);
    const Outcome r = run("plan " + v.args + reference_args + path(v.name));
    ASSERT_EQ(r.code, 0) << r.err;
    EXPECT_NE(r.err.find(v.layout), std::string::npos) << r.err;
    const nlohmann::json got = grasps_in_camera(slurp(path(std::string(v.name) + "/grasps.json")));
    ASSERT_EQ(got.size(), expected.size());
    for (std::size_t i = 0; i < got.size(); ++i) {
      EXPECT_EQ(got[i][0], expected[i][0]) << "grasp " << i;  // pixel centre
      EXPECT_NEAR(got[i][2].get<double>(), expected[i][2].get<double>(), 1e-6) << "grasp " << i;  // score
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(got[i][3][a].get<double>(), expected[i][3][a].get<double>(), 1e-6) << "grasp " << i;
      }
    }
  }
}

// The same task-space as a mask image (8-bit PNG) instead of the config's
// polygon gives the same grasps; a segmentation image of the box alone,
// grown by --mask-grow so the floor is in, keeps the grasp on the box.
TEST_F(Cli, AMaskOrSegmentationImageIsTheTaskSpace) {
  ASSERT_EQ(run("scene --name box --out " + path("box")).code, 0);
  const std::string common = " --depth " + path("box/depth.png") + " --intrinsics " + path("box/camera.yaml") +
                             " --seed 3 --no-pictures --out ";
  ASSERT_EQ(run("plan --config " + path("box/plan.yaml") + common + path("polygon")).code, 0);
  const auto polygon = nlohmann::json::parse(slurp(path("polygon/grasps.json")));
  std::vector<cv::Point2d> corners;
  for (const auto& p : polygon["roi"]["polygon"]) corners.emplace_back(p[0].get<double>(), p[1].get<double>());
  const binpick::DepthImage depth = binpick::io::read_depth(path("box/depth.png"));
  const cv::Mat1b roi = binpick::make_roi_mask({corners}, depth.cols, depth.rows);
  write("roi.png", binpick::io::encode_png(roi));

  const Outcome r = run("plan --mask " + path("roi.png") + common + path("mask"));
  ASSERT_EQ(r.code, 0) << r.err;
  const auto masked = nlohmann::json::parse(slurp(path("mask/grasps.json")));
  EXPECT_EQ(masked["grasps"], polygon["grasps"]);
  EXPECT_EQ(masked["provenance"]["mask_source"], path("roi.png"));
  EXPECT_EQ(masked["roi"]["mask_pixels_inside"], cv::countNonZero(roi));

  // The box's own pixels (3 cm above the floor), as a segmentation image labels them.
  double floor_m = 0;
  cv::minMaxLoc(depth, nullptr, &floor_m);
  cv::Mat1w labels(depth.size(), std::uint16_t{0});
  cv::Mat1b box;
  cv::compare(depth, floor_m - 0.01, box, cv::CMP_LT);
  labels.setTo(5, box);
  ASSERT_GT(cv::countNonZero(labels), 100);
  write("labels.png", binpick::io::encode_png(labels));
  const Outcome seg = run("plan --mask " + path("labels.png") + " --mask-grow 25" + common + path("seg"));
  ASSERT_EQ(seg.code, 0) << seg.err;
  const auto grasps = nlohmann::json::parse(slurp(path("seg/grasps.json")))["grasps"];
  ASSERT_FALSE(grasps.empty());
  EXPECT_NEAR(grasps[0]["centre_world_m"][2].get<double>(), 0.03, 0.006) << "the grasp is not on the box top";

  // Bad masks: another size, and colour.
  write("small.png", binpick::io::encode_png(cv::Mat1b(10, 10, uchar{1})));
  expect_bad_input("plan --mask " + path("small.png") + common.substr(0, common.find(" --out")), path("small.png"),
                   "roi mask is 10 x 10 px");
  write("colour.png", binpick::io::encode_png(cv::Mat3b(depth.size(), cv::Vec3b(1, 1, 1))));
  expect_bad_input("plan --mask " + path("colour.png") + common.substr(0, common.find(" --out")),
                   path("colour.png"), "expected one channel");
}

TEST_F(Cli, SameSeedSameBytes) {
  ASSERT_EQ(run("plan --seed 9 --noise-sigma 0.003 --out " + path("a")).code, 0);
  ASSERT_EQ(run("plan --seed 9 --noise-sigma 0.003 --out " + path("b")).code, 0);
  auto grasps = [&](const std::string& d) {
    auto j = nlohmann::json::parse(slurp(path(d + "/grasps.json")));
    return j["grasps"].dump();
  };
  EXPECT_EQ(grasps("a"), grasps("b"));
  EXPECT_EQ(slurp(path("a/fig7.png")), slurp(path("b/fig7.png")));
}

TEST_F(Cli, EveryPlannerRunsByName) {
  for (const char* p : {"random", "centroid", "min_eigen_axis", "highest_point", "gdi"}) {
    const Outcome r = run(std::string("plan --scene separated --planner ") + p + " --out " + path(p));
    EXPECT_EQ(r.code, 0) << p << ": " << r.err;
  }
}

TEST_F(Cli, BothReadingsOfEquationTwoAreSelectable) {
  for (const char* score : {"max_deviation", "free_fraction"}) {
    const Outcome r = run(std::string("plan --scene separated --gdi-score ") + score + " --out " + path(score));
    ASSERT_EQ(r.code, 0) << score << ": " << r.err;
    const auto j = nlohmann::json::parse(slurp(path(std::string(score) + "/grasps.json")));
    EXPECT_EQ(j["config"]["gdi"]["score"], score) << j.dump();
  }
  const Outcome bad = run("plan --scene separated --gdi-score mean --out " + path("bad"));
  EXPECT_EQ(bad.code, 2);
  EXPECT_FALSE(fs::exists(path("bad")));
}

TEST_F(Cli, AnEmptyFloorIsNoGrasp) {
  write("floor.png", binpick::io::encode_depth_png(binpick::DepthImage(480, 640, 1.3f)));
  write_camera("camera.yaml");
  const Outcome r = run("plan --depth " + path("floor.png") + " --intrinsics " + path("camera.yaml") +
                    " --out " + path("out"));
  EXPECT_EQ(r.code, 1) << r.err;
  EXPECT_NE(r.out.find("no grasp: nothing_above_background"), std::string::npos) << r.out;
  // A no-grasp plan still records its result and pictures.
  EXPECT_TRUE(fs::exists(path("out/grasps.json")));
}

TEST_F(Cli, RenderedCellsPlanToGraspsOnObjects) {
  for (const char* scene : {"bin", "table"}) {
    const std::string d = path(std::string("render_") + scene);
    const Outcome r = run(std::string("render --scene ") + scene + " --seed 3 --out " + d);
    ASSERT_EQ(r.code, 0) << r.err;
    for (const char* f : {"depth.png", "rgb.png", "segmentation.png", "labels.png", "camera.yaml", "plan.yaml",
                          "render.json"}) {
      EXPECT_TRUE(fs::exists(d + "/" + f)) << scene << " " << f;
    }
    EXPECT_EQ(cv::imread(d + "/depth.png", cv::IMREAD_UNCHANGED).type(), CV_16UC1);
    const Outcome p = run("plan --depth " + d + "/depth.png --intrinsics " + d + "/camera.yaml --config " + d +
                          "/plan.yaml --out " + d + "/plan");
    ASSERT_EQ(p.code, 0) << p.err;
    // The demo objects stand 3-10 cm tall: the chosen grasp is on one.
    const auto json = nlohmann::json::parse(slurp(d + "/plan/grasps.json"));
    const double z = json["grasps"][0]["centre_world_m"][2].get<double>();
    EXPECT_GT(z, 0.02) << scene;
    EXPECT_LT(z, 0.12) << scene;
  }
}

// The README's worked example: the bin seen at 40 deg, planned on with the
// tote's inner floor as the task-space (the plan.yaml render writes for the
// tilted camera) and with the same box given by its corners (roi.box).
TEST_F(Cli, ATiltedFramePlansInsideTheToteWithAWorldTaskSpace) {
  const std::string d = path("tilted");
  const Outcome r = run("render --scene bin --camera kinect_tilted --seed 3 --out " + d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(slurp(d + "/plan.yaml").find("tote:"), std::string::npos);
  EXPECT_NE(slurp(d + "/camera.yaml").find("X_world_camera"), std::string::npos);
  const std::string frame = "plan --depth " + d + "/depth.png --intrinsics " + d + "/camera.yaml ";
  std::ofstream(d + "/box.yaml") << "roi:\n  box: {min: [0.26, -0.29, -0.0295], max: [0.64, 0.29, 0.3005]}\n";
  for (const char* config : {"plan.yaml", "box.yaml"}) {
    const Outcome p = run(frame + "--config " + d + "/" + config + " --out " + d + "/plan_" + config);
    ASSERT_EQ(p.code, 0) << p.err;
    EXPECT_NE(p.err.find("pixels inside"), std::string::npos) << p.err;
    const auto json = nlohmann::json::parse(slurp(d + "/plan_" + config + "/grasps.json"));
    ASSERT_EQ(json["grasps"].size(), 5u) << config;
    EXPECT_EQ(json["roi"]["world_box"]["form"], std::string(config) == "plan.yaml" ? "tote" : "box");
    EXPECT_NEAR(json["roi"]["world_box"]["half_size_m"][0].get<double>(), 0.19, 1e-9);
    for (const auto& g : json["grasps"]) {
      const auto& c = g["centre_world_m"];
      // On an object inside the inner faces: none on a wall or rim.
      EXPECT_GT(c[0].get<double>(), 0.26) << config;
      EXPECT_LT(c[0].get<double>(), 0.64) << config;
      EXPECT_LT(std::abs(c[1].get<double>()), 0.29) << config;
      EXPECT_GT(c[2].get<double>(), 0.015) << config;
    }
  }
  const auto tote = nlohmann::json::parse(slurp(d + "/plan_plan.yaml/grasps.json"));
  const auto box = nlohmann::json::parse(slurp(d + "/plan_box.yaml/grasps.json"));
  EXPECT_EQ(tote["grasps"], box["grasps"]);
  // With a mask as well, the region is where both are: here the image's
  // left half; a mask of another size is refused.
  cv::Mat1b left(480, 640, uchar{0});
  left.colRange(0, 320).setTo(255);
  cv::imwrite(d + "/left.png", left);
  cv::imwrite(d + "/small.png", cv::Mat1b(240, 320, uchar{255}));
  const Outcome m = run(frame + "--config " + d + "/plan.yaml --mask " + d + "/left.png --out " + d + "/plan_left");
  ASSERT_EQ(m.code, 0) << m.err;
  for (const auto& g : nlohmann::json::parse(slurp(d + "/plan_left/grasps.json"))["grasps"]) {
    EXPECT_LT(g["centre_px"][0].get<double>(), 320.0);
  }
  const Outcome s = run(frame + "--config " + d + "/plan.yaml --mask " + d + "/small.png --out " + d + "/plan_small");
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.err.find("small.png"), std::string::npos) << s.err;
  EXPECT_NE(s.err.find("320 x 240"), std::string::npos) << s.err;
  // Without it, the whole image: grasps on the tote's walls and its stand.
  const Outcome w = run(frame + "--out " + d + "/plan_whole");
  ASSERT_EQ(w.code, 0) << w.err;
  int outside = 0;
  const auto whole = nlohmann::json::parse(slurp(d + "/plan_whole/grasps.json"));
  for (const auto& g : whole["grasps"]) {
    const auto& c = g["centre_world_m"];
    if (!(c[0].get<double>() > 0.26 && c[0].get<double>() < 0.64 && std::abs(c[1].get<double>()) < 0.29 &&
          c[2].get<double>() > -0.005))
      ++outside;
  }
  EXPECT_GE(outside, 2);
}

TEST_F(Cli, RenderSameSeedSameBytes) {
  ASSERT_EQ(run("render --scene table --seed 5 --out " + path("a")).code, 0);
  ASSERT_EQ(run("render --scene table --seed 5 --out " + path("b")).code, 0);
  ASSERT_EQ(run("render --scene table --seed 6 --out " + path("c")).code, 0);
  EXPECT_EQ(slurp(path("a/depth.png")), slurp(path("b/depth.png")));
  EXPECT_NE(slurp(path("a/depth.png")), slurp(path("c/depth.png")));
}

TEST_F(Cli, ObjectsListShowValidate) {
  Outcome r = run("objects list");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("50 objects"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("hand_drill"), std::string::npos);
  r = run("objects show mug --out " + path("thumbs"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("parts"), std::string::npos);
  EXPECT_NE(r.out.find("thumbnail  " + path("thumbs") + "/mug_thumbnail.png"), std::string::npos) << r.out;
  const cv::Mat thumb = cv::imread(path("thumbs/mug_thumbnail.png"));
  EXPECT_EQ(thumb.cols, 320);
  EXPECT_EQ(thumb.rows, 240);
  r = run("objects show mug no_such_thing --out " + path("none"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no_such_thing"), std::string::npos);
  EXPECT_FALSE(fs::exists(path("none")));
  r = run("objects validate mug baseball");
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("2 settled, 0 failed"), std::string::npos) << r.out;
  EXPECT_EQ(run("objects validate no_such_thing").code, 2);
  EXPECT_EQ(run("objects").code, 2);
  EXPECT_EQ(run("objects list --catalog " + path("missing.yaml")).code, 2);
}

TEST_F(Cli, ObjectsContactSheet) {
  const Outcome r = run("objects sheet --out " + path("sheet.png"));
  ASSERT_EQ(r.code, 0) << r.err;
  const cv::Mat sheet = cv::imread(path("sheet.png"));
  EXPECT_EQ(sheet.cols, 10 * 256);
  EXPECT_EQ(sheet.rows, 5 * (192 + 22));
}

// ---------------------------------------------------------------- objects import

namespace shapes = binpick::test_meshes;

TEST_F(Cli, ImportListShowValidateAUserObject) {
  write("cup.stl", shapes::stl_ascii(shapes::cup(0.04, 0.005, 0.09, 0.006)));
  Outcome r = run("objects import " + path("cup.stl") + " --name my_cup --mass 0.25 --out " + path("user"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("imported my_cup"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(path("user/my_cup/visual.obj")));
  EXPECT_TRUE(fs::exists(path("user/my_cup/collision_00.obj")));
  const auto cat = binpick::objects::read_catalog(path("user/catalog.yaml"));
  ASSERT_EQ(cat.objects.size(), 1u);
  EXPECT_EQ(cat.objects[0].category, "user");
  EXPECT_DOUBLE_EQ(cat.objects[0].mass_kg, 0.25);
  EXPECT_GE(cat.objects[0].parts(), 3);
  // --catalog takes the folder or its catalog.yaml; --user the default folder.
  r = run("objects list --catalog " + path("user"));
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("my_cup"), std::string::npos);
  EXPECT_NE(r.out.find("1 objects"), std::string::npos);
  ::setenv("BINPICK_USER_OBJECTS", path("user").c_str(), 1);
  r = run("objects show --user my_cup --out " + path("thumbs"));
  ::unsetenv("BINPICK_USER_OBJECTS");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("source     sha256 " + cat.objects[0].source_sha256), std::string::npos) << r.out;
  EXPECT_EQ(cv::imread(path("thumbs/my_cup_thumbnail.png")).cols, 320);
  r = run("objects validate my_cup --catalog " + path("user/catalog.yaml"));
  EXPECT_EQ(r.code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("1 settled, 0 failed"), std::string::npos) << r.out;
}

TEST_F(Cli, ImportDefaultsToTheUserFolderAndReimportsToTheSameBytes) {
  write("ell.obj", shapes::obj(shapes::l_shape(0.12, 0.08, 0.03, 0.04)));
  write("box.ply", shapes::ply_ascii(shapes::box({0.05, 0.04, 0.03})));
  ::setenv("BINPICK_USER_OBJECTS", path("user").c_str(), 1);
  const int a = run("objects import " + path("ell.obj")).code;
  const int b = run("objects import " + path("box.ply") + " --density 700").code;
  const auto first = folder_bytes(path("user"));
  const int c = run("objects import " + path("ell.obj")).code;
  ::unsetenv("BINPICK_USER_OBJECTS");
  EXPECT_EQ(a, 0);
  EXPECT_EQ(b, 0);
  EXPECT_EQ(c, 0);
  EXPECT_EQ(first.size(), 1u + 1u + 2u + 1u + 1u) << "catalog, ell visual + 2 parts, box visual + 1 part";
  EXPECT_EQ(folder_bytes(path("user")), first);
}

TEST_F(Cli, ImportAppliesUnitsAndTheUpAxis) {
  write("mm.stl", shapes::stl_binary(shapes::box({60, 40, 30})));
  ASSERT_EQ(run("objects import " + path("mm.stl") + " --units mm --out " + path("user")).code, 0);
  write("yup.obj", shapes::obj(shapes::z_to_y_up(shapes::box({0.05, 0.04, 0.01}))));
  ASSERT_EQ(run("objects import " + path("yup.obj") + " --up y --out " + path("user")).code, 0);
  write("cm.obj", shapes::obj(shapes::box({5, 4, 3})));
  ASSERT_EQ(run("objects import " + path("cm.obj") + " --scale 0.01 --out " + path("user")).code, 0);
  const auto cat = binpick::objects::read_catalog(path("user/catalog.yaml"));
  ASSERT_EQ(cat.objects.size(), 3u);
  EXPECT_NEAR(cat.find("mm")->dimensions_m.x(), 0.06, 1e-6);
  EXPECT_NEAR(cat.find("mm")->dimensions_m.z(), 0.03, 1e-6);
  EXPECT_NEAR(cat.find("yup")->dimensions_m.y(), 0.04, 1e-6);
  EXPECT_NEAR(cat.find("yup")->dimensions_m.z(), 0.01, 1e-6);
  EXPECT_NEAR(cat.find("cm")->dimensions_m.y(), 0.04, 1e-6);
}

TEST_F(Cli, ImportRejectsBadMeshesAndOptionsAndWritesNothing) {
  // A user folder that already holds an object: it must come out unchanged.
  write("good.obj", shapes::obj(shapes::box({0.05, 0.04, 0.03})));
  ASSERT_EQ(run("objects import " + path("good.obj") + " --out " + path("user")).code, 0);
  const auto before = folder_bytes(path("user"));
  shapes::Mesh nan = shapes::box({0.05, 0.05, 0.05});
  nan.vertices[2].y() = std::numeric_limits<double>::infinity();
  write("nan.stl", shapes::stl_binary(nan));
  write("empty.obj", std::string("v 0 0 0\nv 1 0 0\nv 0 1 0\n"));
  write("flat.obj", std::string("v 0 0 0\nv 0.01 0 0\nv 0.02 0 0\nf 1 2 3\nf 3 2 1\n"));
  write("big.obj", shapes::obj(shapes::box({1.5, 0.2, 0.2})));
  write("tiny.ply", shapes::ply_ascii(shapes::box({0.004, 0.004, 0.004})));
  write("corrupt.stl", std::string("solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n"));
  write("junk.glb", std::string("glTF\x02\x00\x00\x00garbage"));
  const std::string out = " --out " + path("user");
  struct Case {
    std::string args, file, problem;
  };
  const std::vector<Case> cases = {
      {path("nan.stl"), "nan.stl", "NaN or infinite"},
      {path("empty.obj"), "empty.obj", "empty mesh"},
      {path("flat.obj"), "flat.obj", "degenerate"},
      {path("big.obj"), "big.obj", "too large"},
      {path("tiny.ply"), "tiny.ply", "too small"},
      {path("corrupt.stl"), "corrupt.stl", "cannot read"},
      {path("junk.glb"), "junk.glb", "GLB file of 5 bytes"},
      {path("missing.obj"), "missing.obj", "no such file"},
      {path("good.obj") + " --mass -0.5", "good.obj", "mass"},
      {path("good.obj") + " --density 0", "good.obj", "density"},
      {path("good.obj") + " --scale -1", "good.obj", "scale"},
      {path("good.obj") + " --units ft", "good.obj", "--units 'ft'"},
      {path("good.obj") + " --up x", "good.obj", "--up 'x'"},
      {path("good.obj") + " --name Bad-Name", "good.obj", "[a-z0-9_]+"},
      {path("good.obj") + " --units mm --scale 0.001", "", "excludes"},
      {path("good.obj") + " --mass 1 --density 500", "", "excludes"},
  };
  for (const auto& c : cases) {
    const Outcome r = run("objects import " + c.args + out);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.file), std::string::npos) << c.args << ": " << r.err;
    EXPECT_NE(r.err.find(c.problem), std::string::npos) << c.args << ": " << r.err;
    EXPECT_EQ(folder_bytes(path("user")), before) << c.args;
  }
}

TEST_F(Cli, ImportRefusesTheBuiltInSet) {
  write("box.obj", shapes::obj(shapes::box({0.05, 0.04, 0.03})));
  const std::string builtin = std::string(BINPICK_SOURCE_DIR) + "/models/objects";
  const std::string catalog = slurp(builtin + "/catalog.yaml");
  const Outcome r = run("objects import " + path("box.obj") + " --out " + builtin);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("read-only"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(builtin + "/box"));
  EXPECT_EQ(slurp(builtin + "/catalog.yaml"), catalog);
}

TEST_F(Cli, TrialRunsAnExperimentFileAndWritesItsResults) {
  write("sep2.yaml", experiment_yaml("sep2", "paper: {not: 15, op: 15, mt: 15, alpha: 100, beta: 100}\n"));
  const Outcome r = run("trial --experiment " + path("sep2.yaml") + " --threads 1 --out " + path("out"));
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* f : {"tables.md", "attempts.csv", "attempts.jsonl", "runs.csv", "experiments.json",
                        "pictures/sep2__gdi.png", "pictures/sep2__scene.png"})
    EXPECT_TRUE(fs::exists(path("out/") + f)) << f;
  const std::string tables = slurp(path("out/tables.md"));
  EXPECT_NE(tables.find("Table II"), std::string::npos);
  EXPECT_NE(tables.find("| Seperated(Wood) | paper"), std::string::npos) << tables;
  const std::string csv = slurp(path("out/attempts.csv"));
  EXPECT_EQ(csv.rfind("# binpick ", 0), 0u);           // provenance first
  EXPECT_NE(csv.find("sep2,gdi,0,"), std::string::npos);  // attempts logged
  EXPECT_NE(r.out.find("sep2"), std::string::npos);
}

TEST_F(Cli, TrialRunsBothGdiReadingsAndTheOracleOnTheSameScene) {
  std::string yaml = experiment_yaml("three", "");
  yaml.replace(yaml.find("planners: [gdi]"), 15, "planners: [gdi_max, gdi_share, oracle]");
  write("three.yaml", yaml);
  const Outcome r = run("trial --experiment " + path("three.yaml") + " --threads 2 --out " + path("out"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string tables = slurp(path("out/tables.md"));
  for (const char* m : {"binpick gdi_max (n=1)", "binpick gdi_share (n=1)", "binpick oracle (n=1)"})
    EXPECT_NE(tables.find(m), std::string::npos) << m << "\n" << tables;
  const std::string gap = slurp(path("out/gap.md"));
  EXPECT_NE(gap.find("oracle, this cell (`oracle`)"), std::string::npos) << gap;
  const std::string csv = slurp(path("out/attempts.csv"));
  for (const char* m : {"three,gdi_max,0,", "three,gdi_share,0,", "three,oracle,0,"})
    EXPECT_NE(csv.find(m), std::string::npos) << m;
  // --planner takes any method, listed or not.
  const Outcome one = run("trial --experiment " + path("three.yaml") + " --planner gdi_share_noise_free --out " +
                          path("one"));
  ASSERT_EQ(one.code, 0) << one.err;
  EXPECT_NE(slurp(path("one/attempts.csv")).find("three,gdi_share_noise_free,0,"), std::string::npos);
  yaml.replace(yaml.find("oracle]"), 7, "oracel]");
  yaml.replace(0, yaml.find('\n'), "name: typo_method");
  write("typo_method.yaml", yaml);
  fs::remove_all(path("out"));
  expect_bad_input("trial --experiment " + path("typo_method.yaml"), "typo_method.yaml", "unknown planner 'oracel'");
}

TEST_F(Cli, ObjectsIsolationWritesTheTableOfObjectsAlone) {
  const Outcome r = run("objects isolation soap_bar --poses 1 --threads 2 --out " + path("iso"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string md = slurp(path("iso/objects.md"));
  EXPECT_NE(md.find("| soap_bar "), std::string::npos) << md;
  EXPECT_NE(md.find("oracle table"), std::string::npos) << md;
  EXPECT_TRUE(fs::exists(path("iso/objects_attempts.csv")));
  EXPECT_FALSE(fs::exists(path("iso/tables.md")));  // no experiments, no tables
  expect_bad_input("objects isolation no_such_object", "objects", "no object 'no_such_object'");
}

TEST_F(Cli, ObjectsGradeWritesAGridPerPlannerAndRefusesUngradedObjects) {
  const Outcome r = run("objects grade c0_d0_bar_easy --planner oracle gdi_plus --repeats 1 --clutter 2 --threads 2 "
                        "--out " + path("grade"));
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string md = slurp(path("grade/grade.md"));
  EXPECT_NE(md.find("## oracle"), std::string::npos) << md;
  EXPECT_NE(md.find("## gdi_plus"), std::string::npos) << md;
  // The easy bar's cell is measured; the others have no runs.
  const std::size_t row = md.find("| d0 easy", md.find("## oracle"));
  ASSERT_NE(row, std::string::npos) << md;
  std::vector<std::string> cells;
  std::istringstream easy(md.substr(row, md.find('\n', row) - row));
  for (std::string cell; std::getline(easy, cell, '|');) cells.push_back(cell);
  ASSERT_GE(cells.size(), 4u) << md;
  EXPECT_EQ(cells[2].find("—"), std::string::npos) << cells[2];  // c0 bar: measured
  EXPECT_NE(cells[3].find("— / —"), std::string::npos) << cells[3];  // c1 L shape: not graded here
  for (const char* f : {"plots/grade_alone.png", "plots/grade_clutter.png", "runs.csv", "sweep.json"})
    EXPECT_TRUE(fs::exists(fs::path(path("grade")) / f)) << f;
  // The clutter runs had the bar in them, among built-in objects.
  const std::string csv = slurp(path("grade/runs.csv"));
  const std::string rows = csv.substr(csv.find("wall_s\n") + 7);  // after the column header
  EXPECT_NE(rows.find("grade_clutter_c0_d0_bar_easy,oracle,0,"), std::string::npos) << csv;
  EXPECT_EQ(rows.find(",error,"), std::string::npos) << csv;
  // The built-in catalogue's objects have no grid cell.
  expect_bad_input("objects grade banana --catalog " + (fs::path(BINPICK_SOURCE_DIR) / "models/objects").string(),
                   "models/objects", "object 'banana' has no grid cell");
  expect_bad_input("objects grade no_such_object", "models/graded", "no object 'no_such_object'");
}

TEST_F(Cli, ObjectsTryRunsAnImportedMesh) {
  write("block.obj", shapes::obj(shapes::box(Eigen::Vector3d(0.04, 0.05, 0.06))));
  Outcome r = run("objects import " + path("block.obj") + " --name my_block --mass 0.2 --out " + path("user"));
  ASSERT_EQ(r.code, 0) << r.err;
  r = run("objects try my_block --catalog " + path("user") + " --attempts 1 --clutter 2 --threads 2 --out " +
          path("try"));
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("my_block alone, gdi: picked in"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("my_block clutter, gdi: picked in"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("my_block alone, oracle: picked in"), std::string::npos) << r.out;
  EXPECT_TRUE(fs::exists(path("try/tables.md")));
  EXPECT_TRUE(fs::exists(path("try/pictures/try_my_block_alone_table__scene.png")));
  // Every run had the block in it.
  const std::string csv = slurp(path("try/runs.csv"));
  const std::string rows = csv.substr(csv.find("wall_s\n") + 7);  // after the column header
  EXPECT_EQ(rows.find(",error,"), std::string::npos) << csv;
  EXPECT_NE(rows.find("try_my_block_clutter_bin,gdi,0,"), std::string::npos) << csv;
  r = run("objects try no_such_object --catalog " + path("user") + " --out " + path("try2"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("no object 'no_such_object'"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(path("try2")));
}
