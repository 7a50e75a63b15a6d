#include "binpick/io/camera_io.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "binpick/io/error.hpp"
#include "io/io_test_util.hpp"

namespace binpick::io {
namespace {

using test::expect_input_error;
using test::TempDir;

/// A valid ROS camera_info file with `replace` substituted for the line
/// starting with the same key (or appended when no line starts with it).
std::string ros_yaml(const std::string& replace = "", const std::string& drop = "") {
  std::vector<std::string> lines = {
      "image_width: 640",
      "image_height: 480",
      "camera_name: kinect_v1",
      "camera_matrix: {rows: 3, cols: 3, data: [525, 0, 319.5, 0, 525, 239.5, 0, 0, 1]}",
      "distortion_model: plumb_bob",
      "distortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0, 0, 0]}",
      "rectification_matrix: {rows: 3, cols: 3, data: [1, 0, 0, 0, 1, 0, 0, 0, 1]}",
      "projection_matrix: {rows: 3, cols: 4, data: [525, 0, 319.5, 0, 0, 525, 239.5, 0, 0, 0, 1, "
      "0]}",
  };
  std::string text;
  bool replaced = false;
  const std::string key = replace.substr(0, replace.find(':') + 1);
  for (const std::string& line : lines) {
    if (!drop.empty() && line.rfind(drop + ":", 0) == 0) continue;
    if (!replace.empty() && line.rfind(key, 0) == 0) {
      text += replace + "\n";
      replaced = true;
    } else {
      text += line + "\n";
    }
  }
  if (!replace.empty() && !replaced) text += replace + "\n";
  return text;
}

TEST(CameraIo, ReadsRosCameraInfo) {
  TempDir dir;
  const CameraModel camera = read_camera_yaml(dir.write("kinect.yaml", ros_yaml()));
  EXPECT_EQ(camera.intrinsics.width, 640);
  EXPECT_EQ(camera.intrinsics.height, 480);
  EXPECT_EQ(camera.intrinsics.fx, 525.0);
  EXPECT_EQ(camera.intrinsics.fy, 525.0);
  EXPECT_EQ(camera.intrinsics.cx, 319.5);
  EXPECT_EQ(camera.intrinsics.cy, 239.5);
  EXPECT_TRUE(camera.X_world_camera.matrix().isIdentity(0.0));
}

TEST(CameraIo, OptionalKeysMayBeLeftOut) {
  TempDir dir;
  const std::string minimal =
      "image_width: 320\nimage_height: 240\n"
      "camera_matrix:\n  data: [300, 0, 160, 0, 310, 120, 0, 0, 1]\n";
  const CameraModel camera = read_camera_yaml(dir.write("minimal.yaml", minimal));
  EXPECT_EQ(camera.intrinsics.fy, 310.0);
  EXPECT_EQ(camera.intrinsics.width, 320);
}

TEST(CameraIo, RoundTripThroughCameraYaml) {
  TempDir dir;
  CameraModel camera;
  camera.intrinsics = Intrinsics{612.345678901234, 611.1, 321.987654321, 238.25, 848, 480};
  camera.X_world_camera.translate(Eigen::Vector3d(0.1, -0.2, 1.3));
  camera.X_world_camera.rotate(
      Eigen::AngleAxisd(2.9, Eigen::Vector3d(0.3, -0.5, 0.8).normalized()));
  const std::string text = camera_yaml(camera, "d435: front");
  const std::string path = dir.write("camera.yaml", text);
  const CameraModel read = read_camera_yaml(path);
  EXPECT_EQ(read.intrinsics.fx, camera.intrinsics.fx);
  EXPECT_EQ(read.intrinsics.fy, camera.intrinsics.fy);
  EXPECT_EQ(read.intrinsics.cx, camera.intrinsics.cx);
  EXPECT_EQ(read.intrinsics.cy, camera.intrinsics.cy);
  EXPECT_EQ(read.intrinsics.width, 848);
  EXPECT_EQ(read.intrinsics.height, 480);
  // Bit-exact: the writer uses enough digits to round trip every double.
  EXPECT_TRUE(read.X_world_camera.matrix() == camera.X_world_camera.matrix())
      << read.X_world_camera.matrix() << "\nvs\n"
      << camera.X_world_camera.matrix();
  EXPECT_NE(text.find("camera_name: \"d435: front\""), std::string::npos) << text;
  EXPECT_NE(text.find("distortion_coefficients:"), std::string::npos);
  EXPECT_NE(text.find("X_world_camera:"), std::string::npos);
  // Writing what was read gives the same text.
  EXPECT_EQ(camera_yaml(read, "d435: front"), text);
}

TEST(CameraIo, MissingFileAndMalformedYaml) {
  TempDir dir;
  const std::string missing = dir.file("none.yaml");
  expect_input_error([&] { read_camera_yaml(missing); }, missing, "not found");
  const std::string bad =
      dir.write("bad.yaml", std::string("image_width: [640\nimage_height: 480\n"));
  expect_input_error([&] { read_camera_yaml(bad); }, bad, "malformed YAML");
  const std::string list = dir.write("list.yaml", std::string("- 1\n- 2\n"));
  expect_input_error([&] { read_camera_yaml(list); }, list, "mapping");
  const std::string empty = dir.write("empty.yaml", std::string(""));
  expect_input_error([&] { read_camera_yaml(empty); }, empty, "mapping");
}

struct BadCamera {
  const char* name;
  std::string yaml;
  const char* expected;  ///< the key and a word of the problem
};

class MalformedCamera : public ::testing::TestWithParam<BadCamera> {};

TEST_P(MalformedCamera, IsRejectedNamingFileAndKey) {
  TempDir dir;
  const std::string path = dir.write(std::string(GetParam().name) + ".yaml", GetParam().yaml);
  expect_input_error([&] { read_camera_yaml(path); }, path, GetParam().expected);
}

const char* const kNonOrthonormal =
    "X_world_camera: {rows: 4, cols: 4, data: [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 1.3, 0, 0, 0, 1]}";

INSTANTIATE_TEST_SUITE_P(
    CameraIo, MalformedCamera,
    ::testing::Values(
        BadCamera{"no_width", ros_yaml("", "image_width"), "image_width: missing"},
        BadCamera{"no_height", ros_yaml("", "image_height"), "image_height: missing"},
        BadCamera{"no_matrix", ros_yaml("", "camera_matrix"), "camera_matrix: missing"},
        BadCamera{"width_text", ros_yaml("image_width: wide"), "image_width: expected an integer"},
        BadCamera{"width_fraction", ros_yaml("image_width: 640.5"),
                  "image_width: expected an integer"},
        BadCamera{"width_zero", ros_yaml("image_width: 0"), "image_width: must be positive"},
        BadCamera{"height_negative", ros_yaml("image_height: -480"),
                  "image_height: must be positive"},
        BadCamera{
            "fx_text",
            ros_yaml(
                "camera_matrix: {rows: 3, cols: 3, data: [abc, 0, 319.5, 0, 525, 239.5, 0, 0, 1]}"),
            "camera_matrix.data[0]: expected a number"},
        BadCamera{"fx_nan",
                  ros_yaml("camera_matrix: {rows: 3, cols: 3, data: [.nan, 0, 319.5, 0, 525, "
                           "239.5, 0, 0, 1]}"),
                  "camera_matrix.data[0]: expected a finite number"},
        BadCamera{
            "cy_inf",
            ros_yaml(
                "camera_matrix: {rows: 3, cols: 3, data: [525, 0, 319.5, 0, 525, .inf, 0, 0, 1]}"),
            "camera_matrix.data[5]: expected a finite number"},
        BadCamera{
            "fx_zero",
            ros_yaml(
                "camera_matrix: {rows: 3, cols: 3, data: [0, 0, 319.5, 0, 525, 239.5, 0, 0, 1]}"),
            "fx must be positive"},
        BadCamera{"fy_negative",
                  ros_yaml("camera_matrix: {rows: 3, cols: 3, data: [525, 0, 319.5, 0, -525, "
                           "239.5, 0, 0, 1]}"),
                  "fy must be positive"},
        BadCamera{
            "matrix_short",
            ros_yaml(
                "camera_matrix: {rows: 3, cols: 3, data: [525, 0, 319.5, 0, 525, 239.5, 0, 0]}"),
            "camera_matrix.data: expected 9 values"},
        BadCamera{"matrix_rows", ros_yaml("camera_matrix: {rows: 4, cols: 3, data: [1]}"),
                  "camera_matrix.rows: expected 3"},
        BadCamera{"matrix_not_map", ros_yaml("camera_matrix: [525, 0, 319.5]"),
                  "camera_matrix: expected a {rows, cols, data} mapping"},
        BadCamera{
            "skew",
            ros_yaml(
                "camera_matrix: {rows: 3, cols: 3, data: [525, 2, 319.5, 0, 525, 239.5, 0, 0, 1]}"),
            "camera_matrix.data[1]: must be 0"},
        BadCamera{
            "cx_outside",
            ros_yaml(
                "camera_matrix: {rows: 3, cols: 3, data: [525, 0, 700, 0, 525, 239.5, 0, 0, 1]}"),
            "intrinsics.cx"},
        BadCamera{"distortion",
                  ros_yaml("distortion_coefficients: {rows: 1, cols: 5, data: [0.1, 0, 0, 0, 0]}"),
                  "distortion_coefficients.data[0]: must be 0"},
        BadCamera{"distortion_length",
                  ros_yaml("distortion_coefficients: {rows: 1, cols: 5, data: [0, 0, 0]}"),
                  "distortion_coefficients.data: expected 5 values"},
        BadCamera{"pose_last_row",
                  ros_yaml("X_world_camera: {rows: 4, cols: 4, data: [1, 0, 0, 0, 0, 1, 0, 0, 0, "
                           "0, 1, 0, 0, 0, 1, 1]}"),
                  "X_world_camera.data[14]: the last row must be 0 0 0 1"},
        BadCamera{
            "pose_length",
            ros_yaml(
                "X_world_camera: {rows: 4, cols: 4, data: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0]}"),
            "X_world_camera.data: expected 16 values"},
        BadCamera{"pose_nan",
                  ros_yaml("X_world_camera: {rows: 4, cols: 4, data: [1, 0, 0, .nan, 0, 1, 0, 0, "
                           "0, 0, 1, 0, 0, 0, 0, 1]}"),
                  "X_world_camera.data[3]: expected a finite number"},
        BadCamera{"pose_not_rotation", ros_yaml(kNonOrthonormal), "orthonormal"},
        BadCamera{"unknown_key", ros_yaml("X_world_camrea: {rows: 4, cols: 4, data: []}"),
                  "X_world_camrea: unknown key"},
        BadCamera{"name_not_string", ros_yaml("camera_name: [a, b]"),
                  "camera_name: expected a string"}),
    [](const ::testing::TestParamInfo<BadCamera>& param) { return std::string(param.param.name); });

// ---- read_camera: the three layouts --------------------------------------

const char* const kIntr =
    R"({"_cy": 239.5, "_cx": 319.5, "_fy": 525.0, "_height": 480, "_fx": 525.0, "_width": 640, )"
    R"("_skew": 0.0, "_K": 0, "_frame": "primesense_overhead"})";

void expect_kinect(const CameraModel& camera, int width = 640, int height = 480) {
  EXPECT_EQ(camera.intrinsics.width, width);
  EXPECT_EQ(camera.intrinsics.height, height);
  EXPECT_EQ(camera.intrinsics.fx, 525.0);
  EXPECT_EQ(camera.intrinsics.fy, 525.0);
  EXPECT_EQ(camera.intrinsics.cx, 319.5);
  EXPECT_EQ(camera.intrinsics.cy, 239.5);
  EXPECT_TRUE(camera.X_world_camera.matrix().isIdentity(0.0));
}

TEST(ReadCamera, EachLayoutByItsExtension) {
  TempDir dir;
  const CameraFile ros = read_camera(dir.write("kinect.yaml", ros_yaml()));
  EXPECT_EQ(ros.layout, CameraLayout::kRosCameraInfo);
  expect_kinect(ros.camera);

  const CameraFile intr = read_camera(dir.write("primesense.intr", std::string(kIntr)));
  EXPECT_EQ(intr.layout, CameraLayout::kIntrinsicsJson);
  expect_kinect(intr.camera);
  // Without the leading '_', and only the six required keys, as .json.
  const CameraFile plain = read_camera(dir.write(
      "plain.json",
      std::string(R"({"fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480})")));
  EXPECT_EQ(plain.layout, CameraLayout::kIntrinsicsJson);
  expect_kinect(plain.camera);

  // numpy.savetxt's layout, and numpy's print with brackets and a comment.
  const std::string savetxt =
      "5.250000000000000000e+02 0.000000000000000000e+00 3.195000000000000000e+02\n"
      "0.000000000000000000e+00 5.250000000000000000e+02 2.395000000000000000e+02\n"
      "0.000000000000000000e+00 0.000000000000000000e+00 1.000000000000000000e+00\n";
  const CameraFile text = read_camera(dir.write("K.txt", savetxt), cv::Size(640, 480));
  EXPECT_EQ(text.layout, CameraLayout::kMatrixText);
  expect_kinect(text.camera);
  const CameraFile brackets = read_camera(
      dir.write("K2.txt", std::string("# Kinect V1 depth\n[[525., 0., 319.5],\n [0., 525., 239.5],\n [0., 0., 1.]]\n")),
      cv::Size(640, 480));
  expect_kinect(brackets.camera);
  EXPECT_EQ(std::string(to_string(CameraLayout::kMatrixText)), "3 x 3 matrix text");
}

// A world task-space needs the camera's pose: only camera_info's
// X_world_camera gives it.
TEST(ReadCamera, SaysWhetherTheFileGaveThePose) {
  TempDir dir;
  EXPECT_FALSE(read_camera(dir.write("kinect.yaml", ros_yaml())).has_pose);
  CameraModel posed;
  posed.X_world_camera.translate(Eigen::Vector3d(0.45, 0.0, 1.3));
  const CameraFile with = read_camera(dir.write("posed.yaml", camera_yaml(posed)));
  EXPECT_TRUE(with.has_pose);
  EXPECT_TRUE(with.camera.X_world_camera.matrix().isApprox(posed.X_world_camera.matrix()));
  EXPECT_FALSE(read_camera(dir.write("primesense.intr", std::string(kIntr))).has_pose);
  EXPECT_FALSE(read_camera(dir.write("K.txt", std::string("525 0 319.5\n0 525 239.5\n0 0 1\n")), cv::Size(640, 480))
                   .has_pose);
}

TEST(ReadCamera, AnotherExtensionIsReadAsWhatItsTextLooksLike) {
  TempDir dir;
  EXPECT_EQ(read_camera(dir.write("camera.cam", ros_yaml())).layout, CameraLayout::kRosCameraInfo);
  EXPECT_EQ(read_camera(dir.write("camera.cfg", std::string(kIntr))).layout, CameraLayout::kIntrinsicsJson);
  EXPECT_EQ(read_camera(dir.write("camera.K", std::string("525 0 319.5\n0 525 239.5\n0 0 1\n")), cv::Size(640, 480))
                .layout,
            CameraLayout::kMatrixText);
}

TEST(ReadCamera, AMatrixTakesItsSizeFromTheDepthImageOrIsRefused) {
  TempDir dir;
  const std::string path = dir.write("K.txt", std::string("525 0 319.5\n0 525 239.5\n0 0 1\n"));
  expect_kinect(read_camera(path, cv::Size(640, 480)).camera);
  expect_input_error([&] { read_camera(path); }, path, "holds no image size");
  // The principal point is checked against the size it was given.
  expect_input_error([&] { read_camera(path, cv::Size(300, 200)); }, path, "(read as 3 x 3 matrix text)");
}

struct BadCameraFile {
  const char* name;
  std::string text;
  const char* expected;
};

class MalformedCameraFile : public ::testing::TestWithParam<BadCameraFile> {};

TEST_P(MalformedCameraFile, IsRefusedNamingFileLayoutAndProblem) {
  TempDir dir;
  const std::string path = dir.write(GetParam().name, GetParam().text);
  expect_input_error([&] { read_camera(path, cv::Size(640, 480)); }, path, GetParam().expected);
  expect_input_error([&] { read_camera(path, cv::Size(640, 480)); }, path, "(read as ");
}

INSTANTIATE_TEST_SUITE_P(
    ReadCamera, MalformedCameraFile,
    ::testing::Values(
        BadCameraFile{"broken.json", R"({"fx": 525, "fy": )", "malformed JSON intrinsics"},
        BadCameraFile{"list.json", "[525, 525]", "expected a JSON object"},
        BadCameraFile{"no_fx.json", R"({"fy": 525, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480})",
                      "\"fx\": missing"},
        BadCameraFile{"text_fx.json",
                      R"({"fx": "525", "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480})",
                      "\"fx\": expected a number, got string"},
        BadCameraFile{"width_fraction.json",
                      R"({"fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640.5, "height": 480})",
                      "\"width\": expected a whole number"},
        BadCameraFile{"skew.intr",
                      R"({"fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480, "skew": 1})",
                      "\"skew\": must be 0"},
        BadCameraFile{"unknown.json",
                      R"({"fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480, "fz": 1})",
                      "\"fz\": unknown key"},
        BadCameraFile{"duplicate.json",
                      R"({"fx": 525, "fx": 600, "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480})",
                      "\"fx\": duplicate key"},
        BadCameraFile{"both.json",
                      R"({"fx": 525, "_fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480})",
                      "with and without the leading '_'"},
        BadCameraFile{"frame.json",
                      R"({"fx": 525, "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480, "frame": 3})",
                      "\"frame\": expected a string"},
        BadCameraFile{"fx_zero.json",
                      R"({"fx": 0, "fy": 525, "cx": 319.5, "cy": 239.5, "width": 640, "height": 480})",
                      "fx"},
        BadCameraFile{"eight.txt", "525 0 319.5\n0 525 239.5\n0 0\n", "expected the 9 numbers"},
        BadCameraFile{"word.txt", "525 0 cx\n0 525 239.5\n0 0 1\n", "line 1: 'cx' is not a finite number"},
        BadCameraFile{"nan.txt", "525 0 319.5\n0 525 .nan\n0 0 1\n", "is not a finite number"},
        BadCameraFile{"skew.txt", "525 1 319.5\n0 525 239.5\n0 0 1\n", "entry (1, 2) must be 0"},
        BadCameraFile{"last.txt", "525 0 319.5\n0 525 239.5\n0 0 2\n", "entry (3, 3) must be 1"},
        BadCameraFile{"bad.yaml", "image_width: [640\n", "malformed YAML"}),
    [](const ::testing::TestParamInfo<BadCameraFile>& param) {
      std::string name = param.param.name;
      for (char& c : name) {
        if (c == '.') c = '_';
      }
      return name;
    });

TEST(ReadCamera, MissingFileAndFolderAreNamed) {
  TempDir dir;
  const std::string missing = dir.file("none.intr");
  expect_input_error([&] { read_camera(missing); }, missing, "file not found");
  expect_input_error([&] { read_camera(dir.path().string()); }, dir.path().string(), "is a directory");
}

}  // namespace
}  // namespace binpick::io
