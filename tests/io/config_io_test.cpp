#include "binpick/io/config_io.hpp"

#include <gtest/gtest.h>

#include <string>

#include "binpick/io/error.hpp"
#include "io/io_test_util.hpp"

namespace binpick::io {
namespace {

using test::expect_input_error;
using test::TempDir;

/// Parses `yaml` and expects an InputError naming the source and `word`.
void expect_rejected(const std::string& yaml, const std::string& word) {
  SCOPED_TRACE(yaml);
  expect_input_error([&] { parse_plan_config(yaml, "test.yaml"); }, "test.yaml", word);
}

TEST(ConfigIo, RoiConfigReadsBackExactly) {
  const RegionOfInterest roi{{{100.25, 50.5}, {540.125, 50.5}, {540.125, 430.75}, {100.25, 1.0 / 3.0}}};
  const PlanFile file = parse_plan_config(roi_config_yaml(roi, "a region"), "roi.yaml");
  ASSERT_TRUE(file.roi.has_value());
  ASSERT_EQ(file.roi->polygon.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(file.roi->polygon[i], roi.polygon[i]);
}

TEST(ConfigIo, EmptyMappingGivesDefaults) {
  const PlanFile file = parse_plan_config("{}", "empty.yaml");
  EXPECT_EQ(plan_config_json(file.config), plan_config_json(PlanConfig{}));
  EXPECT_FALSE(file.roi.has_value());
  // An empty document (no mapping at all) is the same.
  EXPECT_EQ(plan_config_json(parse_plan_config("", "blank.yaml").config),
            plan_config_json(PlanConfig{}));
  EXPECT_EQ(plan_config_json(parse_plan_config("# only a comment\n", "c.yaml").config),
            plan_config_json(PlanConfig{}));
}

TEST(ConfigIo, OverridesArePresentKeysOnly) {
  const std::string yaml = R"(
planner: random
top_n: 3
min_region_area_px: 50
gripper: {opening_px: 42.5, max_finger_depth_m: 0.02}
sampling: {count: 2000}
background:
  method: percentile
  percentile: 0.9
  grid_step_px: 2
filter: {depth_margin_m: 0.01, end_depth_difference_m: 0.03}
kmeans: {clusters: 7, restarts: 5, tolerance_px: 0.5}
axis: {formula: paper_printed}
gdi: {score: free_fraction, samples_along: 3, insertion_depth_m: 0.02}
)";
  const PlanConfig c = parse_plan_config(yaml, "overrides.yaml").config;
  const PlanConfig d;
  EXPECT_EQ(c.planner, PlannerKind::kRandom);
  EXPECT_EQ(c.top_n, 3);
  EXPECT_EQ(c.min_region_area_px, 50);
  EXPECT_EQ(c.gripper.opening_px, 42.5);
  EXPECT_EQ(c.gripper.max_finger_depth_m, 0.02);
  EXPECT_EQ(c.gripper.finger_width_m, d.gripper.finger_width_m);  // untouched
  EXPECT_EQ(c.sampling.count, 2000);
  EXPECT_EQ(c.background.method, BackgroundMethod::kPercentile);
  EXPECT_EQ(c.background.percentile, 0.9);
  EXPECT_EQ(c.background.grid_step_px, 2);
  EXPECT_EQ(c.background.ransac_iterations, d.background.ransac_iterations);
  EXPECT_EQ(c.filter.depth_margin_m, 0.01);
  EXPECT_EQ(c.filter.end_depth_difference_m, 0.03);
  EXPECT_EQ(c.kmeans.clusters, 7);
  EXPECT_EQ(c.kmeans.restarts, 5);
  EXPECT_EQ(c.kmeans.tolerance_px, 0.5);
  EXPECT_EQ(c.kmeans.max_iterations, d.kmeans.max_iterations);
  EXPECT_EQ(c.axis.formula, AxisFormula::kPaperPrinted);
  EXPECT_EQ(c.gdi.score, GdiScore::kFreeFraction);
  EXPECT_EQ(c.gdi.samples_along, 3);
  EXPECT_EQ(c.gdi.samples_across, d.gdi.samples_across);
  EXPECT_EQ(c.gdi.insertion_depth_m, 0.02);
}

TEST(ConfigIo, EveryPlannerNameIsAccepted) {
  for (PlannerKind kind : all_planners()) {
    const std::string name = to_string(kind);
    EXPECT_EQ(parse_plan_config("planner: " + name, "p.yaml").config.planner, kind) << name;
  }
}

TEST(ConfigIo, ABoxInTheWorldIsTheTaskSpace) {
  const PlanFile file = parse_plan_config("roi:\n  box: {min: [0.26, -0.29, -0.03], max: [0.64, 0.29, 0.3]}\n", "b.yaml");
  EXPECT_FALSE(file.roi.has_value());
  ASSERT_TRUE(file.task_space_box.has_value());
  EXPECT_EQ(file.roi_form, "box");
  EXPECT_TRUE(file.task_space_box->contains({0.45, 0.0, 0.0}));
  EXPECT_FALSE(file.task_space_box->contains({0.25, 0.0, 0.1}));
  EXPECT_NEAR(file.task_space_box->half_size_m.x(), 0.19, 1e-12);
}

TEST(ConfigIo, ToteConfigReadsBack) {
  const std::array<Eigen::Vector3d, 4> corners = {Eigen::Vector3d(0.25, -0.3, 0.0005), Eigen::Vector3d(0.65, -0.3, 0.0005),
                                                  Eigen::Vector3d(0.65, 0.3, 0.0005), Eigen::Vector3d(0.25, 0.3, 0.0005)};
  const std::string yaml = tote_config_yaml(corners, 0.3, 0.01, "a tote");
  EXPECT_NE(yaml.find("corners: [[0.25, -0.3, 0.0005], [0.65, -0.3, 0.0005]"), std::string::npos) << yaml;
  const PlanFile file = parse_plan_config(yaml, "t.yaml");
  ASSERT_TRUE(file.task_space_box.has_value());
  EXPECT_EQ(file.roi_form, "tote");
  const TaskSpaceBox expected = TaskSpaceBox::tote(corners, 0.3, 0.01);
  EXPECT_TRUE(file.task_space_box->X_world_box.isApprox(expected.X_world_box, 1e-12));
  EXPECT_TRUE(file.task_space_box->half_size_m.isApprox(expected.half_size_m, 1e-12));
  // below_m given: the box reaches that far under the floor.
  const PlanFile deep = parse_plan_config(
      "roi: {tote: {corners: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], height_m: 0.2, inset_m: 0, below_m: 0.1}}",
      "t.yaml");
  EXPECT_TRUE(deep.task_space_box->contains({0.5, 0.5, -0.099}));
  EXPECT_FALSE(deep.task_space_box->contains({0.5, 0.5, -0.101}));
  EXPECT_TRUE(deep.task_space_box->contains({0.5, 0.5, 0.199}));
}

TEST(ConfigIo, BadBoxesAndTotesAreRejectedWithTheirKey) {
  expect_rejected("roi: {box: {min: [0, 0, 0]}}", "roi.box: missing max");
  expect_rejected("roi: {box: {min: [0, 0, 0], max: [1, 1]}}", "roi.box.max: expected a point [x, y, z]");
  expect_rejected("roi: {box: {min: [0, 0, 0], max: [1, 1, .nan]}}", "roi.box.max[2]: expected a finite number");
  expect_rejected("roi: {box: {min: [0, 2, 0], max: [1, 1, 1]}}", "roi.box: min y (2) must be below max y (1)");
  expect_rejected("roi: {box: {min: [0, 0, 0], max: [1, 1, 1], margin: 1}}", "roi.box.margin: unknown key");
  expect_rejected("roi: {box: [0, 0, 0, 1, 1, 1]}", "roi.box: expected a mapping of min, max");
  expect_rejected("roi: {tote: {height_m: 0.2}}", "roi.tote: missing corners");
  expect_rejected("roi: {tote: {corners: [[0, 0, 0], [1, 0, 0], [1, 1, 0]]}}", "roi.tote.corners: expected the 4 corners");
  expect_rejected("roi: {tote: {corners: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]}}", "roi.tote: the corners are not a rectangle");
  expect_rejected("roi: {tote: {corners: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], height_m: -1}}", "roi.tote: tote height_m must be in (0, 10], got -1");
  expect_rejected("roi: {tote: {corners: [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0]], inset_m: 0.6}}", "leaves nothing");
}

TEST(ConfigIo, UnknownKeysAreRejectedWithDottedName) {
  expect_rejected("topn: 5", "topn: unknown key");
  expect_rejected("gripper: {opening: 30}", "gripper.opening: unknown key");
  expect_rejected("kmeans:\n  k: 6\n", "kmeans.k: unknown key");
  expect_rejected("gdi: {score: max_deviation, samples: 4}", "gdi.samples: unknown key");
  expect_rejected("roi: {circle: [1, 2, 3]}", "roi.circle: unknown key (expected rectangle, polygon, box or tote)");
}

TEST(ConfigIo, OutOfRangeValuesAreRejectedByValidate) {
  expect_rejected("filter: {depth_margin_m: -1}", "filter.depth_margin_m must be in");
  expect_rejected("top_n: 0", "top_n");
  expect_rejected("gripper: {opening_px: 5000}", "gripper.opening_px");
  expect_rejected("kmeans: {clusters: 0}", "kmeans.clusters");
  expect_rejected("background: {percentile: 1.5}", "background.percentile");
}

TEST(ConfigIo, NonFiniteValuesAreRejected) {
  expect_rejected("gripper: {opening_px: .nan}", "gripper.opening_px: expected a finite number");
  expect_rejected("filter: {depth_margin_m: .NaN}",
                  "filter.depth_margin_m: expected a finite number");
  expect_rejected("gdi: {insertion_depth_m: .inf}",
                  "gdi.insertion_depth_m: expected a finite number");
  expect_rejected("kmeans: {tolerance_px: -.inf}", "kmeans.tolerance_px: expected a finite number");
}

TEST(ConfigIo, WrongTypesAreRejected) {
  expect_rejected("top_n: five", "top_n: expected an integer, got 'five'");
  expect_rejected("top_n: 2.5", "top_n: expected an integer");
  expect_rejected("top_n: \"5\"", "top_n: expected an integer, got the string");
  expect_rejected("top_n: 99999999999", "top_n: integer 99999999999 is out of range");
  expect_rejected("sampling: {count: [1, 2]}",
                  "sampling.count: expected an integer, got a sequence");
  expect_rejected("gripper: {opening_px: wide}", "gripper.opening_px: expected a number");
  expect_rejected("gripper: {opening_px: true}", "gripper.opening_px: expected a number");
  expect_rejected("gripper: {opening_px: }", "gripper.opening_px: expected a number, got null");
  expect_rejected("gripper: 30", "gripper: expected a mapping");
  expect_rejected("planner: best", "planner: unknown value 'best', expected one of");
  expect_rejected("planner: {name: gdi}", "planner: expected a string");
  expect_rejected("background: {method: sphere}", "background.method: unknown value 'sphere'");
  expect_rejected("axis: {formula: printed}", "expected one of standard, paper_printed");
  expect_rejected("gdi: {score: mean}", "expected one of max_deviation, free_fraction");
  expect_rejected("- planner: gdi", "expected a mapping");
}

TEST(ConfigIo, MalformedYamlAndDuplicates) {
  expect_rejected("gripper: {opening_px: 30", "malformed YAML");
  expect_rejected("top_n: 3\ntop_n: 4\n", "top_n: duplicate key");
}

TEST(ConfigIo, ErrorsGiveTheLine) {
  expect_rejected("planner: gdi\n\ngripper:\n  opening_px: x\n", "(line 4)");
}

TEST(ConfigIo, RoiRectangleAndPolygon) {
  const PlanFile rect = parse_plan_config("roi: {rectangle: [10, 20, 300, 200.5]}", "r.yaml");
  ASSERT_TRUE(rect.roi.has_value());
  const RegionOfInterest expected = RegionOfInterest::rectangle(10, 20, 300, 200.5);
  EXPECT_EQ(rect.roi->polygon, expected.polygon);

  const PlanFile poly =
      parse_plan_config("roi:\n  polygon: [[0, 0], [100, 0], [50.5, 80]]\n", "p.yaml");
  ASSERT_TRUE(poly.roi.has_value());
  ASSERT_EQ(poly.roi->polygon.size(), 3u);
  EXPECT_EQ(poly.roi->polygon[2], cv::Point2d(50.5, 80));
}

TEST(ConfigIo, MalformedRoi) {
  expect_rejected("roi: {rectangle: [1, 2, 3]}", "roi.rectangle: expected [x0, y0, x1, y1]");
  expect_rejected("roi: {rectangle: [300, 20, 10, 200]}", "roi.rectangle: needs x0 < x1");
  expect_rejected("roi: {rectangle: [1, 2, .nan, 4]}",
                  "roi.rectangle[2]: expected a finite number");
  expect_rejected("roi: {polygon: [[0, 0], [1, 1]]}",
                  "roi.polygon: expected a sequence of at least 3");
  expect_rejected("roi: {polygon: [[0, 0], [1, 1], [2]]}", "roi.polygon[2]: expected a point");
  expect_rejected("roi: {rectangle: [0, 0, 1, 1], polygon: [[0, 0], [1, 0], [0, 1]]}",
                  "roi: expected a mapping with exactly one of rectangle, polygon");
  expect_rejected("roi: [0, 0, 1, 1]", "roi: expected a mapping");
}

TEST(ConfigIo, JsonHasEveryFieldAndFeedsBack) {
  PlanConfig c;
  c.planner = PlannerKind::kHighestPoint;
  c.top_n = 4;
  c.gripper.opening_px = 33.25;
  c.background.method = BackgroundMethod::kPercentile;
  c.axis.formula = AxisFormula::kPaperPrinted;
  c.gdi.score = GdiScore::kFreeFraction;
  c.kmeans.clusters = 8;
  c.filter.depth_margin_m = 0.0125;
  const nlohmann::json j = plan_config_json(c);
  EXPECT_EQ(j["planner"], "highest_point");
  EXPECT_EQ(j["top_n"], 4);
  EXPECT_EQ(j["min_region_area_px"], c.min_region_area_px);
  EXPECT_EQ(j["gripper"]["opening_px"], 33.25);
  for (const char* key : {"opening_px", "finger_width_m", "finger_clearance_m", "max_opening_m",
                          "max_finger_depth_m"}) {
    EXPECT_TRUE(j["gripper"].contains(key)) << key;
  }
  EXPECT_EQ(j["sampling"]["count"], c.sampling.count);
  EXPECT_EQ(j["background"]["method"], "percentile");
  for (const char* key :
       {"percentile", "grid_step_px", "ransac_iterations", "inlier_tolerance_m"}) {
    EXPECT_TRUE(j["background"].contains(key)) << key;
  }
  EXPECT_EQ(j["filter"]["depth_margin_m"], 0.0125);
  EXPECT_TRUE(j["filter"].contains("end_depth_difference_m"));
  EXPECT_EQ(j["kmeans"]["clusters"], 8);
  for (const char* key : {"max_iterations", "restarts", "tolerance_px"}) {
    EXPECT_TRUE(j["kmeans"].contains(key)) << key;
  }
  EXPECT_EQ(j["axis"]["formula"], "paper_printed");
  EXPECT_EQ(j["gdi"]["score"], "free_fraction");
  for (const char* key : {"samples_along", "samples_across", "insertion_depth_m"}) {
    EXPECT_TRUE(j["gdi"].contains(key)) << key;
  }
  for (const char* key : {"finger_thickness_m", "opening_margin_m", "min_insertion_m", "insertion_depth_m",
                          "side_clearance_m", "edge_slack_m", "floor_noise_m", "palm_length_m", "palm_width_m",
                          "palm_height_m"}) {
    EXPECT_TRUE(j["gdi_plus"].contains(key)) << key;
  }
  EXPECT_EQ(j.size(), 11u);  // planner, top_n, min_region_area_px and 8 sections

  // JSON is YAML: the output reads back as the same configuration.
  const PlanConfig back = parse_plan_config(j.dump(2), "config.json").config;
  EXPECT_EQ(plan_config_json(back), j);
}

TEST(ConfigIo, ReadPlanConfigFromFile) {
  TempDir dir;
  const std::string path =
      dir.write("plan.yaml", std::string("planner: centroid\nroi: {rectangle: [0, 0, 64, 48]}\n"));
  const PlanFile file = read_plan_config(path);
  EXPECT_EQ(file.config.planner, PlannerKind::kCentroid);
  EXPECT_TRUE(file.roi.has_value());

  const std::string missing = dir.file("missing.yaml");
  expect_input_error([&] { read_plan_config(missing); }, missing, "not found");
  const std::string bad = dir.write("bad.yaml", std::string("filter:\n  depth_margin_m: -1\n"));
  expect_input_error([&] { read_plan_config(bad); }, bad, "filter.depth_margin_m");
  const std::string typo = dir.write("typo.yaml", std::string("gripper:\n  opening_pxx: 30\n"));
  expect_input_error([&] { read_plan_config(typo); }, typo, "gripper.opening_pxx");
}

}  // namespace
}  // namespace binpick::io
