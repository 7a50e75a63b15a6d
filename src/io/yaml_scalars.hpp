// Private to binpick::io: strict conversion of YAML scalars, shared by the
// camera, config, experiment and cell-file readers.
//
// yaml-cpp's Node::as<T>() is too lenient for input checking: it reads "010"
// as octal, accepts quoted strings as numbers and reports failures without
// the key. These helpers parse with std::from_chars (locale-independent),
// accept YAML's .nan/.inf spellings so they can be reported as non-finite,
// and throw InputError naming the file, the dotted key and the YAML line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <system_error>

#include "binpick/io/error.hpp"

namespace binpick::io::detail {

/// `v` in the shortest of 15-17 significant digits that reads back to the
/// same double, NaN and infinities in YAML's spellings (so a reader names
/// them): for files that must round-trip and for messages.
inline std::string format_double(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  char buffer[32];
  for (int precision = 15; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
    if (std::strtod(buffer, nullptr) == v) break;
  }
  return buffer;
}

// A key missing from a const mapping reads as an *invalid* node in yaml-cpp:
// IsDefined() is false and Type(), IsScalar() and Mark() throw
// YAML::InvalidNode. Every helper here asks IsDefined() first, so a missing
// key reads as "nothing" (found by fuzz_experiment: a `paper:` row without
// its "mt" escaped as YAML::InvalidNode).

/// " (line N)" for messages, empty when yaml-cpp knows no position.
inline std::string yaml_line(const YAML::Node& node) {
  if (!node.IsDefined()) return {};
  const YAML::Mark mark = node.Mark();
  if (mark.is_null() || mark.line < 0) return {};
  return " (line " + std::to_string(mark.line + 1) + ")";
}

/// What a node holds, for "expected X, got Y" messages.
inline std::string describe_node(const YAML::Node& node) {
  if (!node.IsDefined()) return "nothing";
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
      return "nothing";
    case YAML::NodeType::Null:
      return "null";
    case YAML::NodeType::Sequence:
      return "a sequence";
    case YAML::NodeType::Map:
      return "a mapping";
    case YAML::NodeType::Scalar:
      break;
  }
  // yaml-cpp tags quoted scalars "!"; plain ones "?".
  if (node.Tag() == "!") return "the string \"" + node.Scalar() + "\"";
  return "'" + node.Scalar() + "'";
}

/// A yaml-cpp parse error as one line: its message and, when known, the line.
inline std::string yaml_error_text(const YAML::Exception& e) {
  std::string text = "malformed YAML: " + e.msg;
  if (!e.mark.is_null()) text += " (line " + std::to_string(e.mark.line + 1) + ")";
  return text;
}

[[noreturn]] inline void fail(const std::string& file, const std::string& key,
                              const YAML::Node& node, const std::string& problem) {
  throw InputError(file, key + ": " + problem + yaml_line(node));
}

/// True for an unquoted scalar (a quoted "5" is a string, not a number).
inline bool is_plain_scalar(const YAML::Node& node) {
  return node.IsDefined() && node.IsScalar() && node.Tag() != "!";
}

/// A YAML float: decimal or exponent notation, or .nan / .inf / -.inf.
/// Non-finite values are returned as such; the caller decides.
inline bool parse_yaml_double(const std::string& text, double& value) {
  std::string s = text;
  bool negative = false;
  if (!s.empty() && (s[0] == '+' || s[0] == '-')) {
    negative = s[0] == '-';
    s.erase(0, 1);
  }
  if (s == ".nan" || s == ".NaN" || s == ".NAN") {
    if (negative || text[0] == '+') return false;
    value = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
  if (s == ".inf" || s == ".Inf" || s == ".INF") {
    value = negative ? -std::numeric_limits<double>::infinity()
                     : std::numeric_limits<double>::infinity();
    return true;
  }
  // from_chars would also take "nan", "inf" and "1e"; insist on a digit first
  // (or ".5") so that only YAML's spellings name the specials.
  if (s.empty() ||
      !(std::isdigit(static_cast<unsigned char>(s[0])) ||
        (s[0] == '.' && s.size() > 1 && std::isdigit(static_cast<unsigned char>(s[1]))))) {
    return false;
  }
  double parsed = 0.0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(begin, end, parsed, std::chars_format::general);
  if (ec != std::errc() || ptr != end) return false;
  value = negative ? -parsed : parsed;
  return true;
}

/// A finite number.
inline double to_double(const std::string& file, const std::string& key, const YAML::Node& node) {
  double value = 0.0;
  if (!is_plain_scalar(node) || !parse_yaml_double(node.Scalar(), value)) {
    fail(file, key, node, "expected a number, got " + describe_node(node));
  }
  if (!std::isfinite(value)) {
    fail(file, key, node, "expected a finite number, got " + node.Scalar());
  }
  return value;
}

/// A decimal integer in [INT_MIN, INT_MAX] ("5", "-3"; not "5.0" or "0x5").
inline int to_int(const std::string& file, const std::string& key, const YAML::Node& node) {
  if (!is_plain_scalar(node)) {
    fail(file, key, node, "expected an integer, got " + describe_node(node));
  }
  std::string s = node.Scalar();
  if (!s.empty() && s[0] == '+') s.erase(0, 1);
  long long parsed = 0;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, parsed);
  if (ec == std::errc::result_out_of_range ||
      (ec == std::errc() && ptr == end &&
       (parsed < std::numeric_limits<int>::min() || parsed > std::numeric_limits<int>::max()))) {
    fail(file, key, node, "integer " + node.Scalar() + " is out of range");
  }
  if (s.empty() || ec != std::errc() || ptr != end) {
    fail(file, key, node, "expected an integer, got " + describe_node(node));
  }
  return static_cast<int>(parsed);
}

/// A string (plain or quoted scalar).
inline std::string to_string_value(const std::string& file, const std::string& key,
                                   const YAML::Node& node) {
  if (!node.IsDefined() || !node.IsScalar()) fail(file, key, node, "expected a string, got " + describe_node(node));
  return node.Scalar();
}

/// The key of a mapping entry as a string; a non-scalar key is an error.
inline std::string key_name(const std::string& file, const std::string& parent,
                            const YAML::Node& key) {
  if (!key.IsDefined() || !key.IsScalar()) {
    fail(file, parent.empty() ? std::string("(top level)") : parent, key,
         "mapping keys must be strings, got " + describe_node(key));
  }
  return parent.empty() ? key.Scalar() : parent + "." + key.Scalar();
}

}  // namespace binpick::io::detail
