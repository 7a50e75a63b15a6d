// Every kind of bad input, and the one line each gets (issue 13, item 5).
//
// Each case runs binpick or binpick-driver as a user does, in a folder of its
// own that holds only the case's files. It must exit 2 with exactly one line
// on stderr that names the file or endpoint and says what is wrong, and leave
// the folder as it found it: nothing written, nothing half-written. The
// README's table "What bad input gets" is written from these cases and the
// lines the programs printed; the test fails when the README's table differs
// (so it cannot drift), and with BINPICK_UPDATE_README=1 it writes the table
// into the README instead.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>
#include <zlib.h>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <limits>
#include <thread>

#include <opencv2/imgcodecs.hpp>

#include "binpick/io/depth_io.hpp"
#include "binpick/io/results_io.hpp"
#include "cli/cli_fixture.hpp"
#include "objects/test_meshes.hpp"

namespace shapes = binpick::test_meshes;

namespace {

using Files = std::function<void(const fs::path&)>;

struct Case {
  std::string input;    ///< what is wrong with it, as the table says
  std::string command;  ///< the program's name and arguments, run in the case's folder
  std::string names;    ///< the file or endpoint the message must name
  std::string says;     ///< what the message must say
  Files files;          ///< writes the case's files into its folder
  std::string port = "";  ///< a test peer's port, shown as PORT in the table
};

void put(const fs::path& dir, const std::string& name, const std::string& bytes) {
  std::ofstream(dir / name, std::ios::binary) << bytes;
}

std::string depth_png(int rows = 480, int cols = 640, float metres = 1.3f) {
  const auto bytes = binpick::io::encode_depth_png(binpick::DepthImage(rows, cols, metres));
  return std::string(bytes.begin(), bytes.end());
}

void put_be32(std::string& b, std::size_t at, std::uint32_t v) {
  for (int k = 0; k < 4; ++k) b[at + k] = static_cast<char>((v >> (24 - 8 * k)) & 0xff);
}

// A .npy file: the header dictionary padded to a 64-byte boundary, then `data`.
std::string npy(const std::string& dict, const std::string& data) {
  std::string header = dict;
  while ((10 + header.size() + 1) % 64 != 0) header += ' ';
  header += '\n';
  std::string out = "\x93NUMPY";
  out += '\x01';
  out += '\x00';
  out += static_cast<char>(header.size() & 0xff);
  out += static_cast<char>(header.size() >> 8);
  return out + header + data;
}

void camera(const fs::path& d) { put(d, "camera.yaml", binpick::io::camera_yaml(binpick::synth::overhead_camera(1.3))); }

std::string cell_file() { return slurp(std::string(BINPICK_SOURCE_DIR) + "/scenes/cells/example_ur5_cell.yaml"); }
std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const std::size_t at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

// A TCP listener on 127.0.0.1 that a case's client connects to: it accepts
// nothing (the kernel completes the handshake, then silence) or, with
// `greeting`, accepts one connection and sends it.
class Peer {
 public:
  explicit Peer(std::string greeting = "") {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    a.sin_port = 0;
    EXPECT_EQ(::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a), 0);
    EXPECT_EQ(::listen(fd_, 4), 0);
    socklen_t len = sizeof a;
    ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
    port_ = ntohs(a.sin_port);
    if (!greeting.empty())
      thread_ = std::thread([this, greeting] {
        const int c = ::accept(fd_, nullptr, nullptr);
        if (c < 0) return;
        (void)!::write(c, greeting.data(), greeting.size());
        char buf[256];
        while (::read(c, buf, sizeof buf) > 0) {
        }
        ::close(c);
      });
  }
  ~Peer() {
    ::shutdown(fd_, SHUT_RDWR);
    if (thread_.joinable()) thread_.join();
    ::close(fd_);
  }
  std::string port() const { return std::to_string(port_); }

 private:
  int fd_ = -1;
  int port_ = 0;
  std::thread thread_;
};

// What a folder holds: every entry, and the bytes of files under 1 MiB (the
// size of bigger ones).
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root)) {
    const std::string name = fs::relative(e.path(), root).string();
    if (!e.is_regular_file()) out[name] = "(folder)";
    else if (e.file_size() < (1u << 20)) out[name] = slurp(e.path());
    else out[name] = "(" + std::to_string(e.file_size()) + " bytes)";
  }
  return out;
}

std::string table_row(const std::string& input, const std::string& command, const std::string& message) {
  auto cell = [](std::string s) {
    for (std::size_t at = 0; (at = s.find('|', at)) != std::string::npos; at += 2) s.replace(at, 1, "\\|");
    return s;
  };
  return "| " + cell(input) + " | `" + cell(command) + "` | " + cell(message) + " |\n";
}

const char* kBegin = "<!-- bad-inputs:begin (written by tests/cli/bad_inputs_test.cpp) -->\n";
const char* kEnd = "<!-- bad-inputs:end -->\n";

}  // namespace

class BadInputs : public Cli {
 protected:
  // Runs the case and returns its row of the table (the source folder left
  // out of the message, a peer's port shown as PORT).
  std::string check(const Case& c) {
    const fs::path folder = dir_ / "case";
    fs::remove_all(folder);
    fs::create_directories(folder);
    if (c.files) c.files(folder);
    const auto before = snapshot(folder);
    std::string command = c.command;
    const std::string program = command.substr(0, command.find(' '));
    const std::string exe = program == "binpick-driver" ? BINPICK_DRIVER_EXE : BINPICK_EXE;
    const std::string shell = "cd " + folder.string() + " && " + exe + command.substr(program.size()) + " > " +
                              (dir_ / "stdout").string() + " 2> " + (dir_ / "stderr").string();
    const int status = std::system(shell.c_str());
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    std::string err = slurp(dir_ / "stderr");
    SCOPED_TRACE(c.command + "\n" + err);
    EXPECT_EQ(code, 2);
    EXPECT_TRUE(!err.empty() && err.find('\n') == err.size() - 1) << "not one line";
    EXPECT_NE(err.find(c.names), std::string::npos) << "does not name " << c.names;
    EXPECT_NE(err.find(c.says), std::string::npos) << "does not say " << c.says;
    EXPECT_EQ(snapshot(folder), before) << "the folder changed";
    if (!err.empty() && err.back() == '\n') err.pop_back();
    for (const std::string source = std::string(BINPICK_SOURCE_DIR) + "/";;) {
      const std::size_t at = err.find(source);
      if (at == std::string::npos) break;
      err.erase(at, source.size());
    }
    std::string shown = c.command;
    if (!c.port.empty())
      for (std::string* text : {&err, &shown})
        for (std::size_t at = 0; (at = text->find(c.port, at)) != std::string::npos;) text->replace(at, c.port.size(), "PORT");
    return table_row(c.input, shown, err);
  }
};

TEST_F(BadInputs, EachGetsOneLineNamingTheFileAndNothingIsWritten) {
  const std::string plan = "binpick plan --intrinsics camera.yaml --out out --depth ";
  const std::string import = "binpick objects import --out user ";
  const std::string trial = "binpick trial --out out --experiment ";
  const auto experiment = [](const std::string& extra) {
    return [extra](const fs::path& d) { put(d, "e.yaml", experiment_yaml("e", extra)); };
  };
  const auto frame = [](const std::string& name, const std::string& bytes) {  // beside camera.yaml
    return [name, bytes](const fs::path& d) {
      camera(d);
      put(d, name, bytes);
    };
  };
  const auto mesh = [](const std::string& name, const std::string& bytes) {
    return [name, bytes](const fs::path& d) { put(d, name, bytes); };
  };
  const std::string status = "binpick-driver status --no-gripper --timeout-ms 200 --robot ";
  const Peer silent;
  const Peer web("HTTP/1.1 400 Bad Request\r\n\r\n");
  shapes::Mesh nan = shapes::box({0.05, 0.05, 0.05});
  nan.vertices[2].y() = std::numeric_limits<double>::infinity();

  std::vector<Case> cases = {
      // Depth frames (binpick plan).
      {"depth: no such file", plan + "nope.png", "nope.png", "not exist", camera},
      {"depth: a colour photo", plan + "photo.png", "photo.png", "depth",
       [](const fs::path& d) {
         camera(d);
         cv::imwrite((d / "photo.png").string(), cv::Mat3b(480, 640, cv::Vec3b(10, 20, 30)));
       }},
      {"depth: not an image", plan + "garbage.png", "garbage.png", "",
       frame("garbage.png", std::string("this is not a PNG"))},
      {"depth: a PNG cut short", plan + "cut.png", "cut.png", "",
       [](const fs::path& d) {
         camera(d);
         const std::string png = depth_png();
         put(d, "cut.png", png.substr(0, png.size() / 2));
       }},
      {"depth: a PNG header claiming 60000 x 60000 px", plan + "huge.png", "huge.png", "60000 x 60000 px",
       [](const fs::path& d) {
         camera(d);
         std::string png = depth_png(3, 4);
         put_be32(png, 16, 60000);
         put_be32(png, 20, 60000);
         put_be32(png, 29,
                  static_cast<std::uint32_t>(::crc32(0, reinterpret_cast<const Bytef*>(png.data() + 12), 17)));
         put(d, "huge.png", png);
       }},
      {"depth: a .npy header claiming 100000 x 100000 px", plan + "huge.npy", "huge.npy", "100000 x 100000 px",
       frame("huge.npy", npy("{'descr': '<f4', 'fortran_order': False, 'shape': (100000, 100000), }",
                   std::string(8, '\0')))},
      {"depth: a file larger than any depth image", plan + "scan.tiff", "scan.tiff", "larger than any depth image",
       [](const fs::path& d) {
         camera(d);
         put(d, "scan.tiff", std::string("II*\0", 4));
         fs::resize_file(d / "scan.tiff", binpick::io::kMaxDepthFileBytes + 1);  // sparse: takes no disk
       }},
      {"depth: another size than the intrinsics", plan + "small.png", "small.png", "320 x 240",
       frame("small.png", depth_png(240, 320))},
      {"depth: every pixel invalid (0)", plan + "zeros.png", "zeros.png", "invalid",
       frame("zeros.png", depth_png(480, 640, 0.0f))},
      {"depth: a negative depth (float TIFF)", plan + "negative.tiff", "negative.tiff", "negative",
       [](const fs::path& d) {
         camera(d);
         cv::Mat1f negative(480, 640, 1.3f);
         negative(5, 5) = -0.5f;
         cv::imwrite((d / "negative.tiff").string(), negative);
       }},
      {"depth: .npy of a dtype it does not read", plan + "i8.npy", "i8.npy", "<i8",
       frame("i8.npy", npy("{'descr': '<i8', 'fortran_order': False, 'shape': (2, 2), }",
                   std::string(32, '\0')))},
      {"depth: .npy of three channels", plan + "rgb.npy", "rgb.npy", "shape",
       frame("rgb.npy", npy("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 2, 3), }",
                   std::string(48, '\0')))},
      {"depth: .npy shorter than its shape", plan + "short.npy", "short.npy", "",
       frame("short.npy", npy("{'descr': '<f4', 'fortran_order': False, 'shape': (480, 640), }",
                   std::string(100, '\0')))},
      {"depth: a format it does not read", plan + "depth.jpg", "depth.jpg", "",
       frame("depth.jpg", std::string("\xff\xd8\xff"))},
      // Intrinsics and the planner's configuration.
      {"camera: no such file", "binpick plan --depth depth.png --intrinsics nope.yaml --out out", "nope.yaml",
       "not exist", [](const fs::path& d) { put(d, "depth.png", depth_png()); }},
      {"camera: malformed YAML", "binpick plan --depth depth.png --intrinsics broken.yaml --out out", "broken.yaml",
       "",
       [](const fs::path& d) {
         put(d, "depth.png", depth_png());
         put(d, "broken.yaml", std::string("image_width: [640\nimage_height: 480\n"));
       }},
      {"camera: a NaN in the camera matrix", "binpick plan --depth depth.png --intrinsics nan.yaml --out out",
       "nan.yaml", "",
       [](const fs::path& d) {
         put(d, "depth.png", depth_png());
         put(d, "nan.yaml",
             std::string("image_width: 640\nimage_height: 480\ncamera_matrix: {rows: 3, cols: 3, "
                         "data: [.nan, 0, 319.5, 0, 525, 239.5, 0, 0, 1]}\n"));
       }},
      {"camera: JSON intrinsics with skew", "binpick plan --depth depth.png --intrinsics skew.intr --out out",
       "skew.intr", "must be 0",
       [](const fs::path& d) {
         put(d, "depth.png", depth_png());
         put(d, "skew.intr",
             std::string(R"({"_fx": 525, "_fy": 525, "_cx": 319.5, "_cy": 239.5, "_width": 640, "_height": 480, )"
                         R"("_skew": 0.5})"));
       }},
      {"camera: a 3 x 3 matrix with 8 numbers", "binpick plan --depth depth.png --intrinsics K.txt --out out",
       "K.txt", "9 numbers",
       [](const fs::path& d) {
         put(d, "depth.png", depth_png());
         put(d, "K.txt", std::string("525 0 319.5\n0 525 239.5\n0 0\n"));
       }},
      {"mask: another size than the depth", "binpick plan --depth depth.png --intrinsics camera.yaml --mask m.png --out out",
       "m.png", "320 x 240",
       [](const fs::path& d) {
         camera(d);
         put(d, "depth.png", depth_png());
         const auto m = binpick::io::encode_png(cv::Mat1b(240, 320, uchar{1}));
         put(d, "m.png", std::string(m.begin(), m.end()));
       }},
      {"mask: a colour image", "binpick plan --depth depth.png --intrinsics camera.yaml --mask m.png --out out",
       "m.png", "one channel",
       [](const fs::path& d) {
         camera(d);
         put(d, "depth.png", depth_png());
         const auto m = binpick::io::encode_png(cv::Mat3b(480, 640, cv::Vec3b(0, 0, 255)));
         put(d, "m.png", std::string(m.begin(), m.end()));
       }},
      {"config: no such file", "binpick plan --config nope.yaml --out out", "nope.yaml", "not exist", nullptr},
      {"config: a value out of range", "binpick plan --config margin.yaml --out out", "margin.yaml",
       "filter.depth_margin_m",
       [](const fs::path& d) { put(d, "margin.yaml", std::string("filter:\n  depth_margin_m: -1\n")); }},
      {"config: a misspelt key", "binpick plan --config typo.yaml --out out", "typo.yaml", "kmeans.clustres",
       [](const fs::path& d) { put(d, "typo.yaml", std::string("kmeans:\n  clustres: 8\n")); }},
      {"config: a world box with min above max", "binpick plan --config box.yaml --out out", "box.yaml",
       "roi.box: min z (0.5) must be below max z (0.2)",
       [](const fs::path& d) { put(d, "box.yaml", std::string("roi:\n  box: {min: [0, 0, 0.5], max: [1, 1, 0.2]}\n")); }},
      {"config: tote corners that are not a rectangle", "binpick plan --config tote.yaml --out out", "tote.yaml",
       "not a rectangle",
       [](const fs::path& d) {
         put(d, "tote.yaml", std::string("roi:\n  tote: {corners: [[0, 0, 0], [1, 0, 0], [0, 1, 0], [1, 1, 0]]}\n"));
       }},
      {"config: a world box, the camera without X_world_camera",
       "binpick plan --depth depth.png --intrinsics K.txt --config box.yaml --out out", "K.txt", "X_world_camera",
       [](const fs::path& d) {
         put(d, "depth.png", depth_png());
         put(d, "K.txt", std::string("525 0 319.5\n0 525 239.5\n0 0 1\n"));
         put(d, "box.yaml", std::string("roi:\n  box: {min: [-1, -1, -0.1], max: [1, 1, 0.3]}\n"));
       }},
      {"config: a world box that no pixel's point lies in",
       "binpick plan --depth depth.png --intrinsics camera.yaml --config box.yaml --out out", "box.yaml", "no pixel",
       [](const fs::path& d) {
         camera(d);
         put(d, "depth.png", depth_png());
         put(d, "box.yaml", std::string("roi:\n  box: {min: [-1, -1, 0.5], max: [1, 1, 1]}\n"));
       }},
      // Meshes (binpick objects import).
      {"mesh: no such file", import + "missing.obj", "missing.obj", "no such file", nullptr},
      {"mesh: NaN or infinite vertices", import + "nan.stl", "nan.stl", "NaN or infinite",
       mesh("nan.stl", shapes::stl_binary(nan))},
      {"mesh: vertices and no faces", import + "empty.obj", "empty.obj", "empty mesh",
       mesh("empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")},
      {"mesh: only zero-area triangles", import + "flat.obj", "flat.obj", "degenerate",
       mesh("flat.obj", "v 0 0 0\nv 0.01 0 0\nv 0.02 0 0\nf 1 2 3\nf 3 2 1\n")},
      {"mesh: over 1 m across", import + "big.obj", "big.obj", "too large",
       mesh("big.obj", shapes::obj(shapes::box({1.5, 0.2, 0.2})))},
      {"mesh: under 5 mm across", import + "tiny.ply", "tiny.ply", "too small",
       mesh("tiny.ply", shapes::ply_ascii(shapes::box({0.004, 0.004, 0.004})))},
      {"mesh: an STL cut short", import + "corrupt.stl", "corrupt.stl", "cannot read",
       mesh("corrupt.stl", "solid x\n facet normal 0 0 1\n  outer loop\n   vertex 0 0\n")},
      {"mesh: a GLB that is not glTF", import + "junk.glb", "junk.glb", "GLB header claims",
       mesh("junk.glb", std::string("glTF\x02\x00\x00\x00garbage", 15))},
      {"mesh: a PLY header without end_header", import + "open.ply", "open.ply", "end_header",
       mesh("open.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n0\n")},
      {"mesh: a PLY claiming 400 million vertices", import + "huge.ply", "huge.ply", "claims 400000000",
       mesh("huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 400000000\nproperty float x\n"
                        "end_header\n" + std::string(40, '\0'))},
      {"mesh: a file over 256 MiB", import + "scan.stl", "scan.stl", "larger than the 256 MiB",
       [](const fs::path& d) {
         put(d, "scan.stl", std::string("solid scan\n"));
         fs::resize_file(d / "scan.stl", (std::uintmax_t(257) << 20));  // sparse: takes no disk
       }},
      {"mesh: a negative mass", import + "good.obj --mass -0.5", "good.obj", "mass",
       mesh("good.obj", shapes::obj(shapes::box({0.05, 0.04, 0.03})))},
      // Experiments (binpick trial, sweep, reproduce).
      {"experiment: no such file", trial + "missing.yaml", "missing.yaml", "no such experiment file", nullptr},
      {"experiment: a misspelt key", trial + "e.yaml", "e.yaml", "repeets", experiment("repeets: 3\n")},
      {"experiment: a key that is a mapping (found by fuzz_experiment)", trial + "e.yaml", "e.yaml",
       "mapping keys must be strings, got a mapping", experiment("? {limits: 1}\n: 2\n")},
      {"experiment: a paper row without one of its numbers (found by fuzz_experiment)", trial + "e.yaml", "e.yaml",
       "paper.mt: expected an integer, got nothing", experiment("paper: {not: 10, op: 9, alpha: 90, beta: 95}\n")},
      {"experiment: a value out of range", trial + "e.yaml", "e.yaml", "max_consecutive_failures",
       experiment("limits: {max_consecutive_failures: 0}\n")},
      {"experiment: malformed YAML", trial + "e.yaml", "e.yaml", "malformed YAML",
       [](const fs::path& d) { put(d, "e.yaml", std::string("name: broken\nobjects: [3\n")); }},
      {"experiment: an object not in the catalogue", trial + "e.yaml", "e.yaml", "no object 'no_such'",
       [](const fs::path& d) { put(d, "e.yaml", replaced(experiment_yaml("e", ""), "soap_bar", "no_such")); }},
      {"experiment: an unknown environment", trial + "e.yaml", "e.yaml", "environment",
       [](const fs::path& d) { put(d, "e.yaml", replaced(experiment_yaml("e", ""), "table\narr", "shelf\narr")); }},
      {"experiment: a sleep threshold of 0", trial + "e.yaml", "e.yaml", "sleep.motion_m",
       experiment("sleep: {motion_m: 0}\n")},
      {"experiment: a misspelt sleep key", trial + "e.yaml", "e.yaml", "sleep.enable",
       experiment("sleep: {enable: false}\n")},
      {"experiment: a gap between objects too large to place them", trial + "e.yaml", "e.yaml", "min_gap_m",
       experiment("min_gap_m: 0.5\n")},
      {"experiment: a negative wall gap", trial + "e.yaml", "e.yaml", "wall_gap_m", experiment("wall_gap_m: -0.01\n")},
      {"experiment: an unknown separation rule", trial + "e.yaml", "e.yaml", "separation",
       experiment("separation: loose\n")},
      {"experiment: an unknown protocol", trial + "e.yaml", "e.yaml", "limits.protocol",
       experiment("limits: {protocol: vgn}\n")},
      {"experiment: a band of a planner the experiment does not run", trial + "e.yaml", "e.yaml", "band.planners",
       experiment("band: {draws: 3, planners: [oracle]}\n")},
      {"experiment: a band's friction beyond its range", trial + "e.yaml", "e.yaml", "band.friction",
       experiment("band: {draws: 3, planners: [gdi], friction: 1.5}\n")},
      // Scenes (binpick render).
      {"scene: no such model file", "binpick render --out out --scene nope.xml", "nope.xml", "no such model file",
       nullptr},
      {"scene: MuJoCo refuses the model", "binpick render --out out --scene broken.xml", "broken.xml", "MuJoCo:",
       [](const fs::path& d) {
         put(d, "broken.xml", std::string("<mujoco><worldbody><geom type=\"box\" size=\"-1\"/></worldbody></mujoco>"));
       }},
      {"scene: a camera it does not have", "binpick render --out out --scene table --camera kinect_tilted",
       "cell_table.xml", "kinect_tilted", nullptr},
      {"scene: no Kinect camera in it", "binpick render --out out --scene nocamera.xml", "nocamera.xml", "kinect",
       [](const fs::path& d) {
         put(d, "nocamera.xml",
             std::string("<mujoco><worldbody><geom type=\"plane\" size=\"1 1 1\"/></worldbody></mujoco>"));
       }},
      // Cell files (binpick-driver check, run).
      {"cell: no such file", "binpick-driver check nope.yaml", "nope.yaml", "file not found", nullptr},
      {"cell: malformed YAML", "binpick-driver check cell.yaml", "cell.yaml", "",
       [](const fs::path& d) { put(d, "cell.yaml", std::string("controller: [\n")); }},
      {"cell: a misspelt key", "binpick-driver check cell.yaml", "cell.yaml", "rtde_prot",
       [](const fs::path& d) { put(d, "cell.yaml", replaced(cell_file(), "rtde_port:", "rtde_prot:")); }},
      {"cell: a value out of range", "binpick-driver check cell.yaml", "cell.yaml", "speed_m_s",
       [](const fs::path& d) { put(d, "cell.yaml", replaced(cell_file(), "speed_m_s: 0.15", "speed_m_s: 0.5")); }},
      {"urdf: a revolute joint without limits (urdfdom's own log lines are kept out)",
       "binpick-driver check cell.yaml --urdf arm.urdf", "arm.urdf",
       "not a valid URDF: Joint [j] is of type REVOLUTE but it does not specify limits", [](const fs::path& d) {
         put(d, "cell.yaml", cell_file());
         put(d, "arm.urdf", std::string("<robot name=\"arm\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" "
                                        "type=\"revolute\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>"));
       }},
      {"urdf: text that is not UTF-8", "binpick-driver check cell.yaml --urdf latin1.urdf", "latin1.urdf",
       "not UTF-8 text: byte 0xE9 at offset 16", [](const fs::path& d) {
         put(d, "cell.yaml", cell_file());
         put(d, "latin1.urdf", std::string("<robot name=\"caf\xE9\"/>"));
       }},
      // Sweeps and reports.
      {"sweep: a grid value of the wrong type", "binpick sweep --out out --experiment table1_1_clutter_red_11 --grid k.max=many",
       "k.max", "", nullptr},
      {"report: a folder with no runs", "binpick report --out out empty", "empty", "",
       [](const fs::path& d) { fs::create_directories(d / "empty"); }},
      {"report: folders of two configurations (without --mixed)", "binpick report --out out a b", "b/sweep.json",
       "binpick report --mixed merges them anyway", [](const fs::path& d) {
         put(d, "e.yaml", experiment_yaml("e", ""));
         for (const auto& [folder, repeats] : std::vector<std::pair<std::string, std::string>>{{"a", "1"}, {"b", "2"}}) {
           const std::string make = "cd " + d.string() + " && " + BINPICK_EXE + " sweep --experiment e.yaml --repeats " +
                                    repeats + " --slurm --out " + folder + " > /dev/null 2>&1";
           ASSERT_EQ(std::system(make.c_str()), 0) << make;
         }
       }},
      // Endpoints (binpick-driver status): peers that are not there, say
      // nothing, or are something else.
      {"endpoint: nobody listening", status + "127.0.0.1 --dashboard-port 1", "127.0.0.1:1", "cannot connect",
       nullptr},
      {"endpoint: a peer that accepts and says nothing", status + "127.0.0.1 --dashboard-port " + silent.port(),
       "127.0.0.1:" + silent.port(), "200 ms", nullptr, silent.port()},
      {"endpoint: a peer that is not a dashboard server", status + "127.0.0.1 --dashboard-port " + web.port(),
       "127.0.0.1:" + web.port(), "not a UR dashboard server", nullptr, web.port()},
  };
  std::string table = kBegin;
  table += "| bad input | command (in the files' folder) | what it prints (exit 2, nothing written) |\n|---|---|---|\n";
  for (const Case& c : cases) table += check(c);
  table += kEnd;

  // The README's table is this one.
  const std::string readme_path = std::string(BINPICK_SOURCE_DIR) + "/README.md";
  std::string readme = slurp(readme_path);
  const std::size_t begin = readme.find(kBegin);
  const std::size_t end = readme.find(kEnd);
  ASSERT_NE(begin, std::string::npos) << "README.md has no bad-input table marker";
  ASSERT_NE(end, std::string::npos) << "README.md has no bad-input table end marker";
  const std::string current = readme.substr(begin, end + std::string(kEnd).size() - begin);
  if (const char* update = std::getenv("BINPICK_UPDATE_README"); update && std::string(update) == "1") {
    readme.replace(begin, current.size(), table);
    std::ofstream(readme_path, std::ios::binary) << readme;
  } else {
    EXPECT_EQ(current, table) << "README.md's bad-input table is not what the programs print: "
                                 "BINPICK_UPDATE_README=1 ctest -R BadInputs writes it";
  }
}
