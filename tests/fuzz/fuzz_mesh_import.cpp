// libFuzzer target: objects::import_mesh, a user's mesh tried before a real
// run (assimp reads it; binpick cleans, measures and decomposes it with
// HACD). The input's first byte picks .obj, .stl, .ply, .gltf or .glb; the
// rest is the file. Small budgets keep one execution short (HACD's time grows about
// quadratically with its input). A refusal is objects::ImportError naming the
// file; any other exception escapes and is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "binpick/objects/import.hpp"
#include "scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const char* kExtensions[] = {".obj", ".stl", ".ply", ".gltf", ".glb"};
  const std::string path = binpick::fuzz::scratch_file(std::string("mesh") + kExtensions[data[0] % 5], data + 1, size - 1);
  binpick::objects::ImportOptions options;
  options.name = "fuzz";
  options.max_visual_triangles = 2000;
  options.max_hacd_triangles = 100;
  options.max_parts = 4;
  try {
    (void)binpick::objects::import_mesh(path, options);
  } catch (const binpick::objects::ImportError&) {
  }
  return 0;
}
