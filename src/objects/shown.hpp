// Private to binpick::objects: bytes from a file as they may be shown in a
// message (the PLY and GLB header checks).
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

namespace binpick::objects::detail {

/// `bytes` with every byte outside printable ASCII written as \xNN.
inline std::string shown(std::string_view bytes) {
  std::string s;
  for (unsigned char c : bytes) {
    if (c >= 0x20 && c < 0x7f) {
      s += static_cast<char>(c);
    } else {
      char hex[8];
      std::snprintf(hex, sizeof hex, "\\x%02x", c);
      s += hex;
    }
  }
  return s;
}

}  // namespace binpick::objects::detail
