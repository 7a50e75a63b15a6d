// The fixture of the binpick executable's end-to-end tests: runs it as a
// user does (through the shell, stdout and stderr captured) in a folder of
// its own per test.
#pragma once

#include <unistd.h>
#include <sys/wait.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "binpick/io/camera_io.hpp"
#include "binpick/sim/synthetic_scene.hpp"

namespace fs = std::filesystem;

struct Outcome {
  int code = -1;
  std::string out;
  std::string err;
};

inline std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

class Cli : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("binpick_cli_" + std::to_string(::getpid()) + "_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  Outcome run(const std::string& args) const {
    const std::string cmd = std::string(BINPICK_EXE) + " " + args + " > " + (dir_ / "stdout").string() +
                            " 2> " + (dir_ / "stderr").string();
    const int status = std::system(cmd.c_str());
    Outcome r;
    r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(dir_ / "stdout");
    r.err = slurp(dir_ / "stderr");
    return r;
  }

  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  void write(const std::string& name, const std::string& text) const { std::ofstream(dir_ / name) << text; }
  void write(const std::string& name, const std::vector<std::uint8_t>& bytes) const {
    std::ofstream f(dir_ / name, std::ios::binary);
    f.write(reinterpret_cast<const char*>(bytes.data()), std::streamsize(bytes.size()));
  }
  void write_camera(const std::string& name) const {
    write(name, binpick::io::camera_yaml(binpick::synth::overhead_camera(1.3)));
  }

  // Expect exit 2, one error line naming `file` and saying `problem`, and
  // no output folder.
  void expect_bad_input(const std::string& args, const std::string& file, const std::string& problem) {
    const Outcome r = run(args + " --out " + path("out"));
    EXPECT_EQ(r.code, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find(file), std::string::npos) << r.err;
    EXPECT_NE(r.err.find(problem), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(path("out"))) << "output left behind for " << args;
  }

  fs::path dir_;
};

inline std::map<std::string, std::string> folder_bytes(const fs::path& root) {
  std::map<std::string, std::string> out;
  if (!fs::exists(root)) return out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = slurp(e.path());
  return out;
}

// A small experiment file: `extra` replaces or adds lines.
inline std::string experiment_yaml(const std::string& name, const std::string& extra) {
  return "name: " + name +
         "\ntable: II\nlabel: Seperated(Wood)\nenvironment: table\narrangement: separated\nobjects: 2\n"
         "planners: [gdi]\nrepeats: 1\nseed: 4\nk: {per_object: true}\n"
         "pool: {names: [soap_bar, baseball, dry_erase_eraser]}\n"
         "plan:\n  gripper: {max_finger_depth_m: 0.04}\n" +
         extra;
}
