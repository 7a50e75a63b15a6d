// libFuzzer target: the RTDE codec as the client meets the controller's
// bytes. The input is a byte stream: it is split into messages, and each
// message's payload is decoded as what the client would take it for (a
// data package against a recipe chosen by the first byte of the input, a
// text message). A refusal is an RtdeError, as the client expects; any other
// exception escapes and is a finding. What decodes must encode back to the
// same payload.
#include <cstddef>
#include <cstdint>
#include <cstdlib>

#include "binpick/driver/rtde.hpp"

namespace rtde = binpick::driver::rtde;

namespace {

// A recipe of up to 8 variables, their types from the input's first bytes.
rtde::Recipe recipe_from(const std::uint8_t* data, std::size_t size, std::size_t* used) {
  rtde::Recipe recipe;
  recipe.id = 1;
  const std::size_t n = size > 0 ? data[0] % 9 : 0;
  *used = std::min(size, n + 1);
  for (std::size_t i = 1; i < *used; ++i) {
    recipe.names.push_back("v" + std::to_string(i));
    recipe.types.push_back(static_cast<rtde::ValueType>(data[i] % 10));
  }
  return recipe;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::size_t used = 0;
  const rtde::Recipe recipe = recipe_from(data, size, &used);
  rtde::Bytes buffer(data + used, data + size);
  std::vector<rtde::Message> messages;
  try {
    messages = rtde::split_messages(buffer);
  } catch (const binpick::driver::RtdeError&) {
    return 0;  // a header with a size under 3: refused, as it must be
  }
  for (const rtde::Message& m : messages) {
    try {
      const std::vector<rtde::Value> values = rtde::decode_data(recipe, m.payload);
      if (rtde::encode_data(recipe, values) != m.payload) std::abort();
    } catch (const binpick::driver::RtdeError&) {
    }
    try {
      const rtde::TextMessage text = rtde::decode_text_message(m.payload);
      (void)text.is_error();
    } catch (const binpick::driver::RtdeError&) {
    }
  }
  return 0;
}
