// Importing a user's mesh as a catalogue object: read any format assimp
// reads, scale, turn y-up into z-up, validate, simplify, decompose into convex
// parts (HACD), compute mass properties, and write the object's files and
// catalogue entry into a user object folder.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "binpick/objects/catalog.hpp"
#include "binpick/objects/mesh.hpp"

namespace binpick::objects {

/// Bad input to an import (unreadable file, bad mesh, bad option): the
/// message names the file and the problem.
class ImportError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

enum class UpAxis { kZ, kY };

struct ImportOptions {
  std::string name;                  ///< [a-z0-9_]+; empty: from the file name
  double scale = 1.0;                ///< metres per file unit (> 0)
  std::optional<double> mass_kg;     ///< given mass (> 0), else density x volume
  double density_kg_m3 = 500.0;      ///< used when no mass is given (> 0)
  std::optional<UpAxis> up;          ///< empty: y for glTF/GLB/DAE, z otherwise
  double friction = 0.8;
  std::string stands_for;            ///< empty: "imported from <file name>"
  int max_visual_triangles = 20000;  ///< visual mesh budget (vertex clustering above it)
  int max_hacd_triangles = 1000;     ///< the decomposition's input budget (HACD's time grows ~quadratically)
  int max_parts = 16;                ///< convex collision parts at most
  int max_hull_vertices = 64;        ///< vertices per part hull at most
  double hacd_concavity = 0.03;      ///< HACD's concavity limit, as a fraction of the bounding-box diagonal
  /// Throws ImportError naming `path` for a value out of range.
  void validate(const std::string& path) const;
};

/// Size limits of an importable object (largest extent) [m].
constexpr double kMinObjectSize_m = 0.005;
constexpr double kMaxObjectSize_m = 1.0;
/// The largest mesh file import_mesh() reads (assimp holds several copies of
/// it in memory) [bytes].
constexpr std::uintmax_t kMaxMeshFileBytes = std::uintmax_t(256) << 20;

struct ImportResult {
  CatalogEntry entry;          ///< files relative to the user folder: <name>/visual.obj, <name>/collision_NN.obj
  Mesh visual;                 ///< object frame: origin at the centre of mass, z up
  std::vector<Mesh> parts;     ///< convex hulls, object frame
  std::vector<std::string> warnings;
  int source_triangles = 0;    ///< as read, all meshes merged
  bool watertight = false;
  double mesh_volume_m3 = 0;   ///< of the closed mesh (0 when not watertight)
  double parts_volume_m3 = 0;  ///< sum of the part hulls' volumes (overlaps counted twice)
  double parts_union_volume_m3 = 0;  ///< the volume the parts cover together (sampled on a 48^3 grid)
};

/// Imports `path`. Throws ImportError (the file and the problem) for an
/// unreadable or corrupt file (with assimp's message; a PLY's header is
/// checked first, see ply_header.hpp), a file over kMaxMeshFileBytes, an empty mesh, NaN or
/// infinite vertices, only degenerate triangles, a size outside
/// [5 mm, 1 m], or bad options. Not watertight (volume then from the convex
/// hull) and a decomposition that fills cavities are warnings. Same file and
/// options give the same result, bit for bit.
ImportResult import_mesh(const std::string& path, const ImportOptions& options);

/// Where user objects live: $BINPICK_USER_OBJECTS if set and not empty,
/// else $HOME/.local/share/binpick/objects.
std::string default_user_objects_folder();

/// Writes the object into `folder` (created if needed): <name>/visual.obj,
/// <name>/collision_NN.obj, and the entry into folder/catalog.yaml (replacing
/// an entry of the same name; entries sorted by name). All or nothing: the
/// object's files are written to a temporary folder and renamed into place
/// with the catalogue. Refuses (ImportError) a folder that is one of
/// `read_only_folders` or whose catalogue holds objects not in category
/// "user" (the built-in set).
void write_user_object(const std::string& folder, const ImportResult& result,
                       const std::vector<std::string>& read_only_folders = {});

/// SHA-256 of a byte string, lower-case hex.
std::string sha256_hex(const std::string& bytes);

/// Vertex-clustering simplification: vertices are snapped to a cubic grid
/// (each cell's vertices replaced by their mean) and triangles that collapse
/// are dropped; the cell grows until at most `max_triangles` remain. Returns
/// the mesh unchanged when it is already within budget.
Mesh decimated(const Mesh& mesh, int max_triangles);

}  // namespace binpick::objects
