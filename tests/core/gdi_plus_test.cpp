#include "binpick/core/gdi_plus.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "test_depth.hpp"

namespace binpick {
namespace {

// The bin's floor 1.3 m below a Kinect V1; objects drawn as boxes in metres
// at the image centre (about 2.2 mm a pixel there).
constexpr float kFloor = 1.3f;
const Intrinsics K = kinect_v1_intrinsics();
const cv::Point2d kCentre(320.0, 240.0);

double px(double metres, double depth = kFloor - 0.03) { return metres_to_pixels(K, metres, depth); }

// A box `width` along u, `length` along v, `height` above the floor, its
// middle `offset_u` metres right of the image centre.
void put_box(DepthImage& depth, double width, double length, double height, double offset_u = 0.0,
             double offset_v = 0.0) {
  const double z = kFloor - height;
  test::fill_rect(depth, kCentre + cv::Point2d(px(offset_u, z), px(offset_v, z)), cv::Size2d(px(width, z), px(length, z)),
                  0.0, static_cast<float>(z));
}

TEST(GdiPlus, ConfigNamesTheFieldOutOfRange) {
  GdiPlusConfig c;
  EXPECT_NO_THROW(c.validate());
  c.insertion_depth_m = 0.001;  // below min_insertion_m
  try {
    c.validate();
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("gdi_plus.insertion_depth_m"), std::string::npos) << e.what();
  }
  c = GdiPlusConfig{};
  c.finger_thickness_m = 0.0;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(GdiPlus, AFootprintsFreeDepthIsItsHighestPointBelowThePalm) {
  DepthImage depth = test::flat(kFloor);
  put_box(depth, 0.04, 0.06, 0.03);
  const double z = kFloor - 0.03;
  const cv::Point2d right(1.0, 0.0);
  // On the box: nothing below the palm's level; beyond it: the floor, 3 cm down.
  EXPECT_NEAR(footprint_free_depth(K, depth, z, kCentre, right, 0.0, 0.012, 0.011), 0.0, 1e-6);
  EXPECT_NEAR(footprint_free_depth(K, depth, z, kCentre, right, 0.025, 0.037, 0.011), 0.03, 1e-6);
  // A footprint over the box's edge is as high as the box.
  EXPECT_NEAR(footprint_free_depth(K, depth, z, kCentre, right, 0.015, 0.027, 0.011), 0.0, 1e-6);
  // A 2 mm post under one pixel of the far footprint: below a tenth of it, so
  // the fingers' share does not see it; the palm's (the highest pixel) does.
  depth(cvRound(kCentre.y), cvRound(kCentre.x + px(0.031))) = static_cast<float>(z - 0.02);
  EXPECT_NEAR(footprint_free_depth(K, depth, z, kCentre, right, 0.025, 0.037, 0.011), 0.03, 1e-6);
  EXPECT_NEAR(footprint_free_depth(K, depth, z, kCentre, right, 0.025, 0.037, 0.011, 0.0), -0.02, 1e-6);
  // Nothing seen (a shadow): no obstacle.
  depth(cv::Rect(0, 0, 640, 480)) = 0.0f;
  EXPECT_TRUE(std::isinf(footprint_free_depth(K, depth, z, kCentre, right, 0.0, 0.012, 0.011)));
}

TEST(GdiPlus, FindsTheEdgesOfABoxAndTheFingersGoInAsDeepAsWanted) {
  DepthImage depth = test::flat(kFloor);
  put_box(depth, 0.04, 0.06, 0.03);
  const GdiPlusConfig config;
  const GdiPlusEvaluation e = evaluate_gdi_plus(config, GripperConfig{}, K, depth, kCentre, 0.0);
  ASSERT_TRUE(e.valid()) << to_string(e.reject);
  const double pixel = 1.0 / px(1.0);
  EXPECT_NEAR(e.span_m, 0.04, 2.5 * pixel);
  EXPECT_NEAR(e.edge_m[0], 0.02, 1.5 * pixel);
  EXPECT_NEAR(e.edge_m[1], 0.02, 1.5 * pixel);
  EXPECT_NEAR(e.centre.x, kCentre.x, 1.0);
  EXPECT_DOUBLE_EQ(e.finger_depth_m, config.insertion_depth_m);
  EXPECT_DOUBLE_EQ(e.room_m, config.side_clearance_m);
  EXPECT_DOUBLE_EQ(e.score, 1.0);
  EXPECT_NEAR(e.palm_margin_m, config.palm_height_m - e.finger_depth_m, 1e-6);
  // As GDI's rectangle: the grasp opens to the span, at the palm depth.
  const GdiEvaluation g = e.as_gdi();
  EXPECT_TRUE(g.valid);
  EXPECT_NEAR(pixels_to_metres(K, g.rect.opening_px, g.z_centre_m), e.span_m, 1e-9);
  EXPECT_DOUBLE_EQ(g.finger_free_depth_m[0], e.finger_depth_m);
}

TEST(GdiPlus, MovesThePalmToTheMiddleOfAnOffCentreObject) {
  DepthImage depth = test::flat(kFloor);
  put_box(depth, 0.04, 0.06, 0.03, 0.012);  // the box's middle 12 mm right of the cluster's centre
  const GdiPlusEvaluation e = evaluate_gdi_plus(GdiPlusConfig{}, GripperConfig{}, K, depth, kCentre, 0.0);
  ASSERT_TRUE(e.valid()) << to_string(e.reject);
  EXPECT_NEAR(e.edge_m[0], 0.008, 0.003);
  EXPECT_NEAR(e.edge_m[1], 0.032, 0.003);
  EXPECT_NEAR(e.centre.x, kCentre.x + px(0.012), 1.5);
}

TEST(GdiPlus, AnObjectWiderThanTheStrokeIsGraspedAcrossItsNarrowSide) {
  DepthImage depth = test::flat(kFloor);
  put_box(depth, 0.10, 0.04, 0.03);  // 10 cm along u, 4 cm along v
  const GdiPlusConfig config;
  const GdiPlusEvaluation along_u = evaluate_gdi_plus(config, GripperConfig{}, K, depth, kCentre, 0.0);
  EXPECT_EQ(along_u.reject, GdiPlusReject::kTooWide);
  // The cluster's major axis along u: the paper's direction (across it, along v)
  // is the narrow side, and that is the one kept.
  const GdiPlusEvaluation best = evaluate_gdi_plus_best(config, GripperConfig{}, K, depth, kCentre, 0.0);
  ASSERT_TRUE(best.valid()) << to_string(best.reject);
  EXPECT_NEAR(best.theta_rad, 0.5 * M_PI, 1e-12);
  EXPECT_NEAR(best.span_m, 0.04, 0.005);
  // Axis the other way: along it is now the narrow side, and it is found.
  const GdiPlusEvaluation other = evaluate_gdi_plus_best(config, GripperConfig{}, K, depth, kCentre, 0.5 * M_PI);
  ASSERT_TRUE(other.valid());
  EXPECT_NEAR(other.theta_rad, 0.5 * M_PI, 1e-12);
}

TEST(GdiPlus, ANeighbourBesideAFingerCostsRoomThenTheGrasp) {
  const GdiPlusConfig config;
  // The open finger's outer face: 20 mm (the edge) + 10 mm (half the margin)
  // + 18 mm (the finger) = 48 mm from the middle.
  auto with_neighbour_at = [&](double inner_face_m) {
    DepthImage depth = test::flat(kFloor);
    put_box(depth, 0.04, 0.06, 0.03);
    put_box(depth, 0.03, 0.06, 0.05, inner_face_m + 0.015);  // 3 cm wide, 5 cm tall, to the right
    return evaluate_gdi_plus(config, GripperConfig{}, K, depth, kCentre, 0.0);
  };
  const GdiPlusEvaluation far = with_neighbour_at(0.07);
  ASSERT_TRUE(far.valid());
  EXPECT_DOUBLE_EQ(far.score, 1.0);
  const GdiPlusEvaluation near = with_neighbour_at(0.053);  // 5 mm of room
  ASSERT_TRUE(near.valid()) << to_string(near.reject);
  EXPECT_NEAR(near.room_m, 0.005, 0.003);
  EXPECT_NEAR(near.score, near.room_m / config.side_clearance_m, 1e-12);
  EXPECT_LT(near.score, 0.8);
  // Where the open finger would land on it: no grasp.
  EXPECT_EQ(with_neighbour_at(0.04).reject, GdiPlusReject::kShallow);
}

TEST(GdiPlus, AnObjectThinnerThanTheInsertionDepthIsGraspedAsDeepAsItIs) {
  DepthImage depth = test::flat(kFloor);
  put_box(depth, 0.03, 0.08, 0.008);  // 8 mm thin
  const GdiPlusConfig config;
  // The planner gives the palm's height above the background: the edge is
  // where the floor is reached, within the depth's noise.
  const GdiPlusEvaluation e = evaluate_gdi_plus(config, GripperConfig{}, K, depth, kCentre, 0.0, 0.008);
  ASSERT_TRUE(e.valid()) << to_string(e.reject);
  EXPECT_NEAR(e.span_m, 0.03, 0.005);
  EXPECT_NEAR(e.finger_depth_m, 0.008, 1e-6);
  EXPECT_NEAR(e.score, 0.008 / config.insertion_depth_m, 1e-5);
  // Not knowing the height, the edge wants 15 mm: none on a thin object.
  EXPECT_EQ(evaluate_gdi_plus(config, GripperConfig{}, K, depth, kCentre, 0.0).reject, GdiPlusReject::kTooWide);
  // Thinner than the least insertion: no edge to squeeze, nowhere along the stroke.
  DepthImage flat_card = test::flat(kFloor);
  put_box(flat_card, 0.03, 0.08, 0.003);
  EXPECT_FALSE(evaluate_gdi_plus(config, GripperConfig{}, K, flat_card, kCentre, 0.0, 0.003).valid());
}

TEST(GdiPlus, ATallNeighbourUnderThePalmRulesTheGraspOut) {
  const GdiPlusConfig config;
  DepthImage depth = test::flat(kFloor);
  put_box(depth, 0.04, 0.06, 0.03);
  // A post 10 cm tall, beside the fingers' line (13-16 mm across it, outside
  // the 22 mm wide fingers, inside the 32 mm wide palm), 44-48 mm along it.
  put_box(depth, 0.004, 0.003, 0.10, 0.046, 0.0145);
  const GdiPlusEvaluation e = evaluate_gdi_plus(config, GripperConfig{}, K, depth, kCentre, 0.0);
  EXPECT_EQ(e.reject, GdiPlusReject::kPalmHits) << to_string(e.reject);
  // 6 cm tall (3 cm above the box) it passes under the palm, 57 mm above the
  // palm point (the fingers 15 mm down, the palm 72 mm above them).
  DepthImage low = test::flat(kFloor);
  put_box(low, 0.04, 0.06, 0.03);
  put_box(low, 0.004, 0.003, 0.06, 0.046, 0.0145);
  EXPECT_TRUE(evaluate_gdi_plus(config, GripperConfig{}, K, low, kCentre, 0.0).valid());
}

TEST(GdiPlus, APalmOffTheObjectOrWithoutDepthIsNoGrasp) {
  DepthImage depth = test::flat(kFloor);
  put_box(depth, 0.04, 0.06, 0.03, 0.05);  // the box well right of the centre: the palm on the floor
  EXPECT_EQ(evaluate_gdi_plus(GdiPlusConfig{}, GripperConfig{}, K, depth, kCentre, 0.0).reject,
            GdiPlusReject::kTooWide);  // nothing below the palm's level: no edge
  DepthImage none = test::flat(0.0f);
  EXPECT_EQ(evaluate_gdi_plus(GdiPlusConfig{}, GripperConfig{}, K, none, kCentre, 0.0).reject,
            GdiPlusReject::kNoPalmDepth);
}

}  // namespace
}  // namespace binpick
