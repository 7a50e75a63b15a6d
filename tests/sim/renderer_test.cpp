// The off-screen renderer against known geometry: a box at a known height
// under a Kinect V1 1.3 m above the floor.
#include "binpick/sim/renderer.hpp"

#include <cmath>
#include <cstdlib>
#include <thread>

#include <gtest/gtest.h>
#include <opencv2/core.hpp>

#include "binpick/sim/cell.hpp"

namespace binpick::sim {
namespace {

// A 10 x 6 x 4 cm box on the floor at (0.05, -0.03), turned 0.3 rad.
const char* kBoxModel = R"(
<mujoco>
  <visual><global offwidth="640" offheight="480"/></visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" directional="true"/>
    <geom name="floor" type="plane" size="2 2 0.1" rgba="0.6 0.6 0.6 1"/>
    <body name="box" pos="0.05 -0.03 0.02" euler="0 0 0.3">
      <geom name="box" type="box" size="0.05 0.03 0.02" rgba="0.8 0.1 0.1 1"/>
    </body>
    <camera name="kinect" pos="0 0 1.3" xyaxes="0 -1 0 1 0 0" fovy="49.134342641"/>
  </worldbody>
</mujoco>)";

struct Scene {
  ModelPtr model = load_model_from_string(kBoxModel, "box scene");
  DataPtr data = make_data(model.get());
  Scene() {
    set_clip_planes(model.get(), 0.05, 6.0);
    mj_forward(model.get(), data.get());
  }
};

Frame render_all(Renderer& renderer, const Scene& s) {
  return renderer.render(s.model.get(), s.data.get(), camera_id(s.model.get(), "kinect"), {true, true, true});
}

TEST(Renderer, DescribesItsBackend) {
  auto renderer = make_renderer(RenderBackend::kOsmesa, 640, 480);
  EXPECT_NE(renderer->description().find("osmesa"), std::string::npos) << renderer->description();
}

TEST(Renderer, CameraModelIsTheKinect) {
  Scene s;
  const CameraModel camera = camera_model(s.model.get(), s.data.get(), 0, 640, 480);
  EXPECT_NEAR(camera.intrinsics.fx, 525.0, 1e-6);
  EXPECT_NEAR(camera.intrinsics.fy, 525.0, 1e-6);
  EXPECT_DOUBLE_EQ(camera.intrinsics.cx, 319.5);
  EXPECT_DOUBLE_EQ(camera.intrinsics.cy, 239.5);
  // Looking straight down from 1.3 m: the optical axis is world -z.
  EXPECT_NEAR((camera.X_world_camera.linear() * Eigen::Vector3d::UnitZ()).z(), -1.0, 1e-12);
  EXPECT_NEAR(camera.X_world_camera.translation().z(), 1.3, 1e-12);
}

TEST(Renderer, DepthOfABoxTopMatchesTheGeometryWithinAMillimetre) {
  Scene s;
  auto renderer = make_renderer(RenderBackend::kOsmesa, 640, 480);
  const Frame f = render_all(*renderer, s);
  const CameraModel camera = camera_model(s.model.get(), s.data.get(), 0, 640, 480);
  const int box_body = mj_name2id(s.model.get(), mjOBJ_BODY, "box");
  // Every pixel whose 3x3 neighbourhood is all box lies on the top face.
  int top = 0;
  double worst = 0.0;
  for (int r = 1; r < 479; ++r) {
    for (int c = 1; c < 639; ++c) {
      bool interior = true;
      for (int dr = -1; dr <= 1 && interior; ++dr)
        for (int dc = -1; dc <= 1 && interior; ++dc) interior = f.segmentation(r + dr, c + dc) == box_body;
      if (!interior) continue;
      ++top;
      worst = std::max(worst, std::abs(f.depth(r, c) - 1.26));
    }
  }
  // The top face is 10 x 6 cm at 1.26 m: about 41.7 x 25 px.
  EXPECT_NEAR(top, 0.10 * 525 / 1.26 * 0.06 * 525 / 1.26, 150);
  EXPECT_LT(worst, 0.001);
  // The floor is 1.3 m along the optical axis everywhere, not only below.
  EXPECT_NEAR(f.depth(5, 5), 1.3, 0.001);
  EXPECT_NEAR(f.depth(240, 40), 1.3, 0.001);
  // The box centre projects where the box is seen.
  const Eigen::Vector3d centre_camera = camera.X_world_camera.inverse() * Eigen::Vector3d(0.05, -0.03, 0.04);
  const cv::Point2d px = project(camera.intrinsics, centre_camera);
  EXPECT_EQ(f.segmentation(int(std::lround(px.y)), int(std::lround(px.x))), box_body);
}

TEST(Renderer, SegmentationLabelsTheBodies) {
  Scene s;
  auto renderer = make_renderer(RenderBackend::kOsmesa, 640, 480);
  const Frame f = render_all(*renderer, s);
  const int box_body = mj_name2id(s.model.get(), mjOBJ_BODY, "box");
  EXPECT_EQ(f.segmentation(5, 5), 0);  // the floor belongs to the world body
  int box_pixels = 0;
  for (int r = 0; r < 480; ++r)
    for (int c = 0; c < 640; ++c) box_pixels += f.segmentation(r, c) == box_body;
  EXPECT_GT(box_pixels, 1000);
  // Colour: the red box over the grey floor (BGR).
  const cv::Vec3b box_colour = f.rgb(240 - 6, 320 + 16);
  EXPECT_GT(box_colour[2], box_colour[0] + 50);
}

TEST(Renderer, DepthAloneEqualsDepthWithColour) {
  Scene s;
  auto renderer = make_renderer(RenderBackend::kOsmesa, 640, 480);
  const int camera = camera_id(s.model.get(), "kinect");
  const Frame alone = renderer->render(s.model.get(), s.data.get(), camera, {true, false, false});
  const Frame all = render_all(*renderer, s);
  EXPECT_TRUE(alone.rgb.empty());
  EXPECT_TRUE(alone.segmentation.empty());
  EXPECT_EQ(cv::norm(alone.depth, all.depth, cv::NORM_INF), 0.0);
}

// The renderer leaves the shadow map out until a colour image needs it, so
// colour after depth must be the colour of a fresh renderer, shadow and all.
TEST(Renderer, ColourAfterDepthFramesHasItsShadows) {
  // The box lit from the side: its shadow falls on the floor beside it.
  std::string xml = kBoxModel;
  const std::string overhead = R"(<light pos="0 0 3" dir="0 0 -1" directional="true"/>)";
  xml.replace(xml.find(overhead), overhead.size(), R"(<light pos="-2 0 2" dir="1 0 -1" directional="true"/>)");
  const ModelPtr model = load_model_from_string(xml, "box lit from the side");
  const DataPtr data = make_data(model.get());
  set_clip_planes(model.get(), 0.05, 6.0);
  mj_forward(model.get(), data.get());
  const int camera = camera_id(model.get(), "kinect");
  auto fresh = make_renderer(RenderBackend::kOsmesa, 640, 480);
  const cv::Mat3b first = fresh->render(model.get(), data.get(), camera, {false, true, false}).rgb;
  auto used = make_renderer(RenderBackend::kOsmesa, 640, 480);
  const Frame depth = used->render(model.get(), data.get(), camera, {true, false, false});
  const cv::Mat3b after = used->render(model.get(), data.get(), camera, {false, true, false}).rgb;
  EXPECT_EQ(cv::norm(first, after, cv::NORM_INF), 0.0);
  // The floor in the box's shadow (light from -x: the shadow on +x, image
  // up) is darker than the floor on the other side.
  const CameraModel K = camera_model(model.get(), data.get(), camera, 640, 480);
  const auto pixel = [&](double x, double y) {
    const Eigen::Vector3d p = K.X_world_camera.inverse() * Eigen::Vector3d(x, y, 0.0);
    return after(static_cast<int>(K.intrinsics.cy + K.intrinsics.fy * p.y() / p.z()),
                 static_cast<int>(K.intrinsics.cx + K.intrinsics.fx * p.x() / p.z()));
  };
  const cv::Vec3b shadow = pixel(0.05 + 0.07, -0.03), lit = pixel(0.05 - 0.09, -0.03);
  EXPECT_LT(int(shadow[0]) + 30, int(lit[0])) << "shadow " << shadow << ", lit " << lit;
  // And the depth frame did not change by it.
  const Frame again = used->render(model.get(), data.get(), camera, {true, false, false});
  EXPECT_EQ(cv::norm(depth.depth, again.depth, cv::NORM_INF), 0.0);
}

TEST(Renderer, AFrameKeptByTheCallerIsNotOverwritten) {
  Scene s;
  auto renderer = make_renderer(RenderBackend::kOsmesa, 640, 480);
  const int camera = camera_id(s.model.get(), "kinect");
  const Frame first = renderer->render(s.model.get(), s.data.get(), camera, {true, false, false});
  const DepthImage copy = first.depth.clone();
  // Lift the box 10 cm and render again while `first` is still held.
  const int body = mj_name2id(s.model.get(), mjOBJ_BODY, "box");
  s.model->body_pos[3 * body + 2] += 0.1;
  mj_forward(s.model.get(), s.data.get());
  const Frame second = renderer->render(s.model.get(), s.data.get(), camera, {true, false, false});
  EXPECT_EQ(cv::norm(first.depth, copy, cv::NORM_INF), 0.0);
  EXPECT_GT(cv::norm(first.depth, second.depth, cv::NORM_INF), 0.09);
}

TEST(Renderer, TwoRenderersInTwoThreadsMatchOne) {
  Scene s;
  auto single = make_renderer(RenderBackend::kOsmesa, 640, 480);
  const Frame reference = render_all(*single, s);
  Frame a, b;
  std::thread ta([&] {
    auto r = make_renderer(RenderBackend::kOsmesa, 640, 480);
    a = render_all(*r, s);
  });
  std::thread tb([&] {
    auto r = make_renderer(RenderBackend::kOsmesa, 640, 480);
    b = render_all(*r, s);
  });
  ta.join();
  tb.join();
  for (const Frame* f : {&a, &b}) {
    EXPECT_EQ(cv::norm(f->depth, reference.depth, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::norm(f->rgb, reference.rgb, cv::NORM_INF), 0.0);
    EXPECT_EQ(cv::countNonZero(f->segmentation != reference.segmentation), 0);
  }
}

TEST(Renderer, AMissingOsmesaSaysSo) {
  setenv("BINPICK_OSMESA_LIBRARY", "/nonexistent/libOSMesa.so.8", 1);
  try {
    make_renderer(RenderBackend::kOsmesa, 640, 480);
    unsetenv("BINPICK_OSMESA_LIBRARY");
    FAIL() << "expected a RenderError";
  } catch (const RenderError& e) {
    unsetenv("BINPICK_OSMESA_LIBRARY");
    EXPECT_NE(std::string(e.what()).find("OSMesa is not available"), std::string::npos) << e.what();
  }
}

TEST(Renderer, TooSmallAnOffscreenBufferIsAnError) {
  Scene s;
  auto renderer = make_renderer(RenderBackend::kOsmesa, 1280, 960);
  EXPECT_THROW(render_all(*renderer, s), RenderError);
}

}  // namespace
}  // namespace binpick::sim
