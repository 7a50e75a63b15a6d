// libFuzzer target: objects::read_catalog, an object catalogue
// (models/objects/catalog.yaml's layout, which `--catalog` and `objects
// import` folders use too). A refusal is std::runtime_error naming the file
// (io::InputError is one); anything else that escapes is a finding. What it
// reads must write back as YAML that reads back as the same catalogue.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "binpick/objects/catalog.hpp"
#include "scratch_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = binpick::fuzz::scratch_file("catalog.yaml", data, size);
  binpick::objects::Catalog catalog;
  try {
    catalog = binpick::objects::read_catalog(path);
  } catch (const std::runtime_error&) {
    return 0;
  }
  const std::string yaml = binpick::objects::catalog_yaml(catalog);
  const std::string again = binpick::fuzz::scratch_file(
      "catalog_again.yaml", reinterpret_cast<const std::uint8_t*>(yaml.data()), yaml.size());
  std::string twice;
  try {
    twice = binpick::objects::catalog_yaml(binpick::objects::read_catalog(again));
  } catch (const std::runtime_error& e) {
    std::fprintf(stderr, "a catalogue written by catalog_yaml does not read back: %s\n", e.what());
    std::abort();
  }
  if (twice != yaml) {
    std::fprintf(stderr, "a catalogue does not read back as itself:\n%s\n---\n%s\n", yaml.c_str(), twice.c_str());
    std::abort();
  }
  return 0;
}
