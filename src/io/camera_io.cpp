#include "binpick/io/camera_io.hpp"

#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include "binpick/io/error.hpp"
#include "yaml_scalars.hpp"

namespace binpick::io {
namespace {

namespace fs = std::filesystem;
using detail::fail;
using detail::format_double;

/// The keys of a ROS camera calibration file plus binpick's X_world_camera.
/// Anything else is rejected: a misspelt X_world_camera would otherwise pass
/// silently and leave the camera at the world origin.
const std::set<std::string>& known_keys() {
  static const std::set<std::string> keys = {
      "image_width",          "image_height",      "camera_name",
      "camera_matrix",        "distortion_model",  "distortion_coefficients",
      "rectification_matrix", "projection_matrix", "X_world_camera"};
  return keys;
}

/// The data of a {rows, cols, data} matrix node. `rows`/`cols` < 0: any size,
/// but rows x cols must match the data length when both are given.
std::vector<double> read_matrix(const std::string& path, const std::string& key,
                                const YAML::Node& node, int rows, int cols) {
  if (!node.IsMap()) {
    fail(path, key, node,
         "expected a {rows, cols, data} mapping, got " + detail::describe_node(node));
  }
  std::set<std::string> seen;
  for (const auto& entry : node) {
    const std::string name = detail::key_name(path, key, entry.first);
    if (!seen.insert(name).second) fail(path, name, entry.first, "duplicate key");
    if (name != key + ".rows" && name != key + ".cols" && name != key + ".data") {
      fail(path, name, entry.first, "unknown key (expected rows, cols, data)");
    }
  }
  const YAML::Node data = node["data"];
  if (!data) fail(path, key + ".data", node, "missing");
  if (!data.IsSequence()) {
    fail(path, key + ".data", data,
         "expected a sequence of numbers, got " + detail::describe_node(data));
  }
  int declared_rows = rows;
  int declared_cols = cols;
  if (const YAML::Node r = node["rows"]) {
    declared_rows = detail::to_int(path, key + ".rows", r);
    if (rows >= 0 && declared_rows != rows) {
      fail(path, key + ".rows", r, "expected " + std::to_string(rows) + ", got " + r.Scalar());
    }
  }
  if (const YAML::Node c = node["cols"]) {
    declared_cols = detail::to_int(path, key + ".cols", c);
    if (cols >= 0 && declared_cols != cols) {
      fail(path, key + ".cols", c, "expected " + std::to_string(cols) + ", got " + c.Scalar());
    }
  }
  if (declared_rows >= 0 && declared_cols >= 0 &&
      data.size() !=
          static_cast<std::size_t>(declared_rows) * static_cast<std::size_t>(declared_cols)) {
    fail(path, key + ".data", data,
         "expected " + std::to_string(declared_rows * declared_cols) + " values (" +
             std::to_string(declared_rows) + " x " + std::to_string(declared_cols) + "), got " +
             std::to_string(data.size()));
  }
  std::vector<double> values;
  values.reserve(data.size());
  for (std::size_t i = 0; i < data.size(); ++i) {
    values.push_back(detail::to_double(path, key + ".data[" + std::to_string(i) + "]", data[i]));
  }
  return values;
}

int read_size(const std::string& path, const YAML::Node& root, const std::string& key) {
  const YAML::Node node = root[key];
  if (!node) throw InputError(path, key + ": missing (required)");
  const int value = detail::to_int(path, key, node);
  if (value <= 0) fail(path, key, node, "must be positive, got " + node.Scalar());
  return value;
}

/// A pinhole camera matrix, row-major [fx 0 cx; 0 fy cy; 0 0 1], fixes these
/// entries (binpick's pinhole has no skew): the value at `index`.
double fixed_entry(int index) { return index == 8 ? 1.0 : 0.0; }
/// The first of them that `k` (9 values) does not hold as fixed, or -1.
int first_unfixed_entry(const std::vector<double>& k) {
  for (const int i : {1, 3, 6, 7, 8}) {
    if (k[static_cast<std::size_t>(i)] != fixed_entry(i)) return i;
  }
  return -1;
}

/// %.17g round-trips every double; shorter forms are used when they do too,
/// so 525 stays "525" and 0.1 stays "0.1".
std::string matrix_yaml(const std::string& key, int rows, int cols,
                        const std::vector<double>& data) {
  std::string s = key + ":\n  rows: " + std::to_string(rows) + "\n  cols: " + std::to_string(cols) +
                  "\n  data: [";
  for (std::size_t i = 0; i < data.size(); ++i) {
    if (i > 0) s += ", ";
    s += format_double(data[i]);
  }
  return s + "]\n";
}

/// Missing files and folders get their own messages, as each needs a different fix.
void check_file(const std::string& path, const char* what) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  if (!fs::exists(status)) throw InputError(path, "file not found");
  if (fs::is_directory(status)) throw InputError(path, std::string("is a directory, not ") + what);
}

/// The largest intrinsics file read: camera files are a few hundred bytes.
constexpr std::uintmax_t kMaxCameraFileBytes = 1 << 20;

std::string read_text(const std::string& path) {
  check_file(path, "a camera file");
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > kMaxCameraFileBytes) {
    throw InputError(path, std::to_string(size) + " bytes, larger than any camera file (at most 1 MiB)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path, "cannot open file for reading (" + std::string(std::strerror(errno)) + ")");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path, "read error");
  return text;
}

// ---- JSON intrinsics (perception / gqcnn) --------------------------------

/// Keys of the object, refusing a key given twice (nlohmann keeps the last
/// silently, which would hide which fx was meant).
nlohmann::json parse_json_object(const std::string& path, const std::string& text) {
  std::vector<std::set<std::string>> open_objects;
  std::string duplicate;
  const auto callback = [&](int /*depth*/, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
    using Event = nlohmann::json::parse_event_t;
    if (event == Event::object_start) open_objects.emplace_back();
    if (event == Event::object_end && !open_objects.empty()) open_objects.pop_back();
    if (event == Event::key && !open_objects.empty() && parsed.is_string() &&
        !open_objects.back().insert(parsed.get<std::string>()).second && duplicate.empty()) {
      duplicate = parsed.get<std::string>();
    }
    return true;
  };
  nlohmann::json root;
  try {
    root = nlohmann::json::parse(text, callback);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path, std::string("malformed JSON intrinsics: ") + e.what());
  }
  if (!duplicate.empty()) throw InputError(path, "\"" + duplicate + "\": duplicate key");
  if (!root.is_object()) {
    throw InputError(path, std::string("expected a JSON object of intrinsics (fx, fy, cx, cy, width, height), got ") +
                               root.type_name());
  }
  return root;
}

CameraModel read_intrinsics_json(const std::string& path, const std::string& text) {
  const nlohmann::json root = parse_json_object(path, text);
  static const std::set<std::string> known = {"fx", "fy", "cx", "cy", "width", "height", "skew", "frame", "K"};
  std::map<std::string, const nlohmann::json*> fields;  // by the name without '_'
  for (const auto& [key, value] : root.items()) {
    const std::string name = !key.empty() && key[0] == '_' ? key.substr(1) : key;
    if (known.count(name) == 0) {
      throw InputError(path, "\"" + key + "\": unknown key (expected fx, fy, cx, cy, width, height, and "
                             "optionally skew, frame, K; each with or without a leading '_')");
    }
    if (!fields.emplace(name, &value).second) {
      throw InputError(path, "\"" + key + "\": given twice, with and without the leading '_'");
    }
  }
  const auto number = [&](const std::string& name) {
    const auto it = fields.find(name);
    if (it == fields.end()) throw InputError(path, "\"" + name + "\": missing (required)");
    const nlohmann::json& v = *it->second;
    if (!v.is_number()) throw InputError(path, "\"" + name + "\": expected a number, got " + std::string(v.type_name()));
    const double d = v.get<double>();
    if (!std::isfinite(d)) throw InputError(path, "\"" + name + "\": not a finite number");
    return d;
  };
  const auto size = [&](const std::string& name) {
    const double d = number(name);
    if (d != std::floor(d) || d < 1 || d > 1e6) {
      throw InputError(path, "\"" + name + "\": expected a whole number of pixels, 1 or more, got " + format_double(d));
    }
    return static_cast<int>(d);
  };
  CameraModel camera;
  Intrinsics& K = camera.intrinsics;
  K.fx = number("fx");
  K.fy = number("fy");
  K.cx = number("cx");
  K.cy = number("cy");
  K.width = size("width");
  K.height = size("height");
  if (fields.count("skew") != 0 && number("skew") != 0.0) {
    throw InputError(path, "\"skew\": must be 0 (binpick's pinhole has no skew), got " + format_double(number("skew")));
  }
  if (const auto it = fields.find("frame"); it != fields.end() && !it->second->is_string()) {
    throw InputError(path, "\"frame\": expected a string, got " + std::string(it->second->type_name()));
  }
  // "K" is perception's placeholder (it saves 0); binpick reads the scalars.
  return camera;
}

// ---- a 3 x 3 matrix as text ----------------------------------------------

CameraModel read_matrix_text(const std::string& path, const std::string& text,
                             std::optional<cv::Size> image_size) {
  std::vector<double> values;
  std::istringstream lines(text);
  std::string line;
  int line_number = 0;
  while (std::getline(lines, line)) {
    ++line_number;
    line = line.substr(0, line.find('#'));
    for (char& c : line) {
      if (c == ',' || c == '[' || c == ']' || c == ';') c = ' ';
    }
    std::istringstream tokens(line);
    std::string token;
    while (tokens >> token) {
      double v = 0.0;
      if (!detail::parse_yaml_double(token, v) || !std::isfinite(v)) {
        throw InputError(path, "line " + std::to_string(line_number) + ": '" + token.substr(0, 40) +
                                   "' is not a finite number");
      }
      values.push_back(v);
    }
  }
  if (values.size() != 9) {
    throw InputError(path, "expected the 9 numbers of a 3 x 3 camera matrix, got " + std::to_string(values.size()));
  }
  if (const int i = first_unfixed_entry(values); i >= 0) {
    throw InputError(path, "entry (" + std::to_string(i / 3 + 1) + ", " + std::to_string(i % 3 + 1) + ") must be " +
                               format_double(fixed_entry(i)) + " in [fx 0 cx; 0 fy cy; 0 0 1], got " +
                               format_double(values[static_cast<std::size_t>(i)]));
  }
  if (!image_size) {
    throw InputError(path, "a 3 x 3 matrix holds no image size, and none was given (plan takes it from the depth image)");
  }
  CameraModel camera;
  Intrinsics& K = camera.intrinsics;
  K.fx = values[0];
  K.cx = values[2];
  K.fy = values[4];
  K.cy = values[5];
  K.width = image_size->width;
  K.height = image_size->height;
  return camera;
}

/// The layout a file's name, or else its text, says it is.
CameraLayout layout_of(const std::string& path, const std::string& text) {
  std::string extension = fs::path(path).extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (extension == ".yaml" || extension == ".yml") return CameraLayout::kRosCameraInfo;
  if (extension == ".json" || extension == ".intr") return CameraLayout::kIntrinsicsJson;
  if (extension == ".txt") return CameraLayout::kMatrixText;
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first != std::string::npos && text[first] == '{' && text.find("fx\"") != std::string::npos) {
    return CameraLayout::kIntrinsicsJson;
  }
  if (first != std::string::npos && text.find_first_not_of("0123456789+-.eE,;[] \t\r\n") == std::string::npos) {
    return CameraLayout::kMatrixText;
  }
  return CameraLayout::kRosCameraInfo;
}

}  // namespace

const char* to_string(CameraLayout layout) {
  switch (layout) {
    case CameraLayout::kRosCameraInfo:
      return "ROS camera_info YAML";
    case CameraLayout::kIntrinsicsJson:
      return "perception/gqcnn intrinsics JSON";
    case CameraLayout::kMatrixText:
      return "3 x 3 matrix text";
  }
  return "?";
}

// camera_info with whether it holds X_world_camera (has_pose may be null).
CameraModel read_camera_info(const std::string& path, bool* has_pose);

CameraFile read_camera(const std::string& path, std::optional<cv::Size> image_size) {
  if (image_size && (image_size->width <= 0 || image_size->height <= 0)) {
    throw std::invalid_argument("read_camera: image size must be positive");
  }
  CameraFile file;
  const std::string text = read_text(path);
  file.layout = layout_of(path, text);
  try {
    switch (file.layout) {
      case CameraLayout::kRosCameraInfo:
        file.camera = read_camera_info(path, &file.has_pose);
        break;
      case CameraLayout::kIntrinsicsJson:
        file.camera = read_intrinsics_json(path, text);
        break;
      case CameraLayout::kMatrixText:
        file.camera = read_matrix_text(path, text, image_size);
        break;
    }
    file.camera.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(path, std::string(e.what()) + " (read as " + to_string(file.layout) + ")");
  } catch (const InputError& e) {
    throw InputError(path, e.problem() + " (read as " + to_string(file.layout) + ")");
  }
  return file;
}

CameraModel read_camera_yaml(const std::string& path) { return read_camera_info(path, nullptr); }

CameraModel read_camera_info(const std::string& path, bool* has_pose) {
  if (has_pose) *has_pose = false;
  check_file(path, "a camera YAML file");

  // const: operator[] on a non-const node would insert the keys it looks up.
  const YAML::Node root = [&path] {
    try {
      return YAML::LoadFile(path);
    } catch (const YAML::BadFile&) {
      throw InputError(path, "cannot open file for reading");
    } catch (const YAML::Exception& e) {
      throw InputError(path, detail::yaml_error_text(e));
    }
  }();
  if (!root.IsMap()) {
    throw InputError(path,
                     "expected a mapping of camera_info keys, got " + detail::describe_node(root));
  }
  std::set<std::string> seen;
  for (const auto& entry : root) {
    const std::string key = detail::key_name(path, "", entry.first);
    if (!seen.insert(key).second) fail(path, key, entry.first, "duplicate key");
    if (known_keys().count(key) == 0) {
      fail(path, key, entry.first,
           "unknown key (expected image_width, image_height, camera_matrix, camera_name, "
           "distortion_model, distortion_coefficients, rectification_matrix, "
           "projection_matrix, X_world_camera)");
    }
  }

  CameraModel camera;
  Intrinsics& K = camera.intrinsics;
  K.width = read_size(path, root, "image_width");
  K.height = read_size(path, root, "image_height");

  if (const YAML::Node name = root["camera_name"]) {
    detail::to_string_value(path, "camera_name", name);
  }
  if (const YAML::Node model = root["distortion_model"]) {
    detail::to_string_value(path, "distortion_model", model);
  }

  const YAML::Node matrix_node = root["camera_matrix"];
  if (!matrix_node) throw InputError(path, "camera_matrix: missing (required)");
  const std::vector<double> m = read_matrix(path, "camera_matrix", matrix_node, 3, 3);
  const YAML::Node data = matrix_node["data"];
  // Layout [fx, s, cx, 0, fy, cy, 0, 0, 1]; binpick's pinhole has no skew.
  if (const int i = first_unfixed_entry(m); i >= 0) {
    fail(path, "camera_matrix.data[" + std::to_string(i) + "]", data[i],
         "must be " + format_double(fixed_entry(i)) + " in [fx, 0, cx, 0, fy, cy, 0, 0, 1], got " +
             format_double(m[static_cast<std::size_t>(i)]));
  }
  K.fx = m[0];
  K.cx = m[2];
  K.fy = m[4];
  K.cy = m[5];
  if (K.fx <= 0) {
    fail(path, "camera_matrix.data[0]", data[0], "fx must be positive, got " + format_double(K.fx));
  }
  if (K.fy <= 0) {
    fail(path, "camera_matrix.data[4]", data[4], "fy must be positive, got " + format_double(K.fy));
  }

  if (const YAML::Node d = root["distortion_coefficients"]) {
    const std::vector<double> coefficients = read_matrix(path, "distortion_coefficients", d, 1, -1);
    for (std::size_t i = 0; i < coefficients.size(); ++i) {
      if (coefficients[i] != 0.0) {
        fail(path, "distortion_coefficients.data[" + std::to_string(i) + "]", d["data"][i],
             "must be 0, got " + format_double(coefficients[i]) +
                 " (binpick expects a rectified, undistorted depth image)");
      }
    }
  }
  // Checked for shape and numbers only; binpick derives nothing from them.
  if (const YAML::Node r = root["rectification_matrix"]) {
    read_matrix(path, "rectification_matrix", r, 3, 3);
  }
  if (const YAML::Node p = root["projection_matrix"]) {
    read_matrix(path, "projection_matrix", p, 3, 4);
  }

  if (const YAML::Node x = root["X_world_camera"]) {
    const std::vector<double> v = read_matrix(path, "X_world_camera", x, 4, 4);
    const double last_row[] = {0.0, 0.0, 0.0, 1.0};
    for (int c = 0; c < 4; ++c) {
      if (v[static_cast<std::size_t>(12 + c)] != last_row[c]) {
        fail(path, "X_world_camera.data[" + std::to_string(12 + c) + "]", x["data"][12 + c],
             "the last row must be 0 0 0 1, got " +
                 format_double(v[static_cast<std::size_t>(12 + c)]));
      }
    }
    Eigen::Matrix4d M;
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) M(r, c) = v[static_cast<std::size_t>(4 * r + c)];
    }
    camera.X_world_camera.matrix() = M;
    if (has_pose) *has_pose = true;
  }

  try {
    camera.validate();
  } catch (const std::invalid_argument& e) {
    throw InputError(path, e.what());
  }
  return camera;
}

std::string camera_yaml(const CameraModel& camera, const std::string& camera_name) {
  const Intrinsics& K = camera.intrinsics;
  // The emitter quotes a name that YAML would otherwise misread.
  YAML::Emitter name;
  name << camera_name;

  std::string s;
  s += "image_width: " + std::to_string(K.width) + "\n";
  s += "image_height: " + std::to_string(K.height) + "\n";
  s += std::string("camera_name: ") + name.c_str() + "\n";
  s += matrix_yaml("camera_matrix", 3, 3, {K.fx, 0, K.cx, 0, K.fy, K.cy, 0, 0, 1});
  s += "distortion_model: plumb_bob\n";
  s += matrix_yaml("distortion_coefficients", 1, 5, {0, 0, 0, 0, 0});
  s += matrix_yaml("rectification_matrix", 3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1});
  s += matrix_yaml("projection_matrix", 3, 4, {K.fx, 0, K.cx, 0, 0, K.fy, K.cy, 0, 0, 0, 1, 0});
  const Eigen::Matrix4d M = camera.X_world_camera.matrix();
  std::vector<double> pose;
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) pose.push_back(M(r, c));
  }
  s += matrix_yaml("X_world_camera", 4, 4, pose);
  return s;
}

}  // namespace binpick::io
