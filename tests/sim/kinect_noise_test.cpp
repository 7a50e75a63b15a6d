#include "binpick/sim/kinect_noise.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>
#include <opencv2/core/utility.hpp>

#include "binpick/sim/synthetic_scene.hpp"
#include "sim/test_util.hpp"

namespace binpick::synth {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kHeight = 1.3;

// Kinect V1 with an integer principal point: the optical axis hits a pixel centre.
Intrinsics centred_intrinsics() { return Intrinsics{525.0, 525.0, 320.0, 240.0, 640, 480}; }

Scene scene_with(std::vector<Shape> shapes, double height_m = kHeight) {
  Scene scene;
  scene.name = "test";
  scene.camera = overhead_camera(height_m, centred_intrinsics());
  scene.shapes = std::move(shapes);
  return scene;
}

DepthImage floor_at(double height_m) { return render(scene_with({}, height_m)).depth; }

using test::same_bytes;

int count_invalid(const DepthImage& d) {
  int n = 0;
  for (int v = 0; v < d.rows; ++v) {
    for (int u = 0; u < d.cols; ++u) n += is_valid_depth(d(v, u)) ? 0 : 1;
  }
  return n;
}

// Only the effect under test: no dropouts, no edge noise.
KinectNoiseConfig quiet_config() {
  KinectNoiseConfig c;
  c.dropout_probability = 0.0;
  c.lateral_edge_px = 0.0;
  return c;
}

std::string message_of(const KinectNoiseConfig& c) {
  try {
    c.validate();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// --- names and analytic values ---------------------------------------------

TEST(ApplyDepthNoise, TheBytesDoNotDependOnTheThreadCount) {
  const Scene scene = builtin_scene("clutter");
  const DepthImage depth = render(scene).depth;
  const int threads = cv::getNumThreads();
  cv::setNumThreads(1);
  const DepthImage one = apply_depth_noise(KinectNoiseConfig{}, depth, scene.camera.intrinsics, 21);
  cv::setNumThreads(4);
  const DepthImage four = apply_depth_noise(KinectNoiseConfig{}, depth, scene.camera.intrinsics, 21);
  cv::setNumThreads(threads);
  ASSERT_EQ(one.size(), four.size());
  EXPECT_EQ(std::memcmp(one.data, four.data, one.total() * sizeof(float)), 0);
}

TEST(NoiseModel, NamesRoundTrip) {
  for (const NoiseModel m : {NoiseModel::kNone, NoiseModel::kGaussian, NoiseModel::kKinectV1}) {
    EXPECT_EQ(noise_model_from_string(to_string(m)), m) << to_string(m);
  }
  EXPECT_STREQ(to_string(NoiseModel::kKinectV1), "kinect_v1");
  EXPECT_STREQ(to_string(NoiseModel::kGaussian), "gaussian");
  EXPECT_STREQ(to_string(NoiseModel::kNone), "none");
  for (const char* bad : {"", "kinect", "Kinect_V1", "gauss", "none "}) {
    EXPECT_FALSE(noise_model_from_string(bad).has_value()) << bad;
  }
}

TEST(KinectModel, AnalyticValues) {
  EXPECT_NEAR(kinect_axial_sigma_m(1.3, 0.0), 0.0012 + 0.0019 * 0.81, 1e-15);  // 2.74 mm
  EXPECT_NEAR(kinect_axial_sigma_m(0.4, 0.0), 0.0012, 1e-15);
  // The angle term at 60 deg: (pi/3)^2 / (pi/6)^2 = 4.
  EXPECT_NEAR(kinect_axial_sigma_m(1.0, kPi / 3) - kinect_axial_sigma_m(1.0, 0.0), 0.0004, 1e-12);
  EXPECT_DOUBLE_EQ(kinect_lateral_sigma_px(0.0), 0.8);
  EXPECT_NEAR(kinect_lateral_sigma_px(kPi / 4), 0.835, 1e-12);
  const KinectNoiseConfig c;
  EXPECT_NEAR(kinect_quantisation_step_m(c, 1.3), 1.69 / (580.0 * 0.075) / 8.0, 1e-15);
  EXPECT_NEAR(kinect_quantisation_step_m(c, 1.3), 0.00486, 0.00001);
}

// --- config -------------------------------------------------------------------

TEST(KinectNoiseConfig, DefaultsAreValid) { EXPECT_NO_THROW(KinectNoiseConfig{}.validate()); }

TEST(KinectNoiseConfig, ValidateNamesTheField) {
  const auto expect_names = [](KinectNoiseConfig c, const std::string& field) {
    const std::string what = message_of(c);
    EXPECT_NE(what.find(field), std::string::npos) << "expected '" << field << "' in: '" << what << "'";
  };
  KinectNoiseConfig c;
  c.baseline_m = -0.075;
  expect_names(c, "baseline_m");
  c = {};
  c.gaussian_sigma_m = std::numeric_limits<double>::quiet_NaN();
  expect_names(c, "gaussian_sigma_m");
  c = {};
  c.min_range_m = 4.0;
  c.max_range_m = 4.0;
  expect_names(c, "min_range_m");
  c = {};
  c.min_range_m = 5.0;
  expect_names(c, "min_range_m");
  c = {};
  c.dropout_probability = 1.5;
  expect_names(c, "dropout_probability");
  c = {};
  c.subpixel = 0.0;
  expect_names(c, "subpixel");
  c = {};
  c.disparity_focal_px = std::numeric_limits<double>::infinity();
  expect_names(c, "disparity_focal_px");
  c = {};
  c.lateral_edge_px = -1.0;
  expect_names(c, "lateral_edge_px");
  c = {};
  c.edge_jump_m = 0.0;
  expect_names(c, "edge_jump_m");
  c = {};
  c.model = static_cast<NoiseModel>(7);
  expect_names(c, "model");
}

TEST(ApplyDepthNoise, RejectsBadInput) {
  KinectNoiseConfig bad;
  bad.baseline_m = -1.0;
  const DepthImage d = floor_at(kHeight);
  EXPECT_THROW(apply_depth_noise(bad, d, centred_intrinsics(), 1), std::invalid_argument);
  // The image must match the intrinsics, whatever the model.
  for (const NoiseModel m : {NoiseModel::kNone, NoiseModel::kGaussian, NoiseModel::kKinectV1}) {
    KinectNoiseConfig c;
    c.model = m;
    EXPECT_THROW(apply_depth_noise(c, DepthImage(240, 320, 1.0f), centred_intrinsics(), 1), std::invalid_argument);
  }
}

// --- determinism and switching -------------------------------------------------

TEST(ApplyDepthNoise, SameSeedSameBytesOtherSeedDiffers) {
  const Scene scene = builtin_scene("clutter");
  const DepthImage clean = render(scene).depth;
  const DepthImage before = clean.clone();
  const KinectNoiseConfig c;
  const DepthImage a = apply_depth_noise(c, clean, scene.camera.intrinsics, 42);
  const DepthImage b = apply_depth_noise(c, clean, scene.camera.intrinsics, 42);
  const DepthImage other = apply_depth_noise(c, clean, scene.camera.intrinsics, 43);
  EXPECT_TRUE(same_bytes(a, b));
  EXPECT_FALSE(same_bytes(a, other));
  EXPECT_TRUE(same_bytes(clean, before)) << "the input must not change";
  EXPECT_FALSE(same_bytes(a, clean));
}

TEST(ApplyDepthNoise, NoneIsAnExactCopy) {
  DepthImage d = render(builtin_scene("box")).depth;
  d(0, 0) = std::numeric_limits<float>::quiet_NaN();
  d(0, 1) = 0.0f;
  KinectNoiseConfig c;
  c.model = NoiseModel::kNone;
  const DepthImage out = apply_depth_noise(c, d, kinect_v1_intrinsics(), 7);
  EXPECT_TRUE(same_bytes(out, d));
  EXPECT_NE(out.data, d.data) << "a copy, not a view";
}

TEST(ApplyDepthNoise, GaussianMatchesAddGaussianNoise) {
  const DepthImage d = render(builtin_scene("clutter")).depth;
  KinectNoiseConfig c;
  c.model = NoiseModel::kGaussian;
  c.gaussian_sigma_m = 0.004;
  DepthImage expected = d.clone();
  add_gaussian_noise(expected, 0.004, 11);
  EXPECT_TRUE(same_bytes(apply_depth_noise(c, d, kinect_v1_intrinsics(), 11), expected));
}

TEST(ApplyDepthNoise, InvalidInputStaysInvalid) {
  DepthImage d = floor_at(kHeight);
  d(100, 100) = 0.0f;
  d(100, 101) = std::numeric_limits<float>::quiet_NaN();
  d(100, 102) = -1.0f;
  // Without edge noise, which would move the holes' borders (both ways).
  const DepthImage out = apply_depth_noise(quiet_config(), d, centred_intrinsics(), 3);
  // Invalid pixels read 0 (what the sensor gives), never NaN or negative.
  EXPECT_EQ(out(100, 100), 0.0f);
  EXPECT_EQ(out(100, 101), 0.0f);
  EXPECT_EQ(out(100, 102), 0.0f);
}

// --- axial noise and quantisation --------------------------------------------------

// The model's std of (noisy - true) at a pixel: axial sigma at the true depth
// and surface angle, plus uniform quantisation (step^2 / 12).
double model_variance(const KinectNoiseConfig& c, double z, double theta) {
  const double s = kinect_axial_sigma_m(z, theta);
  const double q = kinect_quantisation_step_m(c, z);
  return s * s + q * q / 12.0;
}

// Angle between the viewing ray of (u, v) and a plane with camera-frame normal n.
double ray_angle(const Intrinsics& K, int u, int v, const Eigen::Vector3d& n) {
  const Eigen::Vector3d r((u - K.cx) / K.fx, (v - K.cy) / K.fy, 1.0);
  return std::acos(std::abs(r.normalized().dot(n.normalized())));
}

TEST(KinectNoise, FlatFloorStdMatchesTheModel) {
  const Intrinsics K = centred_intrinsics();
  const DepthImage clean = floor_at(kHeight);
  const KinectNoiseConfig c = quiet_config();
  const DepthImage noisy = apply_depth_noise(c, clean, K, 5);
  double sum = 0.0, sum2 = 0.0, expected_var = 0.0;
  int n = 0;
  for (int v = 0; v < K.height; ++v) {
    for (int u = 0; u < K.width; ++u) {
      ASSERT_TRUE(is_valid_depth(noisy(v, u))) << u << "," << v;
      const double e = static_cast<double>(noisy(v, u)) - clean(v, u);
      sum += e;
      sum2 += e * e;
      expected_var += model_variance(c, clean(v, u), ray_angle(K, u, v, Eigen::Vector3d::UnitZ()));
      ++n;
    }
  }
  const double mean = sum / n;
  const double measured = std::sqrt(sum2 / n - mean * mean);
  const double expected = std::sqrt(expected_var / n);
  // Head-on at 1.3 m: sqrt(2.739^2 + 4.856^2 / 12) = 3.08 mm.
  const double head_on = std::sqrt(model_variance(c, kHeight, 0.0));
  EXPECT_NEAR(head_on, 0.00308, 0.00001);
  EXPECT_NEAR(measured, expected, 0.10 * expected) << "measured " << measured << " model " << expected;
  EXPECT_NEAR(measured, head_on, 0.10 * head_on);
  EXPECT_LT(std::abs(mean), 0.0003) << "noise must be unbiased";
}

// The band's noise scale: 1 leaves the bytes as they were; the axial part
// of the spread scales with it (the quantisation's does not).
TEST(KinectNoise, AxialScaleScalesTheAxialSpreadOnly) {
  const Intrinsics K = centred_intrinsics();
  const DepthImage clean = floor_at(kHeight);
  KinectNoiseConfig c = quiet_config();
  const DepthImage base = apply_depth_noise(c, clean, K, 5);
  c.axial_scale = 1.0;
  EXPECT_EQ(cv::norm(apply_depth_noise(c, clean, K, 5), base, cv::NORM_INF), 0.0);
  const auto spread = [&](double scale) {
    KinectNoiseConfig s = quiet_config();
    s.axial_scale = scale;
    const DepthImage noisy = apply_depth_noise(s, clean, K, 5);
    double sum = 0.0, sum2 = 0.0;
    int n = 0;
    for (int v = 0; v < K.height; ++v)
      for (int u = 0; u < K.width; ++u) {
        const double e = static_cast<double>(noisy(v, u)) - clean(v, u);
        sum += e;
        sum2 += e * e;
        ++n;
      }
    return std::sqrt(sum2 / n - (sum / n) * (sum / n));
  };
  // sqrt((s x 2.739)^2 + 4.856^2 / 12) mm at 1.3 m head-on.
  EXPECT_NEAR(spread(2.0), std::sqrt(std::pow(2 * 0.002739, 2) + std::pow(0.004856, 2) / 12), 0.0006);
  EXPECT_LT(spread(0.0), 0.0016);  // the quantisation's 1.4 mm alone
  c.axial_scale = 6.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(KinectNoise, DistinctDepthsAreSpacedByTheQuantisationStep) {
  const DepthImage noisy = apply_depth_noise(quiet_config(), floor_at(kHeight), centred_intrinsics(), 9);
  std::vector<float> values(noisy.begin(), noisy.end());
  std::sort(values.begin(), values.end());
  values.erase(std::unique(values.begin(), values.end()), values.end());
  // About +-3 sigma of 2.7 mm: a handful of levels, each 4.86 mm apart.
  ASSERT_GE(values.size(), 3u);
  ASSERT_LE(values.size(), 12u);
  const double step = kinect_quantisation_step_m(KinectNoiseConfig{}, kHeight);
  int checked = 0;
  for (std::size_t i = 1; i < values.size(); ++i) {
    if (std::abs(values[i] - kHeight) > 0.01) continue;  // the populated middle
    EXPECT_NEAR(values[i] - values[i - 1], step, 0.10 * step) << values[i - 1] << " -> " << values[i];
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

TEST(KinectNoise, SurfaceAngleRaisesNoiseAsModelled) {
  // A camera tilted 75 deg from the floor normal: the angle term of the model
  // nearly doubles the head-on sigma, so this checks the normals of step 1.
  const Intrinsics K = centred_intrinsics();
  const double tilt = 75.0 * kPi / 180.0;
  Scene scene = scene_with({});
  scene.camera = overhead_camera(kHeight * std::cos(tilt), K);  // 1.3 m along the optical axis
  scene.camera.X_world_camera.linear() =
      scene.camera.X_world_camera.linear() * Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
  const DepthImage clean = render(scene).depth;
  ASSERT_NEAR(clean(240, 320), kHeight, 1e-5);
  const Eigen::Vector3d n = scene.camera.X_world_camera.linear().transpose() * Eigen::Vector3d::UnitZ();
  const KinectNoiseConfig c = quiet_config();
  const DepthImage noisy = apply_depth_noise(c, clean, K, 21);
  double sum = 0.0, sum2 = 0.0, expected_var = 0.0, head_on_var = 0.0;
  int n_px = 0;
  for (int v = 200; v <= 280; ++v) {  // 71-79 deg: below the 85 deg clamp
    for (int u = 0; u < K.width; ++u) {
      ASSERT_TRUE(is_valid_depth(noisy(v, u)));
      const double e = static_cast<double>(noisy(v, u)) - clean(v, u);
      sum += e;
      sum2 += e * e;
      expected_var += model_variance(c, clean(v, u), ray_angle(K, u, v, n));
      head_on_var += model_variance(c, clean(v, u), 0.0);
      ++n_px;
    }
  }
  const double mean = sum / n_px;
  const double measured = std::sqrt(sum2 / n_px - mean * mean);
  const double expected = std::sqrt(expected_var / n_px);
  EXPECT_NEAR(measured, expected, 0.10 * expected) << "measured " << measured << " model " << expected;
  EXPECT_GT(expected, 1.3 * std::sqrt(head_on_var / n_px)) << "the test must be sensitive to the angle";
}

// --- range and dropouts ----------------------------------------------------------------

TEST(KinectNoise, RangeLimits) {
  const KinectNoiseConfig c = quiet_config();
  const Intrinsics K = centred_intrinsics();
  EXPECT_EQ(count_invalid(apply_depth_noise(c, floor_at(0.5), K, 1)), 640 * 480);
  EXPECT_EQ(count_invalid(apply_depth_noise(c, floor_at(5.0), K, 1)), 640 * 480);
  EXPECT_EQ(count_invalid(apply_depth_noise(c, floor_at(0.9), K, 1)), 0);
  EXPECT_EQ(count_invalid(apply_depth_noise(c, floor_at(3.8), K, 1)), 0);
  KinectNoiseConfig wide = c;
  wide.min_range_m = 0.3;
  wide.max_range_m = 6.0;
  EXPECT_EQ(count_invalid(apply_depth_noise(wide, floor_at(0.5), K, 1)), 0);
  EXPECT_EQ(count_invalid(apply_depth_noise(wide, floor_at(5.0), K, 1)), 0);
}

TEST(KinectNoise, DropoutRateMatchesTheProbability) {
  const DepthImage clean = floor_at(kHeight);
  const Intrinsics K = centred_intrinsics();
  const double n = 640.0 * 480.0;
  for (const double p : {0.002, 0.01, 0.1}) {
    KinectNoiseConfig c = quiet_config();
    c.dropout_probability = p;
    for (const std::uint64_t seed : {1u, 2u}) {
      const int dropped = count_invalid(apply_depth_noise(c, clean, K, seed));
      // 0.002: 614 expected, binomial sd 25, so 15% is about 3.7 sd.
      EXPECT_NEAR(dropped, p * n, 0.15 * p * n) << "p " << p << " seed " << seed;
    }
  }
  KinectNoiseConfig none = quiet_config();
  EXPECT_EQ(count_invalid(apply_depth_noise(none, clean, K, 1)), 0);
  KinectNoiseConfig all = quiet_config();
  all.dropout_probability = 1.0;
  EXPECT_EQ(count_invalid(apply_depth_noise(all, clean, K, 1)), 640 * 480);
}

TEST(KinectNoise, DropoutsDoNotChangeTheOtherNoise) {
  // Each step has its own random stream: the kept pixels read the same.
  const DepthImage clean = floor_at(kHeight);
  KinectNoiseConfig c = quiet_config();
  const DepthImage a = apply_depth_noise(c, clean, centred_intrinsics(), 4);
  c.dropout_probability = 0.05;
  const DepthImage b = apply_depth_noise(c, clean, centred_intrinsics(), 4);
  for (int v = 0; v < 480; ++v) {
    for (int u = 0; u < 640; ++u) {
      if (b(v, u) > 0.0f) {
        ASSERT_EQ(a(v, u), b(v, u));
      }
    }
  }
}

// --- projector shadows --------------------------------------------------------------------

// Widths, per box row, of the invalid strips touching the box on its left and right.
struct StripWidths {
  std::vector<int> left, right;
};

StripWidths shadow_strips(const Rendering& r, const DepthImage& noisy) {
  StripWidths w;
  for (int v = 0; v < r.labels.rows; ++v) {
    int first = -1, last = -1;
    for (int u = 0; u < r.labels.cols; ++u) {
      if (r.labels(v, u) == 0) {
        if (first < 0) first = u;
        last = u;
      }
    }
    if (first < 0) continue;
    int left = 0, right = 0;
    while (first - 1 - left >= 0 && !is_valid_depth(noisy(v, first - 1 - left))) ++left;
    while (last + 1 + right < noisy.cols && !is_valid_depth(noisy(v, last + 1 + right))) ++right;
    w.left.push_back(left);
    w.right.push_back(right);
  }
  return w;
}

TEST(KinectNoise, TallBoxCastsAShadowOnTheSideAwayFromTheProjector) {
  // A 30 cm box: top at 1.0 m, floor at 1.3 m. The projector is 7.5 cm to +x,
  // so the floor just left (-x) of the box is hidden from it:
  // fx b (1/1.0 - 1/1.3) = 9.1 px.
  const Intrinsics K = centred_intrinsics();
  const Rendering r = render(scene_with({resting_box(0.0, 0.0, 0.0, {0.10, 0.10, 0.30})}));
  const double expected = K.fx * 0.075 * (1.0 / (kHeight - 0.3) - 1.0 / kHeight);
  ASSERT_NEAR(expected, 9.09, 0.01);
  const StripWidths w = shadow_strips(r, apply_depth_noise(quiet_config(), r.depth, K, 1));
  ASSERT_GT(w.left.size(), 40u);
  for (std::size_t i = 0; i < w.left.size(); ++i) {
    EXPECT_GE(w.left[i], static_cast<int>(std::floor(expected))) << "row " << i;
    EXPECT_LE(w.left[i], static_cast<int>(std::ceil(expected))) << "row " << i;
    EXPECT_EQ(w.right[i], 0) << "row " << i;
  }
  // Only the strip beside the box: nowhere else on the floor.
  const DepthImage noisy = apply_depth_noise(quiet_config(), r.depth, K, 1);
  int strip = 0;
  for (const int x : w.left) strip += x;
  EXPECT_EQ(count_invalid(noisy), strip);
  // Switched off, no shadow.
  KinectNoiseConfig off = quiet_config();
  off.projector_shadows = false;
  EXPECT_EQ(count_invalid(apply_depth_noise(off, r.depth, K, 1)), 0);
}

TEST(KinectNoise, ShadowSideSurvivesTheFullModel) {
  // Defaults (edge noise and dropouts on): the edges are ragged, so count the
  // invalid pixels within 15 px of each side of the box, row by row. The left
  // side still holds the ~9 px shadow (less the 27% of rows where the edge
  // shifts over its first pixel); the right one only a rare dropout.
  const Rendering r = render(scene_with({resting_box(0.0, 0.0, 0.0, {0.10, 0.10, 0.30})}));
  const DepthImage noisy = apply_depth_noise(KinectNoiseConfig{}, r.depth, centred_intrinsics(), 2);
  double left = 0.0, right = 0.0;
  int rows = 0;
  for (int v = 0; v < r.labels.rows; ++v) {
    int first = -1, last = -1;
    for (int u = 0; u < r.labels.cols; ++u) {
      if (r.labels(v, u) == 0) {
        if (first < 0) first = u;
        last = u;
      }
    }
    if (first < 0) continue;
    ++rows;
    for (int k = 1; k <= 15; ++k) {
      left += is_valid_depth(noisy(v, first - k)) ? 0 : 1;
      right += is_valid_depth(noisy(v, last + k)) ? 0 : 1;
    }
  }
  ASSERT_GT(rows, 40);
  left /= rows;
  right /= rows;
  EXPECT_NEAR(left, 9.1 - 0.27, 0.5);
  EXPECT_LT(right, 0.2);
}

TEST(KinectNoise, LowBoxCastsAtMostAOnePixelShadow) {
  // 3 cm: fx b (1/1.27 - 1/1.3) = 0.72 px, so each row has 0 or 1 shadowed
  // pixel (1 for a straight edge: round(0.72)), and still none on the right.
  const Rendering r = render(scene_with({resting_box(0.0, 0.0, 0.0, {0.10, 0.10, 0.03})}));
  const StripWidths w = shadow_strips(r, apply_depth_noise(quiet_config(), r.depth, centred_intrinsics(), 1));
  int shadowed_rows = 0;
  for (std::size_t i = 0; i < w.left.size(); ++i) {
    EXPECT_LE(w.left[i], 1);
    EXPECT_EQ(w.right[i], 0);
    shadowed_rows += w.left[i];
  }
  EXPECT_GT(shadowed_rows, 0);
}

TEST(KinectNoise, ShadowsMatchRayCastingFromTheProjector) {
  // Boxes of 3, 10 and 30 cm slid across sub-pixel positions (their walls stay
  // hidden from the camera): per row, the shadow strip is the floor pixels
  // whose ray to the projector (at x = +b) passes through the box top, to
  // within the one pixel that sampling the box's edge leaves open. Where in
  // its pixel the edge lies is lost, so the strip is round(w) px wide (w = fx
  // b (1/z_top - 1/z_floor)) against w on average: off by at most 0.5 px.
  const Intrinsics K = centred_intrinsics();
  const double b = KinectNoiseConfig{}.baseline_m;
  for (const double height : {0.03, 0.10, 0.30}) {
    double signed_sum = 0.0;
    int rows = 0;
    const double z_top = kHeight - height;
    for (int step = 0; step < 10; ++step) {
      const double x0 = 0.1 * step * z_top / K.fx;  // 0 to 0.9 px at the box top
      const Rendering r = render(scene_with({resting_box(x0, 0.0, 0.0, {0.10, 0.10, height})}));
      const DepthImage noisy = apply_depth_noise(quiet_config(), r.depth, K, 1);
      for (int v = 0; v < K.height; ++v) {
        int first = -1;
        for (int u = 0; u < K.width && first < 0; ++u) first = r.labels(v, u) == 0 ? u : -1;
        if (first < 0) continue;
        int model = 0, rays = 0;
        for (int u = first - 1; u >= std::max(0, first - 20); --u) {
          model += is_valid_depth(noisy(v, u)) ? 0 : 1;
          // The projector ray to this floor point, where it crosses the top's plane.
          const Eigen::Vector3d p = deproject(K, u, v, r.depth(v, u));
          const double t = z_top / p.z();
          const double x = b + t * (p.x() - b);
          const double y = t * p.y();
          rays += (std::abs(x - x0) <= 0.05 && std::abs(y) <= 0.05) ? 1 : 0;
        }
        EXPECT_LE(std::abs(model - rays), 1) << "height " << height << " x0 " << x0 << " row " << v;
        signed_sum += model - rays;
        ++rows;
      }
      // Nothing is invalid but the strips left of the box.
      int strips = 0;
      for (const int width : shadow_strips(r, noisy).left) strips += width;
      EXPECT_EQ(count_invalid(noisy), strips);
    }
    const double w = K.fx * b * (1.0 / z_top - 1.0 / kHeight);
    EXPECT_NEAR(signed_sum / rows, std::round(w) - w, 0.05) << "height " << height;
    EXPECT_LE(std::abs(signed_sum / rows), 0.5) << "height " << height;
  }
}

// --- lateral edge noise ---------------------------------------------------------------------

TEST(KinectNoise, EdgesComeOutRaggedWithinTheBand) {
  // Without shadows, the floor pixel beside a box edge takes the box's depth
  // when the edge shifts by more than 0.5 px: P(N(0, 0.8) > 0.5) = 27%; the
  // second pixel (1.5 px) 3%; none beyond lateral_edge_px.
  const Rendering r = render(scene_with({resting_box(0.0, 0.0, 0.0, {0.10, 0.10, 0.30})}));
  KinectNoiseConfig c;
  c.projector_shadows = false;
  c.dropout_probability = 0.0;
  const DepthImage noisy = apply_depth_noise(c, r.depth, centred_intrinsics(), 8);
  int first = 0, first_moved = 0, second = 0, second_moved = 0, beyond_moved = 0;
  for (int v = 2; v < 478; ++v) {
    for (int u = 2; u < 638; ++u) {
      if (r.labels(v, u) != -1) continue;
      // Distance (in pixels, 4-neighbourhood) to the nearest box pixel, up to 3.
      int dist = 4;
      for (int k = 3; k >= 1; --k) {
        for (const cv::Point d : {cv::Point(1, 0), cv::Point(-1, 0), cv::Point(0, 1), cv::Point(0, -1)}) {
          const int x = u + k * d.x, y = v + k * d.y;
          if (x >= 0 && x < 640 && y >= 0 && y < 480 && r.labels(y, x) == 0) dist = k;
        }
      }
      const bool moved = noisy(v, u) < 1.15f;  // reads the box top (1.0 m), not the floor
      if (dist == 1) {
        ++first;
        first_moved += moved ? 1 : 0;
      } else if (dist == 2) {
        ++second;
        second_moved += moved ? 1 : 0;
      } else {
        beyond_moved += moved ? 1 : 0;
      }
    }
  }
  ASSERT_GT(first, 150);  // 4 sides of 52 px
  const double p1 = static_cast<double>(first_moved) / first;
  const double p2 = static_cast<double>(second_moved) / second;
  EXPECT_NEAR(p1, 0.266, 0.08);
  EXPECT_NEAR(p2, 0.030, 0.03);
  EXPECT_EQ(beyond_moved, 0);
}

// --- libfreenect millimetres ----------------------------------------------------------------

TEST(ToFreenectMm, RoundsAndMapsInvalidToZero) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  const float inf = std::numeric_limits<float>::infinity();
  const std::vector<float> in = {1.2344f, 1.2346f, 0.0f, nan, -1.0f, inf, 0.0004f, 0.8f, 65.535f, 65.5356f, 70.0f};
  const std::vector<unsigned short> want = {1234, 1235, 0, 0, 0, 0, 0, 800, 65535, 0, 0};
  DepthImage d(1, static_cast<int>(in.size()));
  for (std::size_t i = 0; i < in.size(); ++i) d(0, static_cast<int>(i)) = in[i];
  const cv::Mat1w mm = to_freenect_mm(d);
  ASSERT_EQ(mm.size(), d.size());
  for (std::size_t i = 0; i < in.size(); ++i) EXPECT_EQ(mm(0, static_cast<int>(i)), want[i]) << in[i];
}

TEST(ToFreenectMm, KinectOutputSurvivesTheRoundTrip) {
  // The sensor's 1/8 px depth steps are ~5 mm at 1.3 m: millimetres lose at most 0.5 mm.
  const Scene scene = builtin_scene("clutter");
  const DepthImage noisy = apply_depth_noise(KinectNoiseConfig{}, render(scene).depth, scene.camera.intrinsics, 1);
  const cv::Mat1w mm = to_freenect_mm(noisy);
  for (int v = 0; v < noisy.rows; ++v) {
    for (int u = 0; u < noisy.cols; ++u) {
      ASSERT_EQ(mm(v, u) == 0, noisy(v, u) == 0.0f);
      ASSERT_LE(std::abs(mm(v, u) * 0.001 - noisy(v, u)), 0.0005 + 1e-6);
    }
  }
}

}  // namespace
}  // namespace binpick::synth
