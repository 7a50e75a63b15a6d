#include "binpick/io/results_io.hpp"
#include "binpick/io/html.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include "binpick/io/config_io.hpp"
#include "binpick/io/error.hpp"
#include "io/io_test_util.hpp"

namespace binpick::io {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using test::expect_input_error;
using test::read_text;
using test::TempDir;

constexpr double kPi = 3.14159265358979323846;

/// Every entry under `dir`, relative, recursively.
std::set<std::string> listing(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    names.insert(fs::relative(entry.path(), dir).string());
  }
  return names;
}

struct Fixture {
  Provenance provenance;
  PlanConfig config;
  PlanInput input;
  PlanResult result;
};

Fixture example() {
  Fixture f;
  f.provenance.version = "0.1.0";
  f.provenance.git_commit = "abc1234";
  f.provenance.command = "binpick plan --scene clutter --seed 7";
  f.provenance.seed = 7;
  f.provenance.depth_source = "clutter";
  f.provenance.camera_source = "built-in";
  f.config.top_n = 2;
  f.input.camera.intrinsics = Intrinsics{525, 526, 319.5, 239.5, 640, 480};
  f.input.camera.X_world_camera.translate(Eigen::Vector3d(0.0, 0.0, 1.3));
  f.input.camera.X_world_camera.rotate(Eigen::AngleAxisd(kPi, Eigen::Vector3d::UnitX()));

  f.result.status = PlanStatus::kOk;
  f.result.reason = "2 grasps";
  f.result.counts = StageCounts{10000, 6000, 2500, 1500, 10, 10, 3};
  for (int i = 0; i < 2; ++i) {
    Grasp g;
    g.rank = i + 1;
    g.centre_px = {100.5 + i, 200.25};
    g.theta_rad = kPi / 6 * (i + 1);
    g.opening_px = 30;
    g.score = i == 0 ? 0.045 : std::numeric_limits<double>::quiet_NaN();
    g.cluster_size = 120 - i;
    g.centre_camera_m = {0.1, -0.05, 1.25};
    g.centre_world_m = {0.1, 0.05, 0.05};
    g.approach_world = {0, 0, -1};
    g.closing_world = {std::cos(g.theta_rad), -std::sin(g.theta_rad), 0};
    g.X_world_grasp.translate(g.centre_world_m);
    g.opening_m = 0.0714;
    g.finger_depth_m = 0.02;
    f.result.grasps.push_back(g);
  }
  return f;
}

TEST(ResultsIo, JsonHasEveryKey) {
  const Fixture f = example();
  const json j = plan_result_json(f.provenance, f.config, f.input, f.result);
  for (const char* key :
       {"provenance", "config", "camera", "status", "reason", "counts", "grasps"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  const json& p = j["provenance"];
  EXPECT_EQ(p["tool"], "binpick");
  EXPECT_EQ(p["version"], "0.1.0");
  EXPECT_EQ(p["git_commit"], "abc1234");
  EXPECT_EQ(p["command"], "binpick plan --scene clutter --seed 7");
  EXPECT_EQ(p["seed"], 7u);
  EXPECT_EQ(p["depth_source"], "clutter");
  EXPECT_EQ(p["camera_source"], "built-in");

  EXPECT_EQ(j["config"], plan_config_json(f.config));
  EXPECT_EQ(j["status"], to_string(PlanStatus::kOk));
  EXPECT_EQ(j["reason"], "2 grasps");

  const json& cam = j["camera"];
  EXPECT_EQ(cam["fx"], 525.0);
  EXPECT_EQ(cam["fy"], 526.0);
  EXPECT_EQ(cam["cx"], 319.5);
  EXPECT_EQ(cam["cy"], 239.5);
  EXPECT_EQ(cam["width"], 640);
  EXPECT_EQ(cam["height"], 480);
  ASSERT_EQ(cam["X_world_camera"].size(), 4u);
  EXPECT_EQ(cam["X_world_camera"][0].size(), 4u);
  EXPECT_EQ(cam["X_world_camera"][2][3], 1.3);
  EXPECT_NEAR(cam["X_world_camera"][1][1].get<double>(), -1.0, 1e-12);
  EXPECT_EQ(cam["X_world_camera"][3], json::array({0.0, 0.0, 0.0, 1.0}));

  const json& n = j["counts"];
  EXPECT_EQ(n["sampled"], 10000);
  EXPECT_EQ(n["removed_level1"], 6000);
  EXPECT_EQ(n["removed_level2"], 2500);
  EXPECT_EQ(n["survivors"], 1500);
  EXPECT_EQ(n["clusters"], 10);
  EXPECT_EQ(n["candidates"], 10);
  EXPECT_EQ(n["rejected_candidates"], 3);
}

TEST(ResultsIo, GraspValues) {
  const Fixture f = example();
  const json grasps = plan_result_json(f.provenance, f.config, f.input, f.result)["grasps"];
  ASSERT_EQ(grasps.size(), 2u);
  const json& g = grasps[0];
  EXPECT_EQ(g["rank"], 1);
  EXPECT_EQ(g["centre_px"], json::array({100.5, 200.25}));
  EXPECT_NEAR(g["theta_deg"].get<double>(), 30.0, 1e-12);
  EXPECT_EQ(g["opening_px"], 30.0);
  EXPECT_EQ(g["score"], 0.045);
  EXPECT_EQ(g["cluster_size"], 120);
  EXPECT_EQ(g["centre_camera_m"], json::array({0.1, -0.05, 1.25}));
  EXPECT_EQ(g["centre_world_m"], json::array({0.1, 0.05, 0.05}));
  EXPECT_EQ(g["approach_world"], json::array({0.0, 0.0, -1.0}));
  EXPECT_NEAR(g["closing_world"][0].get<double>(), std::cos(kPi / 6), 1e-12);
  EXPECT_EQ(g["opening_m"], 0.0714);
  EXPECT_EQ(g["finger_depth_m"], 0.02);
  ASSERT_EQ(g["X_world_grasp"].size(), 4u);
  EXPECT_EQ(g["X_world_grasp"][0], json::array({1.0, 0.0, 0.0, 0.1}));
  EXPECT_EQ(g["X_world_grasp"][2][3], 0.05);

  EXPECT_EQ(grasps[1]["rank"], 2);
  EXPECT_NEAR(grasps[1]["theta_deg"].get<double>(), 60.0, 1e-12);
  EXPECT_TRUE(grasps[1]["score"].is_null());  // NaN has no JSON number
  // The document serialises (non-finite values would make dump() invalid JSON).
  const std::string text = plan_result_json(f.provenance, f.config, f.input, f.result).dump();
  EXPECT_EQ(text.find("NaN"), std::string::npos);
  EXPECT_EQ(json::parse(text)["grasps"][0]["rank"], 1);
}

TEST(ResultsIo, NonUtf8TextIsReplacedNotThrown) {
  Fixture f = example();
  f.provenance.command = "binpick plan --depth caf\xe9.png";  // Latin-1, not UTF-8
  const json j = plan_result_json(f.provenance, f.config, f.input, f.result);
  std::string dumped;
  EXPECT_NO_THROW(dumped = j.dump());
  EXPECT_EQ(j["provenance"]["command"], "binpick plan --depth caf\xef\xbf\xbd.png");
}

TEST(ResultsIo, FailedPlanHasEmptyGrasps) {
  Fixture f = example();
  f.result.status = PlanStatus::kNothingAboveBackground;
  f.result.reason = "nothing stands above the background";
  f.result.grasps.clear();
  const json j = plan_result_json(f.provenance, f.config, f.input, f.result);
  EXPECT_EQ(j["status"], to_string(PlanStatus::kNothingAboveBackground));
  EXPECT_TRUE(j["grasps"].is_array());
  EXPECT_TRUE(j["grasps"].empty());
}

TEST(OutputSet, WritesEveryFileOnlyAtCommit) {
  TempDir dir;
  const fs::path out = dir.path() / "run" / "one";
  OutputSet files;
  files.add("grasps.json", std::string("{\"a\": 1}\n"));
  files.add("stages/01_samples.png", std::vector<std::uint8_t>{0x89, 'P', 'N', 'G', 0, 255});
  files.add("stages/deep/note.txt", std::string(""));
  EXPECT_EQ(files.files().size(), 3u);
  EXPECT_FALSE(fs::exists(dir.path() / "run"));  // nothing happens before commit

  files.commit(out.string());
  EXPECT_EQ(read_text((out / "grasps.json").string()), "{\"a\": 1}\n");
  EXPECT_EQ(read_text((out / "stages/01_samples.png").string()), std::string("\x89PNG\0\xff", 6));
  EXPECT_TRUE(fs::is_regular_file(out / "stages/deep/note.txt"));
  EXPECT_EQ(fs::file_size(out / "stages/deep/note.txt"), 0u);
  EXPECT_EQ(listing(out), (std::set<std::string>{"grasps.json", "stages", "stages/01_samples.png",
                                                 "stages/deep", "stages/deep/note.txt"}));
}

TEST(OutputSet, ReplacesEarlierOutputsAndKeepsOtherFiles) {
  TempDir dir;
  const std::string out = dir.path().string();
  dir.write("grasps.json", std::string("old"));
  dir.write("unrelated.txt", std::string("keep me"));
  OutputSet files;
  files.add("grasps.json", std::string("new"));
  files.commit(out);
  EXPECT_EQ(read_text(dir.file("grasps.json")), "new");
  EXPECT_EQ(read_text(dir.file("unrelated.txt")), "keep me");
  EXPECT_EQ(listing(dir.path()), (std::set<std::string>{"grasps.json", "unrelated.txt"}));
}

TEST(OutputSet, FailureLeavesNothingNew) {
  TempDir dir;
  // A regular file where a subdirectory must go.
  dir.write("stages", std::string("in the way"));
  dir.write("grasps.json", std::string("previous"));
  const std::set<std::string> before = listing(dir.path());

  OutputSet files;
  files.add("grasps.json", std::string("new"));
  files.add("summary.txt", std::string("new"));
  files.add("stages/01_samples.png", std::string("png"));
  expect_input_error([&] { files.commit(dir.path().string()); }, dir.file("stages"),
                     "not a directory");
  EXPECT_EQ(listing(dir.path()), before);
  EXPECT_EQ(read_text(dir.file("grasps.json")), "previous");
  EXPECT_EQ(read_text(dir.file("stages")), "in the way");
}

TEST(OutputSet, FailureRemovesDirectoriesItCreated) {
  TempDir dir;
  const fs::path out = dir.path() / "new" / "nested";
  OutputSet files;
  files.add("a.txt", std::string("a"));
  files.add("sub/b.txt", std::string("b"));
  // The target of the last file is a directory already: commit writes the
  // others, then fails and must undo its temp files and new directories.
  files.add("c.txt", std::string("c"));
  fs::create_directories(out.parent_path());
  fs::create_directories(out / "c.txt");
  const std::set<std::string> before = listing(dir.path());
  expect_input_error([&] { files.commit(out.string()); }, (out / "c.txt").string(), "directory");
  EXPECT_EQ(listing(dir.path()), before);
  EXPECT_FALSE(fs::exists(out / "sub"));

  // A target directory whose parent is a regular file: nothing is created.
  const std::string file_parent = dir.write("plain", std::string("x"));
  OutputSet more;
  more.add("a.txt", std::string("a"));
  const fs::path under_file = fs::path(file_parent) / "out";
  expect_input_error([&] { more.commit(under_file.string()); }, file_parent, "not a directory");
  EXPECT_EQ(read_text(file_parent), "x");

  // A target directory that does not exist yet is removed again on failure.
  const fs::path fresh = dir.path() / "fresh" / "run";
  OutputSet clash;
  clash.add("x", std::string("file"));
  clash.add("x/y", std::string("needs x to be a directory"));
  EXPECT_THROW(clash.commit(fresh.string()), InputError);
  EXPECT_FALSE(fs::exists(dir.path() / "fresh"));
}

TEST(OutputSet, RejectsBadRelativePaths) {
  OutputSet files;
  EXPECT_THROW(files.add("", std::string("x")), std::invalid_argument);
  EXPECT_THROW(files.add("/etc/passwd", std::string("x")), std::invalid_argument);
  EXPECT_THROW(files.add("../escape.txt", std::string("x")), std::invalid_argument);
  EXPECT_THROW(files.add("dir/", std::string("x")), std::invalid_argument);
  files.add("a/b.txt", std::string("x"));
  EXPECT_THROW(files.add("a/b.txt", std::string("y")), std::invalid_argument);
  EXPECT_THROW(OutputSet().commit(""), InputError);
}

}  // namespace
}  // namespace binpick::io

// ------------------------------------------------------------ html.hpp

namespace binpick {
namespace {

TEST(MarkdownToHtml, TablesHeadingsAndCodeAsHtmlRawHtmlLeftOut) {
  const std::string html = io::markdown_to_html(
      "# Title\n\n<!-- configuration: x -->\n\n| a | b (%) |\n| - | --: |\n| gdi <1> | 90.90 ± 1.2 |\n\n`code`\n");
  EXPECT_NE(html.find("<h1>Title</h1>"), std::string::npos) << html;
  EXPECT_NE(html.find("<table>"), std::string::npos);
  EXPECT_NE(html.find("<th>a</th>"), std::string::npos);
  EXPECT_NE(html.find("<td align=\"right\">90.90 ± 1.2</td>"), std::string::npos) << html;
  EXPECT_NE(html.find("gdi &lt;1&gt;"), std::string::npos);
  EXPECT_NE(html.find("<code>code</code>"), std::string::npos);
  EXPECT_EQ(html.find("configuration: x"), std::string::npos);
}

TEST(HtmlEscape, EscapesWhatWouldEndAnElementOrAnAttribute) {
  EXPECT_EQ(io::html_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
  EXPECT_EQ(io::html_escape("plain ± text"), "plain ± text");
}

}  // namespace
}  // namespace binpick
