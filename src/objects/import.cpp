#include "binpick/objects/import.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <utility>

#include <Eigen/Geometry>
#include <openssl/evp.h>
#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <hacdHACD.h>

#include "binpick/objects/glb_header.hpp"
#include "binpick/objects/ply_header.hpp"

namespace binpick::objects {

namespace fs = std::filesystem;

namespace {

[[noreturn]] void fail(const std::string& path, const std::string& what) { throw ImportError(path + ": " + what); }

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, "cannot open");
  std::stringstream s;
  s << in.rdbuf();
  if (in.bad()) fail(path, "read error");
  return s.str();
}

std::string lower(std::string s) {
  for (char& c : s)
    if (c >= 'A' && c <= 'Z') c = static_cast<char>(c - 'A' + 'a');
  return s;
}

bool valid_name(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  return true;
}

// The default name: the file's stem, lower case, anything else as '_'.
std::string name_from_path(const std::string& path) {
  std::string s = lower(fs::path(path).stem().string());
  for (char& c : s)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) c = '_';
  return s.empty() ? std::string("object") : s;
}

std::string fmt(const char* format, double a, double b = 0.0) {
  char buf[160];
  std::snprintf(buf, sizeof buf, format, a, b);
  return buf;
}

// All meshes of the scene, each under its nodes' accumulated transforms, as
// one triangle soup (file units, file axes). Points and lines are skipped.
void collect(const aiScene* scene, const aiNode* node, const aiMatrix4x4& parent, Mesh& out) {
  const aiMatrix4x4 world = parent * node->mTransformation;
  for (unsigned k = 0; k < node->mNumMeshes; ++k) {
    const aiMesh* m = scene->mMeshes[node->mMeshes[k]];
    const int base = static_cast<int>(out.vertices.size());
    for (unsigned i = 0; i < m->mNumVertices; ++i) {
      const aiVector3D p = world * m->mVertices[i];
      out.vertices.emplace_back(double(p.x), double(p.y), double(p.z));
    }
    for (unsigned f = 0; f < m->mNumFaces && m->mFaces; ++f) {
      // A polygon as a fan from its first corner (what aiProcess_Triangulate
      // does for a convex one); points and lines are skipped, and so is a
      // face naming a vertex the mesh does not have.
      const aiFace& face = m->mFaces[f];
      if (face.mNumIndices < 3 || !face.mIndices) continue;
      bool inside = true;
      for (unsigned i = 0; i < face.mNumIndices; ++i) inside = inside && face.mIndices[i] < m->mNumVertices;
      if (!inside) continue;
      for (unsigned i = 1; i + 1 < face.mNumIndices; ++i)
        out.triangles.emplace_back(base + int(face.mIndices[0]), base + int(face.mIndices[i]),
                                   base + int(face.mIndices[i + 1]));
    }
  }
  for (unsigned c = 0; c < node->mNumChildren; ++c) collect(scene, node->mChildren[c], world, out);
}

Mesh read_any(const std::string& path) {
  Assimp::Importer importer;
  // The file as it is: polygons are triangulated by collect(), vertices
  // welded here with a tolerance after scaling. No assimp post-processing:
  // Debian's assimp is built with its asserts on, and a malformed PLY (a
  // misspelt property, found by fuzz_mesh_import) reached an ai_assert in
  // aiProcess_Triangulate, which aborted the process; aiProcess_ValidateDataStructure
  // did not catch it.
  const aiScene* scene = importer.ReadFile(path, 0);
  if (!scene) fail(path, std::string("cannot read: ") + importer.GetErrorString());
  Mesh mesh;
  if (scene->mRootNode) collect(scene, scene->mRootNode, aiMatrix4x4(), mesh);
  return mesh;
}

// Every directed edge used once: a closed mesh whose triangles all face the
// same way (outwards or inwards).
bool consistently_oriented(const Mesh& mesh) {
  std::set<std::pair<int, int>> directed;
  for (const auto& t : mesh.triangles)
    for (int k = 0; k < 3; ++k)
      if (!directed.insert({t[k], t[(k + 1) % 3]}).second) return false;
  return true;
}

// Farthest-point selection of at most `max_vertices` points, then their hull:
// the hull's vertices are a subset of the points, the extreme ones first.
Mesh capped_hull(const std::vector<Eigen::Vector3d>& points, int max_vertices) {
  Mesh hull = convex_hull(points);
  if (static_cast<int>(hull.vertices.size()) <= max_vertices) return hull;
  const std::vector<Eigen::Vector3d>& v = hull.vertices;
  const Eigen::Vector3d mean = [&] {
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (const auto& p : v) m += p;
    return Eigen::Vector3d(m / double(v.size()));
  }();
  std::vector<double> dist(v.size());
  std::size_t first = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    dist[i] = (v[i] - mean).squaredNorm();
    if (dist[i] > dist[first]) first = i;
  }
  std::vector<Eigen::Vector3d> chosen = {v[first]};
  for (std::size_t i = 0; i < v.size(); ++i) dist[i] = (v[i] - v[first]).squaredNorm();
  while (static_cast<int>(chosen.size()) < max_vertices) {
    const std::size_t next = static_cast<std::size_t>(std::max_element(dist.begin(), dist.end()) - dist.begin());
    if (dist[next] <= 0.0) break;
    chosen.push_back(v[next]);
    for (std::size_t i = 0; i < v.size(); ++i) dist[i] = std::min(dist[i], (v[i] - v[next]).squaredNorm());
  }
  return convex_hull(chosen);
}

struct Decomposition {
  std::vector<Mesh> parts;
  int hacd_clusters = 0;
  std::string problem;  // why HACD gave nothing usable (then one hull)
};

// HACD (Mamou & Ghorbel 2009) on the mesh: triangles are merged into
// clusters while each cluster's concavity (distance from its surface to its
// convex hull) stays under the limit; each cluster becomes one convex part.
std::vector<long> hacd_partition(const Mesh& mesh, std::size_t min_clusters, double concavity_fraction,
                                 int max_hull_vertices, std::size_t& clusters) {
  // HACD rescales its input in place: give it a copy.
  std::vector<HACD::Vec3<HACD::Real>> points;
  points.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) points.emplace_back(v.x(), v.y(), v.z());
  std::vector<HACD::Vec3<long>> triangles;
  triangles.reserve(mesh.triangles.size());
  for (const auto& t : mesh.triangles) triangles.emplace_back(t[0], t[1], t[2]);
  HACD::HACD hacd;
  hacd.SetPoints(points.data());
  hacd.SetNPoints(points.size());
  hacd.SetTriangles(triangles.data());
  hacd.SetNTriangles(triangles.size());
  // HACD normalises the mesh so that its bounding-box diagonal is
  // 2 x scale; the concavity limit is in those units.
  const double scale = 1000.0;
  hacd.SetScaleFactor(scale);
  hacd.SetConcavity(concavity_fraction * 2.0 * scale);
  hacd.SetNClusters(min_clusters);
  hacd.SetCompacityWeight(0.1);
  hacd.SetVolumeWeight(0.0);
  hacd.SetNVerticesPerCH(static_cast<std::size_t>(max_hull_vertices));
  hacd.SetAddExtraDistPoints(true);
  hacd.SetAddNeighboursDistPoints(false);
  hacd.SetAddFacesPoints(true);
  hacd.SetCallBack(nullptr);
  clusters = 0;
  if (!hacd.Compute()) return {};
  clusters = hacd.GetNClusters();
  const long* partition = hacd.GetPartition();
  return std::vector<long>(partition, partition + mesh.triangles.size());
}

Decomposition decompose(const Mesh& mesh, const ImportOptions& o) {
  Decomposition d;
  std::size_t clusters = 0;
  std::vector<long> partition = hacd_partition(mesh, 1, o.hacd_concavity, o.max_hull_vertices, clusters);
  if (clusters > static_cast<std::size_t>(o.max_parts)) {
    // Too many parts at this concavity: merge on, ignoring the limit, down to
    // the cap.
    partition = hacd_partition(mesh, static_cast<std::size_t>(o.max_parts), 1e9, o.max_hull_vertices, clusters);
  }
  d.hacd_clusters = static_cast<int>(clusters);
  std::vector<std::vector<Eigen::Vector3d>> groups(clusters);
  if (!partition.empty()) {
    std::vector<std::set<int>> used(clusters);
    for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
      const long c = partition[t];
      if (c < 0 || static_cast<std::size_t>(c) >= clusters) continue;
      for (int k = 0; k < 3; ++k) used[c].insert(mesh.triangles[t][k]);
    }
    for (std::size_t c = 0; c < clusters; ++c)
      for (int i : used[c]) groups[c].push_back(mesh.vertices[i]);
  }
  // A flat cluster (a patch of an open surface) has no hull: it is dropped.
  std::vector<std::vector<Eigen::Vector3d>> solid;
  for (auto& g : groups) {
    try {
      (void)convex_hull(g);
      solid.push_back(std::move(g));
    } catch (const std::invalid_argument&) {
    }
  }
  // More parts than allowed (disconnected pieces HACD cannot merge): join the
  // two whose point means are closest until within the cap.
  while (static_cast<int>(solid.size()) > o.max_parts) {
    std::vector<Eigen::Vector3d> means;
    for (const auto& g : solid) {
      Eigen::Vector3d m = Eigen::Vector3d::Zero();
      for (const auto& p : g) m += p;
      means.push_back(m / double(g.size()));
    }
    std::size_t bi = 0, bj = 1;
    double best = (means[0] - means[1]).squaredNorm();
    for (std::size_t i = 0; i < solid.size(); ++i)
      for (std::size_t j = i + 1; j < solid.size(); ++j)
        if ((means[i] - means[j]).squaredNorm() < best) {
          best = (means[i] - means[j]).squaredNorm();
          bi = i;
          bj = j;
        }
    solid[bi].insert(solid[bi].end(), solid[bj].begin(), solid[bj].end());
    solid.erase(solid.begin() + static_cast<std::ptrdiff_t>(bj));
  }
  for (const auto& g : solid) d.parts.push_back(capped_hull(g, o.max_hull_vertices));
  if (d.parts.empty()) {
    d.problem = partition.empty() ? "HACD failed" : "HACD gave only flat parts";
    d.parts.push_back(capped_hull(mesh.vertices, o.max_hull_vertices));
  }
  return d;
}

// The volume the parts cover together (overlaps counted once), from a
// regular grid of n^3 sample points over their bounding box.
double union_volume(const std::vector<Mesh>& parts, int n) {
  struct Plane {
    Eigen::Vector3d normal;
    double offset;
  };
  std::vector<std::vector<Plane>> planes;
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (const auto& p : parts) {
    Eigen::Vector3d inside = Eigen::Vector3d::Zero();
    for (const auto& v : p.vertices) {
      inside += v;
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    inside /= double(p.vertices.size());
    std::vector<Plane> faces;
    for (const auto& t : p.triangles) {
      Eigen::Vector3d nrm = (p.vertices[t[1]] - p.vertices[t[0]]).cross(p.vertices[t[2]] - p.vertices[t[0]]);
      if (!(nrm.norm() > 0.0)) continue;
      nrm.normalize();
      if (nrm.dot(inside - p.vertices[t[0]]) > 0.0) nrm = -nrm;
      faces.push_back({nrm, nrm.dot(p.vertices[t[0]])});
    }
    planes.push_back(std::move(faces));
  }
  if (parts.empty()) return 0.0;
  const Eigen::Vector3d cell = (hi - lo) / n;
  long inside_count = 0;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const Eigen::Vector3d q = lo + cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
        for (const auto& faces : planes) {
          bool in = true;
          for (const auto& f : faces)
            if (f.normal.dot(q) > f.offset) {
              in = false;
              break;
            }
          if (in) {
            ++inside_count;
            break;
          }
        }
      }
  return double(inside_count) * cell.prod();
}

std::string join(const std::vector<std::string>& items, const std::string& sep) {
  std::string s;
  for (std::size_t i = 0; i < items.size(); ++i) s += (i ? sep : "") + items[i];
  return s;
}

}  // namespace

void ImportOptions::validate(const std::string& path) const {
  if (!name.empty() && !valid_name(name)) fail(path, "--name '" + name + "' must match [a-z0-9_]+");
  if (!(scale > 0.0) || !std::isfinite(scale)) fail(path, fmt("scale %g must be positive", scale));
  if (mass_kg && (!(*mass_kg > 0.0) || !std::isfinite(*mass_kg)))
    fail(path, fmt("mass %g kg must be positive", *mass_kg));
  if (!(density_kg_m3 > 0.0) || !std::isfinite(density_kg_m3))
    fail(path, fmt("density %g kg/m^3 must be positive", density_kg_m3));
  if (!(friction > 0.0) || !std::isfinite(friction)) fail(path, fmt("friction %g must be positive", friction));
  if (max_visual_triangles < 12 || max_hacd_triangles < 12) fail(path, "triangle budgets must be at least 12");
  if (max_parts < 1) fail(path, "at least one part is needed");
  if (max_hull_vertices < 4) fail(path, "part hulls need at least four vertices");
  if (!(hacd_concavity > 0.0)) fail(path, "the HACD concavity must be positive");
}

// ------------------------------------------------------------ decimation

Mesh decimated(const Mesh& mesh, int max_triangles) {
  // Vertex clustering (Rossignac & Borrel 1993), written here: the simplest
  // decimation that is deterministic and bounded. It does not preserve
  // topology: thin walls thinner than a cell collapse, so the budget is
  // generous.
  if (static_cast<int>(mesh.triangles.size()) <= max_triangles || mesh.vertices.empty()) return mesh;
  Eigen::Vector3d lo = mesh.vertices.front();
  Eigen::Vector3d hi = lo;
  for (const auto& v : mesh.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  double area = 0.0;
  for (const auto& t : mesh.triangles)
    area += 0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
  // About two triangles per occupied cell: start a little finer than that
  // and grow the cell by 10 % until the budget holds.
  double cell = 0.7 * std::sqrt(2.0 * area / max_triangles);
  if (!(cell > 0.0)) cell = (hi - lo).norm() / 100.0;
  for (int iteration = 0; iteration < 200; ++iteration, cell *= 1.1) {
    std::map<std::array<std::int64_t, 3>, int> cells;
    std::vector<int> map(mesh.vertices.size());
    std::vector<Eigen::Vector3d> sum;
    std::vector<int> count;
    for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
      const Eigen::Vector3d q = (mesh.vertices[i] - lo) / cell;
      const std::array<std::int64_t, 3> key = {static_cast<std::int64_t>(std::floor(q.x())),
                                               static_cast<std::int64_t>(std::floor(q.y())),
                                               static_cast<std::int64_t>(std::floor(q.z()))};
      const auto [it, inserted] = cells.emplace(key, static_cast<int>(sum.size()));
      if (inserted) {
        sum.push_back(Eigen::Vector3d::Zero());
        count.push_back(0);
      }
      map[i] = it->second;
      sum[it->second] += mesh.vertices[i];
      ++count[it->second];
    }
    Mesh out;
    for (std::size_t c = 0; c < sum.size(); ++c) out.vertices.push_back(sum[c] / double(count[c]));
    // Collapsed triangles go; of triangles that now share their three
    // vertices, an even number (pairs facing each other: a squashed slab)
    // cancel, an odd number leave one.
    std::map<std::array<int, 3>, std::pair<int, int>> seen;  // sorted vertices -> (count, first index)
    std::vector<Eigen::Vector3i> tris;
    for (const auto& t : mesh.triangles) {
      const Eigen::Vector3i m(map[t[0]], map[t[1]], map[t[2]]);
      if (m[0] == m[1] || m[1] == m[2] || m[0] == m[2]) continue;
      std::array<int, 3> key = {m[0], m[1], m[2]};
      std::sort(key.begin(), key.end());
      auto [it, inserted] = seen.emplace(key, std::make_pair(0, static_cast<int>(tris.size())));
      if (inserted) tris.push_back(m);
      ++it->second.first;
    }
    for (const auto& [key, info] : seen) {
      (void)key;
      if (info.first % 2 == 1) out.triangles.push_back(tris[info.second]);
    }
    std::sort(out.triangles.begin(), out.triangles.end(), [](const Eigen::Vector3i& a, const Eigen::Vector3i& b) {
      return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3);
    });
    if (static_cast<int>(out.triangles.size()) <= max_triangles) return cleaned(out, 0.0);
  }
  return mesh;  // not reached for any finite mesh
}

// ------------------------------------------------------------ import

ImportResult import_mesh(const std::string& path, const ImportOptions& o) {
  std::error_code ec;
  if (!fs::exists(path, ec)) fail(path, "no such file");
  if (fs::is_directory(path, ec)) fail(path, "is a folder, not a mesh file");
  o.validate(path);
  const std::uintmax_t file_bytes = fs::file_size(path, ec);
  if (ec) fail(path, "cannot read its size: " + ec.message());
  if (file_bytes > kMaxMeshFileBytes)
    fail(path, std::to_string(file_bytes) + " bytes, larger than the " + std::to_string(kMaxMeshFileBytes >> 20) +
                   " MiB a mesh file may have (decimate it first)");
  ImportResult r;
  const std::string bytes = read_bytes(path);
  // assimp reads any file starting with "ply" (any case) as a PLY, whatever
  // its extension (fuzz_mesh_import found its endless loop in a ".gltf").
  // The same for binary glTF: any file starting with "glTF" (its 1.8 GB
  // allocation for a 618-byte file was found in a ".glb").
  try {
    if (lower(bytes.substr(0, 3)) == "ply") (void)read_ply_header(bytes);
    if (bytes.compare(0, kGlbMagic.size(), kGlbMagic) == 0) (void)read_glb_header(bytes);
  } catch (const std::invalid_argument& e) {
    fail(path, e.what());
  }
  Mesh raw = read_any(path);
  r.source_triangles = static_cast<int>(raw.triangles.size());
  if (raw.triangles.empty()) fail(path, "empty mesh: no triangles");
  int non_finite = 0;
  for (const auto& v : raw.vertices)
    if (!v.allFinite()) ++non_finite;
  if (non_finite > 0)
    fail(path, "NaN or infinite vertex coordinates (" + std::to_string(non_finite) + " of " +
                   std::to_string(raw.vertices.size()) + " vertices as read)");

  // File units and axes -> metres, z up.
  const std::string ext = lower(fs::path(path).extension().string());
  const UpAxis up = o.up ? *o.up : (ext == ".gltf" || ext == ".glb" || ext == ".dae") ? UpAxis::kY : UpAxis::kZ;
  for (auto& v : raw.vertices) {
    v *= o.scale;
    if (up == UpAxis::kY) v = Eigen::Vector3d(v.x(), -v.z(), v.y());  // +90 deg about x: +y -> +z
  }
  const double span = extent(raw).maxCoeff();
  Mesh mesh = cleaned(raw, 1e-7 * span);
  if (mesh.triangles.empty())
    fail(path, "all " + std::to_string(r.source_triangles) + " triangles are degenerate (zero area)");
  const Eigen::Vector3d size = extent(mesh);
  if (size.maxCoeff() > kMaxObjectSize_m)
    fail(path, fmt("too large: %.3f m across (at most 1 m; wrong --units or --scale?)", size.maxCoeff()));
  if (size.maxCoeff() < kMinObjectSize_m)
    fail(path, fmt("too small: %.2f mm across (at least 5 mm; wrong --units or --scale?)", 1000 * size.maxCoeff()));

  // Mass properties from the full-resolution mesh when it is closed, else
  // from its convex hull.
  const MeshReport report = inspect(mesh);
  MassProperties mp;
  r.watertight = report.watertight() && consistently_oriented(mesh);
  if (r.watertight) {
    mp = mass_properties(mesh);
    if (mp.volume_m3 < 0.0) {  // inside out: turn every triangle over
      for (auto& t : mesh.triangles) std::swap(t[1], t[2]);
      mp = mass_properties(mesh);
    }
    if (!(mp.volume_m3 > 1e-6 * size.prod())) r.watertight = false;
  }
  if (!r.watertight) {
    r.warnings.push_back(
        report.watertight()
            ? std::string("the mesh is closed but its triangles do not all face the same way: volume and inertia "
                          "from its convex hull")
            : "not watertight (" + std::to_string(report.boundary_edges) + " open and " +
                  std::to_string(report.non_manifold_edges) +
                  " non-manifold edges): volume and inertia from its convex hull");
    try {
      mp = mass_properties(convex_hull(mesh.vertices));
    } catch (const std::invalid_argument&) {
      fail(path, "flat mesh: all vertices lie in one plane, so it has no volume");
    }
  } else {
    r.mesh_volume_m3 = mp.volume_m3;
  }
  for (auto& v : mesh.vertices) v -= mp.centroid;

  // The visual mesh within its budget, and a coarser one for HACD.
  r.visual = decimated(mesh, o.max_visual_triangles);
  if (r.visual.triangles.size() < mesh.triangles.size())
    r.warnings.push_back("simplified from " + std::to_string(mesh.triangles.size()) + " to " +
                         std::to_string(r.visual.triangles.size()) + " triangles (budget " +
                         std::to_string(o.max_visual_triangles) + ")");
  const Mesh coarse = decimated(r.visual, o.max_hacd_triangles);
  Decomposition d = decompose(coarse, o);
  if (!d.problem.empty()) r.warnings.push_back(d.problem + ": one convex part (the hull)");
  r.parts = std::move(d.parts);
  for (const auto& p : r.parts) r.parts_volume_m3 += mass_properties(p).volume_m3;
  r.parts_union_volume_m3 = union_volume(r.parts, 48);
  if (r.watertight && r.parts_union_volume_m3 > 1.5 * r.mesh_volume_m3) {
    r.warnings.push_back(fmt("the convex parts fill cavities: together they cover %.3g cm^3, the mesh holds %.3g cm^3",
                             1e6 * r.parts_union_volume_m3, 1e6 * r.mesh_volume_m3) +
                         " (" + std::to_string(r.parts.size()) + " parts, at most " + std::to_string(o.max_parts) +
                         ")");
  }

  CatalogEntry& e = r.entry;
  e.name = o.name.empty() ? name_from_path(path) : o.name;
  e.category = "user";
  const std::string file_name = fs::path(path).filename().string();
  e.stands_for = o.stands_for.empty() ? "imported from " + file_name : o.stands_for;
  e.dimensions_m = extent(r.visual);
  e.volume_m3 = mp.volume_m3;
  e.mass_kg = o.mass_kg ? *o.mass_kg : o.density_kg_m3 * mp.volume_m3;
  const Eigen::Matrix3d I = mp.inertia_unit_density * (e.mass_kg / mp.volume_m3);
  e.inertia_kg_m2 << I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2);
  e.friction = o.friction;
  e.visual_file = e.name + "/visual.obj";
  for (std::size_t k = 0; k < r.parts.size(); ++k) {
    char file[64];
    std::snprintf(file, sizeof file, "/collision_%02d.obj", static_cast<int>(k));
    e.collision_files.push_back(e.name + file);
  }
  e.source_sha256 = sha256_hex(bytes);
  e.note = join(r.warnings, "; ");
  return r;
}

std::string default_user_objects_folder() {
  if (const char* env = std::getenv("BINPICK_USER_OBJECTS"); env && *env) return env;
  const char* home = std::getenv("HOME");
  return std::string(home && *home ? home : ".") + "/.local/share/binpick/objects";
}

// ------------------------------------------------------------ writing

void write_user_object(const std::string& folder, const ImportResult& result,
                       const std::vector<std::string>& read_only_folders) {
  const fs::path root(folder);
  std::error_code ec;
  for (const auto& ro : read_only_folders) {
    if (fs::exists(root, ec) && fs::exists(ro, ec) && fs::equivalent(root, ro, ec))
      fail(folder, "is the built-in object set, which is read-only: import into a user folder (--out DIR)");
  }
  const fs::path catalog_path = root / "catalog.yaml";
  Catalog catalog;
  if (fs::exists(catalog_path, ec)) {
    try {
      catalog = read_catalog(catalog_path.string());
    } catch (const std::runtime_error& e) {
      throw ImportError(e.what());
    }
    for (const auto& entry : catalog.objects)
      if (entry.category != "user")
        fail(catalog_path.string(), "holds built-in objects ('" + entry.name + "', category " + entry.category +
                                        "): that set is read-only; import into a user folder (--out DIR)");
  }
  const CatalogEntry& e = result.entry;
  catalog.objects.erase(std::remove_if(catalog.objects.begin(), catalog.objects.end(),
                                       [&](const CatalogEntry& x) { return x.name == e.name; }),
                        catalog.objects.end());
  catalog.objects.push_back(e);
  std::sort(catalog.objects.begin(), catalog.objects.end(),
            [](const CatalogEntry& a, const CatalogEntry& b) { return a.name < b.name; });

  auto write_file = [](const fs::path& p, const std::string& text) {
    std::ofstream out(p, std::ios::binary);
    out << text;
    out.close();
    if (!out) fail(p.string(), "cannot write");
  };
  const fs::path staged = root / ("." + e.name + ".tmp-binpick");
  const fs::path old = root / ("." + e.name + ".old-binpick");
  const fs::path target = root / e.name;
  const fs::path catalog_temp = root / "catalog.yaml.tmp-binpick";
  try {
    fs::create_directories(root);
    fs::remove_all(staged);
    fs::remove_all(old);
    fs::create_directories(staged);
    const std::string origin = "source sha256 " + e.source_sha256;
    write_file(staged / "visual.obj", obj_text(result.visual, "binpick object " + e.name + ": visual mesh\n" + origin));
    for (std::size_t k = 0; k < result.parts.size(); ++k)
      write_file(staged / fs::path(e.collision_files[k]).filename(),
                 obj_text(result.parts[k], "binpick object " + e.name + ": convex part " + std::to_string(k + 1) +
                                               " of " + std::to_string(result.parts.size()) + "\n" + origin));
    write_file(catalog_temp, catalog_yaml(catalog));
    // Publish: the old folder aside, the new one in, the catalogue, then the
    // old one away.
    if (fs::exists(target)) fs::rename(target, old);
    try {
      fs::rename(staged, target);
      fs::rename(catalog_temp, catalog_path);
    } catch (...) {
      fs::remove_all(target, ec);
      if (fs::exists(old, ec)) fs::rename(old, target, ec);
      throw;
    }
    fs::remove_all(old, ec);
  } catch (const fs::filesystem_error& err) {
    fs::remove_all(staged, ec);
    fs::remove(catalog_temp, ec);
    fail(folder, std::string("cannot write the object: ") + err.what());
  } catch (const ImportError&) {
    fs::remove_all(staged, ec);
    fs::remove(catalog_temp, ec);
    throw;
  }
}

// ------------------------------------------------------------ SHA-256

std::string sha256_hex(const std::string& bytes) {
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  if (EVP_Digest(bytes.data(), bytes.size(), digest, &size, EVP_sha256(), nullptr) != 1)
    throw std::runtime_error("sha256_hex: OpenSSL's SHA-256 failed");
  std::string hex;
  char buf[3];
  for (unsigned int i = 0; i < size; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", digest[i]);
    hex += buf;
  }
  return hex;
}

}  // namespace binpick::objects
