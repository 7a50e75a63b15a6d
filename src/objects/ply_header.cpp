#include "binpick/objects/ply_header.hpp"

#include <stdexcept>

#include "shown.hpp"

namespace binpick::objects {

namespace {

using detail::shown;

std::vector<std::string_view> words(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
  return out;
}

// Bytes of a PLY scalar type in a binary file; 0 for a word that is no type.
std::uint64_t type_bytes(std::string_view t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32") return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

bool integer_type(std::string_view t) { return type_bytes(t) != 0 && t != "float" && t != "float32" && t != "double" && t != "float64"; }

[[noreturn]] void bad(int line, const std::string& what) {
  throw std::invalid_argument("PLY header line " + std::to_string(line) + ": " + what);
}

}  // namespace

PlyHeader read_ply_header(std::string_view file) {
  PlyHeader h;
  bool have_format = false;
  bool ended = false;
  std::size_t pos = 0;
  int number = 0;
  while (!ended) {
    const std::size_t eol = file.find('\n', pos);
    if (eol == std::string_view::npos)
      throw std::invalid_argument(number == 0 ? "not a PLY file: no line ends" : "PLY header has no end_header line");
    std::string_view line = file.substr(pos, eol - pos);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos = eol + 1;
    ++number;
    const std::vector<std::string_view> w = words(line);
    if (number == 1) {
      if (w.size() != 1 || w[0] != "ply") throw std::invalid_argument("not a PLY file: the first line is not 'ply'");
      continue;
    }
    if (w.empty()) bad(number, "empty line");
    const std::string_view key = w[0];
    if (key == "comment" || key == "obj_info") continue;
    if (key == "format") {
      if (have_format) bad(number, "a second format line");
      if (w.size() != 3 || (w[2] != "1.0" && w[2] != "1")) bad(number, "expected 'format FORMAT 1.0'");
      if (w[1] == "ascii") h.format = PlyFormat::kAscii;
      else if (w[1] == "binary_little_endian") h.format = PlyFormat::kBinaryLittleEndian;
      else if (w[1] == "binary_big_endian") h.format = PlyFormat::kBinaryBigEndian;
      else bad(number, "unknown format '" + shown(w[1]) + "' (ascii, binary_little_endian or binary_big_endian)");
      have_format = true;
      continue;
    }
    if (!have_format) bad(number, "'" + shown(key) + "' before the format line");
    if (key == "element") {
      if (w.size() != 3) bad(number, "expected 'element NAME COUNT'");
      std::uint64_t count = 0;
      for (char c : w[2]) {
        if (c < '0' || c > '9') bad(number, "element count '" + shown(w[2]) + "' is not a whole number");
        if (count > (UINT64_MAX - 9) / 10) bad(number, "element count '" + shown(w[2]) + "' is too large");
        count = count * 10 + std::uint64_t(c - '0');
      }
      h.elements.push_back({std::string(w[1]), count, 0});
    } else if (key == "property") {
      if (h.elements.empty()) bad(number, "a property before any element");
      PlyElement& e = h.elements.back();
      const bool binary = h.format != PlyFormat::kAscii;
      if (w.size() == 5 && w[1] == "list") {
        if (!integer_type(w[2])) bad(number, "list count type '" + shown(w[2]) + "' is not an integer type");
        if (type_bytes(w[3]) == 0) bad(number, "unknown property type '" + shown(w[3]) + "'");
        e.min_bytes += binary ? type_bytes(w[2]) : 2;
      } else if (w.size() == 3) {
        if (type_bytes(w[1]) == 0) bad(number, "unknown property type '" + shown(w[1]) + "'");
        e.min_bytes += binary ? type_bytes(w[1]) : 2;
      } else {
        bad(number, "expected 'property TYPE NAME' or 'property list COUNT_TYPE ITEM_TYPE NAME'");
      }
    } else if (key == "end_header") {
      if (w.size() != 1) bad(number, "words after end_header");
      ended = true;
    } else if ((key[0] >= '0' && key[0] <= '9') || key[0] == '-' || key[0] == '.') {
      bad(number, "data before end_header (the header has no end_header line?)");
    } else {
      bad(number, "unknown keyword '" + shown(key) + "'");
    }
  }
  if (!have_format) throw std::invalid_argument("PLY header has no format line");
  h.size_bytes = pos;
  // Every element must fit in what follows (ASCII: the last value of the
  // file needs no separator after it).
  std::uint64_t left = file.size() - pos + (h.format == PlyFormat::kAscii ? 1 : 0);
  for (const PlyElement& e : h.elements) {
    if (e.min_bytes == 0) {
      if (e.count > 0) throw std::invalid_argument("PLY element '" + shown(e.name) + "' has no properties");
      continue;
    }
    if (e.count > left / e.min_bytes)
      throw std::invalid_argument("PLY element '" + shown(e.name) + "' claims " + std::to_string(e.count) +
                                  " entries of at least " + std::to_string(e.min_bytes) + " bytes, but only " +
                                  std::to_string(file.size() - pos) + " bytes follow the header");
    left -= e.count * e.min_bytes;
  }
  return h;
}

}  // namespace binpick::objects
