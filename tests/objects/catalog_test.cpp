#include "binpick/objects/catalog.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>

#include <unistd.h>

#include "binpick/objects/mesh.hpp"

namespace bo = binpick::objects;

namespace {

// One folder per process, so parallel ctest runs do not share files.
std::string temp_dir() {
  const auto d = std::filesystem::temp_directory_path() / ("binpick_catalog_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(d);
  return d.string();
}

// Removes the folder when the test program ends.
struct TempDirCleanup {
  ~TempDirCleanup() {
    std::error_code ec;
    std::filesystem::remove_all(temp_dir(), ec);
  }
} temp_dir_cleanup;

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

const char* kGood = R"(objects:
  - name: cube
    category: user
    stands_for: "a \"test\" cube"
    dimensions_m: [0.05, 0.05, 0.05]
    mass_kg: 0.1
    friction: 0.7
    volume_m3: 0.000125
    inertia_kg_m2: [4.1e-05, 4.1e-05, 4.1e-05, 0, 0, 0]
    parts: 2
    files:
      visual: cube/visual.obj
      collision: [cube/c0.obj, cube/c1.obj]
    source_sha256: "abc123"
    note: "imported"
  - name: ball_2
    category: household
    dimensions_m: [0.04, 0.04, 0.04]
    mass_kg: 0.05
    volume_m3: 3.3e-05
    inertia_kg_m2: [8e-06, 8e-06, 8e-06, 0, 0, 0]
    files:
      visual: ball/visual.obj
      collision: [ball/c0.obj]
)";

std::string error_of(const std::string& text) {
  const std::string path = temp_dir() + "/bad.yaml";
  write(path, text);
  try {
    bo::read_catalog(path);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

}  // namespace

TEST(Catalog, ReadsAndRoundTrips) {
  const std::string path = temp_dir() + "/catalog.yaml";
  write(path, kGood);
  const bo::Catalog a = bo::read_catalog(path);
  ASSERT_EQ(a.objects.size(), 2u);
  EXPECT_EQ(a.objects[0].stands_for, "a \"test\" cube");
  EXPECT_EQ(a.objects[0].parts(), 2);
  EXPECT_DOUBLE_EQ(a.objects[1].friction, 0.8);  // default
  EXPECT_EQ(a.folder, std::filesystem::path(temp_dir()).lexically_normal().string());
  ASSERT_NE(a.find("ball_2"), nullptr);
  EXPECT_EQ(a.find("nope"), nullptr);
  const std::string yaml = bo::catalog_yaml(a);
  write(path, yaml);
  const bo::Catalog b = bo::read_catalog(path);
  ASSERT_EQ(b.objects.size(), a.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const auto& x = a.objects[i];
    const auto& y = b.objects[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.category, y.category);
    EXPECT_EQ(x.stands_for, y.stands_for);
    EXPECT_EQ(x.dimensions_m, y.dimensions_m);
    EXPECT_EQ(x.mass_kg, y.mass_kg);
    EXPECT_EQ(x.friction, y.friction);
    EXPECT_EQ(x.volume_m3, y.volume_m3);
    EXPECT_EQ(x.inertia_kg_m2, y.inertia_kg_m2);
    EXPECT_EQ(x.visual_file, y.visual_file);
    EXPECT_EQ(x.collision_files, y.collision_files);
    EXPECT_EQ(x.source_sha256, y.source_sha256);
    EXPECT_EQ(x.note, y.note);
  }
  EXPECT_EQ(bo::catalog_yaml(b), yaml);
}

TEST(Catalog, BadCataloguesNameTheEntry) {
  std::string e = error_of(replaced(kGood, "name: ball_2", "name: cube"));
  EXPECT_NE(e.find("duplicate name 'cube'"), std::string::npos) << e;
  EXPECT_NE(e.find("object 1"), std::string::npos) << e;
  e = error_of(replaced(kGood, "    mass_kg: 0.05\n", ""));
  EXPECT_NE(e.find("'ball_2'"), std::string::npos) << e;
  EXPECT_NE(e.find("mass_kg"), std::string::npos) << e;
  e = error_of(replaced(kGood, "      visual: ball/visual.obj\n", ""));
  EXPECT_NE(e.find("'ball_2'"), std::string::npos) << e;
  EXPECT_NE(e.find("visual"), std::string::npos) << e;
  e = error_of(replaced(kGood, "parts: 2", "parts: 3"));
  EXPECT_NE(e.find("'cube'"), std::string::npos) << e;
  e = error_of(replaced(kGood, "category: user", "category: toys"));
  EXPECT_NE(e.find("unknown category"), std::string::npos) << e;
  e = error_of(replaced(kGood, "mass_kg: 0.1", "mass_kg: -0.1"));
  EXPECT_NE(e.find("'cube'"), std::string::npos) << e;
  e = error_of(replaced(kGood, "friction: 0.7", "frictoin: 0.7"));
  EXPECT_NE(e.find("unknown key 'frictoin'"), std::string::npos) << e;
  e = error_of(replaced(kGood, "name: ball_2", "name: Ball"));
  EXPECT_NE(e.find("[a-z0-9_]"), std::string::npos) << e;
  e = error_of("objects: [a, b");
  EXPECT_NE(e.find("malformed YAML"), std::string::npos) << e;
  EXPECT_THROW(bo::read_catalog(temp_dir() + "/missing.yaml"), std::runtime_error);
}

TEST(Catalog, ObjectMjcf) {
  const std::string path = temp_dir() + "/catalog_mjcf.yaml";
  write(path, kGood);
  const bo::Catalog c = bo::read_catalog(path);
  const bo::ObjectMjcf m = bo::object_mjcf(c, c.objects[0], "obj3", Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_NE(m.assets.find("<mesh name=\"obj3_part_00\" file=\"" + c.folder + "/cube/c0.obj\"/>"), std::string::npos)
      << m.assets;
  EXPECT_NE(m.assets.find("obj3_part_01"), std::string::npos);
  EXPECT_NE(m.assets.find("obj3_visual"), std::string::npos);
  EXPECT_NE(m.body.find("<body name=\"obj3\" pos=\"0.1 0.2 0.3\" quat=\"1 0 0 0\">"), std::string::npos) << m.body;
  EXPECT_NE(m.body.find("<freejoint/>"), std::string::npos);
  EXPECT_NE(m.body.find("mass=\"0.1\" fullinertia=\"4.1e-05 4.1e-05 4.1e-05 0 0 0\""), std::string::npos) << m.body;
  EXPECT_NE(m.body.find("friction=\"0.7 0.005 0.0001\" condim=\"4\" group=\"3\""), std::string::npos);
  EXPECT_NE(m.body.find("contype=\"0\" conaffinity=\"0\" group=\"1\""), std::string::npos);
}

// ------------------------------------------------------------ the built-in set

class Builtin : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { catalog_ = new bo::Catalog(bo::read_catalog(bo::builtin_catalog_path(BINPICK_SOURCE_DIR))); }
  static void TearDownTestSuite() {
    delete catalog_;
    catalog_ = nullptr;
  }
  static std::string file(const std::string& rel) { return catalog_->folder + "/" + rel; }
  static bo::Catalog* catalog_;
};
bo::Catalog* Builtin::catalog_ = nullptr;

TEST_F(Builtin, FiftyObjectsInTheirCategories) {
  ASSERT_EQ(catalog_->objects.size(), 50u);
  std::map<std::string, int> count;
  for (const auto& e : catalog_->objects) ++count[e.category];
  EXPECT_EQ(count["apc2016"] + count["arc2017"], 35);
  EXPECT_EQ(count["household"] + count["office"], 15);
  EXPECT_EQ(count["user"], 0);
}

TEST_F(Builtin, RoundTripsThroughYaml) {
  const std::string path = temp_dir() + "/builtin_copy.yaml";
  write(path, bo::catalog_yaml(*catalog_));
  const bo::Catalog b = bo::read_catalog(path);
  EXPECT_EQ(bo::catalog_yaml(b), bo::catalog_yaml(*catalog_));
}

TEST_F(Builtin, MeshesAreSoundAndMatchTheCatalogue) {
  for (const auto& e : catalog_->objects) {
    SCOPED_TRACE(e.name);
    const bo::Mesh visual = bo::read_obj(file(e.visual_file));
    const bo::MeshReport r = bo::inspect(visual);
    EXPECT_TRUE(r.watertight());
    EXPECT_EQ(r.degenerate_triangles, 0);
    EXPECT_LE(r.triangles, 2000);
    const bo::MassProperties mp = bo::mass_properties(visual);
    EXPECT_LT(mp.centroid.norm(), 0.001);
    EXPECT_NEAR(mp.volume_m3, e.volume_m3, 0.01 * e.volume_m3);
    const Eigen::Vector3d ext = bo::extent(visual);
    EXPECT_LT((ext - e.dimensions_m).cwiseAbs().maxCoeff(), 0.001);
    EXPECT_GE(ext.maxCoeff(), 0.02);
    EXPECT_LE(ext.maxCoeff(), 0.30);
    const double density = e.mass_kg / mp.volume_m3;
    EXPECT_NEAR(mp.inertia_unit_density(0, 0) * density, e.inertia_kg_m2[0], 0.01 * e.inertia_kg_m2[0]);
    EXPECT_NEAR(mp.inertia_unit_density(2, 2) * density, e.inertia_kg_m2[2], 0.01 * e.inertia_kg_m2[2]);
    // Resting pose: z is not the longest axis of a lying item, the bottom is -z.
    double zmin = 0.0;
    for (const auto& v : visual.vertices) zmin = std::min(zmin, v.z());
    EXPECT_LT(zmin, 0.0);
    EXPECT_GE(e.parts(), 1);
    EXPECT_LE(e.parts(), 16);
    for (const auto& c : e.collision_files) {
      SCOPED_TRACE(c);
      const bo::Mesh part = bo::read_obj(file(c));
      EXPECT_TRUE(bo::inspect(part).watertight());
      EXPECT_LE(part.vertices.size(), 64u);
      const double v = bo::mass_properties(part).volume_m3;
      EXPECT_GT(v, 0.0);
      const double hull_v = bo::mass_properties(bo::convex_hull(part.vertices)).volume_m3;
      EXPECT_NEAR(v, hull_v, 0.01 * hull_v);  // convex
    }
  }
}
