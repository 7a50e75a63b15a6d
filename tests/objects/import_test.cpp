// Importing meshes: files the tests write themselves (OBJ, STL, PLY, glTF)
// go through objects::import_mesh and write_user_object, and come out with
// the expected parts, mass, frame and files, and settle in the simulation.
#include "binpick/objects/import.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <unistd.h>

#include "binpick/sim/settle.hpp"
#include "objects/test_meshes.hpp"

namespace bo = binpick::objects;
namespace shapes = binpick::test_meshes;
namespace fs = std::filesystem;

namespace {

class Import : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::temp_directory_path() / ("binpick_import_" + std::string(info->name()) + "_" + std::to_string(::getpid()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& bytes) const {
    const std::string p = (dir_ / name).string();
    std::ofstream(p, std::ios::binary) << bytes;
    return p;
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }

  // Imports, writes into <dir>/objects, reads the catalogue back and drops
  // the object onto the table.
  bo::ImportResult import_and_settle(const std::string& file, const bo::ImportOptions& options) {
    const auto t0 = std::chrono::steady_clock::now();
    bo::ImportResult r = bo::import_mesh(file, options);
    std::printf("%s: %zu parts, %zu visual triangles, imported in %.1f ms\n", fs::path(file).filename().c_str(),
                r.parts.size(), r.visual.triangles.size(),
                1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    for (const auto& w : r.warnings) std::printf("  warning: %s\n", w.c_str());
    bo::write_user_object(path("objects"), r);
    const bo::Catalog cat = bo::read_catalog(path("objects/catalog.yaml"));
    EXPECT_NE(cat.find(r.entry.name), nullptr);
    const binpick::sim::SettleReport s = binpick::sim::drop_and_settle(cat, r.entry.name, 0.03, 2.0);
    EXPECT_TRUE(s.ok()) << r.entry.name << ": compiled " << s.compiled << " (" << s.error << ") finite " << s.finite
                        << " stayed " << s.stayed << " settled " << s.settled << " speed " << s.speed_m_s;
    return r;
  }

  fs::path dir_;
};

std::string slurp(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

TEST(Sha256, KnownDigests) {
  EXPECT_EQ(bo::sha256_hex(""), "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855");
  EXPECT_EQ(bo::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
  EXPECT_EQ(bo::sha256_hex(std::string(1000, 'a')),
            "41edece42d63e8d9bf515a9ba6932e1c20cbc9f5a5d134645adb5db1b9737ea3");
}

TEST_F(Import, ObjBoxIsOneConvexPartWithDensityTimesVolume) {
  const std::string file = write("box.obj", shapes::obj(shapes::box({0.06, 0.04, 0.03}, {0.2, 0.1, 0.5})));
  bo::ImportOptions o;
  o.density_kg_m3 = 800;
  const bo::ImportResult r = import_and_settle(file, o);
  EXPECT_EQ(r.parts.size(), 1u);
  EXPECT_TRUE(r.warnings.empty());
  EXPECT_EQ(r.entry.name, "box");
  EXPECT_EQ(r.entry.category, "user");
  EXPECT_NEAR(r.entry.mass_kg, 800 * 0.06 * 0.04 * 0.03, 0.05 * 800 * 0.06 * 0.04 * 0.03);
  EXPECT_NEAR(r.entry.dimensions_m.x(), 0.06, 1e-6);  // assimp reads floats
  EXPECT_NEAR(r.entry.dimensions_m.z(), 0.03, 1e-6);
  // Recentred: the centre of mass at the origin.
  EXPECT_LT(bo::mass_properties(r.visual).centroid.norm(), 1e-9);
  // Box inertia: m (y^2 + z^2) / 12 about x.
  const double m = r.entry.mass_kg;
  EXPECT_NEAR(r.entry.inertia_kg_m2[0], m * (0.04 * 0.04 + 0.03 * 0.03) / 12, 1e-9);
  EXPECT_EQ(r.entry.source_sha256, bo::sha256_hex(slurp(file)));
}

TEST_F(Import, StlCupIsSeveralPartsWithTheGivenMass) {
  const shapes::Mesh cup = shapes::cup(0.04, 0.005, 0.09, 0.006);
  const std::string file = write("mug.stl", shapes::stl_ascii(cup));
  bo::ImportOptions o;
  o.mass_kg = 0.3;
  const bo::ImportResult r = import_and_settle(file, o);
  EXPECT_GE(r.parts.size(), 3u);
  EXPECT_LE(r.parts.size(), 16u);
  EXPECT_TRUE(r.watertight);
  EXPECT_DOUBLE_EQ(r.entry.mass_kg, 0.3);
  EXPECT_NEAR(r.entry.volume_m3, shapes::cup_volume(0.04, 0.005, 0.09, 0.006), 0.01 * r.entry.volume_m3);
  for (const auto& p : r.parts) EXPECT_LE(p.vertices.size(), 64u);
  // The cavity stays open: the parts' hulls do not fill it.
  EXPECT_LT(r.parts_volume_m3, 1.5 * r.mesh_volume_m3);
}

TEST_F(Import, PlyLShapeIsAtLeastTwoParts) {
  const std::string file = write("ell.ply", shapes::ply_ascii(shapes::l_shape(0.12, 0.08, 0.03, 0.04)));
  const bo::ImportResult r = import_and_settle(file, bo::ImportOptions());
  EXPECT_GE(r.parts.size(), 2u);
  const double volume = (0.12 * 0.03 + 0.05 * 0.03) * 0.04;
  EXPECT_NEAR(r.entry.mass_kg, 500 * volume, 0.05 * 500 * volume);
}

TEST_F(Import, GltfNodeTransformAndYUp) {
  // A 2 x 1 x 3 cm box stored y-up, scaled by 2 in its node: 4 x 2 x 6 cm, z up.
  const shapes::Mesh box = shapes::z_to_y_up(shapes::box({0.02, 0.01, 0.03}));
  const std::string file = write("brick.gltf", shapes::gltf(box, {1.0, 2.0, 3.0}, 2.0));
  const bo::ImportResult r = import_and_settle(file, bo::ImportOptions());
  EXPECT_EQ(r.parts.size(), 1u);
  EXPECT_NEAR(r.entry.dimensions_m.x(), 0.04, 1e-6);
  EXPECT_NEAR(r.entry.dimensions_m.y(), 0.02, 1e-6);
  EXPECT_NEAR(r.entry.dimensions_m.z(), 0.06, 1e-6);
  EXPECT_NEAR(r.entry.mass_kg, 500 * 0.04 * 0.02 * 0.06, 0.05 * 500 * 0.04 * 0.02 * 0.06);
}

}  // namespace
