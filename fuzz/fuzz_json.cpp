// libFuzzer target: JSON tree import against the tower3 vocabulary. A parsed tree must be
// structurally valid, and exporting it and importing the export must give it back.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "btforge/bt/json.hpp"
#include "fuzz/tower3.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace btforge;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  fuzz::check_round_trip(text, fuzz::tower3().grounded.vocabulary, bt::parse_json_tree, bt::to_json_text);
  return 0;
}
