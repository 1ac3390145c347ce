// libFuzzer target: genome text against the tower3 vocabulary. A parsed tree must be
// structurally valid and survive the text round trip (Tree <-> text is a bijection).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "btforge/bt/genome.hpp"
#include "fuzz/tower3.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace btforge;
  const auto& vocabulary = fuzz::tower3().grounded.vocabulary;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const auto r = fuzz::check_round_trip(text, vocabulary, bt::parse_genome, bt::to_genome);
  if (!r.parsed.ok()) {
    for (const auto& e : r.parsed.errors) fuzz::require(e.offset <= size, "error offset within the text");
    return 0;
  }
  fuzz::require(bt::to_genome(r.reparsed.tree, vocabulary) == r.printed, "printing is stable");
  return 0;
}
