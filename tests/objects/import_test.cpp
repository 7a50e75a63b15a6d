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
#include <map>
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
  EXPECT_LT(r.parts_union_volume_m3, 1.5 * r.mesh_volume_m3);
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

namespace {

// A UV sphere: `rings` x `segments` quads.
shapes::Mesh sphere(double radius, int rings, int segments) {
  shapes::Mesh m;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const double th = M_PI * i / rings, ph = 2 * M_PI * j / segments;
      m.vertices.emplace_back(radius * std::sin(th) * std::cos(ph), radius * std::sin(th) * std::sin(ph),
                              radius * std::cos(th));
    }
  auto id = [&](int i, int j) { return i * segments + (j % segments); };
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      m.triangles.emplace_back(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      m.triangles.emplace_back(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return bo::cleaned(m, 1e-12);
}

std::map<std::string, std::string> folder_bytes(const fs::path& root) {
  std::map<std::string, std::string> out;
  for (const auto& e : fs::recursive_directory_iterator(root))
    if (e.is_regular_file()) out[fs::relative(e.path(), root).string()] = slurp(e.path());
  return out;
}

}  // namespace

TEST_F(Import, AMeshAboveTheBudgetIsSimplifiedAndKeepsItsMass) {
  const shapes::Mesh ball = sphere(0.05, 120, 180);  // ~43,000 triangles
  ASSERT_GT(ball.triangles.size(), 40000u);
  const std::string file = write("ball.stl", shapes::stl_binary(ball));
  // A coarser decomposition input than the default 1,000 triangles keeps the
  // test fast (with the default it takes about 2.2 s); the visual budget is
  // the default.
  bo::ImportOptions o;
  o.max_hacd_triangles = 400;
  const auto t0 = std::chrono::steady_clock::now();
  const bo::ImportResult r = bo::import_mesh(file, o);
  std::printf("ball.stl (%zu triangles): imported in %.0f ms\n", ball.triangles.size(),
              1e3 * std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  EXPECT_LE(r.visual.triangles.size(), 20000u);
  EXPECT_GT(r.visual.triangles.size(), 10000u);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("simplified"), std::string::npos) << r.warnings[0];
  const double volume = 4.0 / 3.0 * M_PI * 0.05 * 0.05 * 0.05;
  EXPECT_NEAR(r.entry.mass_kg, 500 * volume, 0.01 * 500 * volume);  // from the full mesh
  EXPECT_NEAR(r.entry.dimensions_m.maxCoeff(), 0.1, 0.002);
  EXPECT_LE(r.parts.size(), 16u);
}

TEST_F(Import, DecimationStopsAtTheBudget) {
  const shapes::Mesh ball = sphere(0.05, 60, 90);
  const bo::Mesh small = bo::decimated(ball, 1000);
  EXPECT_LE(small.triangles.size(), 1000u);
  EXPECT_GT(small.triangles.size(), 300u);
  EXPECT_EQ(bo::decimated(ball, 1000000).triangles.size(), ball.triangles.size());
  EXPECT_NEAR(bo::mass_properties(small).volume_m3, bo::mass_properties(ball).volume_m3,
              0.1 * bo::mass_properties(ball).volume_m3);
}

TEST_F(Import, AnOpenMeshIsAWarningAndItsHullGivesTheVolume) {
  shapes::Mesh open = shapes::box({0.05, 0.05, 0.05});
  open.triangles.erase(open.triangles.begin() + 2, open.triangles.begin() + 4);  // the top face
  const bo::ImportResult r = bo::import_mesh(write("open.obj", shapes::obj(open)), bo::ImportOptions());
  EXPECT_FALSE(r.watertight);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("not watertight"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.entry.note.find("not watertight"), std::string::npos);
  EXPECT_NEAR(r.entry.volume_m3, 0.05 * 0.05 * 0.05, 1e-9);
}

TEST_F(Import, APartCapThatFillsTheCupIsAWarning) {
  const std::string file = write("cup.obj", shapes::obj(shapes::cup(0.04, 0.005, 0.09, 0.006)));
  bo::ImportOptions o;
  o.max_parts = 1;
  const bo::ImportResult r = bo::import_mesh(file, o);
  ASSERT_EQ(r.parts.size(), 1u);
  EXPECT_GT(r.parts_union_volume_m3, 1.5 * r.mesh_volume_m3);
  ASSERT_EQ(r.warnings.size(), 1u);
  EXPECT_NE(r.warnings[0].find("fill cavities"), std::string::npos) << r.warnings[0];
  EXPECT_NE(r.warnings[0].find("1 parts"), std::string::npos) << r.warnings[0];
}

TEST_F(Import, UnitsAndUpAxis) {
  // Millimetres.
  bo::ImportOptions mm;
  mm.scale = 0.001;
  const bo::ImportResult a = bo::import_mesh(write("mm.obj", shapes::obj(shapes::box({60, 40, 30}))), mm);
  EXPECT_NEAR(a.entry.dimensions_m.x(), 0.06, 1e-6);
  EXPECT_NEAR(a.entry.dimensions_m.y(), 0.04, 1e-6);
  EXPECT_NEAR(a.entry.dimensions_m.z(), 0.03, 1e-6);
  // A y-up OBJ: 1 cm tall along y ends 1 cm tall along z.
  const std::string yup = write("yup.obj", shapes::obj(shapes::box({0.05, 0.01, 0.03})));
  bo::ImportOptions y;
  y.up = bo::UpAxis::kY;
  const bo::ImportResult b = bo::import_mesh(yup, y);
  EXPECT_NEAR(b.entry.dimensions_m.z(), 0.01, 1e-6);
  EXPECT_NEAR(b.entry.dimensions_m.y(), 0.03, 1e-6);
  EXPECT_NEAR(bo::import_mesh(yup, bo::ImportOptions()).entry.dimensions_m.z(), 0.03, 1e-6);
}

TEST_F(Import, ReimportGivesTheSameBytesAndReplacesTheEntry) {
  const std::string cup = write("cup.stl", shapes::stl_binary(shapes::cup(0.04, 0.005, 0.09, 0.006)));
  const std::string box = write("box.obj", shapes::obj(shapes::box({0.05, 0.04, 0.03})));
  bo::write_user_object(path("u"), bo::import_mesh(cup, bo::ImportOptions()));
  bo::write_user_object(path("u"), bo::import_mesh(box, bo::ImportOptions()));
  const auto first = folder_bytes(path("u"));
  bo::write_user_object(path("u"), bo::import_mesh(cup, bo::ImportOptions()));
  EXPECT_EQ(folder_bytes(path("u")), first);
  bo::write_user_object(path("v"), bo::import_mesh(cup, bo::ImportOptions()));
  bo::write_user_object(path("v"), bo::import_mesh(box, bo::ImportOptions()));
  EXPECT_EQ(folder_bytes(path("v")), first);
  const bo::Catalog cat = bo::read_catalog(path("u/catalog.yaml"));
  ASSERT_EQ(cat.objects.size(), 2u);
  EXPECT_EQ(cat.objects[0].name, "box");
  EXPECT_EQ(cat.objects[1].name, "cup");
  // A new mass replaces the entry; fewer parts leave no stale part files.
  bo::ImportOptions one;
  one.max_parts = 1;
  one.mass_kg = 0.2;
  bo::write_user_object(path("u"), bo::import_mesh(cup, one));
  const bo::Catalog again = bo::read_catalog(path("u/catalog.yaml"));
  ASSERT_EQ(again.objects.size(), 2u);
  EXPECT_DOUBLE_EQ(again.find("cup")->mass_kg, 0.2);
  EXPECT_FALSE(fs::exists(path("u/cup/collision_01.obj")));
  for (const auto& e : fs::directory_iterator(path("u")))
    EXPECT_EQ(e.path().filename().string().find("binpick"), std::string::npos) << e.path();
}

TEST_F(Import, BadMeshesAreErrorsNamingTheFile) {
  auto error_of = [&](const std::string& name, const std::string& bytes, const bo::ImportOptions& o = {}) {
    const std::string file = write(name, bytes);
    try {
      bo::import_mesh(file, o);
    } catch (const bo::ImportError& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find(file), std::string::npos) << what;
      return what;
    }
    return std::string("no error");
  };
  EXPECT_NE(error_of("empty.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n").find("empty mesh"), std::string::npos);
  // Found by fuzz_mesh_import (tests/fuzz/regressions/mesh_import/): a PLY
  // with a misspelt property reached an ai_assert in assimp's triangulation,
  // which aborted the process; it is an error like any other bad mesh now.
  EXPECT_NE(error_of("misspelt.ply",
                     "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nprotert y float z\n"
                     "element face 4\nproperty list uchar int vertex_indices\nend_header\n"
                     "0 0 0\n0.03 0 0\n0 0.03 0\n0 0 0.03\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n"),
            "no error");
  // PLY headers are checked before assimp sees them (ply_header.hpp): assimp
  // looped forever on one without end_header and allocated 4.8 GB for one
  // claiming 400 million vertices (both found by fuzz_mesh_import).
  EXPECT_NE(error_of("no_end.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n0\n")
                .find("PLY header line 5: data before end_header"),
            std::string::npos);
  EXPECT_NE(error_of("huge.ply", "ply\nformat ascii 1.0\nelement vertex 400000000\nproperty float x\nend_header\n0\n")
                .find("claims 400000000 entries"),
            std::string::npos);
  // Whatever the extension: assimp reads a file starting with "ply" as PLY.
  EXPECT_NE(error_of("no_end.gltf", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n0\n")
                .find("PLY header line 5: data before end_header"),
            std::string::npos);
  // Binary glTF headers too (glb_header.hpp), whatever the extension: a JSON
  // chunk claiming 1.8 GB in a short file (assimp allocated it).
  const std::string huge_chunk = std::string("glTF\x02\0\0\0\x16\0\0\0\0\x3c\x61\x6d", 16) + "JSON{}";
  EXPECT_NE(error_of("huge_chunk.glb", huge_chunk).find("claims 1835088896 bytes, but only 2 follow it"),
            std::string::npos);
  EXPECT_NE(error_of("huge_chunk.obj", huge_chunk).find("GLB chunk 0"), std::string::npos);
  // Polygons are triangulated by binpick (a fan), no longer by assimp.
  const bo::ImportResult quads = bo::import_mesh(write("quads.obj", "v 0 0 0\nv 0.04 0 0\nv 0.04 0.04 0\nv 0 0.04 0\n"
                                                     "v 0 0 0.04\nv 0.04 0 0.04\nv 0.04 0.04 0.04\nv 0 0.04 0.04\n"
                                                     "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 2 3 7 6\nf 3 4 8 7\nf 4 1 5 8\n"),
                                  {});
  EXPECT_TRUE(quads.watertight);
  EXPECT_NEAR(quads.mesh_volume_m3, 0.04 * 0.04 * 0.04, 1e-9);  // assimp keeps floats
  EXPECT_NE(error_of("flat.obj", "v 0 0 0\nv 0.01 0 0\nv 0.02 0 0\nf 1 2 3\n").find("degenerate"), std::string::npos);
  shapes::Mesh nan = shapes::box({0.05, 0.05, 0.05});
  nan.vertices[3].x() = std::nan("");
  EXPECT_NE(error_of("nan.stl", shapes::stl_binary(nan)).find("NaN or infinite"), std::string::npos);
  EXPECT_NE(error_of("big.obj", shapes::obj(shapes::box({1.2, 0.1, 0.1}))).find("too large"), std::string::npos);
  EXPECT_NE(error_of("tiny.obj", shapes::obj(shapes::box({0.004, 0.003, 0.002}))).find("too small"),
            std::string::npos);
  EXPECT_NE(error_of("junk.stl", "not a mesh at all\x01\x02").find("cannot read"), std::string::npos);
  EXPECT_NE(error_of("sheet.obj", "v 0 0 0\nv 0.05 0 0\nv 0.05 0.05 0\nv 0 0.05 0\nf 1 2 3 4\n").find("flat mesh"),
            std::string::npos);
  bo::ImportOptions negative;
  negative.mass_kg = -1.0;
  EXPECT_NE(error_of("box.obj", shapes::obj(shapes::box({0.05, 0.05, 0.05})), negative).find("mass"),
            std::string::npos);
}

TEST_F(Import, TheBuiltInSetIsReadOnly) {
  const bo::ImportResult r = bo::import_mesh(write("box.obj", shapes::obj(shapes::box({0.05, 0.04, 0.03}))), {});
  // A folder whose catalogue holds built-in categories is refused.
  fs::create_directories(path("builtin"));
  std::ofstream(path("builtin/catalog.yaml"))
      << "objects:\n  - name: mug\n    category: household\n    dimensions_m: [0.1, 0.1, 0.1]\n    mass_kg: 0.3\n"
         "    volume_m3: 0.0002\n    inertia_kg_m2: [1e-4, 1e-4, 1e-4, 0, 0, 0]\n"
         "    files: {visual: mug/visual.obj, collision: [mug/collision_00.obj]}\n";
  const auto before = folder_bytes(path("builtin"));
  EXPECT_THROW(bo::write_user_object(path("builtin"), r), bo::ImportError);
  EXPECT_EQ(folder_bytes(path("builtin")), before);
  // So is one named read-only, even without a catalogue.
  fs::create_directories(path("ro"));
  EXPECT_THROW(bo::write_user_object(path("ro"), r, {path("ro")}), bo::ImportError);
  EXPECT_TRUE(fs::is_empty(path("ro")));
}
