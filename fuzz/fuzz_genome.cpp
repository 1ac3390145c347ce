// libFuzzer target: genome text against the tower3 vocabulary. A parsed tree must be
// structurally valid and survive the text round trip (Tree <-> text is a bijection).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "bt/genome.hpp"
#include "fuzz/tower3.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace btforge;
  const auto& vocabulary = fuzz::tower3().grounded.vocabulary;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  bt::GenomeParse parsed = bt::parse_genome(text, vocabulary);
  if (!parsed.ok()) {
    fuzz::require(parsed.tree.empty(), "a failed parse returns an empty tree");
    for (const auto& e : parsed.errors) fuzz::require(e.offset <= size, "error offset within the text");
    return 0;
  }
  fuzz::require(parsed.tree.structure_error().empty(), "parsed tree is structurally valid");
  fuzz::require(static_cast<std::size_t>(parsed.tree.depth()) <= bt::kMaxTreeDepth, "depth within the import limit");
  fuzz::export_all_formats(parsed.tree, vocabulary);
  const std::string again = bt::to_genome(parsed.tree, vocabulary);
  bt::GenomeParse reparsed = bt::parse_genome(again, vocabulary);
  fuzz::require(reparsed.ok(), "printed genome parses");
  fuzz::require(reparsed.tree == parsed.tree, "genome round trip gives the same tree");
  fuzz::require(bt::to_genome(reparsed.tree, vocabulary) == again, "printing is stable");
  return 0;
}
