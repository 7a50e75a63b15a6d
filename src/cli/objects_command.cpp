// binpick objects: the object catalogue — list, show, validate in the
// simulation.
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <opencv2/imgproc.hpp>
#include <iostream>

#include <spdlog/spdlog.h>

#include "binpick/objects/catalog.hpp"
#include "binpick/objects/import.hpp"
#include "binpick/sim/cell.hpp"
#include "binpick/sim/renderer.hpp"
#include "binpick/sim/scene_builder.hpp"
#include "binpick/sim/settle.hpp"
#include "binpick/io/results_io.hpp"
#include "binpick/version.hpp"
#include "cli/commands.hpp"

namespace binpick::cli {
namespace {

struct ObjectsOptions {
  std::string catalog;  // empty: the built-in one (or the user one with --user)
  bool user = false;
  std::vector<std::string> names;
  double max_time_s = 2.0;
  std::string out;
  // import
  std::string file;
  std::string name;
  std::string units;
  double scale = std::nan("");  // NaN: not given (from --units, default m)
  double mass_kg = std::nan("");
  double density = std::nan("");
  std::string up;
  double friction = 0.8;
};

// --catalog FILE or FOLDER (its catalog.yaml), --user (the user folder's), or
// the built-in one.
std::string catalog_path(const ObjectsOptions& o) {
  if (o.user && !o.catalog.empty()) throw std::runtime_error("--user and --catalog: give one of them");
  std::string path = o.user ? objects::default_user_objects_folder() : o.catalog;
  if (path.empty()) return objects::builtin_catalog_path(sim::data_dir());
  return o.user ? (std::filesystem::path(path) / "catalog.yaml").string() : objects::catalog_file(path);
}

objects::Catalog load(const ObjectsOptions& o) { return objects::read_catalog(catalog_path(o)); }

std::vector<cv::Mat3b> render_thumbnails(const objects::Catalog& catalog,
                                         const std::vector<const objects::CatalogEntry*>& entries, int width,
                                         int height);

int run_list(const ObjectsOptions& o) {
  const objects::Catalog catalog = load(o);
  std::printf("%-24s %-10s %-22s %8s %6s  %s\n", "name", "category", "size x y z [cm]", "mass [g]", "parts",
              "stands for");
  for (const auto& e : catalog.objects) {
    char size[64];
    std::snprintf(size, sizeof size, "%.1f x %.1f x %.1f", 100 * e.dimensions_m.x(), 100 * e.dimensions_m.y(),
                  100 * e.dimensions_m.z());
    std::printf("%-24s %-10s %-22s %8.0f %6d  %s\n", e.name.c_str(), e.category.c_str(), size, 1000 * e.mass_kg,
                e.parts(), e.stands_for.c_str());
  }
  std::printf("%zu objects in %s\n", catalog.objects.size(), catalog.folder.c_str());
  return kExitOk;
}

// Details of each object, and a thumbnail of each in --out (default: the
// working folder) as <name>_thumbnail.png.
int run_show(const ObjectsOptions& o) {
  const objects::Catalog catalog = load(o);
  std::vector<const objects::CatalogEntry*> entries;
  for (const std::string& name : o.names) {
    const objects::CatalogEntry* e = catalog.find(name);
    if (!e) {
      std::cerr << "binpick objects show: error: " << catalog.folder << ": no object '" << name << "'\n";
      return kExitBadInput;
    }
    entries.push_back(e);
  }
  const std::vector<cv::Mat3b> thumbs = render_thumbnails(catalog, entries, 320, 240);
  io::OutputSet out;
  const std::string dir = o.out.empty() ? "." : o.out;
  for (std::size_t i = 0; i < entries.size(); ++i) out.add(entries[i]->name + "_thumbnail.png", io::encode_png(thumbs[i]));
  out.commit(dir);
  for (const objects::CatalogEntry* e : entries) {
    std::printf("%s (%s): %s\n", e->name.c_str(), e->category.c_str(), e->stands_for.c_str());
    std::printf("  size       %.1f x %.1f x %.1f cm\n", 100 * e->dimensions_m.x(), 100 * e->dimensions_m.y(),
                100 * e->dimensions_m.z());
    std::printf("  mass       %.0f g (volume %.1f cm^3, density %.0f kg/m^3)\n", 1000 * e->mass_kg,
                1e6 * e->volume_m3, e->volume_m3 > 0 ? e->mass_kg / e->volume_m3 : 0.0);
    std::printf("  inertia    %.3g %.3g %.3g (xx yy zz) %.3g %.3g %.3g (xy xz yz) kg m^2\n", e->inertia_kg_m2[0],
                e->inertia_kg_m2[1], e->inertia_kg_m2[2], e->inertia_kg_m2[3], e->inertia_kg_m2[4],
                e->inertia_kg_m2[5]);
    std::printf("  friction   %.2f\n  parts      %d convex\n  visual     %s\n", e->friction, e->parts(),
                e->visual_file.c_str());
    if (!e->source_sha256.empty()) std::printf("  source     sha256 %s\n", e->source_sha256.c_str());
    if (!e->note.empty()) std::printf("  note       %s\n", e->note.c_str());
    std::printf("  thumbnail  %s\n", (std::filesystem::path(dir) / (e->name + "_thumbnail.png")).string().c_str());
  }
  return kExitOk;
}

// binpick objects import FILE: the library does the work; this turns the
// options into ImportOptions and reports.
int run_import(const ObjectsOptions& o) {
  objects::ImportOptions opt;
  opt.name = o.name;
  if (!o.units.empty()) {
    if (o.units == "mm") opt.scale = 0.001;
    else if (o.units == "cm") opt.scale = 0.01;
    else if (o.units == "m") opt.scale = 1.0;
    else throw objects::ImportError(o.file + ": unknown --units '" + o.units + "' (mm, cm or m)");
  }
  if (!std::isnan(o.scale)) opt.scale = o.scale;
  if (!std::isnan(o.mass_kg)) opt.mass_kg = o.mass_kg;
  if (!std::isnan(o.density)) opt.density_kg_m3 = o.density;
  if (o.up == "y") opt.up = objects::UpAxis::kY;
  else if (o.up == "z") opt.up = objects::UpAxis::kZ;
  else if (!o.up.empty()) throw objects::ImportError(o.file + ": unknown --up '" + o.up + "' (y or z)");
  opt.friction = o.friction;
  const std::string folder = o.out.empty() ? objects::default_user_objects_folder() : o.out;
  const std::string builtin = std::filesystem::path(objects::builtin_catalog_path(sim::data_dir())).parent_path().string();
  const objects::ImportResult r = objects::import_mesh(o.file, opt);
  objects::write_user_object(folder, r, {builtin});
  for (const std::string& w : r.warnings) std::cerr << "binpick objects import: warning: " << o.file << ": " << w << "\n";
  const auto& e = r.entry;
  std::printf("imported %s: %.1f x %.1f x %.1f cm, %.0f g, volume %.1f cm^3, %d convex parts, %zu visual triangles\n",
              e.name.c_str(), 100 * e.dimensions_m.x(), 100 * e.dimensions_m.y(), 100 * e.dimensions_m.z(),
              1000 * e.mass_kg, 1e6 * e.volume_m3, e.parts(), r.visual.triangles.size());
  std::printf("wrote %s and %s\n", (std::filesystem::path(folder) / e.name).string().c_str(),
              (std::filesystem::path(folder) / "catalog.yaml").string().c_str());
  return kExitOk;
}

int run_validate(const ObjectsOptions& o) {
  const objects::Catalog catalog = load(o);
  std::vector<std::string> names = o.names;
  if (names.empty()) {
    for (const auto& e : catalog.objects) names.push_back(e.name);
  }
  for (const std::string& name : names) {
    if (!catalog.find(name)) {
      std::cerr << "binpick objects validate: error: " << catalog.folder << ": no object '" << name << "'\n";
      return kExitBadInput;
    }
  }
  int failed = 0;
  for (const std::string& name : names) {
    const sim::SettleReport r = sim::drop_and_settle(catalog, name, 0.05, o.max_time_s);
    if (r.ok()) {
      std::printf("ok    %-24s rests after %.2f s at %.1f cm, speed %.2f mm/s\n", name.c_str(), r.settle_time_s,
                  100 * r.rest_height_m, 1000 * r.speed_m_s);
    } else {
      ++failed;
      char moving[96];
      std::snprintf(moving, sizeof moving, "still moving after %.1f s (%.2f mm/s, %.3f rad/s at %.1f cm)",
                    o.max_time_s, 1000 * r.speed_m_s, r.spin_rad_s, 100 * r.rest_height_m);
      std::printf("FAIL  %-24s %s\n", name.c_str(),
                  !r.compiled ? ("does not compile: " + r.error).c_str()
                  : !r.finite ? "NaN or MuJoCo warning while settling"
                  : !r.stayed ? "left the table"
                              : moving);
    }
  }
  std::printf("%zu objects: %zu settled, %d failed\n", names.size(), names.size() - std::size_t(failed), failed);
  return failed == 0 ? kExitOk : 1;
}

// Thumbnails of `entries`, each width x height: the objects are placed apart
// well beyond the cell, and the Kinect camera is moved to look at each from
// 40 deg above, at a distance that fits the object. Used by `sheet` and
// `show`.
std::vector<cv::Mat3b> render_thumbnails(const objects::Catalog& catalog,
                                         const std::vector<const objects::CatalogEntry*>& entries, int width,
                                         int height) {
  sim::SceneSpec spec;
  spec.environment = "table";
  spec.arm = false;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    spec.objects.push_back({entries[i]->name, "sheet_" + std::to_string(i),
                            Eigen::Vector3d(3.0 + 1.0 * double(i % 10), 3.0 + 1.0 * double(i / 10), 0.0),
                            Eigen::Quaterniond::Identity()});
  }
  sim::ModelPtr model = sim::load_scene(spec, catalog);
  sim::set_clip_planes(model.get(), 0.02, 20.0);
  sim::DataPtr data = sim::make_data(model.get());
  mj_forward(model.get(), data.get());
  auto renderer = sim::make_renderer(sim::RenderBackend::kOsmesa, width, height);
  const int camera = sim::camera_id(model.get(), "kinect");
  const double half_fov = 0.5 * model->cam_fovy[camera] * M_PI / 180.0;
  std::vector<cv::Mat3b> out;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const auto& e = *entries[i];
    const Eigen::Vector3d centre(data->xpos + 3 * mj_name2id(model.get(), mjOBJ_BODY, spec.objects[i].body_name.c_str()));
    const double distance = 0.75 * e.dimensions_m.norm() / std::tan(half_fov);
    const double elevation = 40.0 * M_PI / 180.0;
    const Eigen::Vector3d eye = centre + distance * Eigen::Vector3d(0.0, -std::cos(elevation), std::sin(elevation));
    // MuJoCo camera axes: x right, y up, looking along -z.
    const Eigen::Vector3d back = (eye - centre).normalized();
    const Eigen::Vector3d right = Eigen::Vector3d::UnitZ().cross(back).normalized();
    const Eigen::Vector3d up = back.cross(right);
    Eigen::Matrix3d R;
    R << right, up, back;
    for (int k = 0; k < 3; ++k) data->cam_xpos[3 * camera + k] = eye[k];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) data->cam_xmat[9 * camera + 3 * r + c] = R(r, c);
    out.push_back(renderer->render(model.get(), data.get(), camera, {false, true, false}).rgb.clone());
  }
  return out;
}

// A named thumbnail of every object, 10 to a row.
int run_sheet(const ObjectsOptions& o) {
  const objects::Catalog catalog = load(o);
  constexpr int kW = 256, kH = 192, kColumns = 10, kLabel = 22;
  std::vector<const objects::CatalogEntry*> entries;
  for (const auto& e : catalog.objects) entries.push_back(&e);
  const std::vector<cv::Mat3b> thumbs = render_thumbnails(catalog, entries, kW, kH);
  const int rows = (static_cast<int>(catalog.objects.size()) + kColumns - 1) / kColumns;
  cv::Mat3b sheet(rows * (kH + kLabel), kColumns * kW, cv::Vec3b(40, 40, 40));
  for (std::size_t i = 0; i < catalog.objects.size(); ++i) {
    const int x = static_cast<int>(i) % kColumns * kW, y = static_cast<int>(i) / kColumns * (kH + kLabel);
    thumbs[i].copyTo(sheet(cv::Rect(x, y, kW, kH)));
    cv::putText(sheet, catalog.objects[i].name, {x + 6, y + kH + 16}, cv::FONT_HERSHEY_SIMPLEX, 0.45,
                cv::Scalar(235, 235, 235), 1, cv::LINE_AA);
  }
  io::OutputSet out;
  const std::filesystem::path path(o.out);
  out.add(path.filename().string(), io::encode_png(sheet));
  out.commit(path.parent_path().empty() ? "." : path.parent_path().string());
  std::printf("wrote %s (%zu objects)\n", o.out.c_str(), catalog.objects.size());
  return kExitOk;
}

}  // namespace

void add_objects_command(CLI::App& app, std::function<int()>& run) {
  auto o = std::make_shared<ObjectsOptions>();
  CLI::App* sub = app.add_subcommand("objects", "The object catalogue: list, show, validate (drop onto the table)");
  sub->set_version_flag("--version", std::string("binpick ") + kVersion);
  sub->require_subcommand(1);
  sub->add_option("--catalog", o->catalog,
                  "A catalog.yaml, or a folder holding one (default: the built-in models/objects/catalog.yaml)")
      ->check(CLI::ExistingPath);
  sub->add_flag("--user", o->user,
                "Use the user object folder's catalogue ($BINPICK_USER_OBJECTS, else ~/.local/share/binpick/objects)");
  auto wrap = [&run](std::function<int()> body) {
    run = [body] {
      try {
        return body();
      } catch (const std::exception& e) {
        std::cerr << "binpick objects: error: " << e.what() << "\n";
        return int(kExitBadInput);
      }
    };
  };
  CLI::App* list = sub->add_subcommand("list", "List the catalogue: name, category, size, mass, parts");
  list->callback([wrap, o] { wrap([o] { return run_list(*o); }); });
  CLI::App* show = sub->add_subcommand("show", "Show objects in detail");
  show->add_option("names", o->names, "Object names")->required();
  show->add_option("--out", o->out, "Folder for the thumbnails <name>_thumbnail.png (default: the working folder)");
  show->callback([wrap, o] { wrap([o] { return run_show(*o); }); });
  CLI::App* validate = sub->add_subcommand(
      "validate", "Drop objects onto the table in the simulation and check that they settle (no NaN, no ejection, "
                  "resting speed below 1 mm/s); exit 1 if any does not");
  validate->add_option("names", o->names, "Object names (default: all)");
  validate->add_option("--time", o->max_time_s, "Seconds to settle")->check(CLI::Range(0.1, 60.0))->capture_default_str();
  validate->callback([wrap, o] { wrap([o] { return run_validate(*o); }); });
  CLI::App* import = sub->add_subcommand(
      "import", "Import a mesh (OBJ, STL, PLY, glTF/GLB, DAE, OFF, FBX: what assimp reads) as a user object: "
                "scaled, z up, centred on its centre of mass, decomposed into convex parts (HACD), with its mass and "
                "inertia, into the user object folder's catalog.yaml");
  import->add_option("file", o->file, "The mesh file")->required();
  import->add_option("--name", o->name, "Object name, [a-z0-9_]+ (default: from the file name)");
  auto* units = import->add_option("--units", o->units, "File units: mm, cm or m (default m)");
  import->add_option("--scale", o->scale, "Metres per file unit (instead of --units)")->excludes(units);
  auto* mass = import->add_option("--mass", o->mass_kg, "Mass [kg] (default: density x volume)");
  import->add_option("--density", o->density, "Density [kg/m^3] (default 500)")->excludes(mass);
  import->add_option("--up", o->up, "The file's up axis: y or z (default: y for glTF/GLB/DAE, z otherwise)");
  import->add_option("--friction", o->friction, "Sliding friction")->capture_default_str();
  import->add_option("--out", o->out,
                     "User object folder (default: $BINPICK_USER_OBJECTS, else ~/.local/share/binpick/objects)");
  import->callback([wrap, o] { wrap([o] { return run_import(*o); }); });
  CLI::App* sheet = sub->add_subcommand("sheet", "Write a contact sheet: a named thumbnail of every object");
  sheet->add_option("--out", o->out, "PNG file")->required();
  sheet->callback([wrap, o] { wrap([o] { return run_sheet(*o); }); });
}

}  // namespace binpick::cli
