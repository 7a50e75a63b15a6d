// Test meshes (a box, an L-shaped prism, a cup) and writers for the file
// formats the importer reads, so that import tests make their own inputs.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "binpick/objects/mesh.hpp"

namespace binpick::test_meshes {

using objects::Mesh;

/// Axis-aligned box centred at `centre`, outward triangles.
inline Mesh box(const Eigen::Vector3d& size, const Eigen::Vector3d& centre = Eigen::Vector3d::Zero()) {
  Mesh m;
  for (int i = 0; i < 8; ++i)
    m.vertices.push_back(centre + 0.5 * Eigen::Vector3d((i & 1) ? size.x() : -size.x(), (i & 2) ? size.y() : -size.y(),
                                                        (i & 4) ? size.z() : -size.z()));
  const int faces[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& f : faces) {
    m.triangles.emplace_back(f[0], f[1], f[2]);
    m.triangles.emplace_back(f[0], f[2], f[3]);
  }
  return m;
}

/// A counter-clockwise polygon in x-y (with its cap triangulation) extruded
/// along z from 0 to `depth`.
inline Mesh extrude(const std::vector<Eigen::Vector2d>& polygon, const std::vector<Eigen::Vector3i>& cap,
                    double depth) {
  Mesh m;
  const int n = static_cast<int>(polygon.size());
  for (const auto& p : polygon) m.vertices.emplace_back(p.x(), p.y(), 0.0);
  for (const auto& p : polygon) m.vertices.emplace_back(p.x(), p.y(), depth);
  for (const auto& t : cap) {
    m.triangles.emplace_back(t[0], t[2], t[1]);          // bottom, facing -z
    m.triangles.emplace_back(t[0] + n, t[1] + n, t[2] + n);  // top, facing +z
  }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    m.triangles.emplace_back(i, j, j + n);
    m.triangles.emplace_back(i, j + n, i + n);
  }
  return m;
}

/// An L-shaped prism: legs `a` x `t` and `t` x `b` in x-y, `depth` thick.
/// Volume (a t + (b - t) t) depth.
inline Mesh l_shape(double a, double b, double t, double depth) {
  const std::vector<Eigen::Vector2d> poly = {{0, 0}, {a, 0}, {a, t}, {t, t}, {t, b}, {0, b}};
  // Fan from the re-entrant corner (3).
  return extrude(poly, {{3, 4, 5}, {3, 5, 0}, {3, 0, 1}, {3, 1, 2}}, depth);
}

/// An open-top cup: outer radius `r`, wall `wall`, height `h`, bottom
/// `bottom` thick, `segments` around, axis z, base at z = 0.
/// Volume ~ pi (r^2 h - (r - wall)^2 (h - bottom)).
inline Mesh cup(double r, double wall, double h, double bottom, int segments = 32) {
  const double ri = r - wall;
  // The profile (radius, z) around the section, revolved about z.
  const std::vector<Eigen::Vector2d> profile = {{0, 0}, {r, 0}, {r, h}, {ri, h}, {ri, bottom}, {0, bottom}};
  Mesh m;
  const int np = static_cast<int>(profile.size());
  auto id = [&](int k, int j) { return k * segments + (j % segments); };
  for (int k = 0; k < np; ++k)
    for (int j = 0; j < segments; ++j) {
      const double a = 2.0 * M_PI * j / segments;
      m.vertices.emplace_back(profile[k].x() * std::cos(a), profile[k].x() * std::sin(a), profile[k].y());
    }
  for (int k = 0; k < np - 1; ++k)
    for (int j = 0; j < segments; ++j) {
      const int A = id(k, j), B = id(k + 1, j), C = id(k + 1, j + 1), D = id(k, j + 1);
      m.triangles.emplace_back(A, D, C);
      m.triangles.emplace_back(A, C, B);
    }
  // The points on the axis coincide: weld them (and drop the slivers).
  return objects::cleaned(m, 1e-12);
}

inline double cup_volume(double r, double wall, double h, double bottom, int segments = 32) {
  // The polygon's area over the circle's: the revolved polygon is a prism
  // of an n-gon.
  const double f = segments / (2.0 * M_PI) * std::sin(2.0 * M_PI / segments);
  return f * M_PI * (r * r * h - (r - wall) * (r - wall) * (h - bottom));
}

inline std::string num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.9g", x);
  return buf;
}

inline std::string obj(const Mesh& m) {
  std::string s = "# test mesh\no part\n";
  for (const auto& v : m.vertices) s += "v " + num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + "\n";
  for (const auto& t : m.triangles)
    s += "f " + std::to_string(t[0] + 1) + " " + std::to_string(t[1] + 1) + " " + std::to_string(t[2] + 1) + "\n";
  return s;
}

inline std::string stl_ascii(const Mesh& m) {
  std::string s = "solid test\n";
  for (const auto& t : m.triangles) {
    const Eigen::Vector3d n =
        (m.vertices[t[1]] - m.vertices[t[0]]).cross(m.vertices[t[2]] - m.vertices[t[0]]).normalized();
    s += " facet normal " + num(n.x()) + " " + num(n.y()) + " " + num(n.z()) + "\n  outer loop\n";
    for (int k = 0; k < 3; ++k) {
      const auto& v = m.vertices[t[k]];
      s += "   vertex " + num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + "\n";
    }
    s += "  endloop\n endfacet\n";
  }
  return s + "endsolid test\n";
}

inline void put_f32(std::string& s, float f) {
  char b[4];
  std::memcpy(b, &f, 4);
  s.append(b, 4);
}
inline void put_u32(std::string& s, std::uint32_t u) {
  for (int i = 0; i < 4; ++i) s += static_cast<char>((u >> (8 * i)) & 0xff);
}

/// Binary STL (little-endian): 80-byte header, count, 50 bytes a triangle.
inline std::string stl_binary(const Mesh& m) {
  std::string s(80, ' ');
  s.replace(0, 11, "binary test");
  put_u32(s, static_cast<std::uint32_t>(m.triangles.size()));
  for (const auto& t : m.triangles) {
    for (int k = 0; k < 3; ++k) put_f32(s, 0.0f);
    for (int k = 0; k < 3; ++k)
      for (int c = 0; c < 3; ++c) put_f32(s, static_cast<float>(m.vertices[t[k]][c]));
    s += std::string(2, '\0');
  }
  return s;
}

inline std::string ply_ascii(const Mesh& m) {
  std::string s = "ply\nformat ascii 1.0\nelement vertex " + std::to_string(m.vertices.size()) +
                  "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
                  std::to_string(m.triangles.size()) + "\nproperty list uchar int vertex_indices\nend_header\n";
  for (const auto& v : m.vertices) s += num(v.x()) + " " + num(v.y()) + " " + num(v.z()) + "\n";
  for (const auto& t : m.triangles)
    s += "3 " + std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "\n";
  return s;
}

inline std::string base64(const std::string& in) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < in.size(); i += 3) {
    const std::uint32_t v = (std::uint8_t(in[i]) << 16) | (std::uint8_t(in[i + 1]) << 8) | std::uint8_t(in[i + 2]);
    for (int s = 18; s >= 0; s -= 6) out += k[(v >> s) & 63];
  }
  if (i + 1 == in.size()) {
    const std::uint32_t v = std::uint8_t(in[i]) << 16;
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += "==";
  } else if (i + 2 == in.size()) {
    const std::uint32_t v = (std::uint8_t(in[i]) << 16) | (std::uint8_t(in[i + 1]) << 8);
    out += k[(v >> 18) & 63];
    out += k[(v >> 12) & 63];
    out += k[(v >> 6) & 63];
    out += '=';
  }
  return out;
}

/// glTF 2.0 with the buffer embedded (base64 data URI): one mesh under a
/// node with `translation` and a uniform `scale`.
inline std::string gltf(const Mesh& m, const Eigen::Vector3d& translation, double scale) {
  std::string buffer;
  Eigen::Vector3f lo = m.vertices.front().cast<float>(), hi = lo;
  for (const auto& v : m.vertices) {
    for (int c = 0; c < 3; ++c) put_f32(buffer, static_cast<float>(v[c]));
    lo = lo.cwiseMin(v.cast<float>());
    hi = hi.cwiseMax(v.cast<float>());
  }
  const std::size_t vbytes = buffer.size();
  for (const auto& t : m.triangles)
    for (int k = 0; k < 3; ++k) put_u32(buffer, static_cast<std::uint32_t>(t[k]));
  const std::size_t ibytes = buffer.size() - vbytes;
  std::string s = "{\"asset\":{\"version\":\"2.0\"},\"scene\":0,\"scenes\":[{\"nodes\":[0]}],";
  s += "\"nodes\":[{\"mesh\":0,\"translation\":[" + num(translation.x()) + "," + num(translation.y()) + "," +
       num(translation.z()) + "],\"scale\":[" + num(scale) + "," + num(scale) + "," + num(scale) + "]}],";
  s += "\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1,\"mode\":4}]}],";
  s += "\"buffers\":[{\"byteLength\":" + std::to_string(buffer.size()) +
       ",\"uri\":\"data:application/octet-stream;base64," + base64(buffer) + "\"}],";
  s += "\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":" + std::to_string(vbytes) +
       ",\"target\":34962},{\"buffer\":0,\"byteOffset\":" + std::to_string(vbytes) +
       ",\"byteLength\":" + std::to_string(ibytes) + ",\"target\":34963}],";
  s += "\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":" + std::to_string(m.vertices.size()) +
       ",\"type\":\"VEC3\",\"min\":[" + num(lo.x()) + "," + num(lo.y()) + "," + num(lo.z()) + "],\"max\":[" +
       num(hi.x()) + "," + num(hi.y()) + "," + num(hi.z()) + "]},";
  s += "{\"bufferView\":1,\"componentType\":5125,\"count\":" + std::to_string(3 * m.triangles.size()) +
       ",\"type\":\"SCALAR\"}]}\n";
  return s;
}

/// The mesh with every vertex rotated so that +z goes to +y (a z-up mesh as a
/// y-up file holds it).
inline Mesh z_to_y_up(Mesh m) {
  for (auto& v : m.vertices) v = Eigen::Vector3d(v.x(), v.z(), -v.y());
  return m;
}

}  // namespace binpick::test_meshes
