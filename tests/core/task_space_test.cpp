#include "binpick/core/task_space.hpp"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

namespace binpick {
namespace {

// A Kinect 1.0 m from (0.45, 0, 0), tilted 40 deg off vertical towards +x
// (the cell's kinect_tilted): camera x = world +y, image up = world up.
CameraModel tilted_camera() {
  CameraModel camera;
  const double t = 40.0 * M_PI / 180.0;
  const Eigen::Vector3d z(-std::sin(t), 0.0, -std::cos(t));  // optical axis, into the scene
  const Eigen::Vector3d x(0.0, 1.0, 0.0);
  camera.X_world_camera.linear() << x, z.cross(x), z;
  camera.X_world_camera.translation() = Eigen::Vector3d(0.45, 0.0, 0.0) - 1.0 * z;
  return camera;
}

// The pixel a world point is seen at, and a depth image holding that point
// there (all other pixels invalid).
struct Seen {
  cv::Point pixel;
  DepthImage depth;
};
Seen see(const CameraModel& camera, const Eigen::Vector3d& p_world) {
  const Eigen::Vector3d p = camera.X_world_camera.inverse() * p_world;
  const cv::Point2d uv = project(camera.intrinsics, p);
  Seen s{cv::Point(static_cast<int>(std::lround(uv.x)), static_cast<int>(std::lround(uv.y))),
         DepthImage(camera.intrinsics.height, camera.intrinsics.width, 0.0f)};
  // The depth that puts the rounded pixel's ray through the point's plane z.
  s.depth(s.pixel.y, s.pixel.x) = static_cast<float>(p.z());
  return s;
}

bool inside_mask(const TaskSpaceBox& box, const CameraModel& camera, const Eigen::Vector3d& p_world) {
  const Seen s = see(camera, p_world);
  return task_space_box_mask(box, camera, s.depth)(s.pixel) == 255;
}

const TaskSpaceBox kInnerBox =
    TaskSpaceBox::axis_aligned(Eigen::Vector3d(0.26, -0.29, -0.03), Eigen::Vector3d(0.64, 0.29, 0.3));

TEST(TaskSpace, AxisAlignedBoxContainsItsInsideAndFaces) {
  EXPECT_TRUE(kInnerBox.contains({0.45, 0.0, 0.0}));
  EXPECT_TRUE(kInnerBox.contains({0.26, 0.29, 0.3}));
  EXPECT_FALSE(kInnerBox.contains({0.25, 0.0, 0.05}));   // a wall's inner face
  EXPECT_FALSE(kInnerBox.contains({0.45, 0.305, 0.15}));  // a rim
  EXPECT_FALSE(kInnerBox.contains({0.45, 0.0, -0.05}));   // under the floor
}

TEST(TaskSpace, AxisAlignedRefusesAnEmptyOrNonFiniteBox) {
  EXPECT_THROW(TaskSpaceBox::axis_aligned({0, 0, 0}, {1, 0, 1}), std::invalid_argument);
  EXPECT_THROW(TaskSpaceBox::axis_aligned({0, 0, 0}, {1, 1, NAN}), std::invalid_argument);
  try {
    TaskSpaceBox::axis_aligned({0, 2, 0}, {1, 1, 1});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "task-space box: min y (2) must be below max y (1)");
  }
}

TEST(TaskSpace, MaskKeepsTheFloorAndObjectsAndDropsWallsRimsAndGround) {
  const CameraModel camera = tilted_camera();
  EXPECT_TRUE(inside_mask(kInnerBox, camera, {0.45, 0.0, 0.0}));    // floor centre
  EXPECT_TRUE(inside_mask(kInnerBox, camera, {0.30, 0.2, 0.08}));   // an object's top
  EXPECT_FALSE(inside_mask(kInnerBox, camera, {0.25, 0.1, 0.10}));  // the near wall's inner face
  EXPECT_FALSE(inside_mask(kInnerBox, camera, {0.655, 0.0, 0.15})); // the far rim
  EXPECT_FALSE(inside_mask(kInnerBox, camera, {0.9, 0.0, -0.75}));  // the ground beside the tote
}

TEST(TaskSpace, MaskOfAFloorPlaneIsTheBoxFootprint) {
  // The floor z = 0 seen everywhere: the mask is the pixels whose ray meets
  // the floor within the box's x-y extent.
  const CameraModel camera = tilted_camera();
  const Intrinsics& K = camera.intrinsics;
  const Eigen::Isometry3d X_camera_world = camera.X_world_camera.inverse();
  DepthImage depth(K.height, K.width, 0.0f);
  int expected = 0;
  for (int r = 0; r < K.height; ++r) {
    for (int c = 0; c < K.width; ++c) {
      const Eigen::Vector3d ray_w = camera.X_world_camera.linear() * deproject(K, c, r, 1.0);
      const double s = -camera.X_world_camera.translation().z() / ray_w.z();
      if (!(s > 0)) continue;
      const Eigen::Vector3d p = camera.X_world_camera.translation() + s * ray_w;
      depth(r, c) = static_cast<float>((X_camera_world * p).z());
      const Eigen::Vector3d q = camera.X_world_camera * deproject(K, c, r, depth(r, c));
      if (q.x() >= 0.26 && q.x() <= 0.64 && std::abs(q.y()) <= 0.29) ++expected;
    }
  }
  const cv::Mat1b mask = task_space_box_mask(kInnerBox, camera, depth);
  EXPECT_GT(expected, 10000);
  EXPECT_NEAR(cv::countNonZero(mask), expected, 0.001 * expected);
  EXPECT_EQ(mask(K.height / 2, K.width / 2), 255);  // the optical axis meets the floor centre
  EXPECT_EQ(mask(0, 0), 0);
}

TEST(TaskSpace, ToteIsItsInnerRectangleInsetFromBelowTheFloorToItsHeight) {
  const std::array<Eigen::Vector3d, 4> corners = {Eigen::Vector3d(0.25, -0.3, 0), Eigen::Vector3d(0.65, -0.3, 0),
                                                  Eigen::Vector3d(0.65, 0.3, 0), Eigen::Vector3d(0.25, 0.3, 0)};
  const TaskSpaceBox box = TaskSpaceBox::tote(corners, 0.3, 0.01);
  EXPECT_NO_THROW(box.validate());
  EXPECT_TRUE(box.contains({0.45, 0.0, 0.0}));
  EXPECT_TRUE(box.contains({0.261, 0.289, -0.029}));
  EXPECT_TRUE(box.contains({0.45, 0.0, 0.299}));
  EXPECT_FALSE(box.contains({0.255, 0.0, 0.05}));  // within the inset of a wall
  EXPECT_FALSE(box.contains({0.45, 0.0, -0.031}));
  EXPECT_FALSE(box.contains({0.45, 0.0, 0.301}));
  // The same corners the other way round: the same box (z still up).
  const std::array<Eigen::Vector3d, 4> reversed = {corners[3], corners[2], corners[1], corners[0]};
  const TaskSpaceBox back = TaskSpaceBox::tote(reversed, 0.3, 0.01);
  EXPECT_TRUE(back.contains({0.45, 0.0, 0.299}));
  EXPECT_FALSE(back.contains({0.45, 0.0, -0.031}));
}

TEST(TaskSpace, ToteRefusesCornersThatAreNotARectangle) {
  const std::array<Eigen::Vector3d, 4> skew = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                               Eigen::Vector3d(1.5, 1, 0), Eigen::Vector3d(0.5, 1, 0)};
  EXPECT_THROW(TaskSpaceBox::tote(skew, 0.3, 0.0), std::invalid_argument);
  const std::array<Eigen::Vector3d, 4> crossed = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 0, 0),
                                                  Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 1, 0)};
  EXPECT_THROW(TaskSpaceBox::tote(crossed, 0.3, 0.0), std::invalid_argument);
  const std::array<Eigen::Vector3d, 4> small = {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0),
                                                Eigen::Vector3d(0.1, 0.1, 0), Eigen::Vector3d(0, 0.1, 0)};
  EXPECT_THROW(TaskSpaceBox::tote(small, 0.3, 0.05), std::invalid_argument);
  EXPECT_THROW(TaskSpaceBox::tote(small, 0.0, 0.0), std::invalid_argument);
}

TEST(TaskSpace, MaskRefusesAnotherImageSize) {
  DepthImage depth(10, 10, 1.0f);
  EXPECT_THROW(task_space_box_mask(kInnerBox, tilted_camera(), depth), std::invalid_argument);
}

}  // namespace
}  // namespace binpick
