// The Kinect depth source: the frame conversion, the configuration, and a
// clear error where no Kinect is plugged in (as on CI machines).
#include <gtest/gtest.h>

#include <vector>

#include "binpick/driver/kinect.hpp"

namespace binpick::driver {
namespace {

TEST(Kinect, MillimetresBecomeMetresAndNoDataStaysInvalid) {
  const std::vector<std::uint16_t> mm = {0, 1300, 812, 10000, 10001, 65535};  // 3 x 2
  const DepthImage d = depth_from_millimetres(mm.data(), 3, 2);
  ASSERT_EQ(d.cols, 3);
  ASSERT_EQ(d.rows, 2);
  EXPECT_EQ(d(0, 0), 0.0f);  // no data
  EXPECT_FLOAT_EQ(d(0, 1), 1.3f);
  EXPECT_FLOAT_EQ(d(0, 2), 0.812f);
  EXPECT_FLOAT_EQ(d(1, 0), 10.0f);
  EXPECT_EQ(d(1, 1), 0.0f);  // beyond libfreenect's 10 m: not a depth
  EXPECT_EQ(d(1, 2), 0.0f);
  EXPECT_THROW(depth_from_millimetres(nullptr, 3, 2), std::invalid_argument);
}

TEST(Kinect, BadConfigurationsAreRefused) {
  KinectConfig c;
  EXPECT_NO_THROW(c.validate());
  c.device_index = 9;
  EXPECT_THROW(KinectDepth{c}, std::invalid_argument);
  c = KinectConfig();
  c.camera.intrinsics.width = 320;  // not the Kinect's depth size
  c.camera.intrinsics.cx = 159.5;
  EXPECT_THROW(c.validate(), std::invalid_argument);
  c = KinectConfig();
  c.frames_to_skip = -1;
  EXPECT_THROW(c.validate(), std::invalid_argument);
}

TEST(Kinect, NoKinectIsAClearErrorNamingTheDevice) {
  KinectConfig c;
  c.device_index = 7;  // no machine running the tests has eight Kinects
  KinectDepth kinect(c);
  try {
    kinect.capture();
    FAIL() << "a frame from Kinect 7";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("kinect 7: libfreenect gave no depth frame"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace binpick::driver
